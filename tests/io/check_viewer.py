#!/usr/bin/python3
"""Opens the viewer (`itplan plan --html`, and `itplan render --out FILE.html`)
in headless Chromium, offline, in windows of 1400x900 and 800x600, and checks
as a person would see it:

- at three times given as #t=SECONDS, from the screenshots' pixels, that
  every robot stands where plan.json's schedule has it, in its type's colour,
  on the map as the page fits it to the window;
- with --min-pixels N (M), that each robot covers at least N pixels of its
  type's colour at 1400x900 (M at 800x600, N * 0.6 unless given): on a map of
  kilometres the viewer draws robots larger than their footprints;
- that the event list is on screen, and a click on an event takes the
  viewer to its time, the address's #t= with it;
- that the address's #t= follows the slider moved by the keyboard;
- that a real pointer over a robot shows its details (its name, what it does);
- that zooming in keeps the robots where the schedule has them;
- that halfway through a hand-off the payload is drawn midway between the
  two robots (schedule::payload_position's rule, the bag's too);
- that the file needs no network.

With --hostile-names, the scenario and its robots are renamed first to
names holding "<!--<script>", which would put the HTML tokenizer in its
double-escaped state inside the embedded JSON and keep the viewer from ever
starting: the robots must still be drawn where the schedule has them.

Usage: check_viewer.py ITPLAN CHROMIUM SCENARIO WORKDIR [--hostile-names] [--min-pixels N [M]]
"""
import json
import os
import re
import subprocess
import sys

from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from viewer_browser import (Page, browser, coloured_pixels, hex_rgb, pixels_drawn, pose_at, robot_problems,  # noqa: E402
                            scene_of)

SIZES = ((1400, 900), (800, 600))


def robots_where_planned(page, plan, scene, t, tag, min_pixels, workdir):
    image = page.screenshot(os.path.join(workdir, f"{tag}.png"))
    px, scale = page.map_to_screen(plan["world_bounds"])
    types = {r["name"]: scene["types"][r["type"]] for r in scene["robots"]}
    problems = []
    for r in plan["schedule"]["robots"]:
        x, y, theta = pose_at(r["trajectory"], t)
        kind = types[r["robot"]]
        problems += robot_problems(image, px, kind, r["robot"], (x, y, theta), f"{tag} t={t}", scale, scene["types"],
                                   page.stage())
        if min_pixels:
            n = pixels_drawn(image, px, kind, (x, y, theta), scale, scene["types"])
            if n < min_pixels:
                problems.append(f"{tag} t={t}: {r['robot']} covers {n} pixels of its colour, fewer than {min_pixels}")
    return problems


def payload_at_handoff(driver, html, plan, scene, size, workdir, tag):
    """Halfway through the first hand-off the payload's diamond, in its task's
    colour, is drawn midway between the giver and the receiver: where
    schedule::payload_position (and so the ROS bag) puts it."""
    events = [e for e in plan["schedule"]["events"] if e["event"] == "handoff" and e["duration"] > 0]
    if not events:
        return []
    e = events[0]
    t = round(e["time"] + e["duration"] / 2, 3)
    page = Page(driver, f"file://{html}#t={t}", size)
    image = page.screenshot(os.path.join(workdir, f"{tag}-handoff.png"))
    px, _ = page.map_to_screen(plan["world_bounds"])
    trajectory = {r["robot"]: r["trajectory"] for r in plan["schedule"]["robots"]}
    a, b = pose_at(trajectory[e["robot"]], t), pose_at(trajectory[e["to"]], t)
    k = next(i for i, task in enumerate(plan["tasks"]) if task["task"] == e["task"])
    colour = hex_rgb(scene["task_colours"][k % len(scene["task_colours"])])
    n = coloured_pixels(image, px((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), colour, 4)
    if n < 6:
        return [f"{tag} t={t}: {n} pixels of {e['task']}'s colour midway between {e['robot']} and {e['to']}, "
                "expected its payload there"]
    return []


def interactions(page, plan, scene, workdir, tag):
    """The event list, the slider and the hash, the details under the pointer, zoom."""
    problems = []
    driver = page.driver
    width, height = page.js("return [innerWidth, innerHeight]")
    items = driver.find_elements(By.CSS_SELECTOR, "#events li")
    events = plan["schedule"]["events"]
    if items:
        first = items[0].rect
        if not (0 <= first["x"] < width and 0 <= first["y"] < height):
            problems.append(f"{tag}: the event list starts at ({first['x']}, {first['y']}), off the window")
        pick = len(items) // 2
        driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", items[pick])
        items[pick].click()
        clock = page.js("return document.getElementById('slider').value")
        if abs(float(clock) - events[pick]["time"]) > 0.01:
            problems.append(f"{tag}: a click on event {pick} went to {clock}, not {events[pick]['time']}")
        if not re.fullmatch(r"#t=" + re.escape(f"{events[pick]['time']:.2f}"), page.js("return location.hash")):
            problems.append(f"{tag}: after a click on event {pick} the address ends {page.js('return location.hash')}")
    slider = driver.find_element(By.ID, "slider")
    slider.send_keys(Keys.HOME)
    for _ in range(5):
        slider.send_keys(Keys.ARROW_RIGHT)
    value = float(slider.get_attribute("value"))
    hash_ = page.js("return location.hash")
    if value <= 0 or hash_ != f"#t={value:.2f}":
        problems.append(f"{tag}: the slider at {value} left the address at {hash_!r}")

    # A real pointer moved over a robot where the schedule has it.
    t = round(plan["schedule"]["makespan"] * 0.5, 2)
    page.js(f"location.hash = 't={t}'")
    page.wait_ready()
    px, _ = page.map_to_screen(plan["world_bounds"])
    robot = plan["schedule"]["robots"][0]
    x, y, _ = pose_at(robot["trajectory"], t)
    u, v = px(x, y)
    ActionChains(driver).move_by_offset(0, 0).perform()  # from the window's corner
    ActionChains(driver).move_to_element_with_offset(driver.find_element(By.TAG_NAME, "body"),
                                                     int(u - width / 2), int(v - height / 2)).perform()
    tip = driver.find_element(By.ID, "tip")
    if not tip.is_displayed() or not tip.text.startswith(robot["robot"]):
        problems.append(f"{tag}: the pointer over {robot['robot']} at ({u:.0f}, {v:.0f}) shows {tip.text!r}")
    else:
        image = page.screenshot()
        box = tip.rect
        dark = sum(1 for i in range(int(box["x"]), int(box["x"] + box["width"]))
                   for j in range(int(box["y"]), int(box["y"] + box["height"]))
                   if 0 <= i < image.width and 0 <= j < image.height and sum(image.getpixel((i, j))) < 200)
        if dark < 50:
            problems.append(f"{tag}: the details of {robot['robot']} are not to be seen ({dark} dark pixels)")
    ActionChains(driver).move_to_element_with_offset(driver.find_element(By.TAG_NAME, "body"),
                                                     -int(width / 2) + 2, -int(height / 2) + 2).perform()
    # Zoomed in twice about the middle: the robots still where the schedule has them.
    driver.find_element(By.ID, "zoom-in").click()
    driver.find_element(By.ID, "zoom-in").click()
    zoomed = robots_where_planned(page, plan, scene, t, f"{tag}-zoomed", 0, workdir)
    # Off the window is fine when zoomed in; anywhere drawn it must be right.
    problems += [p for p in zoomed if "off the map's view" not in p]
    driver.find_element(By.ID, "fit").click()
    return problems


def check(driver, html, plan, workdir, tag, min_pixels):
    text = open(html).read()
    # Self-contained: nothing fetched (the only URL is the SVG namespace).
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", text)) - {"http://www.w3.org/2000/svg"}
    assert not urls, f"{html} refers to {urls}"
    assert not re.search(r"<(script|link|img)[^>]+(src|href)=", text), f"{html} loads a file"
    scene = scene_of(text)
    makespan = plan["schedule"]["makespan"]
    problems = []
    for size, least in zip(SIZES, min_pixels):
        where = f"{tag}-{size[0]}x{size[1]}"
        for fraction in (0.25, 0.5, 0.8):
            t = round(makespan * fraction, 2)
            page = Page(driver, f"file://{html}#t={t}", size)
            problems += robots_where_planned(page, plan, scene, t, f"{where}-t{t}", least, workdir)
        problems += interactions(page, plan, scene, workdir, where)
        problems += payload_at_handoff(driver, html, plan, scene, size, workdir, where)
    return problems


def hostile_copy(scenario, workdir):
    """The scenario with its name and its robots' names ending in "<!--<script>"."""
    text = open(scenario).read()
    text = re.sub(r"^name: (.+)$", r'name: "\1<!--<script>"', text, count=1, flags=re.M)
    text = re.sub(r"^(\s*- \{name: )([A-Za-z0-9_]+),", r'\1"\2<!--<script>",', text, flags=re.M)
    assert text.count("<!--<script>") >= 2, "the scenario has no name or robots to rename"
    path = os.path.join(workdir, "hostile.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def world_bounds(exe, scenario):
    validate = subprocess.run([exe, "validate", scenario], capture_output=True, text=True, timeout=600)
    w, h, bx, by = map(float, re.search(r"world: ([0-9.]+) m x ([0-9.]+) m from \(([-0-9.]+), ([-0-9.]+)\)",
                                        validate.stdout).groups())
    return [bx, by, bx + w, by + h]


def main():
    exe, chromium, scenario, workdir = sys.argv[1:5]
    options = sys.argv[5:]
    min_pixels = (0, 0)
    if "--min-pixels" in options:
        i = options.index("--min-pixels")
        large = int(options[i + 1])
        small = int(options[i + 2]) if i + 2 < len(options) and options[i + 2].isdigit() else int(0.6 * large)
        min_pixels = (large, small)
    os.makedirs(workdir, exist_ok=True)
    if "--hostile-names" in options:
        scenario = hostile_copy(scenario, workdir)
    run = subprocess.run([exe, "plan", scenario, "--out", workdir, "--html", "--no-roadmap"], capture_output=True,
                         text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    plan = json.load(open(os.path.join(workdir, "plan.json")))
    plan["world_bounds"] = world_bounds(exe, scenario)
    driver = browser(chromium)
    try:
        problems = check(driver, os.path.abspath(os.path.join(workdir, "plan.html")), plan, workdir, "plan",
                         min_pixels)
        # render --plan ... --out FILE.html: the same viewer from plan.json.
        rendered = os.path.abspath(os.path.join(workdir, "rendered.html"))
        run = subprocess.run([exe, "render", scenario, "--plan", os.path.join(workdir, "plan.json"), "--out",
                              rendered], capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stderr
        problems += check(driver, rendered, plan, workdir, "render", min_pixels)
    finally:
        driver.quit()
    assert not problems, "\n".join(problems)
    print("viewer ok:", len(plan["schedule"]["robots"]), "robots at 3 times in 2 windows, twice; events, slider, "
          "details on hover, zoom")


if __name__ == "__main__":
    main()
