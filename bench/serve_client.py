"""What the service benches share: `itplan serve` started on a free port of
127.0.0.1, one request a connection (as the service serves them), and a
scenario's tasks posted in lists the service takes."""
import http.client
import json
import os
import re
import subprocess
import sys

import yaml

WHO = os.path.basename(sys.argv[0])


def start(itplan, scenario, *options):
    """The service (its process) and its port."""
    proc = subprocess.Popen([itplan, "serve", scenario, "--port", "0", "-q", *options], stdout=subprocess.PIPE,
                            text=True)
    line = proc.stdout.readline()
    m = re.search(r"http://127\.0\.0\.1:([0-9]+)/", line)
    if not m:
        proc.kill()
        sys.exit(f"{WHO}: the service did not start: {line!r}")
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
    """Posts the scenario's tasks, 64 a request; how many."""
    tasks = yaml.safe_load(open(scenario)).get("tasks") or []
    for k in range(0, len(tasks), 64):
        chunk = [{"name": t["name"], "start": t["start"], "goal": t["goal"], "radius": t.get("radius", 1.0)}
                 for t in tasks[k:k + 64]]
        status, data = request(port, "POST", "/tasks", chunk)
        if status != 200:
            sys.exit(f"{WHO}: POST /tasks answered {status}: {data[:200]!r}")
    return len(tasks)


def percentile(values, q):
    """Of sorted values."""
    return values[min(len(values) - 1, int(q * (len(values) - 1) + 0.5))]
