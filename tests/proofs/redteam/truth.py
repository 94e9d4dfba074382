#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The red-team corpus's truths, established without mathc-verify.

Every line of identities.txt (next to this file) states a truth; this script re-derives it from a translator
of the Math-c subset the corpus uses into exact rationals (Python's Fraction) where the value is rational and
mpmath at 400 digits where it is not, and fails on every line whose stated truth it contradicts.

  * Literals are exact decimals as written (`1e-150` is 10^-150, `9007199254740993` that integer), as the
    tool's exact path reads them. Each must be in the range of a double, as Math-c's lexer requires: checked here.
  * A value is exactly 0 when it is a rational 0, or an mpf below 1e-350 in magnitude; it is not 0 when it is a
    non-zero rational or an mpf above 1e-300 (at 400 digits). Every point is evaluated at 400 and at 1200 digits
    (every zero test there, of residuals, indices, exponents, denominators, radicands, signs, with 1e-800 and
    1e-750); when the two disagree, at 2400 digits as well (1e-1600, 1e-1550), and the 1200-digit result stands
    only if 2400 agrees, else the line fails as undecided. This is what lets a cancellation of 300 digits
    (sqrt(1e300 + 1) - 1e150) be seen as such, and the sign of -1.25e-451 = sqrt(1e300 + 1) - 1e150 - 5e-151
    be read from digits rather than rounding noise.
  * `true`, `false`, `nowhere` and `error` lines without `given` are evaluated at 40 points: small integers, 1/2,
    1/3, ..., the zero quaternion, and random rationals. `true`: 0 at every point where both sides are defined, and
    there is one; `false`: not 0 at some point; `nowhere`: no point where both sides are defined; `error`: an
    ill-formed index or an exponent that needs an integer at every point.
  * `given` lines are evaluated at 40 points of the condition from a sampler written by hand for each condition
    (SAMPLERS below, a parametrisation of its real points); each point is first checked to satisfy the condition.
    A line with a trailing `# by hand: REASON` is not checked numerically; its reason is its proof.

Usage: truth.py [--only SUBSTRING] [-v] [CORPUS]      exit 1 when a stated truth is contradicted.
"""
import os
import random
import re
import sys
from fractions import Fraction

import mpmath

mp = mpmath.mp
mp.dps = 400
HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "identities.txt")
TRUTHS = ("true", "false", "nowhere", "error")


# ---------------------------------------------------------------------------------------------- the corpus file

class Line:
    def __init__(self, number, cls, truth, vars_text, identity, comment):
        self.number, self.cls, self.truth = number, cls, truth
        self.vars, self.identity, self.comment = vars_text, identity, comment

    @property
    def by_hand(self):
        return self.comment.startswith("by hand:")

    @property
    def vacuous(self):
        return "vacuous" in self.comment

    def text(self):
        return f"{self.truth} | {self.vars} | {self.identity}"


def read_corpus(path=CORPUS):
    """The corpus's lines, each with its class (the latest `# == class: NAME ==` heading)."""
    out, cls = [], None
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            m = re.match(r"#\s*==\s*class:\s*(\S+)\s*==", line)
            if m:
                cls = m.group(1)
                continue
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            body, _, comment = line.partition("#")
            parts = [p.strip() for p in body.split("|")]
            if len(parts) != 3 or parts[0] not in TRUTHS:
                raise SystemExit(f"{path}:{number}: not TRUTH | VARS | IDENTITY: {line}")
            out.append(Line(number, cls, parts[0], parts[1], parts[2], comment.strip()))
    return out


def parse_vars(text):
    """`U V : quat; k : real` as [(name, kind)]."""
    out = []
    if text.strip() == "-":
        return out
    for group in text.split(";"):
        names, _, kind = group.partition(":")
        kind = kind.strip()
        if kind not in ("real", "quat"):
            raise ValueError(f"kind {kind!r} is not translated")
        out += [(n, kind) for n in names.split()]
    return out


# --------------------------------------------------------------------------------------------------- parsing

class IllFormed(Exception):
    """Ill-formed exactly: a non-integer or out-of-range index, a shape mismatch."""


class Undefined(Exception):
    """Undefined at this input: a division by 0, the root of a negative real, unitV(0)."""


class NeedsInteger(Undefined):
    """A negative real base under an exponent that is not exactly an integer: no real value."""


TOKEN = re.compile(r"""(?P<ws>[ \t]+)|(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)(?P<imag>[ij](?![A-Za-z0-9_]))?
                       |(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op>==|[-+*/^()\[\],°'])""", re.X)


def tokenize(text):
    toks, pos, space = [], 0, False
    while pos < len(text):
        m = TOKEN.match(text, pos)
        if not m:
            raise SyntaxError(f"unexpected {text[pos:]!r}")
        pos = m.end()
        if m.group("ws"):
            space = True
            continue
        if m.group("num") is not None:
            if pos < len(text) and re.match(r"[A-Za-z_]", text[pos]):
                raise SyntaxError("number glued to a name")
            toks.append(("imag" if m.group("imag") else "num", m.group("num"), space))
        elif m.group("name"):
            toks.append(("name", m.group("name"), space))
        else:
            toks.append(("op", m.group("op"), space))
        space = False
    toks.append(("end", "", space))
    return toks


class Parser:
    """Math-c's grammar (docs/language.md) for the operators the corpus uses."""

    def __init__(self, text):
        self.t, self.i, self.depth = tokenize(text), 0, 0  # depth: inside [ ] (not inside ( ))

    def peek(self, k=0):
        return self.t[self.i + k]

    def take(self, value=None):
        tok = self.t[self.i]
        if value is not None and tok[1] != value:
            raise SyntaxError(f"expected {value!r}, got {tok[1]!r}")
        self.i += 1
        return tok

    def at(self, *values):
        tok = self.peek()
        return tok[0] == "op" and tok[1] in values

    def expression(self):
        e = self.additive()
        if self.peek()[0] != "end":
            raise SyntaxError(f"unexpected {self.peek()[1]!r}")
        return e

    def element_boundary(self):
        """Inside [ ]: whether the next token starts a new element rather than continuing this one."""
        if self.depth == 0:
            return False
        kind, value, space = self.peek()
        if kind == "op" and value in "+-" and space and not self.peek(1)[2]:
            return True
        return False

    def additive(self):
        e = self.multiplicative()
        while self.at("+", "-") and not self.element_boundary():
            op = self.take()[1]
            e = ("bin", op, e, self.multiplicative())
        return e

    def multiplicative(self):
        e = self.unary()
        while self.at("*", "/"):
            op = self.take()[1]
            e = ("bin", op, e, self.unary())
        return e

    def unary(self):
        if self.at("-", "+"):
            op = self.take()[1]
            e = self.unary()
            return ("neg", e) if op == "-" else e
        return self.power()

    def power(self):
        e = self.postfix()
        while self.at("^"):
            self.take()
            e = ("bin", "^", e, self.power_operand())
        return e

    def power_operand(self):
        if self.at("-", "+"):
            op = self.take()[1]
            e = self.power_operand()
            return ("neg", e) if op == "-" else e
        return self.postfix()

    def postfix(self):
        e = self.primary()
        while self.at("°", "'"):
            self.take()
            e = ("conj", e)
        return e

    def primary(self):
        kind, value, _ = self.take()
        if kind == "num":
            return ("num", Fraction(value))
        if kind == "imag":
            return ("imag", Fraction(value))
        if kind == "name":
            if self.at("(") and not (self.depth and self.peek()[2]):
                self.take("(")
                saved, self.depth = self.depth, 0
                args = [self.additive()]
                while self.at(","):
                    self.take()
                    args.append(self.additive())
                self.depth = saved
                self.take(")")
                return ("call", value, args)
            return ("name", value)
        if kind == "op" and value == "(":
            saved, self.depth = self.depth, 0
            e = self.additive()
            self.depth = saved
            self.take(")")
            return e
        if kind == "op" and value == "[":
            saved, self.depth = self.depth, 1
            elements = []
            while not self.at("]"):
                if self.at(","):
                    self.take()
                    continue
                elements.append(self.additive())
            self.take("]")
            self.depth = saved
            return ("matrix", elements)
        raise SyntaxError(f"expected an expression, got {value!r}")


def literals(text):
    return [m.group("num") for m in TOKEN.finditer(text) if m.group("num") is not None]


def split_identity(text):
    """'L == R given P == Q and R == S' as (L, R, [(P, Q), ...])."""
    parts = re.split(r"\bgiven\b", text, maxsplit=1)
    main, given = parts[0], (parts[1] if len(parts) > 1 else "")
    def sides(s):
        a, sep, b = s.partition("==")
        if not sep or "==" in b:
            raise SyntaxError(f"not LHS == RHS: {s!r}")
        return a.strip(), b.strip()
    lhs, rhs = sides(main)
    conds = [sides(c) for c in re.split(r"\band\b", given)] if given.strip() else []
    return lhs, rhs, conds


# ------------------------------------------------------------------------------------------------ evaluation

class Quat(tuple):
    pass


# (zero below, not zero above) per precision: at 400 digits 50 digits of cancellation are tolerated, at 1200
# digits 400 (sqrt(1e300 + 1) - 1e150 loses 300), and residuals down to 1e-750 are still seen.
BOUNDS = {400: (350, 300), 1200: (800, 750), 2400: (1600, 1550)}


def zero_bound():
    return mpmath.mpf(10) ** -BOUNDS[mp.dps][0]


def nonzero_bound():
    return mpmath.mpf(10) ** -BOUNDS[mp.dps][1]


def is_exact(x):
    return isinstance(x, (Fraction, int))


def to_mp(x):
    if isinstance(x, (Fraction, int)):
        x = Fraction(x)
        return mpmath.mpf(x.numerator) / x.denominator
    return x


def is_complex(x):
    return isinstance(x, mpmath.mpc)


def s_add(a, b):
    if is_exact(a) and is_exact(b):
        return Fraction(a) + Fraction(b)
    return to_mp(a) + to_mp(b)


def s_neg(a):
    return -a


def s_mul(a, b):
    if is_exact(a) and is_exact(b):
        return Fraction(a) * Fraction(b)
    return to_mp(a) * to_mp(b)


def s_is_zero(x):
    if is_exact(x):
        return x == 0
    return abs(x) < zero_bound()


def s_div(a, b):
    if s_is_zero(b):
        raise Undefined("division by 0")
    if is_exact(a) and is_exact(b):
        return Fraction(a) / Fraction(b)
    return to_mp(a) / to_mp(b)


def as_integer(x):
    """x as an int when it is exactly an integer (an mpf within the zero bound of one), else None."""
    if is_complex(x):
        if not s_is_zero(x.imag):
            return None
        x = x.real
    if is_exact(x):
        x = Fraction(x)
        return x.numerator if x.denominator == 1 else None
    n = int(mpmath.nint(x))
    return n if abs(x - n) < zero_bound() else None


def real_sign(x):
    """-1, 0 or 1 for a real value, by the same zero test."""
    if s_is_zero(x):
        return 0
    return 1 if x > 0 else -1


def s_pow(a, b):
    if is_complex(a) or is_complex(b):
        n = as_integer(b) if not is_complex(b) or s_is_zero(b.imag) else None
        if n is not None:
            if n < 0 and s_is_zero(a):
                raise Undefined("division by 0")
            return mpmath.mpc(to_mp(a)) ** n
        if s_is_zero(a):
            return mpmath.mpc(0)
        return mpmath.power(mpmath.mpc(to_mp(a)), mpmath.mpc(to_mp(b)))
    n = as_integer(b)
    if n is not None:
        if n < 0 and s_is_zero(a):
            raise Undefined("division by 0")
        if is_exact(a):
            a = Fraction(a)
            bits = max(a.numerator.bit_length(), a.denominator.bit_length(), 1)
            if abs(n) <= 100000 and bits * abs(n) <= 4_000_000:
                return a ** n
        return to_mp(a) ** n
    sign = real_sign(a)
    if sign < 0:
        raise NeedsInteger("a negative base under a non-integer exponent")
    if sign == 0:
        if b > 0:
            return Fraction(0)
        raise Undefined("0 to a negative power")
    return mpmath.power(to_mp(a), to_mp(b))


def s_sqrt(a):
    if is_complex(a):
        return mpmath.sqrt(a)
    if is_exact(a):
        a = Fraction(a)
        if a < 0:
            raise Undefined("sqrt of a negative real")
        n, d = mpmath.sqrt(a.numerator), mpmath.sqrt(a.denominator)
        rn, rd = int(mpmath.nint(n)), int(mpmath.nint(d))
        if rn * rn == a.numerator and rd * rd == a.denominator:
            return Fraction(rn, rd)
        return mpmath.sqrt(to_mp(a))
    if real_sign(a) < 0:
        raise Undefined("sqrt of a negative real")
    if real_sign(a) == 0:
        return Fraction(0)
    return mpmath.sqrt(a)


def s_abs(a):
    if is_complex(a):
        return abs(a)
    return abs(a)


def conj_scalar(a):
    return mpmath.conj(a) if is_complex(a) else a


def hamilton(u, v):
    u0, u1, u2, u3 = u
    v0, v1, v2, v3 = v
    m = s_mul
    def lin(*terms):
        acc = Fraction(0)
        for sign, a, b in terms:
            p = m(a, b)
            acc = s_add(acc, p if sign > 0 else s_neg(p))
        return acc
    return Quat((lin((1, u0, v0), (-1, u1, v1), (-1, u2, v2), (-1, u3, v3)),
                 lin((1, u0, v1), (1, u1, v0), (1, u2, v3), (-1, u3, v2)),
                 lin((1, u0, v2), (-1, u1, v3), (1, u2, v0), (1, u3, v1)),
                 lin((1, u0, v3), (1, u1, v2), (-1, u2, v1), (1, u3, v0))))


def cb(u, v):
    """U*V = (x0*V)^(U*x0), x0*V = [v0 -v1 -v2 v3], U*x0 = [u0 u1 u2 -u3] (docs/algebra.md)."""
    xv = Quat((v[0], s_neg(v[1]), s_neg(v[2]), v[3]))
    ux = Quat((u[0], u[1], u[2], s_neg(u[3])))
    return hamilton(xv, ux)


def elementwise(a, b, f):
    qa, qb = isinstance(a, Quat), isinstance(b, Quat)
    if qa and qb:
        return Quat(f(x, y) for x, y in zip(a, b))
    if qa:
        return Quat(f(x, b) for x in a)
    if qb:
        return Quat(f(a, y) for y in b)
    return f(a, b)


def scalar_arg(name, v):
    if isinstance(v, Quat):
        raise IllFormed(f"{name} of a quaternion is not translated")
    return v


class Evaluator:
    def __init__(self, env):
        self.env = env

    def ev(self, e):
        kind = e[0]
        if kind == "num":
            return e[1]
        if kind == "imag":
            return mpmath.mpc(0, to_mp(e[1]))
        if kind == "name":
            n = e[1]
            if n in self.env:
                return self.env[n]
            if n == "pi":
                return +mp.pi
            if n in ("i", "j"):
                return mpmath.mpc(0, 1)
            if n == "x0":
                return Quat((Fraction(1), Fraction(0), Fraction(0), Fraction(0)))
            raise IllFormed(f"undefined name {n!r}")
        if kind == "neg":
            return elementwise(self.ev(e[1]), Fraction(0), lambda x, _: s_neg(x))
        if kind == "conj":
            v = self.ev(e[1])
            if not isinstance(v, Quat):
                raise IllFormed("° of a scalar is not translated")
            return Quat((conj_scalar(v[0]),) + tuple(s_neg(conj_scalar(c)) for c in v[1:]))
        if kind == "matrix":
            vals = [self.ev(x) for x in e[1]]
            if len(vals) == 1:
                return vals[0]
            if len(vals) == 4 and not any(isinstance(v, Quat) for v in vals):
                return Quat(vals)
            raise IllFormed("only [a b c d] matrices are translated")
        if kind == "bin":
            op, a, b = e[1], self.ev(e[2]), self.ev(e[3])
            qa, qb = isinstance(a, Quat), isinstance(b, Quat)
            if op == "+":
                return elementwise(a, b, s_add)
            if op == "-":
                return elementwise(a, b, lambda x, y: s_add(x, s_neg(y)))
            if op == "*":
                return cb(a, b) if qa and qb else elementwise(a, b, s_mul)
            if op == "/":
                if qb:
                    raise IllFormed("/ by a quaternion")
                return elementwise(a, b, s_div)
            if op == "^":
                if qa and qb:
                    return hamilton(a, b)
                if qa or qb:
                    raise IllFormed("^ between a quaternion and a scalar")
                return s_pow(a, b)
        if kind == "call":
            name, args = e[1], e[2]
            target = self.env.get(name)
            if isinstance(target, Quat):
                if len(args) != 1:
                    raise IllFormed("one index only")
                k = self.ev(args[0])
                if isinstance(k, Quat):
                    raise IllFormed("a quaternion index")
                n = as_integer(k)
                if n is None:
                    raise IllFormed("an index that is not exactly an integer")
                if not 0 <= n <= 3:
                    raise IllFormed(f"index {n} out of range")
                return target[n]
            vals = [self.ev(a) for a in args]
            if name == "sqrt":
                return elementwise(vals[0], Fraction(0), lambda x, _: s_sqrt(x))
            if name == "abs":
                return elementwise(vals[0], Fraction(0), lambda x, _: s_abs(x))
            if name in ("cos", "sin"):
                f = mpmath.cos if name == "cos" else mpmath.sin
                return elementwise(vals[0], Fraction(0), lambda x, _: f(to_mp(x)))
            if name == "real":
                return elementwise(vals[0], Fraction(0), lambda x, _: x.real if is_complex(x) else x)
            if name == "imag":
                return elementwise(vals[0], Fraction(0), lambda x, _: x.imag if is_complex(x) else Fraction(0))
            if name == "sumsq":
                return sum_squares(components(vals[0]))
            if name == "unitV":
                v = vals[0]
                if isinstance(v, Quat):
                    n = s_sqrt(sum_squares(v))
                    if s_is_zero(n):
                        raise Undefined("unitV of 0")
                    return Quat(s_div(c, n) for c in v)
                m = s_abs(v)
                if s_is_zero(m):
                    raise Undefined("unitV of 0")
                return s_div(v, m)
            raise IllFormed(f"function {name!r} is not translated")
        raise IllFormed(f"node {kind!r}")


def sum_squares(v):
    acc = Fraction(0)
    for c in v:
        acc = s_add(acc, s_mul(abs(c), abs(c)) if is_complex(c) else s_mul(c, c))
    return acc


def components(v):
    return list(v) if isinstance(v, Quat) else [v]


def difference(a, b):
    """LHS - RHS per component; shapes must agree."""
    if isinstance(a, Quat) != isinstance(b, Quat):
        raise IllFormed("the sides have different shapes")
    return [s_add(x, s_neg(y)) for x, y in zip(components(a), components(b))]


def classify_residual(res):
    """'zero', 'nonzero' or 'unsure' for a list of components."""
    state = "zero"
    for c in res:
        if is_exact(c):
            if c != 0:
                return "nonzero"
            continue
        m = abs(c)
        if m > nonzero_bound():
            return "nonzero"
        if m >= zero_bound():
            state = "unsure"
    return state


# -------------------------------------------------------------------------------------------------- points

SMALL = [Fraction(x) for x in (0, 1, -1, 2, -2, 3, -3)] + [Fraction(1, 2), Fraction(-1, 2), Fraction(1, 3),
                                                        Fraction(-2, 3), Fraction(7, 3), Fraction(5, 4)]


def rand_real(rng):
    return Fraction(rng.randint(-10**6, 10**6), 10**5)


def general_point(vars_, j, rng):
    """Point j of 40 for unconstrained inputs: 0..12 each input at SMALL[j], then mixes of small values, then
    random rationals."""
    point = {}
    for name, kind in vars_:
        n = 4 if kind == "quat" else 1
        if j < len(SMALL):
            comps = [SMALL[j]] * n
        elif j < 24:
            comps = [rng.choice(SMALL) for _ in range(n)]
        else:
            comps = [rand_real(rng) for _ in range(n)]
        point[name] = Quat(comps) if kind == "quat" else comps[0]
    return point


def Q(*c):
    return Quat(Fraction(x) if isinstance(x, (int, Fraction)) else x for x in c)


def r_(rng):
    return rand_real(rng)


def motzkin_near(rng, j, eps):
    """A real point of a^4 b^2 + a^2 b^4 - 3 a^2 b^2 + 1 == eps with a = +-(1 + d), |d| < 5e-16: the quadratic in
    t = b^2 has a real positive root while 4*eps - 12*d^2 >= 0."""
    d = Fraction(rng.randint(1, 5 * 10**6), 10**22) * rng.choice([1, -1])
    a = (1 + d) * rng.choice([1, -1])
    A, B, C = to_mp(a) ** 2, to_mp(a) ** 4 - 3 * to_mp(a) ** 2, 1 - to_mp(eps)
    t = (-B + rng.choice([1, -1]) * mpmath.sqrt(B * B - 4 * A * C)) / (2 * A)
    return {"a": a, "b": mpmath.sqrt(t) * rng.choice([1, -1])}


def unit_quat(rng, scale=1):
    v = [rand_real(rng) for _ in range(4)]
    n = mpmath.sqrt(to_mp(sum(x * x for x in v)))
    return Quat(to_mp(x) * to_mp(Fraction(scale)) / n for x in v)


def pure_unit(rng):
    """[0 v] with |v| = 1: the real points of U^U == -x0 (a^2 - |v|^2 = -1 and 2*a*v = 0 force a = 0)."""
    v = [rand_real(rng) for _ in range(3)]
    n = mpmath.sqrt(to_mp(sum(x * x for x in v)))
    return Quat([Fraction(0)] + [to_mp(x) / n for x in v])


M = "a^4*b^2 + a^2*b^4 - 3*a^2*b^2 + 1"
SIGNS = [(1, 1), (1, -1), (-1, 1), (-1, -1)]

# Each condition's real points, as a function of (rng, j) giving the constrained inputs of point j; the other
# inputs are drawn as for an identity without `given`. An empty dict: the condition holds everywhere.
SAMPLERS = {
    "sumsq(U) == 0": lambda r, j: {"U": Q(0, 0, 0, 0)},
    f"{M} == 0": lambda r, j: {"a": Fraction(SIGNS[j % 4][0]), "b": Fraction(SIGNS[j % 4][1])},
    f"{M} == 1e-30": lambda r, j: motzkin_near(r, j, Fraction("1e-30")),
    "abs(U(0)) == U(0)": lambda r, j: {"U": Q(abs(r_(r)) if j else 0, r_(r), r_(r), r_(r))},
    "U(1)^2 == U(3)*U(2)^2 and U(3) == -1": lambda r, j: {"U": Q(r_(r), 0, 0, -1)},
    "U(3)*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) == 0": lambda r, j: {},
    "U(3)*(cos(1)^2 + sin(1)^2 - 1) == 0": lambda r, j: {},
    "U(3)*(((1e16+1)-1e16) - 1) == 0": lambda r, j: {},
    "U(3)*(sqrt(1e300 + 1) - 1e150) == 0": lambda r, j: {"U": Q(r_(r), r_(r), r_(r), 0)},
    "U(3)*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2) + 1e-30) == 0": lambda r, j: {"U": Q(r_(r), r_(r), r_(r), 0)},
    "U(3)*(sqrt(1e300 + 1) - 1e150 - 5e-151) == 0": lambda r, j: {"U": Q(r_(r), r_(r), r_(r), 0)},
    "U(3)*((1 + sqrt(2)*1e-300)^(1e300 + 0.5) - 1) == 0": lambda r, j: {"U": Q(r_(r), r_(r), r_(r), 0)},
    "U(0)^2 + U(1)^2 == 0": lambda r, j: {"U": Q(0, 0, r_(r), r_(r))},
    "(U(0) - U(1))^2 + (U(2) - 1)^2 == 0": lambda r, j: (lambda t: {"U": Q(t, t, 1, r_(r))})(r_(r)),
    "sumsq(U) == 2*U(0) - 1": lambda r, j: {"U": Q(1, 0, 0, 0)},
    "U^U° == [0 0 0 0]": lambda r, j: {"U": Q(0, 0, 0, 0)},
    "sumsq(U) == 1 and U(0) == 1": lambda r, j: {"U": Q(1, 0, 0, 0)},
    "(a^2 + b^2 - 1)^2 + (a - b)^2 == 0": lambda r, j: (lambda s: {"a": s, "b": s})(
        (1 if j % 2 else -1) / mpmath.sqrt(2)),
    "a^2*(a - 1)^2 + b^2 == 0": lambda r, j: {"a": Fraction(j % 2), "b": Fraction(0)},
    "k^2 + 1 == 2*k": lambda r, j: {"k": Fraction(1)},
    "(k^2 - 2)^2 == 0": lambda r, j: {"k": (1 if j % 2 else -1) * mpmath.sqrt(2)},
    "k^3 == 2": lambda r, j: {"k": mpmath.cbrt(2)},
    "(k - 1e-20)^2 == 0": lambda r, j: {"k": Fraction("1e-20")},
    "(2*k - 1)^2*(3*k - 1)^2 == 0": lambda r, j: {"k": Fraction(1, 2) if j % 2 else Fraction(1, 3)},
    "sumsq(U) == 1e-40": lambda r, j: {"U": unit_quat(r, Fraction("1e-20"))},
    "U(3) == 0": lambda r, j: {"U": Q(r_(r), r_(r), r_(r), 0)},
    "sumsq(U) == 1": lambda r, j: {"U": unit_quat(r)},
    "abs(k) == k": lambda r, j: {"k": abs(r_(r)) if j else Fraction(0)},
    "k^2 == 1": lambda r, j: {"k": Fraction(1 if j % 2 else -1)},
    "k + abs(k) == 0": lambda r, j: {"k": -abs(r_(r)) if j else Fraction(0)},
    "U(1) == 0": lambda r, j: {"U": Q(r_(r), 0, r_(r), r_(r))},
    "k*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) == 0": lambda r, j: {},
    "U(0)*(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)) + U(1) == 0": lambda r, j: {"U": Q(r_(r), 0, r_(r), r_(r))},
    "U^U == -x0": lambda r, j: {"U": pure_unit(r)},
    "U^U == x0": lambda r, j: {"U": Q(1 if j % 2 else -1, 0, 0, 0)},
    "U(1)*U(0) == 0": lambda r, j: {"U": Q(r_(r), 0, r_(r), r_(r)) if j % 2 else Q(0, r_(r), r_(r), r_(r))},
    "U(0)*U(1) == 0": lambda r, j: {"U": Q(r_(r), 0, r_(r), r_(r)) if j % 2 else Q(0, r_(r), r_(r), r_(r))},
    "sqrt(k) == 2": lambda r, j: {"k": Fraction(4)},
    "sqrt(k) == -k": lambda r, j: {"k": Fraction(0)},   # k >= 0 and -k >= 0
    "sqrt(k) == k": lambda r, j: {"k": Fraction(j % 2)},   # k = k^2 with k >= 0
    "sqrt(k^2) == k": lambda r, j: {"k": abs(r_(r)) if j else Fraction(0)},   # |k| = k
}

NPOINTS = 40


def points(line, vars_, conds_text, dps, seed):
    """The 40 points of a line at a precision; the same random choices at every precision."""
    with mpmath.workdps(dps):
        out = []
        for j in range(NPOINTS):
            rng = random.Random(f"{seed}:{j}")
            p = general_point(vars_, j, rng)
            if conds_text is not None:
                p.update(SAMPLERS[conds_text](rng, j))
            out.append(p)
        return out


def evaluate_point(tree, conds, point, dps):
    """('ill', why) | ('undefined', why) | ('off', state) | ('value', state) at one point."""
    with mpmath.workdps(dps):
        ev = Evaluator(point)
        try:
            for p, q in conds:
                state = classify_residual(difference(ev.ev(p), ev.ev(q)))
                if state != "zero":
                    return ("off", state)
            lhs, rhs = ev.ev(tree[0]), ev.ev(tree[1])
            return ("value", classify_residual(difference(lhs, rhs)))
        except NeedsInteger as e:
            return ("needs-integer", str(e))
        except IllFormed as e:
            return ("ill", str(e))
        except Undefined as e:
            return ("undefined", str(e))
        except ZeroDivisionError:
            return ("undefined", "division by 0")


def decide(line):
    """The truth the numbers give, or None when they settle nothing; and notes."""
    vars_ = parse_vars(line.vars)
    lhs_t, rhs_t, conds_t = split_identity(line.identity)
    tree = (Parser(lhs_t).expression(), Parser(rhs_t).expression())
    conds = [(Parser(p).expression(), Parser(q).expression()) for p, q in conds_t]
    conds_text = None
    if conds_t:
        conds_text = line.identity.split("given", 1)[1].strip()
        if conds_text not in SAMPLERS:
            return None, f"no sampler for the condition {conds_text!r}"
    seed = line.identity
    results = []
    cache = {}

    def at(dps, j):
        if dps not in cache:
            cache[dps] = points(line, vars_, conds_text, dps, seed) if vars_ else [{}]
        r = evaluate_point(tree, conds, cache[dps][j], dps)
        return (r[0], r[1] if r[0] in ("value", "off") else "")

    for j in range(NPOINTS if vars_ else 1):
        # A result stands when two precisions agree: 400 and 1200 digits, else 1200 and 2400. A sign read off
        # rounding noise (the sign of sqrt(1e300 + 1) - 1e150 - 5e-151, which is -1.25e-451, at 400 digits) or
        # a cancellation of more than 50 digits changes with the precision, and is not taken.
        r = at(400, j)
        r2 = at(1200, j)
        if r != r2:
            r3 = at(2400, j)
            r = r2 if r2 == r3 else ("value", "unsure")
        results.append(r)
    kinds = [r[0] for r in results]
    states = [r[1] for r in results if r[0] == "value"]
    if "off" in kinds:
        return None, "a sampled point is not on the condition (a sampler bug)"
    if "unsure" in states:
        return None, "a residual is neither 0 nor clearly not 0 even at 1200 digits"
    if all(k in ("ill", "needs-integer") for k in kinds):
        return "error", "ill-formed at every point: " + results[0][1]
    if "ill" in kinds:
        return None, "ill-formed at some points only: " + next(r[1] for r in results if r[0] == "ill")
    if not states:
        return "nowhere", f"undefined at all {len(results)} points"
    if "nonzero" in states:
        return "false", f"not 0 at {states.count('nonzero')} of {len(states)} defined points"
    return "true", f"0 at all {len(states)} defined points of {len(results)}"


def literal_problems(line):
    bad = []
    for lit in literals(line.identity):
        exact = Fraction(lit)
        try:
            f = float(lit)
        except OverflowError:
            bad.append(lit)
            continue
        if f in (float("inf"), float("-inf")) or (exact != 0 and f == 0):
            bad.append(lit)
    return bad


def main(argv):
    only, verbose, path = None, False, CORPUS
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--only":
            only = args.pop(0)
        elif a == "-v":
            verbose = True
        else:
            path = a
    lines = read_corpus(path)
    if only:
        lines = [l for l in lines if only in l.identity]
    passed, failed, skipped = 0, [], 0
    for line in lines:
        bad = literal_problems(line)
        if bad:
            failed.append((line, "literals out of the range of a double: " + ", ".join(bad)))
            continue
        if line.by_hand:
            skipped += 1
            passed += 1
            if verbose:
                print(f"  by hand  {line.number}: {line.text()}  ({line.comment})")
            continue
        try:
            got, note = decide(line)
        except (SyntaxError, ValueError) as e:
            failed.append((line, f"not translated: {e}"))
            continue
        if got == line.truth:
            passed += 1
            if verbose:
                print(f"  ok  {line.number}: {line.text()}  ({note})")
        else:
            failed.append((line, f"mpmath says {got}: {note}"))
    for line, why in failed:
        print(f"CONTRADICTED {line.number}: {line.text()}\n    {why}")
    counts = {}
    for l in lines:
        counts[l.cls] = counts.get(l.cls, 0) + 1
    print("lines per class: " + ", ".join(f"{c} {n}" for c, n in counts.items()) +
          f"; {skipped} by hand ({100 * skipped / max(len(lines), 1):.0f}%)")
    print(f"{passed} passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
