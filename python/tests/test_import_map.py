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


def test_georef_puts_lonlat_where_the_imported_map_has_it(tmp_path):
    """The island's corner (0.0005 E, 0.001 N) is a vertex of the imported
    land: itplan.georef takes it from longitude and latitude to that vertex,
    and back, as `itplan georef` does."""
    text = itplan.import_map(write_island(tmp_path), bbox=(0.0, 0.0, 0.001, 0.001), kind_field="use")
    scenario = itplan.Scenario.from_yaml(text + FLEET)
    corner = itplan.georef(scenario, [(0.0005, 0.001)])
    assert corner.shape == (1, 2)
    import yaml

    land = yaml.safe_load(text)["world"]["terrain"][0]["polygon"]
    nearest = min(((x - corner[0, 0]) ** 2 + (y - corner[0, 1]) ** 2) ** 0.5 for x, y in land)
    assert nearest < 0.002  # the file's millimetres
    back = itplan.georef(scenario, corner, from_="local", to="wgs84")
    assert back[0] == pytest.approx((0.0005, 0.001), abs=1e-9)
    out = tmp_path / "world.yaml"
    out.write_text(text)
    run = subprocess.run([ITPLAN, "georef", str(out), "0.0005,0.001"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert [float(v) for v in run.stdout.split()] == pytest.approx(list(corner[0]), abs=1e-3)
    with pytest.raises(ValueError, match="frames are"):
        itplan.georef(scenario, [(0, 0)], from_="utm")


def test_a_ros_map_in_scale_mode_takes_transparent_cells_as_unknown(tmp_path):
    """A grey-and-alpha PNG written by PIL: opaque white cells free, opaque
    black occupied, transparent white cells unknown in `scale` mode (and
    free in `trinary`, which ignores alpha), as map_server reads them; the
    classes make water of the free cells and land of the occupied ones."""
    from PIL import Image

    image = Image.new("LA", (30, 10))
    for x in range(30):
        for y in range(10):
            image.putpixel((x, y), (255, 255) if x < 10 else (0, 255) if x < 20 else (255, 0))
    image.save(tmp_path / "quay.png")
    import yaml

    def kinds(mode, keep_origin=False):
        (tmp_path / "quay.yaml").write_text(f"image: quay.png\nresolution: 1.0\norigin: [100.0, 50.0, 0.0]\n"
                                            f"mode: {mode}\n")
        text = itplan.import_map(str(tmp_path / "quay.yaml"), default_terrain="land", keep_origin=keep_origin,
                                 classes={"free": "water", "occupied": "land", "unknown": "obstacle"})
        world = yaml.safe_load(text)["world"]
        return world, sorted(r["kind"] for r in world.get("terrain", [])), len(world.get("obstacles", []))

    scale, scale_kinds, scale_obstacles = kinds("scale")
    assert scale_obstacles >= 1 and "water" in scale_kinds  # the transparent third is unknown: an obstacle
    _, trinary_kinds, trinary_obstacles = kinds("trinary")
    assert trinary_obstacles == 0 and "water" in trinary_kinds
    # --keep-origin: the world is in the map's own frame.
    kept, _, _ = kinds("scale", keep_origin=True)
    assert kept["bounds"] == [100, 50, 130, 60] and kept["georef"]["origin"] == [0, 0]
    assert scale["bounds"] == [0, 0, 30, 10] and scale["georef"]["origin"] == [100, 50]
