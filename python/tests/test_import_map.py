"""itplan.import_map: the scenario text `itplan import-map` writes, from Python."""
import json
import os
import subprocess

import pytest

import itplan

from support import ITPLAN

ISLAND = {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"use": "land"}, "geometry": {
    "type": "Polygon", "coordinates": [[[0.0, 0.0], [0.0005, 0.0], [0.0005, 0.001], [0.0, 0.001], [0.0, 0.0]]]}}]}

FLEET = """
agent_types:
  truck: {terrain: [land], footprint: {box: [4, 2]}, speed: 2}
  boat: {terrain: [water], footprint: {box: [6, 2]}, speed: 3}
robots:
  - {name: t1, type: truck, start: [20, 50, 0]}
  - {name: b1, type: boat, start: [90, 50, 0]}
tasks:
  - {name: p, start: [20, 60], goal: [25, 40], radius: 1.0}
"""


def write_island(tmp_path):
    path = tmp_path / "island.geojson"
    path.write_text(json.dumps(ISLAND))
    return str(path)


def test_the_text_equals_the_command_lines_file(tmp_path):
    source = write_island(tmp_path)
    text = itplan.import_map(source, bbox=(0.0, 0.0, 0.001, 0.001), simplify=0.5, name="isle")
    out = tmp_path / "isle.yaml"
    run = subprocess.run([ITPLAN, "import-map", source, "--bbox", "0", "0", "0.001", "0.001", "--simplify", "0.5",
                          "--name", "isle", "--out", str(out)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert text == out.read_text()
    assert 'georef: {crs: "EPSG:32631"' in text


def test_the_imported_world_loads_and_plans_once_a_fleet_is_added(tmp_path):
    text = itplan.import_map(write_island(tmp_path), bbox=(0.0, 0.0, 0.001, 0.001), kind_field="use")
    scenario = itplan.Scenario.from_yaml(text + FLEET, "island.yaml")
    plan = itplan.plan(scenario, seed=3)
    assert plan.status == "solved"
    assert plan.to_dict()["tasks"][0]["subtasks"][0]["robot"] == "t1"


def test_a_source_it_cannot_use_is_an_input_error_naming_it(tmp_path):
    source = write_island(tmp_path)
    with pytest.raises(itplan.InputError) as caught:
        itplan.import_map(source, bbox=(10.0, 10.0, 11.0, 11.0))
    assert caught.value.file == source
    assert "holds no polygon of layer" in caught.value.message
    assert str(caught.value).startswith(source + ": error: ")
    with pytest.raises(itplan.InputError, match="unknown coordinate reference system"):
        itplan.import_map(source, crs="EPSG:999999")
    with pytest.raises(ValueError, match="bbox"):
        itplan.import_map(source, bbox=(1.0, 1.0, 0.0, 0.0))


def test_raster_classes_are_a_mapping(tmp_path):
    path = tmp_path / "grid.pgm"
    path.write_bytes(b"P5\n4 2\n255\n" + bytes([0, 0, 255, 255] * 2))
    text = itplan.import_map(str(path), classes={"0": "water", "255": "land"})
    assert 'crs: "local"' in text
    assert "bounds: [0, 0, 4, 2]" in text
    assert os.path.basename(str(path)) in text.splitlines()[0]
