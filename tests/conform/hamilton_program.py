#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
# tests/conform/hamilton_program.py [BUG]: a program of conform's line protocol (docs/conform.md) with the Hamilton
# product and the inverse, in floats. BUG: "wrong" flips the sign of the product's i component; "silent" answers
# the first request and then nothing; "garbage" answers a line that is not JSON; "exit" exits after the first.
import json
import signal
import sys

signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # conform may stop reading: end quietly, as a C program would

bug = sys.argv[1] if len(sys.argv) > 1 else ""


def hamilton(u, v):
    a, b, c, d = u
    e, f, g, h = v
    i = a * f + b * e + c * h - d * g
    return [a * e - b * f - c * g - d * h, -i if bug == "wrong" else i, a * g - b * h + c * e + d * f,
            a * h + b * g - c * f + d * e]


def qinv(u):
    m = max(abs(x) for x in u)  # scaled first: sumsq of 1e200 would overflow, of 1e-200 underflow
    if m == 0:
        raise ZeroDivisionError("qinv of 0")
    s = [x / m for x in u]
    n = sum(x * x for x in s) * m
    return [s[0] / n, -s[1] / n, -s[2] / n, -s[3] / n]


first = True
for line in sys.stdin:
    request = json.loads(line)
    if not first and bug == "silent":
        sys.stdin.read()  # never answers again
    if not first and bug == "exit":
        sys.exit(0)
    if not first and bug == "garbage":
        print("hello", flush=True)
        continue
    first = False
    if request.get("request") == "operators":
        print(json.dumps({"operators": ["hamilton", "qinv"]}), flush=True)
        continue
    try:
        f = {"hamilton": hamilton, "qinv": qinv}[request["op"]]
        print(json.dumps({"value": f(*request["args"])}), flush=True)
    except ZeroDivisionError as e:
        print(json.dumps({"undefined": str(e)}), flush=True)
