"""Exact sparse polynomials over Q, their limits, and emitters (the parser is
:mod:`mmode.algebra.expressions`).

No text from a spec reaches Singular as typed: equations are parsed here into
:class:`Poly` objects (exponent tuple -> Fraction) and re-emitted with
generated variable names.  The same parser reads the polynomials Singular
prints back, so only identifiers we generated can come through; that output
is trusted but large, so it has limits of its own (:data:`SINGULAR_LIMITS`).
Every parse is bounded: a :class:`Budget` counts the term operations of
expansion, weighted by the number of variables and the coefficients' sizes.

sympy would do the algebra too, but importing it costs about 0.7 s, more than
a whole paper analysis; these few operations are all mmode needs.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from fractions import Fraction

MAX_CHARS = 20000
MAX_DEPTH = 60
MAX_EXPONENT = 64
MAX_DEGREE = 256        # total degree of an input polynomial
MAX_TERMS = 20000
MAX_PRODUCT = 4_000_000  # term pairs in one multiplication
MAX_DIGITS = 1000        # of a number literal
MAX_COEFFICIENT_BITS = 20000
# Weighted term operations for all the equations of one spec together (see
# Budget): every spec in mechanisms/ needs under 1,000; 50,000 take 0.3 s at worst.
MAX_WORK = 50_000
# Singular's output: no cap on a literal's digits, but on the whole text and on
# the coefficients, generous multiples of what a spec may give (the library's
# largest output is 3 kB; reading 1 MiB of dense output takes 3 to 6 s).
MAX_OUTPUT_CHARS = 1 << 20
MAX_OUTPUT_COEFFICIENT_BITS = 16 * MAX_COEFFICIENT_BITS

IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}\Z")


class ExprError(ValueError):
    """A polynomial text that mmode refuses; ``column`` is 1-based or None;
    ``symbol`` is the name when the problem is an undefined symbol."""

    def __init__(self, message: str, column: int | None = None, symbol: str | None = None):
        super().__init__(message)
        self.column = column
        self.symbol = symbol


def shown(text: str, limit: int = 60) -> str:
    """``text`` quoted for a one-line message: escaped (no newline or terminal
    escape sequence gets through) and cut to ``limit`` characters."""
    if len(text) <= limit:
        return repr(text)
    return f"{text[:limit]!r}... ({len(text)} characters)"


@dataclass(frozen=True)
class Limits:
    """What one parse may take (``None``: no cap of that kind)."""

    chars: int              # of one polynomial (spec) or one ideal (Singular's output)
    digits: int             # of one number literal
    exponent: int
    degree: int | None      # total degree of any intermediate result
    terms: int | None
    coefficient_bits: int   # of a numerator or denominator
    work: int               # a Budget for a whole spec, or one ideal of output
    scope: str              # how the work limit reads in its message


SPEC_LIMITS = Limits(MAX_CHARS, MAX_DIGITS, MAX_EXPONENT, MAX_DEGREE, MAX_TERMS,
                     MAX_COEFFICIENT_BITS, MAX_WORK, " for all the equations of the spec")
SINGULAR_LIMITS = Limits(MAX_OUTPUT_CHARS, MAX_OUTPUT_COEFFICIENT_BITS * 30103 // 100000 + 1,
                         1 << 31, None, None, MAX_OUTPUT_COEFFICIENT_BITS,
                         4 * MAX_OUTPUT_CHARS, " for one ideal of Singular's output")
LIMITS = {"spec": SPEC_LIMITS, "singular": SINGULAR_LIMITS}


class Budget:
    """The expansion work a parse may still do, in weighted term operations.

    One unit is about one operation on a term with small coefficients (2 to 6
    microseconds); many variables and large coefficients cost more units, so
    that the time of a whole budget stays bounded (see :func:`unit_cost`), and
    every operation costs one unit more for itself (a long chain of small ones).
    """

    def __init__(self, limits: Limits = SPEC_LIMITS):
        self.units, self.left, self.scope = limits.work, limits.work, limits.scope

    def spend(self, units: int, column: int | None) -> None:
        self.left -= units + 1
        if self.left < 0:
            raise ExprError(f"polynomial too large to expand (more than {self.units} "
                            f"term operations{self.scope})", column)


def unit_cost(nvars: int, bits_a: int, bits_b: int) -> int:
    """Units for one operation on two terms: Fraction arithmetic costs about
    (bits_a * bits_b) / 2^18 microseconds for large coefficients (gcds and
    products), and a long exponent tuple about 1 unit per 64 variables
    (measured: 1.5 to 3.5 microseconds a unit for 2 to 200 variables)."""
    return 1 + nvars // 64 + (bits_a * bits_b >> 18)


def coefficient_bits(c: Fraction) -> int:
    return max(c.numerator.bit_length(), c.denominator.bit_length())


def max_bits(p: "Poly") -> int:
    return max(map(coefficient_bits, p.terms.values()), default=0)


def _int_limit() -> int:
    """Python's cap on int <-> str conversions (0: none); it may be set lower by the user."""
    get = getattr(sys, "get_int_max_str_digits", None)
    return get() if get else 0


def _int_from_digits(digits: str) -> int:
    """int(digits) for any length: halves below Python's conversion cap."""
    limit = _int_limit()
    if not limit or len(digits) <= limit:
        return int(digits)
    half = len(digits) // 2
    return _int_from_digits(digits[:-half]) * 10 ** half + _int_from_digits(digits[-half:])


def _int_text(n: int) -> str:
    """str(n) for any size (a large Singular coefficient is not an internal error)."""
    limit = _int_limit()
    if not limit or n.bit_length() * 30103 // 100000 + 1 <= limit:
        return str(n)
    if n < 0:
        return "-" + _int_text(-n)
    half = (n.bit_length() * 30103 // 100000) // 2
    high, low = divmod(n, 10 ** half)
    return _int_text(high) + _int_text(low).rjust(half, "0")


_RATIONAL_TEXT = re.compile(r"(-?)([0-9]+)(?:/([0-9]+)|\.([0-9]+))?\Z")


def exact_rational(text: str) -> Fraction:
    """``-3``, ``5/4`` or ``0.25`` as a Fraction; ValueError if it is none of these,
    ZeroDivisionError for a zero denominator."""
    m = _RATIONAL_TEXT.match(text.strip())
    if not m:
        raise ValueError(f"{text!r} is not an exact rational")
    sign, whole, denominator, decimals = m.groups()
    value = Fraction(_int_from_digits(whole))
    if denominator is not None:
        d = _int_from_digits(denominator)
        if d == 0:
            raise ZeroDivisionError(f"{text!r} divides by zero")
        value /= d
    elif decimals is not None:
        value += Fraction(_int_from_digits(decimals), 10 ** len(decimals))
    return -value if sign else value


class Poly:
    """A polynomial in ``nvars`` variables with rational coefficients."""

    __slots__ = ("nvars", "terms")

    def __init__(self, nvars: int, terms: dict | None = None):
        self.nvars = nvars
        self.terms = {e: c for e, c in (terms or {}).items() if c}

    @classmethod
    def const(cls, nvars: int, value) -> "Poly":
        return cls(nvars, {(0,) * nvars: Fraction(value)})

    @classmethod
    def var(cls, nvars: int, index: int) -> "Poly":
        e = [0] * nvars
        e[index] = 1
        return cls(nvars, {tuple(e): Fraction(1)})

    def is_zero(self) -> bool:
        return not self.terms

    def degree(self) -> int:
        return max((sum(e) for e in self.terms), default=-1)

    def constant_value(self):
        """The value if the polynomial is a constant, else None."""
        if not self.terms:
            return Fraction(0)
        if list(self.terms) == [(0,) * self.nvars]:
            return self.terms[(0,) * self.nvars]
        return None

    def variables_used(self) -> set[int]:
        return {i for e in self.terms for i, k in enumerate(e) if k}

    def __add__(self, other: "Poly") -> "Poly":
        out = dict(self.terms)
        for e, c in other.terms.items():
            out[e] = out.get(e, 0) + c
        return Poly(self.nvars, out)

    def __neg__(self) -> "Poly":
        return Poly(self.nvars, {e: -c for e, c in self.terms.items()})

    def __sub__(self, other: "Poly") -> "Poly":
        return self + (-other)

    def __mul__(self, other: "Poly") -> "Poly":
        if len(self.terms) * len(other.terms) > MAX_PRODUCT:
            raise ExprError("polynomial too large to expand")
        out: dict = {}
        for e1, c1 in self.terms.items():
            for e2, c2 in other.terms.items():
                e = tuple(a + b for a, b in zip(e1, e2))
                out[e] = out.get(e, 0) + c1 * c2
        if len(out) > MAX_TERMS:
            raise ExprError(f"polynomial too large (more than {MAX_TERMS} terms)")
        return Poly(self.nvars, out)

    def scale(self, factor) -> "Poly":
        return Poly(self.nvars, {e: c * factor for e, c in self.terms.items()})

    def __pow__(self, k: int) -> "Poly":
        result, base = Poly.const(self.nvars, 1), self
        while k:
            if k & 1:
                result = result * base
            k >>= 1
            if k:
                base = base * base
        return result

    def __eq__(self, other) -> bool:
        return isinstance(other, Poly) and self.terms == other.terms

    def __hash__(self):
        return hash(frozenset(self.terms.items()))

    def sorted_terms(self):
        """Terms by descending total degree, then lexicographically descending."""
        return sorted(self.terms.items(), key=lambda t: (sum(t[0]), t[0]), reverse=True)

    def evaluate(self, values):
        """Evaluate at a point (numbers of any kind supporting + and *)."""
        total = 0
        for e, c in self.terms.items():
            term = complex(c) if isinstance(values[0], complex) else float(c)
            for v, k in zip(values, e):
                if k:
                    term *= v ** k
            total += term
        return total


def fraction_text(c: Fraction) -> str:
    """``3`` or ``-1/2``, for any size (str() stops at 4,300 digits)."""
    if c.denominator == 1:
        return _int_text(c.numerator)
    return f"{_int_text(c.numerator)}/{_int_text(c.denominator)}"


def format_poly(p: Poly, names, *, params: int = 0) -> str:
    """Human-readable text with the given variable names: ``x^2 - 1/2*y + 3``.

    The last ``params`` names are field parameters: their part of each term is
    grouped into a coefficient, as in ``(a^2 - a)*x*y + 3*x``.
    """
    if params:
        return _format_grouped(p, names, params)
    return _format_plain(p, names)


def _format_grouped(p: Poly, names, params: int) -> str:
    k = len(names) - params
    groups: dict = {}
    for e, c in p.terms.items():
        groups.setdefault(e[:k], {})[e[k:]] = c
    parts = []
    for mono in sorted(groups, key=lambda e: (sum(e), e), reverse=True):
        coef = Poly(params, groups[mono])
        mtext = "*".join(n if d == 1 else f"{n}^{d}" for n, d in zip(names[:k], mono) if d)
        ctext = _format_plain(coef, names[k:])
        if not mtext:
            text = ctext if len(coef.terms) == 1 else f"({ctext})"
        elif len(coef.terms) > 1:
            text = f"({ctext})*{mtext}"
        elif ctext in ("1", "-1"):
            text = ("-" if ctext == "-1" else "") + mtext
        else:
            text = f"{ctext}*{mtext}"
        parts.append(text)
    if not parts:
        return "0"
    out = parts[0]
    for t in parts[1:]:
        out += f" - {t[1:]}" if t.startswith("-") else f" + {t}"
    return out


def _format_plain(p: Poly, names, times: str = "*", power: str = "^",
                  spaced: bool = True) -> str:
    if p.is_zero():
        return "0"
    parts = []
    for e, c in p.sorted_terms():
        monomial = times.join(n if k == 1 else f"{n}{power}{k}"
                              for n, k in zip(names, e) if k)
        sign = "-" if c < 0 else "+"
        mag = abs(c)
        if monomial and mag == 1:
            body = monomial
        elif monomial:
            body = f"{fraction_text(mag)}{times}{monomial}"
        else:
            body = fraction_text(mag)
        parts.append((sign, body))
    sep = " " if spaced else ""
    text = ("-" if parts[0][0] == "-" else "") + parts[0][1]
    for sign, body in parts[1:]:
        text += f"{sep}{sign}{sep}{body}"
    return text


def to_singular(p: Poly, names) -> str:
    """Singular text with generated names; coefficients in parentheses."""
    if p.is_zero():
        return "0"
    out = []
    for e, c in p.sorted_terms():
        factors = [f"({fraction_text(c)})"]
        factors += [n if k == 1 else f"{n}^{k}" for n, k in zip(names, e) if k]
        out.append("*".join(factors))
    return "+".join(out)
