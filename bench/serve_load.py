#!/usr/bin/python3
"""The planning service under many clients (docs/performance.md, "The
service"): `itplan serve` on a scenario, its tasks posted, then CLIENTS
threads each sending GET /plan over and over for SECONDS, and the same with
GET /version (a few bytes, no plan: the baseline of the same run, what the
transport alone costs). Prints the latency percentiles of each and their
ratio, and the plan's size. A new connection per request, as the service
serves one request a connection.

Usage: serve_load.py ITPLAN SCENARIO [--clients 64] [--seconds 10]
"""
import argparse
import http.client
import json
import re
import subprocess
import sys
import threading
import time

import yaml


def start(itplan, scenario):
    proc = subprocess.Popen([itplan, "serve", scenario, "--port", "0", "-q"], stdout=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    m = re.search(r"http://127\.0\.0\.1:([0-9]+)/", line)
    if not m:
        proc.kill()
        sys.exit(f"serve_load: the service did not start: {line!r}")
    return proc, int(m.group(1))


def request(port, method, path, body=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    headers = {"Content-Type": "application/json"} if body is not None else {}
    c.request(method, path, body=None if body is None else json.dumps(body), headers=headers)
    r = c.getresponse()
    data = r.read()
    c.close()
    return r.status, data


def post_tasks(port, scenario):
    tasks = yaml.safe_load(open(scenario)).get("tasks") or []
    for k in range(0, len(tasks), 64):
        chunk = [{"name": t["name"], "start": t["start"], "goal": t["goal"], "radius": t.get("radius", 1.0)}
                 for t in tasks[k:k + 64]]
        status, data = request(port, "POST", "/tasks", chunk)
        if status != 200:
            sys.exit(f"serve_load: POST /tasks answered {status}: {data[:200]!r}")
    return len(tasks)


def hammer(port, path, clients, seconds):
    """Latencies in ms of every request the clients sent for `seconds`."""
    out, lock = [], threading.Lock()
    until = time.monotonic() + seconds

    def client():
        mine = []
        while time.monotonic() < until:
            t0 = time.perf_counter()
            status, _ = request(port, "GET", path)
            mine.append((time.perf_counter() - t0) * 1e3)
            if status != 200:
                raise SystemExit(f"serve_load: GET {path} answered {status}")
        with lock:
            out.extend(mine)

    threads = [threading.Thread(target=client) for _ in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return sorted(out)


def percentile(values, q):
    return values[min(len(values) - 1, int(q * (len(values) - 1) + 0.5))]


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("itplan")
    a.add_argument("scenario")
    a.add_argument("--clients", type=int, default=64)
    a.add_argument("--seconds", type=float, default=10.0)
    args = a.parse_args()
    proc, port = start(args.itplan, args.scenario)
    try:
        posted = post_tasks(port, args.scenario)
        _, plan = request(port, "GET", "/plan")
        print(f"{args.scenario}: {posted} tasks posted, plan.json {len(plan) / 1024:.0f} KiB, "
              f"{args.clients} clients for {args.seconds:g} s each")
        rows = {}
        for path in ("/version", "/plan"):
            ms = hammer(port, path, args.clients, args.seconds)
            rows[path] = ms
            print(f"GET {path:9s} {len(ms):6d} requests ({len(ms) / args.seconds:.0f}/s): p50 "
                  f"{percentile(ms, 0.5):.1f} ms, p99 {percentile(ms, 0.99):.1f} ms, max {ms[-1]:.1f} ms")
        ratio = percentile(rows["/plan"], 0.99) / percentile(rows["/version"], 0.99)
        print(f"case serve_get_plan: p99 of GET /plan over GET /version's, ratio {ratio:.2f}")
    finally:
        proc.terminate()
        proc.wait(timeout=30)


if __name__ == "__main__":
    main()
