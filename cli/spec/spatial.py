"""The ``spatial_linkage:`` spec form: a single closed loop of revolute (and prismatic)
joints given by its Denavit-Hartenberg parameters.

Joint i carries the frame transform (the classical DH convention)

    T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),

and the loop closes when T_1 T_2 ... T_n = I.  A revolute joint's angle theta_i is a
pair of variables (c_i, s_i) with c_i^2 + s_i^2 - 1 (added by the reader, as for
``angles``); a prismatic joint's offset d_i is one variable.  Every constant is a
rational: a length, or an angle given by a rational point (cos, sin) of the unit
circle or by the rational tangent t of its half (cos, sin) = ((1 - t^2), 2 t)/(1 + t^2).

The loop is cut in two halves, T_1 ... T_k = T_n^-1 ... T_(k+1)^-1 with k = ceil(n/2)
(the inverse of T_i is Rx(-alpha_i) Tx(-a_i) Tz(-d_i) Rz(-theta_i), of the same degree
as T_i), so every entry is multilinear of degree at most k; the equations are the
entries of the second and third columns of the rotation part (the first is their
cross product, in SO(3) over C as well) and of the translation column, each scaled
to integer coefficients without common factor, zeros and repeats dropped.  All the
arithmetic is the exact :class:`mmode.algebra.polynomials.Poly` arithmetic, bounded
by one :class:`Budget` for the whole loop.
"""

from __future__ import annotations

from fractions import Fraction
from math import gcd, lcm

from mmode.algebra.polynomials import (Budget, ExprError, Poly, exact_rational, max_bits,
                                       shown, unit_cost)
from mmode.spec.linkage import LinkageProblem

_ROOT = ("spatial_linkage",)
JOINT_TYPES = {"R": "revolute", "P": "prismatic"}
# Joint types of the parallel-manipulator form: named, to say why they do
# not fit a Denavit-Hartenberg loop.
_NOT_IN_A_LOOP = {
    "U": "a U (universal) joint is two R joints with intersecting perpendicular axes: "
         "write it as two loop entries (the first with a: 0, d: 0, twist: [0, 1])",
    "S": "an S (spherical) joint is three R joints with concurrent axes: write it as "
         "three loop entries (a: 0, d: 0, twists [0, 1])",
    "C": "a C (cylindrical) joint is an R and a P joint on one axis: write it as an R "
         "entry followed by a P entry with a: 0 and no twist",
    "E": "an E (planar) joint is three joints (R, P, P or R, R, R with parallel axes): "
         "write them as loop entries",
    "H": "a helical joint couples its angle and offset transcendentally: it has no "
         "polynomial loop equations",
}


def spatial_loop_equations(spec: dict, max_variables: int = 200):
    """Return (variables, angle pairs, equations as Polys) of a ``spatial_linkage:``
    block, or raise ValueError with a list of LinkageProblem in ``args[0]``."""
    problems: list[LinkageProblem] = []
    joints = _read(spec, problems)
    variables: list[str] = []
    owner: dict[str, int] = {}
    for k, joint in enumerate(joints):
        if joint is None:
            continue
        taken = [name for name in joint["variables"] if name in owner]
        if taken:
            problems.append(LinkageProblem(
                _ROOT + ("loop", k, "name" if "name" in joint["raw"] else "joint"),
                f"the variable '{taken[0]}' is also joint {owner[taken[0]] + 1}'s (give the "
                "joints different names)"))
        for name in joint["variables"]:
            owner.setdefault(name, k)
            variables.append(name)
    if len(variables) > max_variables:
        problems.append(LinkageProblem(_ROOT + ("loop",), (
            f"the loop has {len(variables)} variables (2 a revolute joint, 1 a prismatic "
            f"joint), more than {max_variables}")))
    if problems:
        raise ValueError(problems)
    try:
        equations = _closure(joints, variables, Budget())
    except ExprError as e:
        raise ValueError([LinkageProblem(_ROOT + ("loop",), (
            f"the loop-closure equations are too large to derive ({e})"))]) from None
    out, seen = [], set()
    for (row, column), p in equations:
        if p.is_zero():
            continue
        value = p.constant_value()
        if value is not None:
            k = (len(joints) + 1) // 2
            raise ValueError([LinkageProblem(_ROOT + ("loop",), (
                f"the loop cannot close: entry ({row + 1}, {column + 1}) of "
                f"{_span(1, k)} - ({_span(k + 1, len(joints))})^-1 is {value} whatever the "
                "joints do (the "
                "twists and the prismatic joints' fixed angles never compose to the identity)"))])
        p = _primitive(p)
        if p not in seen:
            seen.add(p)
            out.append(p)
    if not out:
        raise ValueError([LinkageProblem(_ROOT + ("loop",), (
            "the loop-closure equations are identically zero (the loop closes whatever the "
            "joints do): check the parameters"))])
    angles = [tuple(j["variables"]) for j in joints if j["type"] == "R"]
    return variables, angles, out


# -- reading ---------------------------------------------------------------------------

def _number(problems, keys, text) -> Fraction | None:
    try:
        return exact_rational(str(text))
    except ZeroDivisionError:
        problems.append(LinkageProblem(keys, f"{shown(str(text))} divides by zero"))
    except ValueError:
        problems.append(LinkageProblem(keys, f"{shown(str(text))} is not an exact rational"))
    return None


def _angle(problems, keys, raw) -> tuple[Fraction, Fraction] | None:
    """(cos, sin) of an angle given as [cos, sin] or {tan_half: t}; None (and a
    problem) if it is not a rational point of the unit circle."""
    if raw is None:
        return None  # the schema said what is wrong
    if isinstance(raw, dict):
        if "tan_half" not in raw:
            problems.append(LinkageProblem(keys, "give the angle as [cos, sin] or "
                                           "{tan_half: t}"))
            return None
        t = _number(problems, keys + ("tan_half",), raw["tan_half"])
        if t is None:
            return None
        return (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
    pair = [_number(problems, keys + (i,), v) for i, v in enumerate(raw)]
    if None in pair:
        return None
    c, s = pair
    if c * c + s * s != 1:
        problems.append(LinkageProblem(keys, (
            f"({c}, {s}) is not on the unit circle (cos^2 + sin^2 = {c * c + s * s}, not 1; "
            "a rational angle is a rational point of the circle, e.g. [3/5, 4/5], or "
            "{tan_half: t})")))
        return None
    return c, s


def _read(spec, problems) -> list[dict | None]:
    """Each loop entry checked and its numbers exact (None where it is bad)."""
    joints: list[dict | None] = []
    for k, raw in enumerate(spec.get("loop") or []):
        keys = _ROOT + ("loop", k)
        if raw is None:
            joints.append(None)
            continue
        kind = raw.get("joint", "R")
        if kind is None:
            joints.append(None)
            continue
        if kind not in JOINT_TYPES:
            why = _NOT_IN_A_LOOP.get(kind.upper(), "a loop joint is R (revolute) or "
                                     "P (prismatic)")
            problems.append(LinkageProblem(keys + ("joint",), (
                f"unknown joint type {shown(kind)} here: {why}")))
            joints.append(None)
            continue
        name = raw.get("name")
        tag = f"_{name}" if name is not None else str(k + 1)
        a = _number(problems, keys + ("a",), raw.get("a", 0))
        twist = _angle(problems, keys + ("twist",), raw.get("twist", [1, 0]))
        joint = {"type": kind, "raw": raw, "a": a, "twist": twist}
        if kind == "R":
            if "angle" in raw:
                problems.append(LinkageProblem(keys + ("angle",), (
                    "a revolute joint's angle is its variable (a fixed angle is a P joint's "
                    "or part of the twist)")))
            joint["d"] = _number(problems, keys + ("d",), raw.get("d", 0))
            joint["variables"] = [f"c{tag}", f"s{tag}"]
        else:
            if "d" in raw:
                problems.append(LinkageProblem(keys + ("d",), (
                    "a prismatic joint's offset d is its variable (give its angle instead)")))
            joint["angle"] = _angle(problems, keys + ("angle",), raw.get("angle", [1, 0]))
            joint["variables"] = [f"d{tag}"]
        bad = (a is None or twist is None or joint.get("d", 0) is None
               or joint.get("angle", 0) is None)
        joints.append(None if bad else joint)
    if not joints:
        problems.append(LinkageProblem(_ROOT + ("loop",), "needs at least one joint"))
    return joints


# -- the loop's product ----------------------------------------------------------------

class _Matrices:
    """4x4 homogeneous transforms with Poly entries, products charged to a budget."""

    def __init__(self, n: int, budget: Budget):
        self.n, self.budget = n, budget

    def const(self, x) -> Poly:
        return Poly.const(self.n, x)

    def times(self, p: Poly, q: Poly) -> Poly:
        # A term operation on exponent tuples of n entries costs about 1 + n/8 units
        # here (measured: 24 joints, 48 variables, 85 microseconds a term pair).
        if p.is_zero() or q.is_zero():
            return Poly(self.n)
        self.budget.spend(len(p.terms) * len(q.terms) * (1 + self.n // 8)
                          * unit_cost(self.n, max_bits(p), max_bits(q)), None)
        return p * q

    def plus(self, p: Poly, q: Poly) -> Poly:
        self.budget.spend((len(p.terms) + len(q.terms)) // 4, None)
        return p + q

    def product(self, x, y):
        out = []
        for i in range(4):
            row = []
            for j in range(4):
                entry = Poly(self.n)
                for k in range(4):
                    entry = self.plus(entry, self.times(x[i][k], y[k][j]))
                row.append(entry)
            out.append(row)
        return out


def _transforms(joint, index, m: _Matrices):
    """T_i and T_i^-1, each written out (T_i^-1 reduced with c^2 + s^2 = 1)."""
    zero, one = m.const(0), m.const(1)
    ca, sa = (m.const(v) for v in joint["twist"])
    a = m.const(joint["a"])
    if joint["type"] == "R":
        c, s = (Poly.var(m.n, index[v]) for v in joint["variables"])
        d = m.const(joint["d"])
    else:
        c, s = (m.const(v) for v in joint["angle"])
        d = Poly.var(m.n, index[joint["variables"][0]])
    forward = [[c, -m.times(s, ca), m.times(s, sa), m.times(a, c)],
               [s, m.times(c, ca), -m.times(c, sa), m.times(a, s)],
               [zero, sa, ca, d],
               [zero, zero, zero, one]]
    # R^T and -R^T p with p = (a c, a s, d): -(a (c^2 + s^2), d sa, d ca)
    inverse = [[c, s, zero, -a],
               [-m.times(s, ca), m.times(c, ca), sa, -m.times(d, sa)],
               [m.times(s, sa), -m.times(c, sa), ca, -m.times(d, ca)],
               [zero, zero, zero, one]]
    return forward, inverse


def _closure(joints, variables, budget: Budget):
    """((row, column), left - right) for the rotation's columns 2 and 3 and the
    translation column of T_1 ... T_k = T_n^-1 ... T_(k+1)^-1."""
    m = _Matrices(len(variables), budget)
    index = {v: i for i, v in enumerate(variables)}
    pairs = [_transforms(j, index, m) for j in joints]
    k = (len(pairs) + 1) // 2
    identity = [[m.const(int(i == j)) for j in range(4)] for i in range(4)]
    left = identity
    for forward, _ in pairs[:k]:
        left = m.product(left, forward)
    right = identity
    for _, inverse in reversed(pairs[k:]):
        right = m.product(right, inverse)
    return [((i, j), left[i][j] - right[i][j]) for j in (1, 2, 3) for i in range(3)]


def _span(first: int, last: int) -> str:
    return f"T_{first}" if first == last else f"T_{first} ... T_{last}"


def _primitive(p: Poly) -> Poly:
    """p times a rational: integer coefficients without a common factor, the first
    term (by :meth:`Poly.sorted_terms`) positive."""
    denominators = lcm(*(c.denominator for c in p.terms.values()))
    numerators = gcd(*(c.numerator for c in p.terms.values()))
    factor = Fraction(denominators, numerators)
    if p.sorted_terms()[0][1] < 0:
        factor = -factor
    return p.scale(factor)

