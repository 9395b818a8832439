"""The viewer in a real headless Chromium, driven by WebDriver (Debian's
chromium-driver and python3-selenium): a window of a given size, offline,
screenshots as a person sees them, real pointer and key events.

Where the map lies on screen is read from the page (the map SVG's screen
transform); the pixels are then checked against plan.json on their own."""
import io
import json
import math
import re
import time
import xml.etree.ElementTree as ET

from PIL import Image
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

SVG = "{http://www.w3.org/2000/svg}"


def browser(chromium):
    options = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
              "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"):
        options.add_argument(a)
    options.binary_location = chromium
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


class Page:
    """One viewer page in a window of `size` (CSS pixels, one device pixel each)."""

    def __init__(self, driver, url, size):
        self.driver = driver
        driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                               {"width": size[0], "height": size[1], "deviceScaleFactor": 1, "mobile": False})
        driver.get(url)
        self.wait_ready()

    def wait_ready(self, timeout=30):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.driver.execute_script("return document.body && document.body.getAttribute('data-ready')"):
                time.sleep(0.2)  # a frame for the layout to settle
                return
            time.sleep(0.1)
        raise AssertionError("the viewer never became ready: " + json.dumps(self.driver.get_log("browser")[-5:]))

    def js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def screenshot(self, out=None):
        png = self.driver.get_screenshot_as_png()
        if out:
            with open(out, "wb") as f:
                f.write(png)
        return Image.open(io.BytesIO(png)).convert("RGB")

    def stage(self):
        """The part of the window the map is shown in: x0, y0, x1, y1."""
        r = self.js("const r = document.getElementById('stage').getBoundingClientRect();"
                    "return [r.left, r.top, r.right, r.bottom];")
        return tuple(r)

    def map_to_screen(self, bounds):
        """World metres to window pixels as the page now draws the map, and
        the screen pixels a metre: from the map's own drawing of its world
        (the default terrain fills the world's bounds) and its screen transform."""
        source = self.js("return document.querySelector('#base svg').outerHTML")
        svg = ET.fromstring(source)
        terrain = next(g for g in svg.iter(SVG + "g") if g.get("class") == "terrain")
        corners = [tuple(map(float, p.split(","))) for p in terrain.find(SVG + "path").get("d").strip("MZ").split("L")]
        x0, x1 = min(c[0] for c in corners), max(c[0] for c in corners)
        y0, y1 = min(c[1] for c in corners), max(c[1] for c in corners)
        sx, sy = (x1 - x0) / (bounds[2] - bounds[0]), (y1 - y0) / (bounds[3] - bounds[1])
        assert abs(sx - sy) < 1e-6 * sx, f"the map is not drawn to scale: {sx} against {sy}"
        m = self.js("const m = document.querySelector('#base svg').getScreenCTM(); return [m.a, m.d, m.e, m.f];")
        assert abs(m[0] - m[1]) < 1e-9 * m[0], f"the map is stretched on screen: {m}"

        def px(x, y):
            return m[2] + m[0] * (x0 + (x - bounds[0]) * sx), m[3] + m[1] * (y0 + (bounds[3] - y) * sy)

        return px, m[0] * sx


def scene_of(html):
    return json.loads(re.search(r'<script id="scene" type="application/json">(.*?)</script>', html, re.S).group(1))


def pose_at(trajectory, t):
    """The schedule's pose at t: linear between samples, heading the shorter way round."""
    if t <= trajectory[0][0]:
        return trajectory[0][1:]
    for a, b in zip(trajectory, trajectory[1:]):
        if a[0] <= t <= b[0]:
            u = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 1.0
            d = math.atan2(math.sin(b[3] - a[3]), math.cos(b[3] - a[3]))
            return [a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), a[3] + u * d]
    return trajectory[-1][1:]


def hex_rgb(text):
    return tuple(int(text[i:i + 2], 16) for i in (1, 3, 5))


def near(pixel, colour, tolerance):
    return all(abs(p - c) <= tolerance for p, c in zip(pixel[:3], colour))


def drawn_scale(kind, scale, types):
    """Screen pixels a metre of a robot of this type is drawn at, where the map
    shows `scale` pixels a metre: that, or more where the robot would be under
    14 px in bounding radius (times the square root of its radius over the
    smallest type's) or 12 px wide (docs/formats.md)."""
    width = 2 * kind["circle"] if "circle" in kind else (max(p[1] for p in kind["polygon"]) -
                                                         min(p[1] for p in kind["polygon"]))
    smallest = min(t["radius"] for t in types)
    return max(scale, 14 * math.sqrt(kind["radius"] / smallest) / kind["radius"], 12 / width)


def robot_problems(image, px, kind, name, pose, where, scale, types, view=None):
    """Whether the robot is drawn at the pose in its type's colour: a problem,
    or none. `view`: the window's part that shows the map (x0, y0, x1, y1)."""
    x, y, theta = pose
    # Along its axis behind the centre (the payload's diamond and its outline
    # sit on it, the bow ahead): from three quarters of the way to the stern,
    # as drawn, on. Where another robot meets it at a hand-off and is drawn
    # over part of it, the rest still shows.
    length = 0.6 * kind["circle"] if "circle" in kind else max(p[0] for p in kind["polygon"])
    length *= drawn_scale(kind, scale, types) / scale
    x0, y0, x1, y1 = view or (0, 0, image.width, image.height)
    found = []
    for back in (0.75, 0.5, 0.3, -0.4):
        u, v = px(x - back * length * math.cos(theta), y - back * length * math.sin(theta))
        if back == 0.75 and not (x0 <= u < x1 and y0 <= v < y1):
            return [f"{where}: {name} at ({x:.2f}, {y:.2f}) is off the map's view [pixel ({u:.0f}, {v:.0f})]"]
        if not (0 <= u < image.width and 0 <= v < image.height):
            continue
        pixel = image.getpixel((int(round(u)), int(round(v))))
        if near(pixel, hex_rgb(kind["colour"]), 40):
            return []
        found.append(f"({u:.0f}, {v:.0f}) {pixel}")
    # Covered along its axis (a truck drawn over its ferry at a hand-off):
    # enough of its colour where it is drawn will do.
    if pixels_drawn(image, px, kind, pose, scale, types) >= 40:
        return []
    return [f"{where}: {name} should stand at ({x:.2f}, {y:.2f}) in {kind['colour']} along its axis, found "
            + ", ".join(found)]


def pixels_drawn(image, px, kind, pose, scale, types):
    """Pixels of the robot's colour in a square that holds it as drawn at the pose."""
    half = int(math.ceil(kind["radius"] * drawn_scale(kind, scale, types))) + 2
    return coloured_pixels(image, px(pose[0], pose[1]), hex_rgb(kind["colour"]), half)


def coloured_pixels(image, centre, colour, half):
    """Pixels of `colour` (within 40 a channel) in the square of side 2 * half around `centre`."""
    u0, v0 = int(round(centre[0])), int(round(centre[1]))
    count = 0
    for u in range(max(0, u0 - half), min(image.width, u0 + half + 1)):
        for v in range(max(0, v0 - half), min(image.height, v0 + half + 1)):
            count += near(image.getpixel((u, v)), colour, 40)
    return count
