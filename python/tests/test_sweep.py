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
