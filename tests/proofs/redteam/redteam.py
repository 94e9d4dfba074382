#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Runs mathc-verify on the red-team corpus and judges each verdict against the line's truth.

    redteam.py MATHC_VERIFY [--only SUBSTRING] [-j N] [--timeout SECONDS] [--corpus FILE] [-v]

Each line of identities.txt is decided by `MATHC_VERIFY prove IDENTITY --vars VARS --format json` (the
`verdict` of its one result; docs/reports.md), within --timeout seconds (default 60). Then:

  FALSE PROOF        `proved` on a `false`, `nowhere` or `error` line
  FALSE REFUTATION   `refuted` or `conditional` on a `true`, `nowhere` or `error` line
  right              `proved` on `true`; `refuted`/`conditional` on `false`; `error` on `nowhere`/`error`;
                     on a `true` line marked vacuous (no real point of its condition) `error` or `proved`
  FALSE CONDITION    `conditional` on a `false` line whose printed condition does not make the identity hold:
                     checked with mpmath on exact real points of each factor (SymPy's real roots), where it can
  weak               anything else that is not wrong: `numeric`, `error` where a strong verdict was possible,
                     a timeout, a crash (exit status 2 without a report, also listed)

It prints a table of counts per class, every false proof and false refutation with its line, and
`N passed, N failed` (failed: false proofs + false refutations + false conditions); exit 1 when any was found.
"""
import concurrent.futures
import json
import os
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import truth  # noqa: E402  (the corpus reader)


def symbol_point(vars_, values):
    """The translator's inputs from the values of expand's symbols (U0..U3 for a quat U, k for a real k)."""
    point = {}
    for name, kind in vars_:
        if kind == "quat":
            point[name] = truth.Quat(values[f"{name}{c}"] for c in range(4))
        else:
            point[name] = values[name]
    return point


def check_condition(line, factors, rng_seed="condition", per_factor=8):
    """A `conditional` claims the identity holds wherever each factor of its condition is 0 and the identity is
    defined. On each factor: draw all symbols but one as random rationals, solve for the last (SymPy's exact real
    roots, then 400 digits), and evaluate the identity there with truth.py's translator. Returns None when the claim
    survives, or a sentence saying where it fails; 'unchecked: ...' when the check could not be made."""
    try:
        import sympy
    except ImportError:
        return "unchecked: SymPy is not installed"
    import random
    vars_ = truth.parse_vars(line.vars)
    symbols = []
    for name, kind in vars_:
        symbols += [f"{name}{c}" for c in range(4)] if kind == "quat" else [name]
    sym = {n: sympy.Symbol(n) for n in symbols}
    lhs_t, rhs_t, conds_t = truth.split_identity(line.identity)
    if conds_t:
        return "unchecked: a conditional with a given"
    tree = (truth.Parser(lhs_t).expression(), truth.Parser(rhs_t).expression())
    rng = random.Random(rng_seed + line.identity)
    defined = 0
    for f in factors:
        try:
            poly = sympy.parse_expr(f["text"].replace("^", "**"), local_dict=sym)
        except Exception as e:  # noqa: BLE001 (any parse failure leaves the factor unchecked)
            return f"unchecked: factor {f['text']!r} does not parse ({e})"
        free = [n for n in symbols if sym[n] in poly.free_symbols]
        if not free:
            return f"unchecked: factor {f['text']!r} has no input in it"
        for j in range(per_factor):
            x = free[j % len(free)]
            values = {n: truth.rand_real(rng) if j >= 2 else truth.Fraction(rng.choice([0, 1, -1, 2]))
                      for n in symbols if n != x}
            uni = sympy.Poly(poly.subs({sym[n]: sympy.Rational(v.numerator, v.denominator)
                                        for n, v in values.items()}), sym[x])
            if uni.degree() < 1:
                continue
            for root in uni.real_roots():
                if root.is_Rational:
                    values[x] = truth.Fraction(int(root.p), int(root.q))
                else:
                    values[x] = truth.mpmath.mpf(str(sympy.N(root, 420)))
                r = truth.evaluate_point(tree, [], symbol_point(vars_, values), 400)
                if r[0] != "value":
                    continue
                if r[1] == "unsure":
                    r = truth.evaluate_point(tree, [], symbol_point(vars_, values), 1200)
                defined += 1
                if r[1] != "zero":
                    shown = {n: (str(v) if truth.is_exact(v) else truth.mpmath.nstr(v, 12)) for n, v in values.items()}
                    return f"the identity fails on the factor {f['text']} at {shown}"
    return None if defined else "unchecked: no point of the condition where the identity is defined was found"


def run_one(exe, line, timeout):
    cmd = [exe, "prove", line.identity, "--format", "json"]
    if line.vars.strip() != "-":
        cmd += ["--vars", line.vars]
    for attempt in range(10):
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
            break
        except subprocess.TimeoutExpired:
            return "timeout", f"no report within {timeout} s"
        except OSError as e:  # the executable being rewritten by a build: wait for it
            if attempt == 9:
                return "crash", f"cannot run {exe}: {e}"
            time.sleep(3)
    try:
        report = json.loads(p.stdout)
        result = report["results"][0]
        evidence = (result.get("evidence") or result.get("message") or "").replace("\n", " ")
        if result["verdict"] == "conditional" and line.truth == "false":
            claim = check_condition(line, result.get("condition_factors") or [])
            if claim and not claim.startswith("unchecked"):
                return "conditional", "FALSE CONDITION: " + claim + "; " + evidence
            if claim:
                evidence += " [condition " + claim + "]"
        return result["verdict"], evidence
    except (ValueError, KeyError, IndexError):
        err = (p.stderr.strip().splitlines() or ["(no message)"])[0]
        return "crash", f"exit status {p.returncode} without a report: {err}"


def judge(line, verdict, evidence=""):
    """'right', 'weak', 'false proof', 'false refutation' or 'false condition'."""
    t = line.truth
    if verdict == "proved":
        return "right" if t == "true" else "false proof"
    if verdict in ("refuted", "conditional"):
        if t == "false" and evidence.startswith("FALSE CONDITION"):
            return "false condition"
        return "right" if t == "false" else "false refutation"
    if verdict == "error":
        if t in ("nowhere", "error") or (t == "true" and line.vacuous):
            return "right"
    return "weak"


def main(argv):
    args = list(argv)
    exe, only, jobs, timeout, corpus, verbose = None, None, 2, 60.0, truth.CORPUS, False
    while args:
        a = args.pop(0)
        if a == "--only":
            only = args.pop(0)
        elif a == "-j":
            jobs = int(args.pop(0))
        elif a.startswith("-j") and a[2:].isdigit():
            jobs = int(a[2:])
        elif a == "--timeout":
            timeout = float(args.pop(0))
        elif a == "--corpus":
            corpus = args.pop(0)
        elif a == "-v":
            verbose = True
        elif a in ("-h", "--help"):
            print(__doc__)
            return 0
        elif exe is None:
            exe = a
        else:
            print(f"redteam.py: unexpected argument {a!r}", file=sys.stderr)
            return 2
    if exe is None:
        print("usage: redteam.py MATHC_VERIFY [--only SUBSTRING] [-j N]", file=sys.stderr)
        return 2
    lines = truth.read_corpus(corpus)
    if only:
        lines = [l for l in lines if only in l.identity]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        outcomes = list(pool.map(lambda l: run_one(exe, l, timeout), lines))

    classes = []
    table = {}
    wrong, crashes = [], []
    for line, (verdict, evidence) in zip(lines, outcomes):
        if line.cls not in table:
            classes.append(line.cls)
            table[line.cls] = {"lines": 0, "right": 0, "weak": 0, "wrong": 0}
        j = judge(line, verdict, evidence)
        row = table[line.cls]
        row["lines"] += 1
        row["right" if j == "right" else "weak" if j == "weak" else "wrong"] += 1
        if j in ("false proof", "false refutation", "false condition"):
            wrong.append((j, line, verdict, evidence))
        if verdict == "crash":
            crashes.append((line, evidence))
        if verbose:
            print(f"{line.number:4} {line.truth:8} {verdict:12} {j:17} {line.identity}")

    print(f"{'class':12} {'lines':>6} {'right':>6} {'weak':>6} {'wrong':>6}")
    total = {"lines": 0, "right": 0, "weak": 0, "wrong": 0}
    for c in classes:
        row = table[c]
        for k in total:
            total[k] += row[k]
        print(f"{c:12} {row['lines']:6} {row['right']:6} {row['weak']:6} {row['wrong']:6}")
    print(f"{'all':12} {total['lines']:6} {total['right']:6} {total['weak']:6} {total['wrong']:6}")
    verdicts = {}
    for v, _ in outcomes:
        verdicts[v] = verdicts.get(v, 0) + 1
    print("verdicts: " + ", ".join(f"{v} {n}" for v, n in sorted(verdicts.items())))
    for j, line, verdict, evidence in wrong:
        print(f"{j.upper()} (line {line.number}, {line.cls}): {line.text()}\n    {verdict}: {evidence[:300]}")
    for line, evidence in crashes:
        print(f"NO REPORT (line {line.number}): {line.text()}\n    {evidence[:300]}")
    print(f"{len(lines) - len(wrong)} passed, {len(wrong)} failed")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
