"""Floating-point work on exact data, for the pictures only: real roots of a
minimal polynomial (as many as the exact count), a square-free test modulo a prime,
and Newton's method on a mode's generators (least-norm steps)."""

from __future__ import annotations

import math
from fractions import Fraction

from mmode.algebra import numberfield as nf
from mmode.algebra.polynomials import Poly

RESIDUAL = 1e-10  # the largest |generator| / its largest coefficient a sample may have


def real_roots(p: list[Fraction], deadline: float) -> list[float]:
    """The real roots, as many as Sturm counts, numerically: Aberth's iteration cut
    short (Newton on the generators polishes them; its rounding floor would
    otherwise keep it going for all its 500 rounds)."""
    count = nf.real_root_count(p, deadline)
    if not count:
        return []
    roots = sorted(nf.complex_roots(p, iterations=60, deadline=deadline), key=lambda z: abs(z.imag))
    return [z.real for z in roots[:count]]


def evaluate(g, x: float) -> float:
    try:
        return float(nf.evaluate([float(c) for c in g], x))
    except OverflowError:
        return math.nan


_PRIME = 2**31 - 1


def squarefree(p: list[Fraction]) -> bool:
    """Whether p has no double root, proved by gcd(p, p') = 1 modulo a prime (False
    also when that prime is unlucky).  A section tangent to the mode has a double
    root: rare, and skipped (the numeric roots of a double root are poor)."""
    modular = [c.numerator * pow(c.denominator, -1, _PRIME) % _PRIME
               if c.denominator % _PRIME else None for c in p]
    if None in modular or not modular[-1]:
        return False
    derivative = [i * c % _PRIME for i, c in enumerate(modular)][1:]
    return len(_gcd_mod(modular, derivative)) == 1


def _gcd_mod(a: list[int], b: list[int]) -> list[int]:
    """gcd of two polynomials modulo _PRIME (coefficients lowest first)."""
    def trim(q):
        while len(q) > 1 and q[-1] == 0:
            q.pop()
        return q
    a, b = trim(list(a)), trim(list(b))
    while b != [0]:
        inverse = pow(b[-1], -1, _PRIME)
        while len(a) >= len(b) and a != [0]:
            q, shift = a[-1] * inverse % _PRIME, len(a) - len(b)
            for i, c in enumerate(b):
                a[shift + i] = (a[shift + i] - q * c) % _PRIME
            a = trim(a[:-1] or [0])
        a, b = b, a
    return a


class System:
    """A mode's generators and their derivatives, in floats, for Newton's method."""

    def __init__(self, generators: list[Poly], n: int):
        self.f = [self._compile(p) for p in generators]
        self.df = [[self._compile(_derivative(p, i)) for i in range(n)] for p in generators]
        self.scale = [max((abs(c) for c, _ in f), default=1.0) for f in self.f]

    @staticmethod
    def _compile(p: Poly):
        return [(float(c), [(i, k) for i, k in enumerate(e) if k]) for e, c in p.terms.items()]

    @staticmethod
    def _value(terms, x) -> float:
        total = 0.0
        for c, powers in terms:
            for i, k in powers:
                c *= x[i] ** k
            total += c
        return total

    def residual(self, x) -> float:
        """The largest |generator| at x, each over its largest coefficient."""
        return max((abs(self._value(f, x)) / scale for f, scale in zip(self.f, self.scale)),
                   default=0.0)

    def refine(self, x: list[float]) -> list[float] | None:
        """A nearby point where every generator is below RESIDUAL (relative to its
        coefficients) and that stays near x; None if Newton's method does not get
        there (a spurious root, or one too far off in floats)."""
        if not all(math.isfinite(v) for v in x):
            return None
        start = list(x)
        for _ in range(6):
            values = [self._value(f, x) for f in self.f]
            if max(abs(v) / scale for v, scale in zip(values, self.scale)) < 1e-15:
                break
            step = least_norm([[self._value(d, x) for d in row] for row in self.df], values)
            x = [xi - di for xi, di in zip(x, step)]
            if not all(math.isfinite(v) for v in x):
                return None
            if max(map(abs, step), default=0.0) < 1e-15 * (1 + max(map(abs, x))):
                break
        x = [v + 0.0 for v in x]  # no -0.0 in the report
        if self.residual(x) > RESIDUAL or \
                math.dist(x, start) > 1e-6 * (1 + math.hypot(*start)):
            return None
        return x


def _derivative(p: Poly, i: int) -> Poly:
    out = {}
    for e, c in p.terms.items():
        if e[i]:
            d = list(e)
            d[i] -= 1
            out[tuple(d)] = c * e[i]
    return Poly(p.nvars, out)


def least_norm(rows: list[list[float]], rhs: list[float]) -> list[float]:
    """The least-norm solution of rows * x = rhs over a maximal set of independent
    rows (Gram-Schmidt; redundant generators are dropped, not averaged)."""
    basis, lower, kept = [], [], []
    for r, row in enumerate(rows):
        norm = math.sqrt(sum(v * v for v in row))
        if norm == 0:
            continue
        coefficients = [sum(a * b for a, b in zip(row, q)) for q in basis]
        w = list(row)
        for coefficient, q in zip(coefficients, basis):
            w = [a - coefficient * b for a, b in zip(w, q)]
        length = math.sqrt(sum(v * v for v in w))
        if length <= 1e-9 * norm:
            continue
        basis.append([v / length for v in w])
        lower.append(coefficients + [length])
        kept.append(r)
    y = []
    for coefficients, r in zip(lower, kept):
        y.append((rhs[r] - sum(c * v for c, v in zip(coefficients, y))) / coefficients[-1])
    out = [0.0] * len(rows[0]) if rows else []
    for yk, q in zip(y, basis):
        out = [a + yk * b for a, b in zip(out, q)]
    return out
