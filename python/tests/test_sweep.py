"""Sweeps on a real Dask cluster: a scheduler and two workers started here on
127.0.0.1 (and stopped), the rows compared with `itplan bench`, and a worker
killed in the middle of a sweep without losing a row."""
import csv
import os
import signal
import socket
import subprocess
import sys
import time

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


WHOLE = {"seed", "solved", "motion_queries", "handoffs", "graph_searches", "edge_checks"}
TEXT = {"scenario", "method", "status"}


def numbers(row):
    """A CSV row (all text) as run() gives it: counts as ints, figures as floats, an empty figure None."""
    return {k: v if k in TEXT or k not in itplan.sweep.COLUMNS else int(v) if k in WHOLE else
            (float(v) if v != "" else None) for k, v in row.items()}


def untimed(rows):
    return [{k: v for k, v in numbers(r).items() if k not in TIMINGS} for r in rows]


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
    assert [r["seed"] for r in first] == [5, 6, 7]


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
    assert [r["seed"] for r in rows] == [7, 8]
    assert [r["seed"] for r in itplan.sweep.run([river], 1, client=client)] == [1]  # the documented default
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


def test_run_sweeps_a_grid_of_parameters_with_numeric_rows(cluster, tmp_path):
    """grid: every combination of the values, each key a column; the rows
    equal bench's on scenario files edited by hand to those values."""
    _, client, _ = cluster
    river = os.path.join(EXAMPLES, "river.yaml")
    text = open(river).read()
    assert "samples: 400" in text and "speed: 1.5" in text
    grid = {"planner.samples": [300, 500], "agent_types.truck.speed": [1.5, 2.5]}
    rows = itplan.sweep.run([river], 2, seed=3, client=client, grid=grid)
    assert len(rows) == 8
    assert list(rows[0])[:3] == ["scenario", "planner.samples", "agent_types.truck.speed"]
    expected = []
    for samples in (300, 500):
        for speed in (1.5, 2.5):
            edited = tmp_path / f"river-{samples}-{speed}.yaml"
            edited.write_text(text.replace("samples: 400", f"samples: {samples}").replace(
                "speed: 1.5", f"speed: {speed}", 1))
            for r in bench_rows(str(edited), 2, 3, "it", tmp_path):
                expected.append(dict(r, scenario=river, **{"planner.samples": samples,
                                                          "agent_types.truck.speed": speed}))
    assert untimed(rows) == [{k: v for k, v in numbers(r).items() if k not in TIMINGS} for r in expected]
    assert all(isinstance(r["makespan"], float) and isinstance(r["seed"], int) for r in rows)
    # A different speed gives different makespans: the setting reached the planner.
    assert rows[0]["makespan"] != rows[2]["makespan"]
    import pandas

    frame = pandas.DataFrame(rows)
    assert pandas.api.types.is_float_dtype(frame["makespan"]) and pandas.api.types.is_integer_dtype(frame["seed"])


def test_run_takes_scenario_objects(cluster):
    _, client, _ = cluster
    river = os.path.join(EXAMPLES, "river.yaml")
    from_path = itplan.sweep.run([river], 2, seed=4, client=client)
    from_object = itplan.sweep.run([itplan.load(river)], 2, seed=4, client=client)
    assert [r["scenario"] for r in from_object] == ["river", "river"]
    assert untimed([dict(r, scenario="") for r in from_object]) == untimed([dict(r, scenario="") for r in from_path])


def test_set_on_the_command_line_writes_its_columns_and_a_summary(cluster, tmp_path):
    address, _, _ = cluster
    out = tmp_path / "grid.csv"
    run = sweep(os.path.join(EXAMPLES, "river.yaml"), "--trials", "2", "--seed", "1", "--set",
                "planner.samples=300,500", "--set", "templates.dock.handoff_cost=2,9", "--scheduler", address,
                "--out", str(out))
    assert run.returncode == 0, run.stderr
    import pandas

    frame = pandas.read_csv(out)  # pandas' own reader: numeric columns, not text
    assert list(frame.columns[:3]) == ["scenario", "planner.samples", "templates.dock.handoff_cost"]
    assert len(frame) == 8 and pandas.api.types.is_float_dtype(frame["makespan"])
    assert sorted(set(zip(frame["planner.samples"], frame["templates.dock.handoff_cost"]))) == [
        (300, 2), (300, 9), (500, 2), (500, 9)]
    # A summary as bench prints, one per combination, its makespan the mean pandas computes.
    assert run.stdout.count("trials solved") == 4, run.stdout
    for (samples, cost), group in frame.groupby(["planner.samples", "templates.dock.handoff_cost"]):
        line = next(i for i, l in enumerate(run.stdout.splitlines())
                    if f"planner.samples={samples}, templates.dock.handoff_cost={cost}," in l)
        figures = run.stdout.splitlines()[line + 2]
        assert f"makespan {group['makespan'].mean():.2f} +- {group['makespan'].std():.2f} s" in figures, figures
        assert f"(worst {group['makespan'].max():.2f} s)" in figures


def test_bad_settings_are_sentences_before_any_trial(tmp_path):
    river = os.path.join(EXAMPLES, "river.yaml")
    out = tmp_path / "rows.csv"
    for setting, message in (("planner.samples", "expected KEY=VALUE"),
                             ("planner.sampels=300", "sampels"),
                             ("agent_types.lorry.speed=2", "has no key agent_types.lorry"),
                             ("robots.9.start=[1,2,0]", "has no robots.9"),
                             ("planner.samples=-5", "planner.samples"),
                             # A key that would edit the YAML around its value: a hidden
                             # setting after a newline, the setting commented out by '#'.
                             ("planner.samples\n  k=3", "expected a key path"),
                             ("planner.samples #=3", "expected a key path"),
                             ("planner.k: 99, samples=3", "expected a key path")):
        run = sweep(river, "--trials", "1", "--set", setting, "--out", str(out))
        assert run.returncode == 2, (setting, run.stdout, run.stderr)
        assert message in run.stderr, (setting, run.stderr)
        assert "Traceback" not in run.stderr
        assert not os.path.exists(out) and not os.path.exists(str(out) + ".partial")


def test_a_grid_key_that_is_not_a_key_path_is_refused():
    for key in ("planner.samples\nk", "planner.#samples", "planner..samples", "robots.0.start: [1, 2]"):
        with pytest.raises(itplan.sweep.SweepError, match="expected a key path"):
            list(itplan.sweep.iter_rows([os.path.join(EXAMPLES, "river.yaml")], 1, grid={key: [300]}))


def test_rows_are_written_as_they_finish_and_kept_when_interrupted(cluster, tmp_path):
    address, _, _ = cluster
    text = open(os.path.join(EXAMPLES, "river.yaml")).read().replace("samples: 400", "samples: 3000")
    path = tmp_path / "river-dense.yaml"
    path.write_text(text)
    out = tmp_path / "rows.csv"
    partial = tmp_path / "rows.csv.partial"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    proc = subprocess.Popen([sys.executable, "-m", "itplan.sweep", str(path), "--trials", "200", "--seed", "1",
                             "--scheduler", address, "--out", str(out)], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            if partial.exists() and len(partial.read_text().splitlines()) >= 3:  # the header and two rows
                break
            time.sleep(0.2)
        else:
            raise AssertionError("no rows appeared in the partial file while the sweep ran")
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "rows written so far are in" in err, err
    assert not out.exists()
    with open(partial, newline="") as f:
        kept = list(csv.DictReader(f))
    assert 2 <= len(kept) < 200
    assert untimed([dict(r, scenario=str(path)) for r in kept]) == untimed(bench_rows(str(path), len(kept), 1, "it",
                                                                                      tmp_path))


def test_a_setting_changes_its_value_and_nothing_else():
    """The scenario's text keeps its comments, layout and every other value;
    a whole list (a fleet of another size) is a value like any other, and a
    key the mapping lacks is added to it."""
    river = os.path.join(EXAMPLES, "river.yaml")
    text = open(river).read()
    fleet = [{"name": "truck1", "type": "truck", "start": [10, 30, 0]},
             {"name": "truck2", "type": "truck", "start": [90, 30, 3.14159]},
             {"name": "boat1", "type": "boat", "start": [50, 50, 1.5708]},
             {"name": "boat2", "type": "boat", "start": [50, 10, 1.5708]}]
    name, changed = itplan.sweep.with_settings(river, text, [("planner.samples", 300), ("robots", fleet),
                                                             ("planner.smoothing", False)])
    assert name == river + " [planner.samples=300, robots=" + itplan.sweep._value_text(fleet) + \
        ", planner.smoothing=false]"
    before, after = text.splitlines(), changed.splitlines()
    assert after[0] == before[0] and after[0].startswith("#")  # comments stay
    removed = [line for line in before if line not in after]
    assert removed == ["  - {name: truck1, type: truck, start: [10, 30, 0]}",
                       "  - {name: truck2, type: truck, start: [90, 30, 3.14159]}",
                       "  - {name: boat1,  type: boat,  start: [50, 50, 1.5708]}", "  samples: 400"], removed
    assert "  samples: 300" in after and "  smoothing: false" in after
    s = itplan.Scenario.from_yaml(changed)
    assert s.robots == ["truck1", "truck2", "boat1", "boat2"]
