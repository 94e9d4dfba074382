#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/bench/scale.py BINARY [N ...]: the cost of one run as suites grow, from generated suites of N `let`s and N
# identities (a tenth of them false), N = 1000, 3000, 10000 by default: the whole run's wall seconds, the seconds
# per identity, and the peak memory of the run (the largest of its processes, from getrusage). The curve is flat
# when the per-identity seconds and the memory per identity stay the same as N grows.
import json
import os
import resource
import subprocess
import sys
import tempfile
import time


def suite(n):
    lines = ["suite scale", "vars U V : quat", "vars k : real"]
    for i in range(n):
        lines.append(f"let L{i} = U^V + {i % 7}*k*x0")
    for i in range(n):
        if i % 10 == 9:
            lines.append(f"fails f{i}: L{i} == V^U + {i % 7}*k*x0")
        else:
            lines.append(f"holds h{i}: L{i} - {i % 7}*k*x0 == U^V")
    return "\n".join(lines) + "\n"


def measure(binary, n):
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "scale.mcv")
        with open(path, "w") as f:
            f.write(suite(n))
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.monotonic()
        out = subprocess.run([binary, "run", path, "--format", "json", "--trials", "100"], cwd=work,
                             capture_output=True, text=True, env=dict(os.environ, MATHC_PROGRESS="none"))
        seconds = time.monotonic() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        summary = json.loads(out.stdout)["summary"]
        assert summary["total"] == n and summary["ok"] == n, summary
        return {"identities": n, "seconds": seconds, "seconds_per_identity": seconds / n,
                "cpu_seconds": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime),
                "peak_rss_mib": after.ru_maxrss / 1024}


def main():
    binary = os.path.abspath(sys.argv[1])
    sizes = [int(a) for a in sys.argv[2:]] or [1000, 3000, 10000]
    rows = [measure(binary, n) for n in sizes]
    for r in rows:
        print(f"{r['identities']:>7} identities (and as many lets): {r['seconds']:8.2f} s, "
              f"{1000 * r['seconds_per_identity']:6.3f} ms each, peak {r['peak_rss_mib']:7.1f} MiB")
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
