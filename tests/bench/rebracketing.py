#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The re-bracketing family `A^B^...^N == A^(B^(...^N))` of n distinct quaternions, decided by `prove` for
n = 2..64: the wall time and the peak resident memory of the whole process tree (the worker included) per n,
by the method the engine chooses (exact random points once the expansion is too large) and by expanding
always (`--max-terms 1e300`, until it first passes the time limit).

Usage: rebracketing.py MATHC_VERIFY OUT.json   (prints a table; plot_rebracketing.py draws OUT.json)
"""

import json
import os
import subprocess
import sys
import time

SIZES = [2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 16, 24, 32, 48, 64]
TIMEOUT = 20


def name(i):
    s = ""
    i += 1
    while i:
        i, r = divmod(i - 1, 26)
        s = chr(97 + r) + s
    return "Q" + s


def identity(n):
    names = [name(i) for i in range(n)]
    right = names[-1]
    for x in reversed(names[:-1]):
        right = f"{x}^({right})"
    return f"{'^'.join(names)} == {right}", " ".join(names) + " : quat"


def measure(binary, n, extra):
    statement, variables = identity(n)
    start = time.perf_counter()
    child = subprocess.Popen([binary, "prove", statement, "--vars", variables, "--timeout", str(TIMEOUT),
                              "--trials", "100", "--format", "json", *extra], stdout=subprocess.PIPE)
    out = child.stdout.read()
    _, _, usage = os.wait4(child.pid, 0)  # ru_maxrss covers the worker the command reaped
    seconds = time.perf_counter() - start
    result = json.loads(out)["results"][0]
    return {"n": n, "seconds": seconds, "peak_kib": usage.ru_maxrss, "verdict": result["verdict"],
            "message": result["message"]}


def main():
    binary, out_path = sys.argv[1], sys.argv[2]
    rows = []
    expanding = True
    for n in SIZES:
        rows.append({"method": "by cost", **measure(binary, n, [])})
        if expanding:
            r = {"method": "expand always", **measure(binary, n, ["--max-terms", "1e300"])}
            rows.append(r)
            expanding = "timed out" not in (r["message"] or "")
    json.dump(rows, open(out_path, "w"), indent=1)
    print("re-bracketing: n, method, seconds, peak MiB, verdict")
    for r in rows:
        print(f'  {r["n"]:3d}  {r["method"]:14s} {r["seconds"]:7.3f} {r["peak_kib"] / 1024:8.1f}  {r["verdict"]}')


if __name__ == "__main__":
    main()
