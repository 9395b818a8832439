"""Experiment sweeps (scenarios x seeds x methods) as Dask distributed tasks.

    python3 -m itplan.sweep SCENARIO... --trials N [--seed S] [--method it|tmp|both]
                            [--scheduler tcp://HOST:8786] --out FILE.csv

Each trial is one task: it plans the scenario with its seed and method and
returns the row `itplan bench` writes for it, with `scenario` first; the same
values for the same seeds apart from the timing columns. Without
--scheduler, a local cluster of this machine's cores (one process each) runs
them; with it, a running scheduler and its workers (start `dask-scheduler` on
one machine, `dask-worker tcp://HOST:8786` on the others). A worker that dies
loses no row: Dask runs its tasks again elsewhere.
"""
import argparse
import contextlib
import csv
import os
import sys

COLUMNS = ["scenario", "seed", "method", "solved", "preprocessing_s", "planning_s", "makespan", "cost",
           "motion_queries", "handoffs", "task_planning_s", "schedule_s", "graph_searches", "edge_checks", "status",
           "makespan_lower_bound"]
TIMINGS = {"preprocessing_s", "planning_s", "task_planning_s", "schedule_s"}


def trial(name, text, seed, method):
    """One trial, as `itplan bench` runs it: the row for `seed` and `method`,
    computed by the library's own bench row (the same code as the CSV's).
    Takes the scenario's text, so that workers on other machines need no file."""
    from . import _itplan

    return dict(zip(COLUMNS, [name] + _itplan._bench_fields(text, name, seed, method)))


def _methods(method):
    if method == "both":
        return ["it", "tmp"]
    if method not in ("it", "tmp"):
        raise ValueError(f"method must be it, tmp or both, not {method!r}")
    return [method]


SEED_MAX = 2**64 - 1


class SweepError(Exception):
    """A sweep that cannot start or go on (a scenario that is not UTF-8, a
    seed range beyond 64 bits, a scheduler that does not answer): str() is
    the sentence the command line prints."""


def _read_scenario(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise SweepError(f"{path}: cannot read it ({e.strerror})") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SweepError(f"{path}: not UTF-8 text (byte 0x{data[e.start]:02x} at offset {e.start}); "
                         "scenario files are UTF-8") from None


def _first_seed(name, text, seed):
    """`seed`, or, as `itplan bench` takes it, the scenario's own, else itplan.DEFAULT_SEED."""
    if seed is not None:
        return seed
    import itplan

    own = itplan.Scenario.from_yaml(text, name=name).seed
    return itplan.DEFAULT_SEED if own is None else own


def _check_seeds(seed, trials):
    if not 0 <= seed <= SEED_MAX:
        raise SweepError(f"seed {seed} is outside 0 to 2^64 - 1")
    if seed + trials - 1 > SEED_MAX:
        raise SweepError(f"seeds {seed} to {seed + trials - 1} go beyond 2^64 - 1: give a smaller --seed or fewer "
                         "--trials")


def _jobs(texts, trials, method):
    """The trials in bench's order, made one at a time (a sweep of 10^8
    trials never holds them all); `texts` holds (path, text, first seed)."""
    methods = _methods(method)
    for path, text, first in texts:
        for i in range(trials):
            for m in methods:
                yield path, text, first + i, m


_GUARD = 'if __name__ == "__main__":'


def _run_as_mp_main():
    """Whether a caller is a script that multiprocessing runs again in a
    process it spawns (as __mp_main__)."""
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_globals.get("__name__") == "__mp_main__":
            return True
        frame = frame.f_back
    return False


@contextlib.contextmanager
def _workers_without_the_main_script():
    """Dask starts its worker processes with multiprocessing's spawn, which
    runs the main script again in each unless the script guards its work
    with `if __name__ == "__main__":`; an unguarded script calling run()
    would start clusters in its workers without end. The workers need
    nothing of the script (trials are this module's own functions), so while
    they start the main module does not say where it came from."""
    main = sys.modules.get("__main__")
    saved = {k: vars(main)[k] for k in ("__file__", "__spec__") if main is not None and k in vars(main)}
    try:
        if "__file__" in saved:
            del main.__file__
        if "__spec__" in saved:
            main.__spec__ = None
        yield
    finally:
        for k, v in saved.items():
            setattr(main, k, v)


def iter_rows(scenarios, trials, seed=1, method="it", client=None, progress=None, window=None):
    """The rows of `run`, yielded in order as they come in; at most `window`
    trials (default: four per worker thread, at least 16) are submitted
    ahead of the first row not yet yielded."""
    import distributed

    if _run_as_mp_main():
        raise RuntimeError("itplan.sweep was called while a process multiprocessing started ran the main script "
                           "again; call it under " + _GUARD + " (docs/python.md, \"Sweeps on a cluster\")")
    if trials < 1:
        raise ValueError("trials must be at least 1")
    _methods(method)
    texts = []
    for path in scenarios:
        text = _read_scenario(path)
        first = _first_seed(path, text, seed)
        _check_seeds(first, trials)
        texts.append((path, text, first))
    total = len(texts) * trials * len(_methods(method))
    own = client is None
    cluster = None
    if own:
        with _workers_without_the_main_script():
            cluster = distributed.LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                               dashboard_address=None)
        client = distributed.Client(cluster)
    try:
        if window is None:
            threads = sum(client.nthreads().values()) or 1
            window = max(16, 4 * threads)
        jobs = _jobs(texts, trials, method)
        pending = {}  # index -> future
        done = {}  # index -> row, waiting for the rows before it
        queue = distributed.as_completed()
        submitted = next_row = finished = 0

        def submit_more():
            nonlocal submitted
            while submitted < total and submitted - next_row < window:
                # Not pure: two equal trials are two runs (their timings
                # differ); a task whose worker dies is run again, up to three times.
                future = client.submit(trial, *next(jobs), pure=False, retries=3)
                future.index = submitted
                pending[submitted] = future
                queue.add(future)
                submitted += 1

        submit_more()
        while next_row < total:
            future = next(queue)
            done[future.index] = future.result()
            del pending[future.index]
            finished += 1
            if progress:
                progress(finished, total)
            while next_row in done:
                yield done.pop(next_row)
                next_row += 1
            submit_more()
    finally:
        if own:
            client.close()
            cluster.close()


def run(scenarios, trials, seed=1, method="it", client=None, progress=None):
    """Every trial of every scenario (paths) on Dask: rows as dicts, in the
    order `itplan bench` writes them (scenario by scenario, seed by seed, it
    before tmp). `seed` is the first trial's (1 by default, as
    docs/formats.md section 5 gives it; None: each scenario's own, else
    itplan.DEFAULT_SEED, as `itplan bench` and `python3 -m itplan.sweep`
    take it). `client` is a distributed.Client; None: a local cluster."""
    return list(iter_rows(scenarios, trials, seed, method, client, progress))


def _output_problem(path):
    """Why `path` cannot be the CSV written, or None (checked before any trial)."""
    if not path:
        return "expected a file name, found an empty path"
    if os.path.isdir(path):
        return f"'{path}' is a folder, expected a file"
    folder = os.path.dirname(os.path.abspath(path))
    at = folder
    while not os.path.exists(at):
        at = os.path.dirname(at)
    if not os.path.isdir(at):
        return f"'{path}' cannot be made: '{at}' is a file, not a folder"
    if not os.access(at, os.W_OK | os.X_OK):
        return f"'{path}' cannot be made: no permission to write in '{at}'"
    return None


def write_csv(rows, path):
    """Writes the rows (any iterable: each is written as it comes) through
    PATH.partial and a rename; on any failure or interruption the partial
    file is removed. A file that cannot be written raises SweepError with
    the reason; the rows' own errors pass through."""
    partial = path + ".partial"

    def cannot(e):
        return SweepError(f"--out: cannot write '{path}': {e.strerror or e}")

    try:
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        f = open(partial, "w", newline="", encoding="utf-8")
    except OSError as e:
        raise cannot(e) from None
    count = 0
    done = False
    try:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        try:
            w.writeheader()
        except OSError as e:
            raise cannot(e) from None
        for row in rows:
            try:
                w.writerow(row)
            except OSError as e:
                raise cannot(e) from None
            count += 1
        try:
            f.close()
            os.replace(partial, path)
        except OSError as e:
            raise cannot(e) from None
        done = True
    finally:
        if not done:
            try:
                f.close()  # a full disk fails this flush too: the file goes anyway
            except OSError:
                pass
            try:
                os.remove(partial)
            except OSError:
                pass
    return count


def _exit_on_signal(signum, frame):
    raise SystemExit(128 + signum)  # unwinds through write_csv, which removes its partial file


def main(argv=None, connect_timeout="30s"):
    import signal

    parser = argparse.ArgumentParser(prog="python3 -m itplan.sweep", description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="+", metavar="SCENARIO")
    parser.add_argument("--trials", type=int, required=True, help="trials per scenario and method")
    parser.add_argument("--seed", type=int, default=None,
                        help="the first trial's seed; the next count up (default: the scenario's, else 1)")
    parser.add_argument("--method", default="it", choices=["it", "tmp", "both"], help="(default: it)")
    parser.add_argument("--scheduler", help="a running Dask scheduler, tcp://HOST:8786 (default: a local cluster)")
    parser.add_argument("--out", required=True, help="the CSV to write")
    args = parser.parse_args(argv)
    if args.trials < 1:
        parser.error("--trials must be at least 1")
    if args.seed is not None and args.seed < 0:
        parser.error("--seed must be 0 or more")
    problem = _output_problem(args.out)
    if problem:
        parser.error(f"--out: {problem}")
    for path in args.scenarios:
        if not os.path.isfile(path):
            parser.error(f"{path}: no such scenario file")
    for signum in (signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
        if signal.getsignal(signum) != signal.SIG_IGN:
            signal.signal(signum, _exit_on_signal)
    import itplan

    progress = None
    if sys.stderr.isatty():
        def progress(done, total):
            print(f"\ritplan sweep: {done}/{total} trials", end="", file=sys.stderr, flush=True)
    client = None
    try:
        try:
            for path in args.scenarios:
                _check_seeds(_first_seed(path, _read_scenario(path), args.seed), args.trials)
            if args.scheduler:
                import distributed

                try:
                    client = distributed.Client(args.scheduler, timeout=connect_timeout)
                except (OSError, TimeoutError) as e:
                    raise SweepError(f"--scheduler: no Dask scheduler answered at {args.scheduler} within "
                                     f"{connect_timeout} ({type(e).__name__})") from None
            count = write_csv(iter_rows(args.scenarios, args.trials, args.seed, args.method, client, progress),
                              args.out)
        finally:
            if client is not None:
                client.close()
    except SweepError as e:
        print(f"itplan sweep: {e}", file=sys.stderr)
        return 2
    except itplan.InputError as e:
        print(str(e), file=sys.stderr)
        return 2
    if progress:
        print(file=sys.stderr)
    print(f"wrote {args.out}: {count} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
