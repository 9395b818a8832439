"""What the Python module does with hostile calls: half-made
objects, unwritable paths, paths as pathlib.Path, a map that names a URL or
standard input, a repair without end stopped by a time limit or Ctrl-C."""
import _thread
import http.server
import json
import math
import os
import pathlib
import threading

import pytest

import itplan

from support import EXAMPLES

RIVER = os.path.join(EXAMPLES, "river.yaml")


@pytest.mark.parametrize("make", [
    lambda: itplan.Plan.__new__(itplan.Plan),
    lambda: itplan.Scenario.__new__(itplan.Scenario),
])
def test_objects_made_without_the_module_are_refused(make):
    with pytest.raises(TypeError, match="cannot be made directly"):
        make()


def test_a_planner_never_initialised_raises_instead_of_reading_garbage():
    p = itplan.Planner.__new__(itplan.Planner)
    for call in (p.plan, p.forget, p.roadmap):
        with pytest.raises(TypeError, match="never initialised"):
            call()


@pytest.fixture(scope="module")
def river_plan():
    return itplan.plan(itplan.load(pathlib.Path(RIVER)), seed=7)


def test_paths_may_be_pathlib_paths(river_plan, tmp_path):
    river_plan.write_svg(tmp_path / "p.svg")
    river_plan.write_html(tmp_path / "p.html")
    assert (tmp_path / "p.svg").read_text().startswith("<?xml")
    assert "<!DOCTYPE html>" in (tmp_path / "p.html").read_text()


@pytest.mark.parametrize("where", ["folder", "empty", "missing-parent"])
def test_a_picture_that_cannot_be_written_is_an_os_error_and_leaves_nothing(river_plan, tmp_path, where):
    target = {"folder": str(tmp_path), "empty": "", "missing-parent": str(tmp_path / "no" / "such" / "p.svg")}[where]
    before = set(os.listdir(tmp_path))
    cwd = os.getcwd()
    os.chdir(tmp_path)  # an empty path would make ./.partial here
    try:
        for write in (river_plan.write_svg, river_plan.write_html):
            with pytest.raises(OSError, match="cannot write|expected a file name"):
                write(target)
    finally:
        os.chdir(cwd)
    assert set(os.listdir(tmp_path)) == before


def _ros_map(tmp_path, image):
    (tmp_path / "room.pgm").write_bytes(b"P5\n4 4\n255\n" + bytes([0] * 5 + [255, 255] + [0] * 2 + [255, 255] + [0] * 5))
    path = tmp_path / "map.yaml"
    path.write_text(f"image: {image}\nresolution: 0.05\norigin: [0, 0, 0]\n")
    return path


class _Counting(http.server.BaseHTTPRequestHandler):
    requests = []

    def do_GET(self):  # noqa: N802 (the standard library's name)
        _Counting.requests.append(self.path)
        self.send_response(404)
        self.end_headers()

    do_HEAD = do_GET

    def log_message(self, *args):
        pass


def test_a_ros_map_naming_a_url_or_stdin_is_refused_and_fetches_nothing(tmp_path):
    server = http.server.HTTPServer(("127.0.0.1", 0), _Counting)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        port = server.server_address[1]
        for image in (f"/vsicurl/http://127.0.0.1:{port}/map.png", f"http://127.0.0.1:{port}/map.png", "/vsistdin/"):
            with pytest.raises(itplan.InputError) as e:
                itplan.import_map(_ros_map(tmp_path, image))
            assert e.value.line == 1 and e.value.column == 8, str(e.value)
            assert "'image'" in e.value.message
    finally:
        server.shutdown()
        server.server_close()
    assert _Counting.requests == []


def test_classes_are_checked_as_the_command_line_checks_them(tmp_path):
    ros = _ros_map(tmp_path, "room.pgm")
    for classes, message in (({"free": ""}, "found an empty name"), ({"free": "land=water"}, "without '='")):
        with pytest.raises(itplan.InputError, match=message):
            itplan.import_map(ros, classes=classes)
    text = itplan.import_map(ros, classes={"free": "water"}, default_terrain="land")
    assert "kind: \"water\"" in text


def _wound_ring(tmp_path, n):
    """A ring wound seven times: about n^2 self-crossings for GEOS to repair."""
    points = []
    for k in range(n + 1):
        a, r = 2 * math.pi * 7 * (k % n) / n, 0.01 * (1 + 0.1 * math.sin((k % n) * 0.37))
        points.append([10 + r * math.cos(a), 50 + r * math.sin(a)])
    path = tmp_path / "wound.geojson"
    path.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [points]}}]}))
    return path


def test_a_time_limit_ends_a_repair(tmp_path):
    with pytest.raises(TimeoutError, match="the time limit ran out while"):
        itplan.import_map(_wound_ring(tmp_path, 40000), time_limit=0.5)


def test_ctrl_c_stops_a_repair(tmp_path):
    source = _wound_ring(tmp_path, 40000)
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            itplan.import_map(source)
    finally:
        timer.cancel()
    # The module imports again afterwards.
    assert "version: 1" in itplan.import_map(_ros_map(tmp_path, "room.pgm"))


def _geotiff(path, pixel_size):
    """A 4 x 4 GeoTIFF of 0 and 255 whose cells are `pixel_size` wide (no CRS),
    written by hand: the tags of TIFF 6.0 and GeoTIFF's pixel scale and tie point."""
    import struct

    pixels = bytes([0, 255, 0, 255] * 4)
    doubles = struct.pack("<3d", pixel_size, pixel_size, 0.0) + struct.pack("<6d", 0, 0, 0, 0, 0, 0)
    scale_at, tie_at = 8 + len(pixels), 8 + len(pixels) + 24
    ifd_at = 8 + len(pixels) + len(doubles)
    short = [(256, 4), (257, 4), (258, 8), (259, 1), (262, 1), (277, 1), (278, 4)]
    entries = [struct.pack("<HHIHH", tag, 3, 1, value, 0) for tag, value in short]
    entries += [struct.pack("<HHII", 273, 4, 1, 8), struct.pack("<HHII", 279, 4, 1, len(pixels)),
                struct.pack("<HHII", 33550, 12, 3, scale_at), struct.pack("<HHII", 33922, 12, 6, tie_at)]
    entries.sort(key=lambda e: struct.unpack("<H", e[:2])[0])
    path.write_bytes(b"II*\x00" + struct.pack("<I", ifd_at) + pixels + doubles + struct.pack("<H", len(entries)) +
                     b"".join(entries) + struct.pack("<I", 0))
    return path


def test_worlds_the_loader_would_refuse_are_refused_saying_how_large(tmp_path):
    fine = itplan.import_map(_geotiff(tmp_path / "fine.tif", 2.0), classes={"0": "land"})
    assert "bounds: [0, 0, 8, 8]" in fine
    with pytest.raises(itplan.InputError, match=r"the box is 4e\+297 x 4e\+297 km, more than the 1000 km"):
        itplan.import_map(_geotiff(tmp_path / "huge.tif", 1e300), classes={"0": "land"})
    far = tmp_path / "far.geojson"
    far.write_text(json.dumps({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
                   "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1e300, 0], [1e300, 1e300], [0, 0]]]}}]}))
    with pytest.raises(itplan.InputError, match="outside the earth's longitudes and latitudes") as e:
        itplan.import_map(far)
    assert "OGR_ENABLE_PARTIAL_REPROJECTION" not in str(e.value)


def test_why_no_polygon_is_left_is_said(tmp_path):
    with pytest.raises(itplan.InputError, match="dropped as slivers .* smaller than a square of --simplify, 1e\\+300"):
        itplan.import_map(_wound_ring(tmp_path, 200), simplify=1e300)
    geopandas = pytest.importorskip("geopandas")
    shapely = pytest.importorskip("shapely.geometry")
    boxes = geopandas.GeoDataFrame({"id": [1, 2, 3]}, geometry=[shapely.box(20 * i, 0, 20 * i + 10, 10)
                                                               for i in range(3)])
    boxes.to_file(tmp_path / "boxes.shp")
    shp = (tmp_path / "boxes.shp").read_bytes()
    (tmp_path / "boxes.shp").write_bytes(shp[:len(shp) - 100])  # the last box cut off
    with pytest.raises(itplan.InputError, match="its features cannot all be read .*; is the file complete?"):
        itplan.import_map(tmp_path / "boxes.shp")
