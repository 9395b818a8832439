#!/usr/bin/python3
"""The live viewer of `itplan serve`, as a person sees it: the service is
started on 127.0.0.1 (a free port, stopped by SIGTERM, all bounded in
time), given two payloads by Python's urllib and its clock moved; then
headless Chromium opens http://127.0.0.1:PORT/ and the screenshot's pixels
must show every robot where GET /robots says it is at the clock, and, after
the clock moves again, the page follows it to the new poses.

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
    finally:
        driver.quit()
        service.send_signal(signal.SIGTERM)
        status = service.wait(timeout=20)
    assert status == 0, f"SIGTERM should stop the service cleanly, exit {status}"
    assert not problems, "\n".join(problems)
    print("live viewer ok: robots where GET /robots has them at 18 s and 40 s; moved:", ", ".join(moved))


if __name__ == "__main__":
    main()
