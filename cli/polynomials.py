"""Exact sparse polynomials over Q, a whitelist parser, and emitters.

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

import operator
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
_TOKEN = re.compile(r"[ \t\r\n]*(?:(?P<num>[0-9]+(?:\.[0-9]+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
                    r"|(?P<op>\*\*|[-+*/^()]))")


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
    that the time of a whole budget stays bounded (see :func:`_unit_cost`), and
    every operation costs one unit more for itself (a long chain of small ones).
    """

    def __init__(self, limits: Limits = SPEC_LIMITS):
        self.units, self.left, self.scope = limits.work, limits.work, limits.scope

    def spend(self, units: int, column: int | None) -> None:
        self.left -= units + 1
        if self.left < 0:
            raise ExprError(f"polynomial too large to expand (more than {self.units} "
                            f"term operations{self.scope})", column)


def _unit_cost(nvars: int, bits_a: int, bits_b: int) -> int:
    """Units for one operation on two terms: Fraction arithmetic costs about
    (bits_a * bits_b) / 2^18 microseconds for large coefficients (gcds and
    products), and a long exponent tuple about 1 unit per 64 variables
    (measured: 1.5 to 3.5 microseconds a unit for 2 to 200 variables)."""
    return 1 + nvars // 64 + (bits_a * bits_b >> 18)


def _coefficient_bits(c: Fraction) -> int:
    return max(c.numerator.bit_length(), c.denominator.bit_length())


def _max_bits(p: "Poly") -> int:
    return max(map(_coefficient_bits, p.terms.values()), default=0)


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


class _Parser:
    """Recursive descent over a token whitelist, within ``limits``; every term
    operation is paid for from ``budget`` before it is done."""

    def __init__(self, text: str, variables: dict, constants: dict, nvars: int,
                 limits: Limits, budget: Budget, symbols: dict):
        self.text, self.limits, self.budget = text, limits, budget
        self.variables, self.constants, self.nvars = variables, constants, nvars
        self.symbols = symbols  # name -> Poly, made once (Polys are never changed in place)
        self.tokens = self._tokenize(text)  # lazily: Singular's output may be long
        self.current = next(self.tokens)

    def _tokenize(self, text):
        i = 0
        while i < len(text):
            m = _TOKEN.match(text, i)
            if not m:
                blank = _BLANK.match(text, i).end()
                if blank == len(text):
                    break
                raise ExprError(f"character {text[blank]!r} is not allowed", blank + 1)
            kind = m.lastgroup
            value = m.group(kind)
            if kind == "num" and len(value) > self.limits.digits:
                raise ExprError(f"a number with more than {self.limits.digits} digits",
                                m.start(kind) + 1)
            yield kind, value, m.start(kind) + 1
            i = m.end()
        yield "end", "", len(text) + 1

    def peek(self):
        return self.current

    def take(self):
        token = self.current
        if token[0] != "end":
            self.current = next(self.tokens)
        return token

    def at_op(self, ops) -> bool:
        kind, value, _ = self.current
        return kind == "op" and value in ops

    def expect_op(self, op):
        kind, value, col = self.take()
        if kind != "op" or value != op:
            raise ExprError(f"expected {op!r}, found {value or 'end of text'!r}", col)

    def parse(self) -> Poly:
        if not self.text.strip():
            raise ExprError("empty polynomial")
        p = self.expr(0)
        kind, value, col = self.peek()
        if kind != "end":
            raise ExprError(f"unexpected {value!r}", col)
        return p

    def expr(self, depth):
        if depth > MAX_DEPTH:
            raise ExprError(f"expression nested too deeply (more than {MAX_DEPTH} parentheses)",
                            self.peek()[2])
        p = self.term(depth)
        if not self.at_op(("+", "-")):
            return p
        # Summed in place: adding term after term to a new Poly each time is quadratic.
        out, bits, cap = dict(p.terms), _max_bits(p), self.limits.coefficient_bits
        while self.at_op(("+", "-")):
            _, op, col = self.take()
            q = self.term(depth)
            self.budget.spend(len(q.terms) * _unit_cost(self.nvars, bits, _max_bits(q)), col)
            for e, c in q.terms.items():
                value = out.get(e, 0) + c if op == "+" else out.get(e, 0) - c
                size = _coefficient_bits(value)
                if size > cap:
                    raise ExprError("a coefficient is too large", col)
                bits = max(bits, size)
                out[e] = value
            if self.limits.terms is not None and len(out) > self.limits.terms:
                raise ExprError(f"polynomial too large (more than {self.limits.terms} terms)", col)
        return Poly(self.nvars, out)

    def term(self, depth):
        p = self.unary(depth)
        while self.at_op(("*", "/")):
            _, op, col = self.take()
            q = self.unary(depth)
            if op == "*":
                p = self.product(p, q, col)
                continue
            value = q.constant_value()
            if value is None:
                raise ExprError("division by a non-constant is not polynomial", col)
            if value == 0:
                raise ExprError("division by zero", col)
            factor = 1 / value
            self.budget.spend(len(p.terms) * _unit_cost(self.nvars, _max_bits(p),
                                                         _coefficient_bits(factor)), col)
            p = self.checked(p.scale(factor), col)
        return p

    def unary(self, depth):
        negative, col = False, self.peek()[2]
        while self.at_op(("+", "-")):
            negative ^= self.take()[1] == "-"
        p = self.power(depth)
        if negative:
            self.budget.spend(len(p.terms) * _unit_cost(self.nvars, 0, 0), col)
            return -p
        return p

    def check_degree(self, degree, col):
        if self.limits.degree is not None and degree > self.limits.degree:
            raise ExprError(f"total degree above {self.limits.degree}", col)

    def checked(self, p, col):
        if self.limits.terms is not None and len(p.terms) > self.limits.terms:
            raise ExprError(f"polynomial too large (more than {self.limits.terms} terms)", col)
        if _max_bits(p) > self.limits.coefficient_bits:
            raise ExprError("a coefficient is too large", col)
        return p

    def product(self, p, q, col):
        """p * q, paid for first: the work is known before it is done."""
        if len(p.terms) == 1 == len(q.terms):  # monomials: most of Singular's output
            (e1, c1), = p.terms.items()
            (e2, c2), = q.terms.items()
            self.budget.spend(_unit_cost(self.nvars, _coefficient_bits(c1),
                                         _coefficient_bits(c2)), col)
            e = tuple(map(operator.add, e1, e2))
            self.check_degree(sum(e), col)
            return self.checked(Poly(self.nvars, {e: c1 * c2}), col)
        self.check_degree(p.degree() + q.degree(), col)
        self.budget.spend(len(p.terms) * len(q.terms)
                          * _unit_cost(self.nvars, _max_bits(p), _max_bits(q)), col)
        return self.checked(p * q, col)

    def power(self, depth):
        base = self.atom(depth)
        if not self.at_op(("^", "**")):
            return base
        self.take()
        kind, value, col = self.take()
        if kind != "num" or "." in value:
            raise ExprError("an exponent must be a non-negative integer", col)
        if len(value) > len(str(self.limits.exponent)) or int(value) > self.limits.exponent:
            digits = value if len(value) <= 20 else value[:20] + "..."
            raise ExprError(f"exponent {digits} is larger than {self.limits.exponent}", col)
        k = int(value)
        if self.at_op(("^", "**")):
            raise ExprError("write repeated powers with parentheses", self.peek()[2])
        self.check_degree(base.degree() * k, col)
        if _max_bits(base) * k > self.limits.coefficient_bits:
            raise ExprError("a coefficient is too large", col)
        if len(base.terms) == 1:  # a monomial: no squaring needed
            self.budget.spend(_unit_cost(self.nvars, _max_bits(base), _max_bits(base)), col)
            (e, c), = base.terms.items()
            return Poly(self.nvars, {tuple(x * k for x in e): c ** k})
        result, square = Poly.const(self.nvars, 1), base
        first = True
        while k:  # by squaring, each product paid for
            if k & 1:
                result = square if first else self.product(result, square, col)
                first = False
            k >>= 1
            if k:
                square = self.product(square, square, col)
        return result

    def atom(self, depth):
        kind, value, col = self.take()
        if kind == "num":
            self.budget.spend(0, col)
            return Poly.const(self.nvars, exact_rational(value))
        if kind == "name":
            name = value if len(value) <= 40 else value[:40] + "..."
            if self.at_op(("(",)):
                raise ExprError(f"'{name}(...)' is not a polynomial term "
                                "(only + - * / ^ and parentheses)", col)
            p = self.symbols.get(value)
            if p is None:
                if value in self.constants:
                    p = Poly.const(self.nvars, self.constants[value])
                elif value in self.variables:
                    p = Poly.var(self.nvars, self.variables[value])
                else:
                    raise ExprError(f"undefined symbol '{name}'", col, symbol=value)
                self.symbols[value] = p
            return p
        if kind == "op" and value == "(":
            p = self.expr(depth + 1)
            self.expect_op(")")
            return p
        raise ExprError(f"unexpected {value or 'end of text'!r}", col)


_BLANK = re.compile(r"[ \t\r\n]*")


def parse_polynomial(text: str, variables, constants: dict | None = None, *,
                     source: str = "spec", budget: Budget | None = None) -> Poly:
    """Parse ``text`` into a Poly in ``variables``; ``constants`` are exact values.

    An optional single ``=`` means left side minus right side.  ``source`` picks
    the limits: ``"spec"`` (user input) or ``"singular"`` (Singular's output, see
    :func:`parse_ideal`).  Pass one ``budget`` to every equation of a spec so that
    their expansion work is bounded together.
    """
    limits = LIMITS[source]
    if len(text) > limits.chars:
        raise ExprError(f"polynomial text longer than {limits.chars} characters")
    budget = budget or Budget(limits)
    names = {name: i for i, name in enumerate(variables)}
    constants = {k: Fraction(v) for k, v in (constants or {}).items()}
    sides = text.split("=")
    if len(sides) > 2:
        raise ExprError("at most one '=' is allowed", text.index("=", text.index("=") + 1) + 1)

    symbols: dict = {}

    def side(part):
        return _Parser(part, names, constants, len(variables), limits, budget, symbols).parse()

    p = side(sides[0])
    if len(sides) == 2:
        offset = len(sides[0]) + 1
        try:
            right = side(sides[1])
        except ExprError as e:
            raise ExprError(str(e), None if e.column is None else e.column + offset,
                            e.symbol) from None
        budget.spend(len(right.terms) * _unit_cost(len(variables), 0, 0), offset)
        p = p - right
    return p


def parse_ideal(text: str, variables, constants: dict | None = None, *,
                source: str = "singular") -> list[Poly]:
    """Parse a comma-separated ideal, by default Singular's ``string(ideal)`` output.

    ``source="singular"`` is for Singular's own output, which is trusted and may
    legitimately exceed the input caps (a Groebner basis's coefficients grow): no
    cap on a literal's digits or on exponents, but the whole text, each
    coefficient and the work are bounded (:data:`SINGULAR_LIMITS`).
    ``source="spec"`` applies the input limits.
    """
    limits = LIMITS[source]
    text = text.strip()
    if not text:
        return []
    if len(text) > limits.chars:
        raise ExprError(f"polynomial text longer than {limits.chars} characters")
    budget = Budget(limits)
    return [parse_polynomial(part, variables, constants, source=source, budget=budget)
            for part in text.split(",")]
