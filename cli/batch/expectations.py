"""A spec's ``expected:`` block compared with an analysis' JSON report.

Used by ``mmode check`` and by the project's golden tests alike.  Every key of the
block is compared; each difference is a :class:`Mismatch` (key, expected, got).
Expected coordinates are numbers written as text (``sqrt(3)/2``, ``-I*sqrt(5)/2``,
``2**(1/8)``, ``1.3247``), read by a small whitelist evaluator, never by ``eval`` or
sympy (which would run code from the spec).  Where the expectation is exact (integers,
fractions, ``sqrt`` of rationals, ``I``, integer powers: no decimal point) and the
report's coordinate is too (over Q, or over a quadratic field, written in radicals),
the two are compared exactly, as sums of square roots over Q(i); otherwise (a decimal
expectation, a root of higher degree) numerically, to COORDINATE_TOLERANCE.
"""

from __future__ import annotations

import ast
import cmath
from collections import Counter
from dataclasses import dataclass
from fractions import Fraction

COORDINATE_TOLERANCE = 1e-8
_MAX_COORDINATE_CHARS = 200


@dataclass(frozen=True)
class Mismatch:
    """One expectation the analysis does not meet."""

    key: str
    expected: object
    got: object

    def __str__(self) -> str:
        return f"{self.key}: expected {self.expected!r}, got {self.got!r}"

    def to_json(self) -> dict:
        return {"key": self.key, "expected": self.expected, "got": self.got}


class CoordinateError(ValueError):
    """An expected coordinate that is not a number this evaluator reads."""


def coordinate_value(text: str) -> complex:
    """The complex value of an exact number written as text: integers, decimals,
    + - * / ** ^, parentheses, sqrt(...), I (the imaginary unit)."""
    if not isinstance(text, str) or len(text) > _MAX_COORDINATE_CHARS:
        raise CoordinateError(f"not a short number: {text!r}")
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
    except SyntaxError:
        raise CoordinateError(f"not a number: {text!r}") from None
    return _evaluate(tree.body, text)


def _evaluate(node, text: str) -> complex:
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return complex(node.value)
    if isinstance(node, ast.Name) and node.id == "I":
        return 1j
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _evaluate(node.operand, text)
        return -value if isinstance(node.op, ast.USub) else value
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
            and node.func.id == "sqrt" and len(node.args) == 1 and not node.keywords:
        return cmath.sqrt(_evaluate(node.args[0], text))
    if isinstance(node, ast.BinOp):
        left, right = _evaluate(node.left, text), _evaluate(node.right, text)
        try:
            if isinstance(node.op, ast.Add):
                return left + right
            if isinstance(node.op, ast.Sub):
                return left - right
            if isinstance(node.op, ast.Mult):
                return left * right
            if isinstance(node.op, ast.Div):
                return left / right
            if isinstance(node.op, ast.Pow):
                if abs(right) > 64 or abs(left) > 1e12:
                    raise CoordinateError(f"a power too large in {text!r}")
                return left ** right
        except (ZeroDivisionError, OverflowError):
            raise CoordinateError(f"not a finite number: {text!r}") from None
    raise CoordinateError(f"not a number this reads (integers, decimals, + - * / ^, "
                          f"sqrt, I): {text!r}")


class Radicals:
    """An exact number sum_k c_k*sqrt(k) over squarefree k >= 1, each c_k in Q(i) (a pair
    of Fractions); distinct sqrt(k) are linearly independent over Q(i), so two values are
    equal exactly when their terms are."""

    __slots__ = ("terms",)

    def __init__(self, terms):
        self.terms = {k: c for k, c in terms.items() if c != (0, 0)}

    @classmethod
    def rational(cls, q: Fraction, imaginary: Fraction = Fraction(0)) -> "Radicals":
        return cls({1: (Fraction(q), Fraction(imaginary))})

    @classmethod
    def sqrt(cls, value: "Radicals") -> "Radicals | None":
        """sqrt of a rational (the principal root), else None (not represented)."""
        if not value.terms:
            return value
        if set(value.terms) != {1} or value.terms[1][1] != 0:
            return None
        q = value.terms[1][0]
        n, d = q.numerator * q.denominator, q.denominator  # sqrt(q) = sqrt(n)/d
        square, free = _square_split(abs(n))
        if free is None:
            return None
        c = Fraction(square, d)
        return cls({free: (c, Fraction(0)) if n > 0 else (Fraction(0), c)})

    def __add__(self, other):
        terms = dict(self.terms)
        for k, (a, b) in other.terms.items():
            x, y = terms.get(k, (Fraction(0), Fraction(0)))
            terms[k] = (x + a, y + b)
        return Radicals(terms)

    def __neg__(self):
        return Radicals({k: (-a, -b) for k, (a, b) in self.terms.items()})

    def __sub__(self, other):
        return self + (-other)

    def __mul__(self, other):
        out = Radicals({})
        for k, (a, b) in self.terms.items():
            for m, (c, d) in other.terms.items():
                square, free = _square_split(k * m)
                if free is None:
                    raise _NotExact
                out = out + Radicals({free: (square * (a * c - b * d), square * (a * d + b * c))})
        return out

    def inverse(self):
        if len(self.terms) != 1:
            raise _NotExact  # only c*sqrt(k) is inverted here; the rest goes numeric
        ((k, (a, b)),) = self.terms.items()
        norm = (a * a + b * b) * k  # 1/(c sqrt k) = conj(c) sqrt(k) / (|c|^2 k)
        return Radicals({k: (a / norm, -b / norm)})

    def __eq__(self, other):
        return isinstance(other, Radicals) and self.terms == other.terms

    __hash__ = None


class _NotExact(Exception):
    """The expression leaves what Radicals represents: compare numerically."""


_SQUARE_SPLIT_LIMIT = 10**12


def _square_split(n: int):
    """(s, f) with n = s^2 * f, f squarefree; (None, None) past the trial-division bound
    (then the value is compared numerically)."""
    if n == 0:
        return 0, 1
    if n > _SQUARE_SPLIT_LIMIT:
        return None, None
    square, free, d = 1, 1, 2
    while d * d <= n:
        while n % (d * d) == 0:
            n //= d * d
            square *= d
        if n % d == 0:
            n //= d
            free *= d
        d += 1
    return square, free * n


def exact_value(text: str, imaginary_names=("I",)) -> Radicals | None:
    """The exact value of a number written without a decimal point, or None where it is
    not exact or not a sum of square roots of rationals over Q(i) (then: numeric)."""
    if not isinstance(text, str) or len(text) > _MAX_COORDINATE_CHARS or "." in text:
        return None
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
        return _exact(tree.body, imaginary_names)
    except (SyntaxError, _NotExact, ZeroDivisionError):
        return None


def _exact(node, imaginary_names) -> Radicals:
    if isinstance(node, ast.Constant) and type(node.value) is int:
        return Radicals.rational(Fraction(node.value))
    if isinstance(node, ast.Name) and node.id in imaginary_names:
        return Radicals.rational(Fraction(0), Fraction(1))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _exact(node.operand, imaginary_names)
        return -value if isinstance(node.op, ast.USub) else value
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
            and node.func.id == "sqrt" and len(node.args) == 1 and not node.keywords:
        root = Radicals.sqrt(_exact(node.args[0], imaginary_names))
        if root is None:
            raise _NotExact
        return root
    if isinstance(node, ast.BinOp):
        left, right = _exact(node.left, imaginary_names), _exact(node.right, imaginary_names)
        if isinstance(node.op, ast.Add):
            return left + right
        if isinstance(node.op, ast.Sub):
            return left - right
        if isinstance(node.op, ast.Mult):
            return left * right
        if isinstance(node.op, ast.Div):
            if not right.terms:
                raise ZeroDivisionError
            return left * right.inverse()
        if isinstance(node.op, ast.Pow) and set(right.terms) <= {1} \
                and right.terms.get(1, (0, 0))[1] == 0:
            e = right.terms.get(1, (Fraction(0), 0))[0]
            if e.denominator == 1 and 0 <= e <= 64:
                out = Radicals.rational(Fraction(1))
                for _ in range(int(e)):
                    out = out * left
                return out
    raise _NotExact


def _report_exact(point: dict, k: int) -> Radicals | None:
    """The exact value of a report point's k-th coordinate: over Q, or over a quadratic
    field, where mmode writes it in radicals (i, sqrt); else None."""
    degree = (point.get("field") or {}).get("degree")
    if degree not in (1, 2):
        return None
    return exact_value(point["coordinates"][k], imaginary_names=("i", "I"))


def _same_coordinate(point: dict, k: int, expected: str) -> bool:
    """Exact where both sides are exact, else within COORDINATE_TOLERANCE."""
    want = exact_value(expected)
    if want is not None:
        have = _report_exact(point, k)
        if have is not None:
            return have == want
    return _close(point["numeric"][k], expected)


def _numeric(text: str) -> complex:
    """A report's numeric coordinate ('0.5', '-0.866025403784i', '1+2i')."""
    return complex(text.replace("i", "j")) if "i" in text else complex(float(text))


def _close(numeric: str, expected: str) -> bool:
    return abs(_numeric(numeric) - coordinate_value(expected)) < COORDINATE_TOLERANCE


def _isolated_points(report: dict) -> list[dict]:
    # generic points of singular curves and surfaces are not isolated singular points
    return [p for p in report["singular_points"] if p["generic_point_of"] is None]


_SORTED = ("mode_dimensions", "modes_smooth", "singular_set_dimensions")


def _facts(report: dict) -> dict:
    """The report's value of each top-level expectation key, computed on demand."""
    modes, points = report["modes"], _isolated_points(report)
    return {
        "radical": lambda: report["ideal"].get("radical"),
        "prime": lambda: report["ideal"].get("prime"),
        "modes": lambda: len(modes),
        "mode_dimensions": lambda: sorted(m["dimension"] for m in modes),
        "modes_smooth": lambda: sorted(m["smooth"] for m in modes),
        "singular_points": lambda: len(points),
        "real_motions": lambda: sum(bool(m["real_motion"]) for m in modes),
        "complex_only_modes": lambda: sum(m["real_points"] is False for m in modes),
        "real_rigid_modes": lambda: sum(m["dimension"] == 0 and m["real_points"] is True
                                        for m in modes),
        "singular_set_dimensions": lambda: sorted(s["dimension"]
                                                  for s in report["singular_set"]),
        "real_singular_points": lambda: sum(p["real"] for p in points),
        # operation modes: orbits of the primes under q -> -q (reports before mmode
        # counted them: one per prime)
        "operation_modes": lambda: (None if report.get("operation_modes", modes) is None
                                    else len(report.get("operation_modes", modes))),
    }


def compare(expected: dict, report: dict) -> list[Mismatch]:
    """Every difference between an ``expected:`` block and a JSON report."""
    mismatches = []
    facts = _facts(report)
    for key, want in expected.items():
        if key in ("points", "time_limit", "along"):
            continue
        got = facts[key]()
        if key in _SORTED:
            want = sorted(want)
        if got != want:
            mismatches.append(Mismatch(key, want, got))
    points = _isolated_points(report)
    for k, want in enumerate(expected.get("points", []), start=1):
        mismatches += _compare_point(f"points[{k}]", want, points)
    if "along" in expected:
        mismatches += compare_along(expected["along"], report)
    return mismatches


def compare_along(wanted: list[dict], report: dict) -> list[Mismatch]:
    """The ``along:`` key: one entry per positive-dimensional part of the singular set
    with a generic point (``dimension``, ``modes``: how many contain it, and any of
    ``multiplicity``, ``tangent_cone_components``, ``intersection_multiplicities``,
    ``tangential_pairs``, ``coordinate_section``), matched to the parts in any order."""
    parts = report["singular_set"]
    generic = [p for p in report["singular_points"] if p.get("generic_point_of")]
    seen = {}  # one point per part: conjugates of a generic point say the same
    for p in generic:
        seen.setdefault(p["generic_point_of"], p)
    have = []
    for k, p in sorted(seen.items()):
        cone = [c for c in p["tangent_cone"]["components"] if not c["embedded"]] \
            if p.get("tangent_cone") else []
        ims = p.get("intersection_multiplicities") or []
        have.append({
            "dimension": parts[k - 1]["dimension"], "modes": len(p["modes"]),
            "multiplicity": p["multiplicity"],
            "tangent_cone_components": sorted(c["multiplicity"] for c in cone),
            "intersection_multiplicities": sorted(i["value"] for i in ims
                                                  if i["value"] is not None)
            + [None] * sum(i["value"] is None for i in ims),
            "tangential_pairs": sum(bool(i["tangential"]) for i in ims),
            "coordinate_section": bool(p.get("section_planes"))})
    if len(have) != len(wanted):
        return [Mismatch("along", f"{len(wanted)} parts with a generic point",
                         f"{len(have)} ({have})")]
    out, free = [], list(range(len(have)))
    for k, want in enumerate(wanted, start=1):
        want = {key: sorted(v) if isinstance(v, list) else v for key, v in want.items()}
        match = next((h for h in free
                      if all(have[h].get(key) == v for key, v in want.items())), None)
        if match is None:
            out.append(Mismatch(f"along[{k}]", want, [have[h] for h in free]))
        else:
            free.remove(match)
    return out


def _compare_point(key: str, want: dict, points: list[dict]) -> list[Mismatch]:
    try:
        matches = [p for p in points
                   if len(p["numeric"]) == len(want["coordinates"])
                   and all(_same_coordinate(p, k, c)
                           for k, c in enumerate(want["coordinates"]))]
    except CoordinateError as e:
        return [Mismatch(f"{key}.coordinates", want["coordinates"], f"unreadable: {e}")]
    if len(matches) != 1:
        return [Mismatch(f"{key}.coordinates", want["coordinates"],
                         f"{len(matches)} isolated singular points there")]
    p = matches[0]
    cone = [c for c in p["tangent_cone"]["components"] if not c["embedded"]] \
        if p.get("tangent_cone") else []
    ims = p.get("intersection_multiplicities") or []
    got = {
        "modes": lambda: len(p["modes"]),
        "multiplicity": lambda: p["multiplicity"],
        "tangent_cone_components": lambda: sorted(c["multiplicity"] for c in cone),
        # distinct lines over C of a curve's cone
        "tangent_cone_lines": lambda: sum(c["degree"] for c in cone if c["dimension"] == 1),
        "intersection_multiplicities": lambda: sorted(i["value"] for i in ims
                                                      if i["value"] is not None),
        "tangential_pairs": lambda: sum(bool(i["tangential"]) for i in ims),
    }
    out = []
    for name, value in want.items():
        if name == "coordinates":
            continue
        expected = sorted(value) if isinstance(value, list) else value
        have = got[name]()
        if name == "intersection_multiplicities":
            same = Counter(have) == Counter(expected) and len(ims) == len(expected)
        else:
            same = have == expected
        if not same:
            out.append(Mismatch(f"{key}.{name}", expected, have))
    return out
