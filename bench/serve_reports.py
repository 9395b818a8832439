#!/usr/bin/python3
"""State reports to the planning service (docs/performance.md, "The
service"): `itplan serve --realtime` on a scenario, its tasks posted, then
RATE state reports a second (`POST /robots/NAME/state`, no `t`: the clock)
for SECONDS, sent by CLIENTS threads on a fixed timetable (open loop: a slow
answer does not slow the senders down), each for a robot drawn at random at
the pose its plan has at that moment; LATE of them (a fraction) put the
robot where it was planned to be 5 s before, so that the session replans.
Prints the latency percentiles (from sending to the whole answer), the
rate reached, and the refusals; then GET /version's latency at the same
rate, the transport's baseline measured in the same run. A new connection
per request, as the service serves one request a connection.

The fleets of itplan_bench_execution are written as scenarios by
`itplan_bench_execution --sizes 250x50 --rivers 0 --write-worlds DIR`.

Usage: serve_reports.py ITPLAN SCENARIO [--rate 1000] [--seconds 10] [--clients 8] [--late 0] [--seed 1]
"""
import argparse
import bisect
import json
import random
import threading
import time

from serve_client import percentile, post_tasks, request, start


class Plan:
    """The service's plan as last fetched, and its clock against ours."""

    def __init__(self, port):
        self.port = port
        self.lock = threading.Lock()
        self.version = -1
        self.refresh()

    def refresh(self):
        t0 = time.monotonic()
        _, data = request(self.port, "GET", "/version")
        v = json.loads(data)
        if v["version"] == self.version:
            return
        _, data = request(self.port, "GET", "/plan")
        robots = {}
        for r in json.loads(data)["schedule"]["robots"]:
            samples = r["trajectory"]
            robots[r["robot"]] = ([s[0] for s in samples], samples)
        with self.lock:
            self.version = v["version"]
            self.robots = robots
            self.offset = v["clock"] - t0  # the service's clock is our monotonic clock plus this

    def pose(self, robot, back=0.0):
        """Where the plan has the robot now (less `back` seconds)."""
        with self.lock:
            times, samples = self.robots[robot]
            t = time.monotonic() + self.offset - back
        k = bisect.bisect_right(times, t)
        if k == 0:
            return samples[0][1:]
        if k == len(samples):
            return samples[-1][1:]
        a, b = samples[k - 1], samples[k]
        f = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
        return [a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), b[3] if f > 0.5 else a[3]]


def timetable(port, rate, clients, seconds, send):
    """Latencies in ms and refusals of `rate` requests a second for `seconds`."""
    out, refused, lock = [], [], threading.Lock()
    begin = time.monotonic() + 0.2

    def client(k):
        mine, bad = [], []
        n = k
        while True:
            due = begin + n / rate
            if due > begin + seconds:
                break
            wait = due - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            t0 = time.perf_counter()
            status, data = send(n)
            mine.append((time.perf_counter() - t0) * 1e3)
            if status != 200:
                bad.append((status, data[:160]))
            n += clients
        with lock:
            out.extend(mine)
            refused.extend(bad)

    threads = [threading.Thread(target=client, args=(k,)) for k in range(clients)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return sorted(out), refused, time.monotonic() - t0 - 0.2


def line(what, ms, refused, took):
    return (f"{what:18s} {len(ms):6d} requests ({len(ms) / took:.0f}/s), {len(refused)} refused: p50 "
            f"{percentile(ms, 0.5):.2f} ms, p99 {percentile(ms, 0.99):.2f} ms, max {ms[-1]:.1f} ms")


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("itplan")
    a.add_argument("scenario")
    a.add_argument("--rate", type=float, default=1000.0)
    a.add_argument("--seconds", type=float, default=10.0)
    a.add_argument("--clients", type=int, default=8)
    a.add_argument("--late", type=float, default=0.0)
    a.add_argument("--seed", type=int, default=1)
    args = a.parse_args()
    proc, port = start(args.itplan, args.scenario, "--realtime")
    try:
        posted = post_tasks(port, args.scenario)
        plan = Plan(port)
        names = sorted(plan.robots)
        print(f"{args.scenario}: {len(names)} robots, {posted} tasks posted; {args.rate:g} reports a second for "
              f"{args.seconds:g} s from {args.clients} clients, {args.late:g} of them late")
        stop = threading.Event()

        def follow():  # the plan moves when the session replans
            while not stop.wait(0.1):
                plan.refresh()

        follower = threading.Thread(target=follow)
        follower.start()
        draws = random.Random(args.seed)
        picks = [(draws.choice(names), draws.random() < args.late) for _ in range(int(args.rate * args.seconds) + 1)]

        def report(n):
            robot, late = picks[n]
            return request(port, "POST", f"/robots/{robot}/state", {"pose": plan.pose(robot, 5.0 if late else 0.0)})

        ms, refused, took = timetable(port, args.rate, args.clients, args.seconds, report)
        stop.set()
        follower.join()
        print(line("POST state", ms, refused, took))
        _, data = request(port, "GET", "/plan")
        faults = json.loads(data).get("faults", [])
        late = [f for f in faults if f["kind"] == "delay"]
        print(f"  the session took {len(late)} of them as late (a replanning each), "
              f"{sum(f['end'] - f['start'] for f in late):.1f} s of lateness in all")
        for status, data in refused[:5]:
            print(f"  refused {status}: {data!r}")
        base, base_refused, base_took = timetable(port, args.rate, args.clients, args.seconds,
                                                  lambda n: request(port, "GET", "/version"))
        print(line("GET /version", base, base_refused, base_took))
        print(f"case serve_reports: p99 of POST state over GET /version's at {args.rate:g}/s, ratio "
              f"{percentile(ms, 0.99) / percentile(base, 0.99):.2f}")
    finally:
        proc.terminate()
        proc.wait(timeout=30)


if __name__ == "__main__":
    main()
