"""A spec's ``expected:`` block compared with an analysis' JSON report.

Used by ``mmode check`` and by the project's golden tests alike.  Every key of the
block is compared; each difference is a :class:`Mismatch` (key, expected, got).
Expected coordinates are exact numbers written as text (``sqrt(3)/2``,
``-I*sqrt(5)/2``, ``2**(1/8)``), read by a small whitelist evaluator, never by
``eval`` or sympy (which would run code from the spec).
"""

from __future__ import annotations

import ast
import cmath
from collections import Counter
from dataclasses import dataclass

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
                   and all(_close(n, c) for n, c in zip(p["numeric"], want["coordinates"]))]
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
