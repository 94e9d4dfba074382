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


def sympy_seconds(entry, limit):
    """SymPy's seconds to decide the entry, and how many of them went to parsing; None past `limit`."""
    names = {"Pi": sympy.pi, "I": sympy.I, "sqrt": sympy.sqrt, "abs": sympy.Abs, "cos": sympy.cos, "sin": sympy.sin}
    for v in entry["inputs"]:
        for s in v["symbols"]:
            names[s] = sympy.Symbol(s, real=True)

    def parts(side):
        if "components" in side:
            return side["components"]
        return [f"({re})+I*({im})" for re, im in zip(side["re"], side["im"])]

    def parse(text):
        # Term by term: Python's compiler, under parse_expr, overflows its stack on a sum of some thousand terms.
        terms, depth, start = [], 0, 0
        for k, c in enumerate(text):
            depth += (c == "(") - (c == ")")
            if depth == 0 and c in "+-" and k > start and text[k - 1] not in "*/^(":
                terms.append(text[start:k])
                start = k
        terms.append(text[start:])
        return sympy.Add(*(parse_expr(t, local_dict=names, transformations=TRANSFORMS) for t in terms if t.strip()))

    lhs, rhs = parts(entry["lhs"]), parts(entry["rhs"])
    start = time.perf_counter()
    parsing = 0.0
    signal.alarm(limit)
    try:
        for a, b in zip(lhs, rhs):
            t = time.perf_counter()
            d = parse(a) - parse(b)
            parsing += time.perf_counter() - t
            sympy.simplify(d) == 0
    except TimedOut:
        return None, None
    finally:
        signal.alarm(0)
    return time.perf_counter() - start, parsing


def compare(binary, suites, timeout=60, limit=SYMPY_LIMIT, first=None):
    """A row for each identity without `given` (the first `first` of them): mathc-verify's seconds and verdict,
    SymPy's seconds (None past `limit`) and its parsing's."""
    signal.signal(signal.SIGALRM, alarm)
    run = subprocess.run([binary, "run", *suites, "--trials", "0", "--timeout", str(timeout), "--format", "json"],
                         capture_output=True, text=True)
    ours = {f'{r["suite"]}.{r["name"]}': r for r in json.loads(run.stdout)["results"]}
    # --timeout bounds the whole listing: the 386 expansions of dual_bench.py take about 14 s, past the default 10.
    listed = subprocess.run([binary, "list", *suites, "--format", "json", "--expand", "--timeout", "3600"],
                            capture_output=True, text=True, check=True)
    rows = []
    for entry in json.loads(listed.stdout)["identities"]:
        name = f'{entry["suite"]}.{entry["name"]}'
        if entry.get("given") or name not in ours or "lhs" not in entry or entry["lhs"] is None:
            continue
        if first is not None and len(rows) >= first:
            break
        theirs, parsing = sympy_seconds(entry, limit)
        rows.append({"identity": name, "mathc_seconds": ours[name]["seconds"], "verdict": ours[name]["verdict"],
                     "message": ours[name]["message"], "sympy_seconds": theirs, "sympy_parse_seconds": parsing})
    return rows


def summary(rows, label, limit=SYMPY_LIMIT):
    decided = [r for r in rows if r["sympy_seconds"] is not None]
    ours_total = sum(r["mathc_seconds"] for r in decided)
    theirs_total = sum(r["sympy_seconds"] for r in decided)
    slower = [r for r in decided if r["mathc_seconds"] > r["sympy_seconds"]]
    line = (f"{label}: {len(rows)} identities; mathc-verify {ours_total:.2f} s, SymPy {theirs_total:.2f} s "
            f"({theirs_total / ours_total:.1f}x), SymPy past {limit} s on {len(rows) - len(decided)}; "
            f"mathc-verify slower on {len(slower)}")
    if slower:
        parse = sum(r["sympy_parse_seconds"] for r in slower) / sum(r["sympy_seconds"] for r in slower)
        slowest = max(r["mathc_seconds"] for r in slower) * 1000
        line += (f" (each at most {slowest:.1f} ms; there {100 * parse:.0f}% of SymPy's time is parsing the "
                 f"expansions it is handed)")
    return line


def main():
    binary, out_path, suites = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = compare(binary, suites)
    json.dump(rows, open(out_path, "w"), indent=1)
    print(summary(rows, "proofs"))


if __name__ == "__main__":
    main()
