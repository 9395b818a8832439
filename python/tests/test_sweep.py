"""Sweeps on a real Dask cluster: a scheduler and two workers started here on
127.0.0.1 (and stopped), the rows compared with `itplan bench`, and a worker
killed in the middle of a sweep without losing a row."""
import csv
import os
import signal
import socket
import subprocess
import sys

import pytest

distributed = pytest.importorskip("distributed")

import itplan.sweep  # noqa: E402

from support import EXAMPLES, ITPLAN  # noqa: E402

TIMINGS = itplan.sweep.TIMINGS


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def cluster():
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    bin_dir = os.path.dirname(sys.executable)
    scheduler = subprocess.Popen([os.path.join(bin_dir, "dask-scheduler"), "--host", "127.0.0.1", "--port", str(port),
                                  "--no-dashboard"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers = [subprocess.Popen([os.path.join(bin_dir, "dask-worker"), address, "--nthreads", "1", "--no-dashboard",
                                 "--name", f"w{i}", "--death-timeout", "60"], env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL) for i in range(2)]
    client = distributed.Client(address, timeout="60s")
    try:
        client.wait_for_workers(2, timeout=60)
        yield address, client, workers
    finally:
        client.close()
        for p in workers + [scheduler]:
            p.terminate()
        for p in workers + [scheduler]:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=20)


def bench_rows(path, trials, seed, method, tmp_path):
    out = tmp_path / f"{os.path.basename(path)}.csv"
    subprocess.run([ITPLAN, "bench", path, "--trials", str(trials), "--seed", str(seed), "--method", method, "--out",
                    str(out)], check=True, capture_output=True, timeout=600)
    with open(out, newline="") as f:
        return [dict(r, scenario=path) for r in csv.DictReader(f)]


def untimed(rows):
    return [{k: v for k, v in r.items() if k not in TIMINGS} for r in rows]


def test_a_sweep_through_a_scheduler_gives_benchs_rows(cluster, tmp_path):
    address, _, _ = cluster
    scenarios = [os.path.join(EXAMPLES, "river.yaml"), os.path.join(EXAMPLES, "harbour.yaml")]
    out = tmp_path / "sweep.csv"
    run = subprocess.run([sys.executable, "-m", "itplan.sweep", *scenarios, "--trials", "3", "--seed", "7",
                          "--method", "both", "--scheduler", address, "--out", str(out)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    with open(out, newline="") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == itplan.sweep.COLUMNS
        rows = list(reader)
    expected = []
    for path in scenarios:
        expected += bench_rows(path, 3, 7, "both", tmp_path)
    assert untimed(rows) == untimed(expected)


def test_a_worker_that_dies_loses_no_row(cluster, tmp_path):
    address, client, workers = cluster
    # Trials of a few tenths of a second each, so that the sweep is still running when a worker goes.
    text = open(os.path.join(EXAMPLES, "river.yaml")).read().replace("samples: 400", "samples: 3000")
    path = tmp_path / "river-dense.yaml"
    path.write_text(text)
    killed = []

    def progress(done, total):
        if done >= 2 and not killed:
            workers[0].send_signal(signal.SIGKILL)
            killed.append(done)

    rows = itplan.sweep.run([str(path)], 12, seed=1, method="it", client=client, progress=progress)
    assert killed and killed[0] < 12, "the worker was not killed in the middle of the sweep"
    assert untimed(rows) == untimed(bench_rows(str(path), 12, 1, "it", tmp_path))
    # A fresh worker in its place, for whoever comes next.
    workers[0] = subprocess.Popen([os.path.join(os.path.dirname(sys.executable), "dask-worker"), address, "--nthreads",
                                   "1", "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                  env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))


def sweep(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "itplan.sweep", *args], capture_output=True, text=True, timeout=600,
                          **kwargs)


def test_the_output_is_checked_before_any_trial(tmp_path):
    river = os.path.join(EXAMPLES, "river.yaml")
    run = sweep(river, "--trials", "1", "--out", str(tmp_path))
    assert run.returncode == 2
    assert "--out: '" in run.stderr and "is a folder, expected a file" in run.stderr
    (tmp_path / "file").write_text("x")
    run = sweep(river, "--trials", "1", "--out", str(tmp_path / "file" / "rows.csv"))
    assert run.returncode == 2
    assert "is a file, not a folder" in run.stderr


def test_bad_scenarios_and_seeds_are_sentences_not_tracebacks(tmp_path):
    latin1 = tmp_path / "latin1.yaml"
    latin1.write_bytes(open(os.path.join(EXAMPLES, "river.yaml"), "rb").read().replace(b"name: river", b"name: r\xe9"))
    out = str(tmp_path / "rows.csv")
    for args, message in (([str(latin1), "--trials", "1"], "not UTF-8 text (byte 0xe9 at offset"),
                          ([os.path.join(EXAMPLES, "river.yaml"), "--trials", "2", "--seed", str(2**64 - 1)],
                           "go beyond 2^64 - 1")):
        run = sweep(*args, "--out", out)
        assert run.returncode == 2, run.stderr
        assert message in run.stderr
        assert "Traceback" not in run.stderr
    assert not os.path.exists(out)


def test_an_unreachable_scheduler_is_a_sentence(tmp_path, capsys):
    port = free_port()  # nobody listens on it
    status = itplan.sweep.main([os.path.join(EXAMPLES, "river.yaml"), "--trials", "1", "--scheduler",
                                f"tcp://127.0.0.1:{port}", "--out", str(tmp_path / "rows.csv")], connect_timeout="2s")
    assert status == 2
    assert f"no Dask scheduler answered at tcp://127.0.0.1:{port} within 2s" in capsys.readouterr().err
    assert not os.path.exists(tmp_path / "rows.csv")


def test_a_sweep_of_a_hundred_million_trials_makes_them_as_it_goes(cluster):
    _, client, _ = cluster
    rows = itplan.sweep.iter_rows([os.path.join(EXAMPLES, "river.yaml")], 10**8, seed=5, client=client)
    first = [next(rows) for _ in range(3)]
    rows.close()
    assert [r["seed"] for r in first] == ["5", "6", "7"]


def test_a_full_disk_is_a_sentence_and_leaves_no_partial_file(cluster, tmp_path):
    address, _, _ = cluster
    out = tmp_path / "rows.csv"

    def small_disk():
        import resource
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG, as a full disk's ENOSPC, instead of a kill
        resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))

    run = sweep(os.path.join(EXAMPLES, "river.yaml"), "--trials", "20", "--scheduler", address, "--out", str(out),
                preexec_fn=small_disk)
    assert run.returncode == 2, run.stderr
    assert f"--out: cannot write '{out}': File too large" in run.stderr
    assert os.listdir(tmp_path) == []


def test_without_a_seed_a_sweep_starts_where_bench_does(cluster, tmp_path):
    _, client, _ = cluster
    river = os.path.join(EXAMPLES, "river.yaml")
    assert itplan.load(river).seed == 7
    assert itplan.Scenario.from_yaml(open(river).read().replace("seed: 7\n", "")).seed is None
    assert itplan.DEFAULT_SEED == 1
    rows = itplan.sweep.run([river], 2, seed=None, client=client)
    assert [r["seed"] for r in rows] == ["7", "8"]
    assert [r["seed"] for r in itplan.sweep.run([river], 1, client=client)] == ["1"]  # the documented default
    out = tmp_path / "b.csv"
    subprocess.run([ITPLAN, "bench", river, "--trials", "2", "--out", str(out)], check=True, capture_output=True,
                   timeout=600)
    with open(out, newline="") as f:
        assert untimed(rows) == untimed([dict(r, scenario=river) for r in csv.DictReader(f)])


def test_a_plain_script_without_a_main_guard_runs_a_sweep(tmp_path):
    """The README's one line in a script of its own, unguarded: Dask's
    spawned workers must not run the script again (before, each did, and
    started clusters of its own without end)."""
    script = tmp_path / "sweep_script.py"
    script.write_text("import itplan.sweep\n"
                      f"rows = itplan.sweep.run([{os.path.join(EXAMPLES, 'river.yaml')!r}], trials=2)\n"
                      "print('ROWS', len(rows), rows[0]['solved'], rows[1]['seed'])\n"
                      "print('FILE', __file__)\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    run = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=240)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "ROWS 2 1 2" in run.stdout, run.stdout
    # The script ran once, in the main process only, its __file__ intact.
    assert run.stdout.count("ROWS") == 1
    assert f"FILE {script}" in run.stdout
    assert "Traceback" not in run.stderr, run.stderr[-3000:]


def test_a_sweep_started_from_a_worker_process_is_refused(tmp_path):
    """Where a spawned process runs a script again (as __mp_main__), run()
    says what to do rather than starting a cluster inside a worker."""
    script = tmp_path / "again.py"
    script.write_text("import itplan.sweep\n"
                      "try:\n"
                      "    itplan.sweep.run(['x.yaml'], trials=1)\n"
                      "except RuntimeError as e:\n"
                      "    print('REFUSED', e)\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    code = f"import runpy; runpy.run_path({str(script)!r}, run_name='__mp_main__')"
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=60)
    assert "REFUSED" in run.stdout and 'if __name__ == "__main__":' in run.stdout, run.stdout + run.stderr
