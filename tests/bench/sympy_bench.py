#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Proofs against SymPy: each identity of the suites decided by mathc-verify (`run --trials 0`: the symbolic
proof and its exact checks, the time each worker reports) and by SymPy deciding the same difference LHS - RHS,
component by component, with `simplify(lhs - rhs) == 0`.

SymPy is handed mathc-verify's expansions of the two sides (`list --format json --expand`), so it is spared
evaluating the algebra; its time is a lower bound of what it would take from the Math-c source. Identities with
a `given` condition are left out (SymPy has no method for them here).

Usage: sympy_bench.py MATHC_VERIFY OUT.json SUITE.mcv...   (prints a summary; OUT.json has each identity)
"""

import json
import signal
import subprocess
import sys
import time

import sympy
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

TRANSFORMS = standard_transformations + (convert_xor,)
SYMPY_LIMIT = 30  # seconds per identity


class TimedOut(Exception):
    pass


def alarm(*_):
    raise TimedOut()


def sympy_seconds(entry):
    names = {"Pi": sympy.pi, "I": sympy.I, "sqrt": sympy.sqrt, "abs": sympy.Abs, "cos": sympy.cos, "sin": sympy.sin}
    for v in entry["inputs"]:
        for s in v["symbols"]:
            names[s] = sympy.Symbol(s, real=True)

    def parts(side):
        if "components" in side:
            return side["components"]
        return [f"({re})+I*({im})" for re, im in zip(side["re"], side["im"])]

    lhs, rhs = parts(entry["lhs"]), parts(entry["rhs"])
    start = time.perf_counter()
    signal.alarm(SYMPY_LIMIT)
    try:
        for a, b in zip(lhs, rhs):
            d = parse_expr(f"({a})-({b})", local_dict=names, transformations=TRANSFORMS)
            sympy.simplify(d) == 0
    except TimedOut:
        return None
    finally:
        signal.alarm(0)
    return time.perf_counter() - start


def main():
    binary, out_path, suites = sys.argv[1], sys.argv[2], sys.argv[3:]
    signal.signal(signal.SIGALRM, alarm)
    run = subprocess.run([binary, "run", *suites, "--trials", "0", "--timeout", "60", "--format", "json"],
                         capture_output=True, text=True)
    ours = {f'{r["suite"]}.{r["name"]}': r for r in json.loads(run.stdout)["results"]}
    listed = subprocess.run([binary, "list", *suites, "--format", "json", "--expand"], capture_output=True, text=True)
    rows = []
    for line in listed.stdout.splitlines():
        entry = json.loads(line)
        name = f'{entry["suite"]}.{entry["name"]}'
        if entry.get("given") or name not in ours or "lhs" not in entry or entry["lhs"] is None:
            continue
        theirs = sympy_seconds(entry)
        rows.append({"identity": name, "mathc_seconds": ours[name]["seconds"], "verdict": ours[name]["verdict"],
                     "sympy_seconds": theirs})
    json.dump(rows, open(out_path, "w"), indent=1)
    decided = [r for r in rows if r["sympy_seconds"] is not None]
    ours_total = sum(r["mathc_seconds"] for r in decided)
    theirs_total = sum(r["sympy_seconds"] for r in decided)
    slower = [r["identity"] for r in decided if r["mathc_seconds"] > r["sympy_seconds"]]
    print(f"proofs: {len(rows)} identities; mathc-verify {ours_total:.2f} s, SymPy {theirs_total:.2f} s "
          f"({theirs_total / ours_total:.1f}x), SymPy past {SYMPY_LIMIT} s on {len(rows) - len(decided)}; "
          f"mathc-verify slower on {len(slower)}: {' '.join(slower[:8])}")


if __name__ == "__main__":
    main()
