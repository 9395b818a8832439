#!/usr/bin/python3
"""The live viewer of `itplan serve`, as a person sees it: the service is
started on 127.0.0.1 (a free port, stopped by SIGTERM, all bounded in
time), given two payloads by Python's urllib and its clock moved; then
headless Chromium opens http://127.0.0.1:PORT/ and the screenshot's pixels
must show every robot where GET /robots says it is at the clock, and, after
the clock moves again, the page follows it to the new poses. Then a robot
is reported down for good and a dock closed: the page marks both in red
where they are, as it did not before.

Usage: check_serve_viewer.py ITPLAN CHROMIUM SCENARIO WORKDIR
"""
import json
import os
import re
import select
import signal
import subprocess
import sys
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from viewer_browser import Page, browser, robot_problems, scene_of  # noqa: E402


def request(url, body=None):
    data = None if body is None else json.dumps(body).encode()
    headers = {"Content-Type": "application/json"} if data else {}
    with urllib.request.urlopen(urllib.request.Request(url, data=data, method="POST" if data else "GET",
                                                       headers=headers), timeout=60) as reply:
        return reply.read().decode()


def start(exe, scenario):
    service = subprocess.Popen([exe, "serve", scenario, "--port", "0", "-q"], stdout=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    line = ""
    while time.time() < deadline and "http://" not in line:
        ready, _, _ = select.select([service.stdout], [], [], 1.0)
        if ready:
            line = service.stdout.readline()
    match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
    assert match, f"the service did not say where it listens: {line!r}"
    return service, f"http://127.0.0.1:{match.group(1)}"


def check_at_clock(driver, base, bounds, workdir, tag):
    scene = scene_of(request(base + "/"))
    types = {r["name"]: scene["types"][r["type"]] for r in scene["robots"]}
    clock = json.loads(request(base + "/version"))["clock"]
    robots = json.loads(request(f"{base}/robots?t={clock}"))["robots"]
    page = Page(driver, base + "/", (1400, 900))
    time.sleep(1.5)  # the page follows the service's clock once a second
    image = page.screenshot(os.path.join(workdir, f"{tag}.png"))
    px, scale = page.map_to_screen(bounds)
    problems = []
    for r in robots:
        problems += robot_problems(image, px, types[r["robot"]], r["robot"], r["pose"], f"{tag} (clock {clock} s)",
                                   scale, scene["types"], page.stage())
    return problems, robots


FAULT_RED = (0xd0, 0x00, 0x00)


def red_pixels(image, centre, half):
    """Pixels of the viewer's fault red (within 20 a channel) in the square of side 2 * half round `centre`."""
    u0, v0 = int(round(centre[0])), int(round(centre[1]))
    count = 0
    for u in range(max(0, u0 - half), min(image.width, u0 + half + 1)):
        for v in range(max(0, v0 - half), min(image.height, v0 + half + 1)):
            count += all(abs(p - c) <= 20 for p, c in zip(image.getpixel((u, v))[:3], FAULT_RED))
    return count


def marks(driver, base, bounds, workdir, tag, robot, dock):
    """Red pixels round the robot and round the dock as the live page draws them, and the robot's label."""
    scene = scene_of(request(base + "/"))
    clock = json.loads(request(base + "/version"))["clock"]
    pose = next(r["pose"] for r in json.loads(request(f"{base}/robots?t={clock}"))["robots"] if r["robot"] == robot)
    page = Page(driver, base + "/", (1400, 900))
    time.sleep(1.5)
    image = page.screenshot(os.path.join(workdir, f"{tag}.png"))
    px, scale = page.map_to_screen(bounds)
    kind = next(scene["types"][r["type"]] for r in scene["robots"] if r["name"] == robot)
    half = int(kind["radius"] * max(scale, 14 / kind["radius"])) + 20
    label = page.js("return [...document.querySelectorAll('.live-label')].map((e) => e.textContent)"
                    ".find((text) => text.startsWith(arguments[0]))", robot)
    return red_pixels(image, px(*pose[:2]), half), red_pixels(image, px(*dock[:2]), 20), label


def main():
    exe, chromium, scenario, workdir = sys.argv[1:5]
    os.makedirs(workdir, exist_ok=True)
    validate = subprocess.run([exe, "validate", scenario], capture_output=True, text=True, timeout=120)
    w, h, bx, by = map(float, re.search(r"world: ([0-9.]+) m x ([0-9.]+) m from \(([-0-9.]+), ([-0-9.]+)\)",
                                        validate.stdout).groups())
    bounds = [bx, by, bx + w, by + h]
    service, base = start(exe, scenario)
    driver = browser(chromium)
    try:
        request(base + "/tasks", {"name": "east", "start": [5, 30], "goal": [95, 30]})
        request(base + "/tasks", [{"name": "west", "start": [95, 20], "goal": [5, 20], "release": 10}])
        request(base + "/advance", {"now": 18})
        problems, first = check_at_clock(driver, base, bounds, workdir, "clock-18")
        request(base + "/advance", {"now": 40})
        more, second = check_at_clock(driver, base, bounds, workdir, "clock-40")
        problems += more
        moved = [a["robot"] for a, b in zip(first, second) if a["pose"][:2] != b["pose"][:2]]
        assert moved, "no robot moved between 18 s and 40 s: the check would not see a stale page"
        dock = json.loads(request(base + "/plan"))["placements"][0]["pose"]
        before = marks(driver, base, bounds, workdir, "before-faults", "boat1", dock)
        request(base + "/robots/boat1/down", {"t": 40})
        request(base + "/placements/0/close", {"from": 40, "until": 400})
        after = marks(driver, base, bounds, workdir, "after-faults", "boat1", dock)
        if before[0] > 5 or before[1] > 5:
            problems.append(f"red round boat1 or dock 0 before any fault: {before[0]} and {before[1]} pixels")
        if after[0] < 40:
            problems.append(f"boat1, down for good, has {after[0]} red pixels round it (expected a red ring)")
        if after[1] < 20:
            problems.append(f"dock 0, closed, has {after[1]} red pixels on it (expected a red no-entry sign)")
        if after[2] != "boat1 (down for good)":
            problems.append(f"boat1's label reads {after[2]!r}, expected 'boat1 (down for good)'")
    finally:
        driver.quit()
        service.send_signal(signal.SIGTERM)
        status = service.wait(timeout=20)
    assert status == 0, f"SIGTERM should stop the service cleanly, exit {status}"
    assert not problems, "\n".join(problems)
    print("live viewer ok: robots where GET /robots has them at 18 s and 40 s; moved:", ", ".join(moved),
          f"; red round boat1 down {after[0]} px (before {before[0]}), on dock 0 closed {after[1]} px (before {before[1]})")


if __name__ == "__main__":
    main()
