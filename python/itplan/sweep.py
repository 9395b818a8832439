"""Experiment sweeps (scenarios x parameter grid x seeds x methods) as Dask distributed tasks.

    python3 -m itplan.sweep SCENARIO... --trials N [--seed S] [--method it|tmp|both]
                            [--set KEY=V1,V2,...]... [--scheduler tcp://HOST:8786] --out FILE.csv

Each trial is one task: it plans the scenario with its seed and method and
returns the row `itplan bench` writes for it, with `scenario` first, then
one column per --set key; the same values for the same seeds apart from the
timing columns. --set varies a key of the scenario file, named by its path
(planner.samples, agent_types.boat.speed, templates.dock.handoff_cost,
robots.0.start): every combination of the values given is swept. Rows are
written as they finish, in order, and a summary is printed at the end. Without
--scheduler, a local cluster of this machine's cores (one process each) runs
them; with it, a running scheduler and its workers (start `dask-scheduler` on
one machine, `dask-worker tcp://HOST:8786` on the others). A worker that dies
loses no row: Dask runs its tasks again elsewhere.
"""
import argparse
import contextlib
import csv
import os
import re
import sys

import itertools

from . import _itplan

# The bench CSV's columns and their types, from the library's one table
# (run::bench_columns), with `scenario` first. Timings are the columns
# whose name ends in `_s`, as in plan.json's stats.
_COLUMN_TYPES = _itplan._bench_columns()
COLUMNS = ["scenario"] + [name for name, _ in _COLUMN_TYPES]
TIMINGS = {name for name, _ in _COLUMN_TYPES if name.endswith("_s")}
# The row's numbers as Python numbers; the rest are text. A figure the row
# leaves empty (the makespan of an unsolved trial) is None.
INTEGERS = {name for name, kind in _COLUMN_TYPES if kind in ("INTEGER", "BOOLEAN")}
FLOATS = {name for name, kind in _COLUMN_TYPES if kind == "REAL"}


def _typed(column, text):
    if column in INTEGERS:
        return int(text)
    if column in FLOATS:
        return float(text) if text != "" else None
    return text


def trial(name, text, seed, method):
    """One trial, as `itplan bench` runs it: the row for `seed` and `method`,
    computed by the library's own bench row (the same code as the CSV's),
    its numbers as ints and floats. Takes the scenario's text, so that
    workers on other machines need no file."""
    fields = _itplan._bench_fields(text, name, seed, method)
    return dict([("scenario", name)] + [(c, _typed(c, v)) for c, v in zip(COLUMNS[1:], fields)])


def _csv_text(column, value):
    """A row's value as bench writes it: six decimals for its figures."""
    if value is None:
        return ""
    if column in FLOATS:
        return f"{value:.6f}"
    if column not in COLUMNS:  # a grid's value, as YAML reads it back
        return _flow_text(value)
    return str(value)


_KEY_PART = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*|[0-9]+")


def check_key(key, origin="--set"):
    """A key path of names and list indices joined by dots, nothing else: a
    newline, a '#', a ':' or a quote would edit the YAML around the value
    (a hidden setting, a setting commented out)."""
    parts = str(key).split(".")
    bad = next((p for p in parts if not _KEY_PART.fullmatch(p)), None)
    if bad is not None:
        raise SweepError(f"{origin} {key!r}: expected a key path of names (letters, digits, _ and -) and list "
                         f"indices joined by dots, e.g. planner.samples or robots.0.start; found {bad!r}")
    return str(key)


def parse_setting(text):
    """`KEY=V1,V2,...` (a --set) as (key, [values]); each value read as YAML
    (400 an int, 2.5 a float, [5, 30, 0] a list, fast a string)."""
    import yaml

    key, equals, values = text.partition("=")
    key = key.strip()
    if not equals or not key or not values.strip():
        raise SweepError(f"--set {text!r}: expected KEY=VALUE[,VALUE...], e.g. planner.samples=400,800")
    check_key(key)
    try:
        parsed = yaml.safe_load("[" + values + "]")
    except yaml.YAMLError as e:
        raise SweepError(f"--set {key}: the values {values!r} are not YAML ({e.problem})") from None
    if not parsed or any(v is None for v in parsed):
        raise SweepError(f"--set {key}: expected values after '=', found {values!r}")
    return key, parsed


def _flow_text(value):
    """`value` as YAML on one line ('yes' quoted, so that no reader takes it for a boolean)."""
    import yaml

    text = yaml.safe_dump(value, default_flow_style=True, width=float("inf"), allow_unicode=True, sort_keys=False)
    text = text.replace("\n...\n", "").strip()
    if "\n" in text or "\r" in text:  # a value must stay on its line, whatever it holds
        raise SweepError(f"the value {value!r} does not fit on one line of YAML")
    return text


def _with_setting(text, key, value, where):
    """The text with `key` (a dotted path; numbers index lists) set to
    `value`: the value's own characters are replaced and nothing else, so
    comments, the order and every other number stay as they were. Every
    key on the way must be there; the last may be new (the loader then says
    whether it knows it), and is added to its mapping."""
    import yaml

    node = yaml.compose(text)
    parts = key.split(".")
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        at = ".".join(parts[:depth + 1])
        if isinstance(node, yaml.SequenceNode):
            if not part.isdigit() or int(part) >= len(node.value):
                raise SweepError(f"--set {key}: {where} has no {at} (a list of {len(node.value)}: give an index "
                                 "from 0)")
            child = node.value[int(part)]
        elif isinstance(node, yaml.MappingNode):
            child = next((v for k, v in node.value if isinstance(k, yaml.ScalarNode) and k.value == part), None)
            if child is None and not last:
                raise SweepError(f"--set {key}: {where} has no key {at}")
            if child is None:
                return _with_new_key(text, node, part, _flow_text(value))
        else:
            raise SweepError(f"--set {key}: {'.'.join(parts[:depth]) or 'the file'} in {where} is a value, not a "
                             "mapping or list")
        if last:
            return text[:child.start_mark.index] + _flow_text(value) + text[_end_of(child):]
        node = child
    return text


def _end_of(node):
    """Where a node's own text ends: a block list or mapping's marks reach
    over the blank lines and comments after it, which stay."""
    import yaml

    if isinstance(node, yaml.ScalarNode) or node.flow_style or not node.value:
        return node.end_mark.index
    last = node.value[-1]
    return _end_of(last[1] if isinstance(node, yaml.MappingNode) else last)


def _with_new_key(text, mapping, key, value):
    """The text with `key: value` added at the end of `mapping`."""
    end = mapping.end_mark.index
    if mapping.flow_style:  # {a: 1}: before the closing brace
        close = text.rindex("}", 0, end)
        return text[:close] + (", " if mapping.value else "") + f"{key}: {value}" + text[close:]
    # A block mapping: a line of its own, indented as its first key.
    column = mapping.value[0][0].start_mark.column if mapping.value else 0
    line = " " * column + f"{key}: {value}\n"
    at_line_start = end == 0 or text[end - 1] == "\n"
    return text[:end] + ("" if at_line_start else "\n") + line + text[end:]


def with_settings(name, text, settings):
    """The scenario text with each (key, value) of `settings` set, checked by
    the loader (bad input raises itplan.InputError, an unknown key
    SweepError), and the name that stands for it in messages."""
    if not settings:
        return name, text
    import itplan

    for key, value in settings:
        text = _with_setting(text, key, value, name)
    label = f"{name} [{', '.join(f'{k}={_value_text(v)}' for k, v in settings)}]"
    warnings = itplan._scenario_from_yaml(text, label).warnings  # the unwrapped loader: no Python warnings here
    for key, _ in settings:
        leaf = key.rsplit(".", 1)[-1]
        for w in warnings:
            if f"'{leaf}'" in w and "unknown" in w:
                raise SweepError(f"--set {key}: {w}")
    return label, text


def _value_text(value):
    """A grid value in a label or a summary: its YAML, without spaces."""
    return _flow_text(value).replace(" ", "")


def _methods(method):
    registered = [m["name"] for m in _itplan.methods()]
    if method == "both":
        return registered
    if method not in registered:
        raise ValueError(f"method must be {', '.join(registered)} or both, not {method!r}")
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


def _combinations(grid):
    """Every combination of the grid's values, as lists of (key, value), the
    last key varying fastest; one empty combination for no grid."""
    keys = list(grid)
    for values in itertools.product(*(grid[k] for k in keys)):
        yield list(zip(keys, values))


def _jobs(texts, trials, method):
    """The trials in bench's order, made one at a time (a sweep of 10^8
    trials never holds them all); `texts` holds (path, settings, name,
    text, first seed): scenario by scenario, combination by combination."""
    methods = _methods(method)
    for path, settings, name, text, first in texts:
        for i in range(trials):
            for m in methods:
                yield (path, settings), (name, text, first + i, m)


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


def _scenario_text(scenario):
    """(name, text) of a path or an itplan.Scenario."""
    import itplan

    if isinstance(scenario, itplan.Scenario):
        return scenario.name, scenario.to_yaml()
    path = os.fspath(scenario)
    return path, _read_scenario(path)


def _grid(grid):
    """The grid as {key: [values]}, checked."""
    if not grid:
        return {}
    out = {}
    for key, values in dict(grid).items():
        if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
            values = [values]
        values = list(values)
        if not values:
            raise SweepError(f"grid {key}: expected at least one value")
        out[check_key(key, "grid")] = values
    return out


def iter_rows(scenarios, trials, seed=1, method="it", client=None, progress=None, window=None, grid=None):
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
    grid = _grid(grid)
    texts = []
    for scenario in scenarios:
        path, text = _scenario_text(scenario)
        for settings in _combinations(grid):
            name, changed = with_settings(path, text, settings)
            first = _first_seed(name, changed, seed)
            _check_seeds(first, trials)
            texts.append((path, settings, name, changed, first))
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
                (path, settings), job = next(jobs)
                future = client.submit(trial, *job, pure=False, retries=3)
                future.index = submitted
                future.labels = path, settings
                pending[submitted] = future
                queue.add(future)
                submitted += 1

        submit_more()
        while next_row < total:
            future = next(queue)
            path, settings = future.labels
            row = future.result()
            # The scenario as given (its path), then the grid's values.
            done[future.index] = dict([("scenario", path)] + settings + [(k, v) for k, v in row.items()
                                                                         if k != "scenario"])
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


def run(scenarios, trials, seed=1, method="it", client=None, progress=None, grid=None):
    """Every trial of every scenario on Dask: rows as dicts, in the order
    `itplan bench` writes them (scenario by scenario, seed by seed, it
    before tmp), numbers as ints and floats (None for a figure an unsolved
    trial has not). `scenarios` are paths or itplan.Scenario objects (the
    column `scenario` is then its name). `grid` maps a key of the scenario
    file (a dotted path, as --set takes it) to the values to sweep: each
    combination is a scenario of its own, and each key a column after
    `scenario`. `seed` is the first trial's (1 by default, as
    docs/formats.md section 5 gives it; None: each scenario's own, else
    itplan.DEFAULT_SEED, as `itplan bench` and `python3 -m itplan.sweep`
    take it). `client` is a distributed.Client; None: a local cluster."""
    return list(iter_rows(scenarios, trials, seed, method, client, progress, grid=grid))


def _mean_sd(values, digits, unit=""):
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    mean = sum(values) / len(values)
    sd = (sum((v - mean) ** 2 for v in values) / (len(values) - 1)) ** 0.5 if len(values) > 1 else 0.0
    return f"{mean:.{digits}f} +- {sd:.{digits}f}{unit}"


def summary(rows):
    """What `itplan bench` prints, for each scenario, combination of the
    grid and method in the rows' order: trials solved, then the mean and
    sample standard deviation over the solved ones of the timings, the
    makespan (and its worst), the cost, motion queries and hand-offs."""
    groups = {}
    for r in rows:
        settings = tuple((k, _value_text(v)) for k, v in r.items() if k not in COLUMNS)
        groups.setdefault((r["scenario"], settings, r["method"]), []).append(r)
    lines = []
    for (scenario, settings, method), group in groups.items():
        solved = [r for r in group if r["solved"]]
        label = scenario + "".join(f", {k}={v}" for k, v in settings)
        lines.append(f"{label}, method {method}: {len(solved)}/{len(group)} trials solved (mean +- sd over the "
                     "solved)")
        figure = lambda column: [r[column] for r in solved]  # noqa: E731
        worst = max(figure("makespan"), default=None)
        lines.append(f"  preprocessing {_mean_sd(figure('preprocessing_s'), 4, ' s')}, task planning "
                     f"{_mean_sd(figure('task_planning_s'), 4, ' s')}, schedule {_mean_sd(figure('schedule_s'), 4, ' s')}")
        lines.append(f"  makespan {_mean_sd(figure('makespan'), 2, ' s')}"
                     f"{'' if worst is None else f' (worst {worst:.2f} s)'}, cost {_mean_sd(figure('cost'), 2, ' s')}, "
                     f"motion queries {_mean_sd(figure('motion_queries'), 1)}, hand-offs "
                     f"{_mean_sd(figure('handoffs'), 2)}")
    return "\n".join(lines) + ("\n" if lines else "")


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


def write_csv(rows, path, columns=COLUMNS, kept=None):
    """Writes the rows (any iterable: each is written and flushed as it
    comes, so PATH.partial fills as trials finish) through PATH.partial and
    a rename. A file that cannot be written raises SweepError with the
    reason and removes the partial file; the rows' own errors pass through
    and remove it too. An interruption (KeyboardInterrupt, SystemExit from a
    signal) keeps the rows written so far in PATH.partial and calls
    kept(count). Returns the number of rows."""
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
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        try:
            w.writeheader()
        except OSError as e:
            raise cannot(e) from None
        try:
            for row in rows:
                try:
                    w.writerow({k: _csv_text(k, v) for k, v in row.items()})
                    f.flush()
                except OSError as e:
                    raise cannot(e) from None
                count += 1
        except (KeyboardInterrupt, SystemExit):
            if kept is not None and count > 0:
                try:
                    f.close()
                    kept(count)
                    done = True  # the partial file stays, with its rows
                except OSError:
                    pass
            raise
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
    parser.add_argument("--method", default="it", choices=[m["name"] for m in _itplan.methods()] + ["both"],
                        help="a method `itplan methods` lists, or both: each in turn (default: it)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=V1,V2,...", dest="settings",
                        help="sweep a key of the scenario file over these values (YAML; repeat for a grid of "
                             "every combination), e.g. planner.samples=400,800 agent_types.boat.speed=2,3")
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
    rows = []

    def kept(count):
        print(f"itplan sweep: interrupted; the {count} rows written so far are in {args.out}.partial",
              file=sys.stderr)

    def collected(rows_in_order):
        for row in rows_in_order:
            rows.append(row)
            yield row

    try:
        try:
            grid = {}
            for text in args.settings:
                key, values = parse_setting(text)
                if key in grid:
                    raise SweepError(f"--set {key} is given twice: give all its values in one, separated by commas")
                grid[key] = values
            # Every combination loads (and its seeds fit) before any trial runs.
            for path in args.scenarios:
                text = _read_scenario(path)
                for settings in _combinations(grid):
                    name, changed = with_settings(path, text, settings)
                    _check_seeds(_first_seed(name, changed, args.seed), args.trials)
            if args.scheduler:
                import distributed

                try:
                    client = distributed.Client(args.scheduler, timeout=connect_timeout)
                except (OSError, TimeoutError) as e:
                    raise SweepError(f"--scheduler: no Dask scheduler answered at {args.scheduler} within "
                                     f"{connect_timeout} ({type(e).__name__})") from None
            columns = COLUMNS[:1] + list(grid) + COLUMNS[1:]
            count = write_csv(collected(iter_rows(args.scenarios, args.trials, args.seed, args.method, client,
                                                  progress, grid=grid)), args.out, columns, kept)
        finally:
            if client is not None:
                client.close()
    except KeyboardInterrupt:
        return 130
    except SweepError as e:
        print(f"itplan sweep: {e}", file=sys.stderr)
        return 2
    except itplan.InputError as e:
        print(str(e), file=sys.stderr)
        return 2
    if progress:
        print(file=sys.stderr)
    print(f"wrote {args.out}: {count} rows")
    print(summary(rows), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
