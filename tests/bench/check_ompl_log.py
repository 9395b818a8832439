#!/usr/bin/env python3
"""`itplan bench --format ompl` read by OMPL's own reader.

Runs the harbour for three seeds with both methods, once as CSV and once as
OMPL's benchmark log, turns the log into Planner Arena's database with
Debian's ompl_benchmark_statistics (ompl-demos), and checks in SQLite that
every run is there under its method with the CSV's figures (timings apart),
the status enum and each method's declared parameters.

usage: check_ompl_log.py ITPLAN OMPL_BENCHMARK_STATISTICS SCENARIO WORKDIR
"""
import csv
import shutil
import sqlite3
import subprocess
import sys
from pathlib import Path

TIMINGS = {"preprocessing_s", "planning_s", "task_planning_s", "schedule_s"}
# The CSV's columns by their name in the database (OMPL's name, spaces as '_').
COLUMN = {"preprocessing_s": "preprocessing_time", "planning_s": "planning_time",
          "task_planning_s": "task_planning_time", "schedule_s": "schedule_time"}


def main():
    itplan, reader, scenario, work = sys.argv[1], sys.argv[2], sys.argv[3], Path(sys.argv[4])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    common = [itplan, "bench", scenario, "--trials", "3", "--seed", "4", "--method", "both",
              "--param", "insertion=order"]
    subprocess.run(common + ["--out", str(work / "runs.csv")], check=True, capture_output=True, timeout=300)
    subprocess.run(common + ["--format", "ompl", "--out", str(work / "runs.log")], check=True,
                   capture_output=True, timeout=300)
    subprocess.run([sys.executable, reader, str(work / "runs.log"), "-d", str(work / "runs.db")], check=True,
                   capture_output=True, timeout=300, cwd=work)
    db = sqlite3.connect(work / "runs.db")
    db.row_factory = sqlite3.Row
    planners = {row["id"]: row for row in db.execute("SELECT id, name, settings FROM plannerConfigs")}
    names = sorted(p["name"] for p in planners.values())
    assert names == ["itplan_it", "itplan_tmp"], names
    for p in planners.values():
        settings = p["settings"]
        assert "samples = " in settings and "search = astar" in settings, settings
        if p["name"] == "itplan_it":
            assert "insertion = order" in settings, settings  # the --param, as the run used it
        else:
            assert "insertion" not in settings, settings  # not a parameter of the baseline
    enums = [r["description"] for r in db.execute("SELECT description FROM enums WHERE name='status' ORDER BY value")]
    assert enums[0] == "solved" and "timeout" in enums, enums
    experiment = db.execute("SELECT name, runcount, seed, robots, tasks FROM experiments").fetchone()
    assert experiment["runcount"] == 3 and experiment["seed"] == "4", tuple(experiment)

    runs = db.execute("SELECT * FROM runs ORDER BY plannerid, seed").fetchall()
    with open(work / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(runs) == len(rows) == 6, (len(runs), len(rows))
    by_key = {(planners[r["plannerid"]]["name"].removeprefix("itplan_"), int(r["seed"])): r for r in runs}
    for row in rows:
        run = by_key[(row["method"], int(row["seed"]))]
        for column, text in row.items():
            if column in ("method",) or column in TIMINGS:
                continue
            value = run[COLUMN.get(column, column)]
            if column == "status":
                assert enums[value] == text, (column, value, text)
            elif text == "":
                assert value is None, (column, value)
            else:
                assert abs(float(value) - float(text)) <= 1e-9 * max(1.0, abs(float(text))), (column, value, text)
        total = float(row["preprocessing_s"]) + float(row["planning_s"])
        assert run["time"] >= 0 and abs(run["time"] - total) < 1.0, (run["time"], total)  # own run, own timing
    print(f"OMPL's reader: {len(runs)} runs of {len(planners)} planners, figures as in the CSV")


if __name__ == "__main__":
    main()
