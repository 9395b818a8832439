"""Plans out to other tools (docs/formats.md section 10), read back by
readers nobody here wrote: the CSV by pandas, the GeoJSON by geopandas and
GDAL's ogr2ogr, the GeoPackage by geopandas; the East River plan lies on
the borough map it was imported from (python3-geopandas' nybb_16a.zip)."""
import json
import os
import re
import subprocess

import pytest

import itplan

from support import EXAMPLES, ITPLAN

pandas = pytest.importorskip("pandas")
geopandas = pytest.importorskip("geopandas")

NYBB = "/usr/lib/python3/dist-packages/geopandas/datasets/nybb_16a.zip"


def test_the_csv_is_every_trajectory_sample_as_pandas_reads_it(tmp_path):
    p = itplan.plan(itplan.load(os.path.join(EXAMPLES, "harbour.yaml")), seed=7)
    p.export(tmp_path / "harbour.csv")
    # pandas' round-trip parser: its default one may miss the last bit of a double.
    frame = pandas.read_csv(tmp_path / "harbour.csv", float_precision="round_trip")
    assert list(frame.columns) == ["robot", "t", "x", "y", "theta"]
    assert all(pandas.api.types.is_float_dtype(frame[c]) for c in ("t", "x", "y", "theta"))
    # Sorted by robot, then time.
    assert list(frame["robot"]) == sorted(frame["robot"])
    for robot, rows in frame.groupby("robot"):
        assert list(rows["t"]) == sorted(rows["t"])
    # Exactly plan.json's samples (read by Python's json): the same doubles.
    for r in json.loads(p.to_json())["schedule"]["robots"]:
        rows = frame[frame["robot"] == r["robot"]][["t", "x", "y", "theta"]].values.tolist()
        assert rows == r["trajectory"], r["robot"]
    # The command line writes the same file from the same plan.
    plan_dir = tmp_path / "cli"
    subprocess.run([ITPLAN, "plan", os.path.join(EXAMPLES, "harbour.yaml"), "--out", str(plan_dir), "--seed", "7",
                    "--export", str(tmp_path / "cli.csv")], check=True, capture_output=True)
    run = subprocess.run([ITPLAN, "export", str(plan_dir / "plan.json"), "--scenario",
                          os.path.join(EXAMPLES, "harbour.yaml"), "--out", str(tmp_path / "again.csv")],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "again.csv").read_text() == (tmp_path / "cli.csv").read_text() == \
        (tmp_path / "harbour.csv").read_text()


@pytest.fixture(scope="module")
def east_river(tmp_path_factory):
    """The East River plan (automatic piers) exported with the plan: GeoJSON and GeoPackage."""
    out = tmp_path_factory.mktemp("east-river")
    run = subprocess.run([ITPLAN, "plan", os.path.join(EXAMPLES, "east-river.yaml"), "--out", str(out),
                          "--export", str(out / "plan.geojson"), "--export", str(out / "plan.gpkg")],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return out, json.load(open(out / "plan.json"))


def _origin():
    import yaml

    world = yaml.safe_load(open(os.path.join(EXAMPLES, "east-river.yaml")))["world"]
    return world["georef"]["crs"], world["georef"]["origin"]


def test_the_geojson_lies_where_the_plan_is_on_the_map_crs(east_river):
    out, plan = east_river
    crs, (ox, oy) = _origin()
    frame = geopandas.read_file(out / "plan.geojson")
    assert frame.crs.to_string() == crs
    subtasks = frame[frame["kind"] == "subtask"]
    handoffs = frame[frame["kind"] == "handoff"]
    expected = [(t["task"], k, s) for t in plan["tasks"] for k, s in enumerate(t["subtasks"])]
    assert len(subtasks) == len(expected) > 0
    for (_, row), (task, k, s) in zip(subtasks.iterrows(), expected):
        assert row["task"] == task and row["index"] == k and row["robot"] == s["robot"]
        assert row.geometry.geom_type == "LineString"
        coords = list(row.geometry.coords)
        assert len(coords) == len(s["path"])
        for (x, y), (px, py, _) in zip(coords, s["path"]):
            assert x == pytest.approx(px + ox, abs=1e-6) and y == pytest.approx(py + oy, abs=1e-6)
    assert len(handoffs) == sum(1 for e in plan["schedule"]["events"] if e["event"] == "handoff") > 0
    events = [e for e in plan["schedule"]["events"] if e["event"] == "handoff"]
    for e in events:
        match = handoffs[(handoffs["task"] == e["task"]) & (handoffs["robot"] == e["robot"]) &
                         (handoffs["to"] == e["to"])]
        assert len(match) >= 1 and any(abs(t - e["time"]) < 1e-9 for t in match["time"]), e
    # GDAL's own reader (ogr2ogr, to CSV with WKT) sees the same features.
    run = subprocess.run(["ogr2ogr", "-f", "CSV", "/vsistdout/", str(out / "plan.geojson"), "-lco",
                          "GEOMETRY=AS_WKT"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.strip().splitlines()
    assert len(lines) == 1 + len(frame)
    assert sum(1 for line in lines if line.startswith('"LINESTRING')) == len(subtasks)


def test_the_plan_lies_on_the_borough_map_it_was_imported_from(east_river):
    """Trucks drive on land, ferries on the water, and they hand over at the
    shore: against the NYC borough boundaries themselves, reprojected by
    geopandas to the plan's CRS."""
    if not os.path.exists(NYBB):
        pytest.skip("python3-geopandas ships no nybb_16a.zip here")
    out, plan = east_river
    crs, _ = _origin()
    boroughs = geopandas.read_file(f"zip://{NYBB}").to_crs(crs)
    land = boroughs.geometry.unary_union
    frame = geopandas.read_file(out / "plan.gpkg", layer="subtasks")
    assert frame.crs.to_string() == crs
    for _, row in frame.iterrows():
        line = row.geometry
        if row["agent_type"] == "truck":
            # The import simplified the shore by 2 m; a truck's footprint is a few metres.
            assert line.difference(land.buffer(15)).length < 1e-6, (row["robot"], line.difference(land).length)
        else:
            assert line.intersection(land.buffer(-15)).length < 1e-6, (row["robot"], line.intersection(land).length)
    handoffs = geopandas.read_file(out / "plan.gpkg", layer="handoffs")
    assert len(handoffs) > 0
    for point in handoffs.geometry:
        assert land.boundary.distance(point) < 60, point  # at a pier: between a truck on the quay and a ferry


def test_a_plan_of_another_scenario_or_no_plan_is_bad_input_and_writes_nothing(east_river, tmp_path):
    out, _ = east_river
    target = tmp_path / "x.csv"
    river = os.path.join(EXAMPLES, "river.yaml")
    run = subprocess.run([ITPLAN, "export", str(out / "plan.json"), "--scenario", river, "--out", str(target)],
                         capture_output=True, text=True)
    assert run.returncode == 2
    assert "placements[0].template: template 'pier' is not in the scenario" in run.stderr, run.stderr
    assert re.search(re.escape(str(out / "plan.json")) + r":\d+:\d+: error:", run.stderr)  # file, line, column
    # The harbour's plan has the river's dock but a truck the river has not.
    subprocess.run([ITPLAN, "plan", os.path.join(EXAMPLES, "harbour.yaml"), "--out", str(tmp_path / "harbour")],
                   check=True, capture_output=True)
    run = subprocess.run([ITPLAN, "export", str(tmp_path / "harbour" / "plan.json"), "--scenario", river, "--out",
                          str(target)], capture_output=True, text=True)
    assert run.returncode == 2
    assert "schedule.robots[2].robot: robot 'truck3' is not in the scenario 'river'" in run.stderr, run.stderr
    assert not target.exists() and not os.path.exists(str(target) + ".partial")
    not_plan = tmp_path / "not-plan.json"
    not_plan.write_text('{"format": "something else"}')
    run = subprocess.run([ITPLAN, "export", str(not_plan), "--scenario", river, "--out", str(target)],
                         capture_output=True, text=True)
    assert run.returncode == 2 and "expected an itplan plan" in run.stderr, run.stderr
    # A sample of the wrong shape, at its key path.
    plan = json.load(open(out / "plan.json"))
    plan["schedule"]["robots"][1]["trajectory"][2] = [1.0, 2.0]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(plan, indent=1))
    run = subprocess.run([ITPLAN, "export", str(bad), "--scenario", os.path.join(EXAMPLES, "east-river.yaml"),
                          "--out", str(target)], capture_output=True, text=True)
    assert run.returncode == 2
    assert "schedule.robots[1].trajectory[2]: expected a sample [t, x, y, theta]" in run.stderr, run.stderr
    for name, message in (("x.txt", "expected a file ending .mcap, .csv, .geojson or .gpkg"),):
        run = subprocess.run([ITPLAN, "export", str(out / "plan.json"), "--scenario",
                              os.path.join(EXAMPLES, "east-river.yaml"), "--out", str(tmp_path / name)],
                             capture_output=True, text=True)
        assert run.returncode == 2 and message in run.stderr, run.stderr
        assert not (tmp_path / name).exists()
    with pytest.raises(ValueError, match="expected a file ending"):
        itplan.plan(itplan.load(river), seed=7).export(tmp_path / "x.txt")


def test_plan_export_writes_the_bag_the_command_line_writes(tmp_path):
    """Plan.export to .mcap: byte for byte the file `itplan export` makes of
    the same plan (which tests/export/check_mcap.cjs decodes with the MCAP
    reference reader), the magic at both ends."""
    path = os.path.join(EXAMPLES, "river.yaml")
    p = itplan.plan(itplan.load(path), seed=7)
    p.export(tmp_path / "mine.mcap", rate=4.0)
    (tmp_path / "plan.json").write_text(p.to_json())
    run = subprocess.run([ITPLAN, "export", str(tmp_path / "plan.json"), "--scenario", path, "--out",
                          str(tmp_path / "cli.mcap"), "--rate", "4"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    mine = (tmp_path / "mine.mcap").read_bytes()
    assert mine == (tmp_path / "cli.mcap").read_bytes()
    assert mine[:8] == mine[-8:] == b"\x89MCAP0\r\n"
    with pytest.raises(ValueError, match="rate"):
        p.export(tmp_path / "x.mcap", rate=0)
