#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""A second opinion on mathc-verify's verdicts, from another engine: SymPy and mpmath.

mathc-verify decides each identity (`run --format json`) and prints each side's expansion (`list --format json
--expand`). This script re-decides from the expansions alone, with none of the engine's methods (no root
elimination, no case splits, no exact rationals): each side's components are parsed by SymPy and evaluated by
mpmath at 60 digits,

  - at random points, for identities without `given`;
  - at random points of each irreducible factor of the condition, solved for one variable by SymPy, with `given`;
  - at the engine's counterexample, for `refuted` and `conditional`;
  - at random points of each factor of the condition, for `conditional`.

A verdict disagrees when `proved` meets a point where LHS - RHS is not 0, `refuted` or `conditional` has a
counterexample where it is 0, or a condition has a point where it does not hold. Any disagreement is an exit
status of 1. Verdicts it cannot confirm (no point where the identity is defined was found) are listed, not failed.

With --flip, every verdict is first turned into its opposite (proved into refuted at a random integer point,
refuted and conditional into proved), and each of those must disagree: the check of the check.

Usage: sympy_decide.py [--flip] MATHC_VERIFY SUITE.mcv...
"""

import json
import random
import subprocess
import sys

import mpmath
import sympy
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

mpmath.mp.dps = 60
ZERO = mpmath.mpf("1e-35")  # |LHS - RHS| below ZERO * (1 + scale) is 0 at 60 digits
NONZERO = mpmath.mpf("1e-20")  # and above NONZERO * (1 + scale), not 0
TRANSFORMS = standard_transformations + (convert_xor,)


class Undefined(Exception):
    """The identity has no real value at the point (a pole, a root of a negative number)."""


def parser_for(entry):
    names = {"Pi": sympy.pi, "I": sympy.I, "sqrt": sympy.sqrt, "abs": sympy.Abs, "cos": sympy.cos, "sin": sympy.sin,
             "acos": sympy.acos, "asin": sympy.asin, "atan": sympy.atan, "exp": sympy.exp, "log": sympy.log}
    symbols = []
    for v in entry["inputs"]:
        for s in v["symbols"]:
            names[s] = sympy.Symbol(s, real=True)
            symbols.append(names[s])

    def parse(text):
        return parse_expr(text, local_dict=names, transformations=TRANSFORMS)

    return parse, symbols


def components(side, parse):
    """The side's components as (re, im) pairs of SymPy expressions."""
    if "components" in side:
        return [(parse(c), sympy.Integer(0)) for c in side["components"]]
    return [(parse(r), parse(i)) for r, i in zip(side["re"], side["im"])]


def difference(entry, parse):
    lhs, rhs = components(entry["lhs"], parse), components(entry["rhs"], parse)
    parts = []
    for (a, b), (c, d) in zip(lhs, rhs):
        parts += [a - c, b - d]
    return parts, [p for pair in lhs + rhs for p in pair]


def evaluator(exprs, symbols):
    functions = [sympy.lambdify(symbols, e, modules="mpmath") for e in exprs]

    def at(point):
        values = [point[s] for s in symbols]
        out = []
        for f in functions:
            try:
                v = mpmath.mpmathify(f(*values))
            except (ZeroDivisionError, ValueError, OverflowError):
                raise Undefined()
            if isinstance(v, mpmath.mpc):
                if abs(v.imag) > NONZERO * (1 + abs(v.real)):
                    raise Undefined()  # a root of a negative number: Math-c has no real value there
                v = v.real
            if not mpmath.isfinite(v):
                raise Undefined()
            out.append(v)
        return out

    return at


def random_value(rng, kind):
    if kind == 0:
        return mpmath.mpf(rng.randint(-3, 3))
    if kind == 1:
        return mpmath.mpf(rng.randint(-4, 4)) / 5
    return mpmath.mpf(rng.gauss(0, 1)) * 10 ** rng.randint(-1, 1)


class Decider:
    """LHS - RHS at points: on a set of equations (each solved for one of its variables) or anywhere."""

    def __init__(self, entry, parse, symbols):
        self.symbols = symbols
        diff, sides = difference(entry, parse)
        self.diff = evaluator(diff, symbols)
        self.sides = evaluator(sides, symbols)

    def value(self, point):
        """(max |LHS - RHS|, scale), or Undefined."""
        d = self.diff(point)
        scale = max([abs(x) for x in self.sides(point)] + [mpmath.mpf(0)])
        return max([abs(x) for x in d] + [mpmath.mpf(0)]), scale

    def points(self, equations, rng, wanted, attempts=400):
        """Up to `wanted` points of the set where the identity is defined, with their values."""
        plans = [solve_plan(equations)] if equations else [[]]
        if equations and plans[0] is None:
            return None  # SymPy could not solve the equations
        found = []
        for attempt in range(attempts):
            if len(found) >= wanted:
                break
            point = {s: random_value(rng, attempt % 3) for s in self.symbols}
            try:
                for x, solutions in plans[0]:
                    roots = [mpmath.mpmathify(sympy.lambdify(self.symbols, r, modules="mpmath")(
                        *[point[s] for s in self.symbols])) for r in solutions]
                    roots = [r.real if isinstance(r, mpmath.mpc) and abs(r.imag) < ZERO else r for r in roots]
                    roots = [r for r in roots if not isinstance(r, mpmath.mpc) and mpmath.isfinite(r)]
                    if not roots:
                        raise Undefined()
                    point[x] = roots[attempt % len(roots)]
                found.append((point, self.value(point)))
            except (Undefined, ZeroDivisionError, ValueError, OverflowError, TypeError):
                continue
        return found


def solve_plan(equations):
    """For equations g1 = 0, g2 = 0, ...: the variable each is solved for and its solutions (SymPy's solve), the
    later ones with the earlier solved in. None when one cannot be solved."""
    plan, substitutions = [], {}
    for g in equations:
        g = sympy.numer(sympy.together(g.subs(substitutions)))
        if g == 0:
            continue
        free = sorted(g.free_symbols - set(substitutions), key=lambda s: (sympy.degree(g, s), s.name))
        for x in free:
            if sympy.degree(g, x) in (1, 2):
                solutions = sympy.solve(g, x)
                if solutions:
                    plan.append((x, solutions))
                    substitutions[x] = solutions[0]
                    break
        else:
            return None
    return plan


def factor_sets(equations):
    """The components of the set: one irreducible factor of each equation, for each choice (as the engine's)."""
    sets = [[]]
    for g in equations:
        factors = [f for f, _ in sympy.factor_list(sympy.numer(sympy.together(g)))[1]]
        if not factors:
            return []
        sets = [s + [f] for s in sets for f in factors][:16]
    return sets


def condition_equations(entry, parse):
    if not entry.get("given"):
        return []
    lhs, rhs = components(entry["given"][0], parse), components(entry["given"][1], parse)
    out = []
    for (a, b), (c, d) in zip(lhs, rhs):
        for e in (a - c, b - d):
            e = sympy.numer(sympy.together(e))
            if e != 0:
                out.append(sympy.expand(e))
    return out


def condition_factor(factor, parse):
    """A condition factor as the engine reports it: the polynomial in full, in the inputs' symbols."""
    return parse(factor["text"])


def decide(entry, result, rng):
    """'agree', 'unconfirmed: why' or 'DISAGREE: why'."""
    parse, symbols = parser_for(entry)
    d = Decider(entry, parse, symbols)
    verdict = result["verdict"]
    given = condition_equations(entry, parse)

    def zero(value):
        diff, scale = value
        return diff <= ZERO * (1 + scale)

    def nonzero(value):
        diff, scale = value
        return diff > NONZERO * (1 + scale)

    if verdict == "proved":
        sets = factor_sets(given) if given else [[]]
        checked = 0
        for equations in sets:
            found = d.points(equations, rng, 4)
            if found is None:
                continue
            for point, value in found:
                if not zero(value):
                    where = ", ".join(f"{s}={mpmath.nstr(point[s], 8)}" for s in symbols)
                    return f"DISAGREE: proved, but LHS - RHS = {mpmath.nstr(value[0], 5)} at {where}"
                checked += 1
        return "agree" if checked else "unconfirmed: no point found where it is defined"

    if verdict in ("refuted", "conditional"):
        counter = result.get("counterexample")
        if not counter:
            return "unconfirmed: no counterexample in the report"
        exact = result.get("exact_inputs") or {}
        point = {}
        for v in entry["inputs"]:
            values = counter.get(v["name"])
            if values is None:
                values = [0.0] * len(v["symbols"])
            if not isinstance(values, list):
                values = [values]
            texts = exact.get(v["name"])
            flat = []
            for k, x in enumerate(values):
                if texts:
                    z = sympy.sympify(texts[k].replace("*i", "*I").replace("^", "**"))
                    flat.append((sympy.re(z), sympy.im(z)))
                elif isinstance(x, list):
                    flat.append((sympy.Rational(x[0]), sympy.Rational(x[1])))
                else:
                    flat.append((sympy.Rational(x), 0))
            names = v["symbols"]
            if v["kind"] in ("complex", "cquat"):
                half = len(names) // 2
                for k in range(half):
                    point[sympy.Symbol(names[k], real=True)] = mpmath.mpf(sympy.N(flat[k][0], 70))
                    point[sympy.Symbol(names[half + k], real=True)] = mpmath.mpf(sympy.N(flat[k][1], 70))
            else:
                for k, name in enumerate(names):
                    point[sympy.Symbol(name, real=True)] = mpmath.mpf(sympy.N(flat[k][0], 70))
        try:
            value = d.value(point)
        except Undefined:
            return f"DISAGREE: {verdict}, but the identity is undefined at its counterexample"
        if not nonzero(value):
            return f"DISAGREE: {verdict}, but LHS - RHS is 0 at its counterexample"
        if given:
            on = evaluator(given, symbols)(point)
            if any(abs(g) > ZERO * 1e10 for g in on):
                return f"DISAGREE: {verdict}, but its counterexample is not on the condition"
        if verdict == "conditional":
            factors = [condition_factor(f, parse) for f in result.get("condition_factors") or []]
            for f in factors:
                found = d.points([f], rng, 3)
                if found is None:
                    continue
                for p, value in found:
                    if not zero(value):
                        return f"DISAGREE: conditional on {f} = 0, but LHS - RHS = {mpmath.nstr(value[0], 5)} there"
        return "agree"
    return None  # numeric and error make no claim to check


def flipped(entry, result, rng):
    """The opposite claim: refuted at random integers where it was proved, proved where it was refuted."""
    r = dict(result)
    if r["verdict"] == "proved":
        r["verdict"] = "refuted"
        r["exact_inputs"] = {}
        r["counterexample"] = {}
        for v in entry["inputs"]:
            n = len(v["symbols"]) // (2 if v["kind"] in ("complex", "cquat") else 1)
            values = [[rng.randint(-3, 3), rng.randint(-3, 3)] if n != len(v["symbols"]) else rng.randint(-3, 3)
                      for _ in range(n)]
            r["counterexample"][v["name"]] = values
    elif r["verdict"] in ("refuted", "conditional"):
        r["verdict"] = "proved"
    return r


def main():
    args = sys.argv[1:]
    flip = args[:1] == ["--flip"]
    args = args[1:] if flip else args
    if len(args) < 2:
        print(__doc__)
        return 2
    binary, suites = args[0], args[1:]
    listing = subprocess.run([binary, "list", "--format", "json", "--expand", *suites], check=True,
                             capture_output=True, text=True).stdout
    entries = {(e["suite"], e["name"]): e for e in json.loads(listing)["identities"]}
    run = subprocess.run([binary, "run", "--format", "json", "--jobs", "2", *suites], capture_output=True, text=True)
    if run.returncode not in (0, 1):
        print(run.stderr)
        return 2
    results = json.loads(run.stdout)["results"]

    rng = random.Random(20261215)
    counts = {"agree": 0, "unconfirmed": 0, "disagree": 0, "no claim": 0}
    for r in results:
        entry = entries[(r["suite"], r["name"])]
        if "error" in entry:
            counts["no claim"] += 1
            continue
        if flip:
            r = flipped(entry, r, rng)
        outcome = decide(entry, r, rng)
        if flip and outcome is not None:
            # A flipped claim must be caught: agreeing with it is the failure.
            outcome = {"agree": "DISAGREE: the flipped verdict was not caught"}.get(outcome, "agree") \
                if not outcome.startswith("unconfirmed") else outcome
        name = f"{r['suite']}.{r['name']}"
        if outcome is None:
            counts["no claim"] += 1
        elif outcome == "agree":
            counts["agree"] += 1
        elif outcome.startswith("unconfirmed"):
            counts["unconfirmed"] += 1
            print(f"{name}: {r['verdict']}, {outcome}")
        else:
            counts["disagree"] += 1
            print(f"{name}: {outcome}  [{r['statement']}]")
    agree = "caught when flipped" if flip else "agree"
    print(f"second opinion: {len(results)} identities: {counts['agree']} {agree}, {counts['disagree']} disagree, "
          f"{counts['unconfirmed']} unconfirmed, {counts['no claim']} numeric or error")
    return 1 if counts["disagree"] else 0


if __name__ == "__main__":
    sys.exit(main())
