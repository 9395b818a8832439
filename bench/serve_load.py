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
import threading
import time

from serve_client import percentile, post_tasks, request, start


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
