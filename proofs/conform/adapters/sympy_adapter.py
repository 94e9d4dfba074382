#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
# proofs/conform/adapters/sympy_adapter.py: `conform --adapter sympy`, SymPy's Quaternion behind the line
# protocol of `conform --exec` (docs/conform.md). Each double becomes the exact rational it is, so SymPy computes
# exactly and rounds once at the end. SymPy has no dot product; sumsq is norm()**2.
import json
import sys

from sympy import Quaternion, Rational, conjugate


def quaternion(x):
    return Quaternion(*(Rational(v) for v in x))


def number(v):
    try:
        f = float(v)
    except (TypeError, ValueError):
        return "nan"  # zoo, nan: what SymPy gives for a division by zero
    return f if f == f and abs(f) != float("inf") else str(f)


def components(q):
    return [number(c) for c in (q.a, q.b, q.c, q.d)]


OPERATORS = {
    "hamilton": lambda u, v: components(quaternion(u) * quaternion(v)),
    "conj": lambda u: components(conjugate(quaternion(u))),
    "qinv": lambda u: components(quaternion(u).inverse()),
    "unitV": lambda u: components(quaternion(u).normalize()),
    "sumsq": lambda u: number(quaternion(u).norm() ** 2),
}


def answer(request):
    if request.get("request") == "operators":
        return {"operators": sorted(OPERATORS)}
    try:
        return {"value": OPERATORS[request["op"]](*request["args"])}
    except (ValueError, ZeroDivisionError) as e:
        return {"undefined": str(e)}


for line in sys.stdin:
    print(json.dumps(answer(json.loads(line))), flush=True)
