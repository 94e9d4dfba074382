#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Dual mode: 386 random small identities on sumsq of products of complex quaternions (dual_identities.py, a fixed
seed), decided by mathc-verify with a 30 s limit each (`run --trials 0`: the proof alone), and the first ones of
them by SymPy too (sympy_bench.py), since SymPy takes minutes on some.

Usage: dual_bench.py MATHC_VERIFY OUT_DIR [SYMPY_COUNT]   (prints two lines; OUT_DIR/dual.json has each identity)
"""

import collections
import json
import os
import subprocess
import sys

import sympy_bench

COUNT, SEED, LIMIT = 386, 1, 30


def main():
    binary, out = sys.argv[1], sys.argv[2]
    sympy_count = int(sys.argv[3]) if len(sys.argv) > 3 else 24
    here = os.path.dirname(os.path.abspath(__file__))
    suite = os.path.join(out, "dual.mcv")
    with open(suite, "w") as f:
        subprocess.run([sys.executable, os.path.join(here, "dual_identities.py"), str(COUNT), str(SEED)], stdout=f,
                       check=True)
    run = subprocess.run([binary, "run", suite, "--trials", "0", "--timeout", str(LIMIT), "--jobs", "1",
                          "--format", "json"], capture_output=True, text=True)
    results = json.loads(run.stdout)["results"]
    verdicts = collections.Counter(r["verdict"] for r in results)
    timed_out = [r for r in results if "timed out" in (r["message"] or "")]
    slowest = max(results, key=lambda r: r["seconds"])
    print(f"dual mode: {len(results)} identities in {sum(r['seconds'] for r in results):.1f} s, "
          f"{len(timed_out)} past {LIMIT} s, slowest {slowest['seconds']:.2f} s; "
          + ", ".join(f"{n} {v}" for v, n in sorted(verdicts.items())))
    rows = sympy_bench.compare(binary, [suite], timeout=LIMIT, limit=LIMIT, first=sympy_count)
    json.dump({"results": results, "sympy": rows}, open(os.path.join(out, "dual.json"), "w"), indent=1)
    print(sympy_bench.summary(rows, f"dual mode, the first {len(rows)} against SymPy", LIMIT))


if __name__ == "__main__":
    main()
