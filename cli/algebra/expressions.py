"""The whitelist parser of polynomial expressions (spec equations, and the polynomials
Singular prints back): recursive descent over a token whitelist, every term operation
paid for from a :class:`~mmode.algebra.polynomials.Budget` before it is done."""

from __future__ import annotations

import operator
import re
from fractions import Fraction

from mmode.algebra.polynomials import (LIMITS, MAX_DEPTH, Budget, ExprError, Limits, Poly,
                                      coefficient_bits, exact_rational, max_bits, unit_cost)

_TOKEN = re.compile(r"[ \t\r\n]*(?:(?P<num>[0-9]+(?:\.[0-9]+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
                    r"|(?P<op>\*\*|[-+*/^()]))")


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
        out, bits, cap = dict(p.terms), max_bits(p), self.limits.coefficient_bits
        while self.at_op(("+", "-")):
            _, op, col = self.take()
            q = self.term(depth)
            self.budget.spend(len(q.terms) * unit_cost(self.nvars, bits, max_bits(q)), col)
            for e, c in q.terms.items():
                value = out.get(e, 0) + c if op == "+" else out.get(e, 0) - c
                size = coefficient_bits(value)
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
            self.budget.spend(len(p.terms) * unit_cost(self.nvars, max_bits(p),
                                                         coefficient_bits(factor)), col)
            p = self.checked(p.scale(factor), col)
        return p

    def unary(self, depth):
        negative, col = False, self.peek()[2]
        while self.at_op(("+", "-")):
            negative ^= self.take()[1] == "-"
        p = self.power(depth)
        if negative:
            self.budget.spend(len(p.terms) * unit_cost(self.nvars, 0, 0), col)
            return -p
        return p

    def check_degree(self, degree, col):
        if self.limits.degree is not None and degree > self.limits.degree:
            raise ExprError(f"total degree above {self.limits.degree}", col)

    def checked(self, p, col):
        if self.limits.terms is not None and len(p.terms) > self.limits.terms:
            raise ExprError(f"polynomial too large (more than {self.limits.terms} terms)", col)
        if max_bits(p) > self.limits.coefficient_bits:
            raise ExprError("a coefficient is too large", col)
        return p

    def product(self, p, q, col):
        """p * q, paid for first: the work is known before it is done."""
        if len(p.terms) == 1 == len(q.terms):  # monomials: most of Singular's output
            (e1, c1), = p.terms.items()
            (e2, c2), = q.terms.items()
            self.budget.spend(unit_cost(self.nvars, coefficient_bits(c1),
                                         coefficient_bits(c2)), col)
            e = tuple(map(operator.add, e1, e2))
            self.check_degree(sum(e), col)
            return self.checked(Poly(self.nvars, {e: c1 * c2}), col)
        self.check_degree(p.degree() + q.degree(), col)
        self.budget.spend(len(p.terms) * len(q.terms)
                          * unit_cost(self.nvars, max_bits(p), max_bits(q)), col)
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
        if max_bits(base) * k > self.limits.coefficient_bits:
            raise ExprError("a coefficient is too large", col)
        if len(base.terms) == 1:  # a monomial: no squaring needed
            self.budget.spend(unit_cost(self.nvars, max_bits(base), max_bits(base)), col)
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
        budget.spend(len(right.terms) * unit_cost(len(variables), 0, 0), offset)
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
