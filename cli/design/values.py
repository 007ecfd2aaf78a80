"""The special values of one design parameter, exactly.

One Singular step (templates/singular/design.sing.j2) prints, as irreducible
factors over Q, the univariate polynomials whose roots are where the c-space
over the parameter line changes: the whole c-space's fibre singular, a mode's
fibre singular, two modes' meeting singular (points collide, become tangent, go
complex, appear), the generic modes (over Q(p)) not specialising, a part of the
c-space over one value only.  Here each factor's real roots in the open range are
isolated exactly (Sturm sequences, numberfield.py): a linear factor gives a
rational value, another an algebraic one, its minimal polynomial with an isolating
interval of rationals that holds no other special value.  No float decides
anything: the floats shown are refined inside the certified intervals.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from mmode.algebra.numberfield import (isolate_real_roots, quadratic_root_text, refine_root,
                                       evaluate)
from mmode.algebra.polynomials import Poly, fraction_text

# What each key of the script's output means, in words (the pair and mode numbers are
# those of the generic modes, over Q(p)).
REASONS = {
    "whole.singular": "the c-space is singular",
    "whole.vertical": "part of the c-space lies over this value only",
    "generic.bad": "the generic equations do not specialise (a leading coefficient or a "
                   "denominator vanishes)",
}


def reason_text(key: str) -> str:
    if key in REASONS:
        return REASONS[key]
    parts = key.split(".")
    if parts[0] == "mode" and parts[2] == "singular":
        return f"generic mode {parts[1]} is singular"
    if parts[0] == "mode" and parts[2] == "bad":
        return f"generic mode {parts[1]} does not specialise (a leading coefficient vanishes)"
    if parts[0] == "pair" and parts[3] == "meeting":
        return (f"the meeting of generic modes {parts[1]} and {parts[2]} changes (points "
                "appear, collide, become tangent or go complex)")
    if parts[0] == "pair" and parts[3] == "bad":
        return (f"the meeting of generic modes {parts[1]} and {parts[2]} does not "
                "specialise (a leading coefficient vanishes)")
    return key


def _sign(x) -> int:
    return (x > 0) - (x < 0)


@dataclass
class SpecialValue:
    """One real root of an irreducible factor: rational (``value``) or algebraic,
    then ``minpoly`` (integer coefficients, lowest degree first) and the root in
    (``low``, ``high``) (rationals, neither a root)."""

    minpoly: list[int]
    low: Fraction
    high: Fraction
    value: Fraction | None = None
    reasons: list[str] = field(default_factory=list)

    @property
    def rational(self) -> bool:
        return self.value is not None

    def sign_at(self, x: Fraction) -> int:
        return _sign(evaluate(self.minpoly, x))

    def split_at(self, x: Fraction) -> None:
        """Narrow the interval to the side of x that holds the root (x no root)."""
        if self.rational or not self.low < x < self.high:
            return
        if self.sign_at(self.low) != self.sign_at(x):
            self.high = x
        else:
            self.low = x

    def halve(self) -> None:
        self.split_at((self.low + self.high) / 2)

    def below(self, x: Fraction) -> bool:
        """Is the value < x (x not the value)?  Decided exactly."""
        if self.rational:
            return self.value < x
        while self.low < x < self.high:
            self.split_at(x)
        return self.high <= x

    @property
    def numeric(self) -> float:
        if self.rational:
            return float(self.value)
        return refine_root(self.minpoly, self.low, self.high)

    def text(self) -> str:
        """The value exactly: a rational, a quadratic's root as radicals, else
        'root of m in (a, b)'."""
        if self.rational:
            return fraction_text(self.value)
        if len(self.minpoly) == 3:
            monic = [Fraction(c, self.minpoly[2]) for c in self.minpoly]
            middle = -monic[1] / 2  # the roots lie either side of it
            return quadratic_root_text(monic, 1 if self.below(middle) else 0)
        return f"root of {self.polynomial_text()} in ({fraction_text(self.low)}, " \
               f"{fraction_text(self.high)})"

    def polynomial_text(self, name: str = "t") -> str:
        n = len(self.minpoly)
        p = Poly(1, {(i,): Fraction(c) for i, c in enumerate(self.minpoly) if c})
        from mmode.algebra.polynomials import format_poly
        return format_poly(p, [name]) if n else "0"

    def exact_json(self, name: str) -> dict:
        out = {"kind": "rational" if self.rational else "algebraic",
               "minimal_polynomial": self.polynomial_text(name)}
        if not self.rational:
            out["interval"] = [fraction_text(self.low), fraction_text(self.high)]
        return out


def univariate(p: Poly, index: int) -> list[int]:
    """p (in one variable, at ``index``) as primitive integer coefficients, lowest
    degree first, the leading one positive."""
    degree = max((e[index] for e in p.terms), default=0)
    coefficients = [Fraction(0)] * (degree + 1)
    for exps, c in p.terms.items():
        coefficients[exps[index]] += c
    from math import gcd, lcm
    common = 1
    for c in coefficients:
        common = lcm(common, c.denominator)
    ints = [int(c * common) for c in coefficients]
    g = 0
    for c in ints:
        g = gcd(g, c)
    ints = [c // g for c in ints]
    return ints if ints[-1] > 0 else [-c for c in ints]


def special_values(factors: dict[str, list[list[int]]], low: Fraction,
                   high: Fraction) -> tuple[list[SpecialValue], list[Fraction]]:
    """The distinct real roots in (low, high) of the factors (reason key -> factors),
    each with the reasons it is a root of, in increasing order and with pairwise
    disjoint intervals; and the rational roots at the ends (special, but not inside)."""
    by_factor: dict[tuple, list[str]] = {}
    for key, polys in factors.items():
        for f in polys:
            by_factor.setdefault(tuple(f), [])
            if key not in by_factor[tuple(f)]:
                by_factor[tuple(f)].append(key)
    found: list[SpecialValue] = []
    ends: list[Fraction] = []
    for f, keys in by_factor.items():
        f = list(f)
        if len(f) == 2:
            root = Fraction(-f[0], f[1])
            if low < root < high:
                found.append(SpecialValue(f, root, root, root, list(keys)))
            elif root in (low, high):
                ends.append(root)
            continue
        for a, b in isolate_real_roots(f):
            v = SpecialValue(f, a, b, None, list(keys))
            # irreducible of degree >= 2: no rational root, so low and high are no roots
            v.split_at(low)
            v.split_at(high)
            if low <= v.low and v.high <= high:
                found.append(v)
    _separate(found)
    found.sort(key=lambda v: v.low)
    return found, sorted(set(ends))


def _separate(values: list[SpecialValue]) -> None:
    """Halve the algebraic values' intervals until no interval meets another value's
    (the values are distinct: roots of distinct irreducible factors)."""
    changed = True
    while changed:
        changed = False
        for v in values:
            for w in values:
                if v is w or v.rational:
                    continue
                if w.rational:
                    if v.low < w.value < v.high:
                        v.split_at(w.value)
                        changed = True
                elif v.low < w.high and w.low < v.high:
                    v.halve()
                    w.halve()
                    changed = True


def samples(values: list[SpecialValue], low: Fraction, high: Fraction) -> list[tuple]:
    """One rational inside each open interval between consecutive special values (and
    the range's ends): [(left end, right end, sample)], the ends as SpecialValue or
    Fraction (a range end).  An algebraic end's interval (l, h) holds its value v, so
    any rational in [h, l'] lies strictly between v and the next value."""
    from mmode.design.reading import simplest_between
    out = []
    ends = [low] + values + [high]
    for left, right in zip(ends, ends[1:]):
        while True:
            a = left if isinstance(left, Fraction) else (left.value if left.rational
                                                         else left.high)
            b = right if isinstance(right, Fraction) else (right.value if right.rational
                                                           else right.low)
            if a < b:
                sample = simplest_between(a, b)
                break
            algebraic = [e for e in (left, right)
                         if isinstance(e, SpecialValue) and not e.rational]
            if a == b and len(algebraic) == 2:
                sample = a
                break
            for e in algebraic:  # a rational end at an algebraic interval's end
                e.halve()
        out.append((left, right, sample))
    return out
