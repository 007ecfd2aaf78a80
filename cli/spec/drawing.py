"""What a picture of the mechanism needs: planar joint positions as polynomials.

A ``planar_linkage`` spec gives them by construction (:func:`mmode.spec.linkage.linkage_drawing`);
an equation spec may give a ``drawing:`` block::

    drawing:
      points: {O: [0, 0], A: [c1, s1], B: [x, y]}   # polynomial expressions
      links: [[O, A], [A, B]]                       # drawn as bars
      ground: [O]                                   # fixed pivots
      circles: [[1, r, r], [1, -r, r]]              # fixed circles: centre x, y, radius
      axes: [x, y]                                  # the coordinates of the mode plot

Expressions are parsed by the project's whitelist parser (never evaluated as
code) and re-emitted into the report's JSON as ``mechanism.drawing``; the
figures parse them back the same way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from mmode.algebra.polynomials import Budget, ExprError, Poly, format_poly
from mmode.algebra.expressions import parse_polynomial


@dataclass
class Drawing:
    points: dict[str, tuple[Poly, Poly]] = field(default_factory=dict)
    links: list[tuple[str, str]] = field(default_factory=list)
    ground: list[str] = field(default_factory=list)
    circles: list[tuple[Poly, Poly, Poly]] = field(default_factory=list)
    # prismatic guides: (a point of the line, its direction), each an (x, y) pair
    lines: list[tuple[tuple[Poly, Poly], tuple[Poly, Poly]]] = field(default_factory=list)
    axes: list[str] | None = None


def angle_names(angles) -> list[str]:
    """The name of each angle pair on plots and in ``axes``: theta + the cosine's
    name without its leading c (c1 -> theta1, c_crank -> theta_crank) where that
    is unambiguous, else theta<k> (k-th pair)."""
    wanted = [f"theta{c[1:]}" if c.startswith("c") and len(c) > 1 else None for c, _ in angles]
    unique = [w if w and wanted.count(w) == 1 else None for w in wanted]
    taken = set(filter(None, unique))
    out = []
    for k, name in enumerate(unique, start=1):
        if name is None:
            name = f"theta{k}"
            while name in taken:
                name += "_"
        taken.add(name)
        out.append(name)
    return out


def read_drawing(raw: dict, variables: list[str], parameters: dict, angles, err,
                 base: Drawing | None = None) -> Drawing | None:
    """The parsed ``drawing:`` block (on top of ``base``, a linkage's own drawing);
    each problem goes to ``err(keys, message)``.  None if there is no block."""
    if raw is None:
        return base
    out = Drawing() if base is None else Drawing(dict(base.points), list(base.links),
                                                 list(base.ground), list(base.circles),
                                                 list(base.lines))
    budget = Budget()

    def expression(text, keys) -> Poly | None:
        if text is None:
            return None
        try:
            return parse_polynomial(str(text), variables, parameters, budget=budget)
        except ExprError as e:
            col = f" (column {e.column} of the expression)" if e.column else ""
            err(keys, f"{e}{col}")
        return None

    for name, xy in (raw.get("points") or {}).items():
        if xy is None:
            continue
        pair = [expression(v, ("drawing", "points", name, i)) for i, v in enumerate(xy)]
        if None not in pair:
            out.points[name] = tuple(pair)
    known = set(out.points) | set(raw.get("points") or {})  # a bad point: said once
    for i, link in enumerate(raw.get("links") or []):
        if link is None or None in link:
            continue
        for j, name in enumerate(link):
            if name not in known:
                err(("drawing", "links", i, j), f"'{name}' is not a point of the drawing")
        out.links.append(tuple(link))
    for i, name in enumerate(raw.get("ground") or []):
        if name is None:
            continue
        if name not in known:
            err(("drawing", "ground", i), f"'{name}' is not a point of the drawing")
        elif name not in out.ground:
            out.ground.append(name)
    for i, circle in enumerate(raw.get("circles") or []):
        if circle is None:
            continue
        values = [expression(v, ("drawing", "circles", i, j)) for j, v in enumerate(circle)]
        if None in values:
            continue
        if any(p.constant_value() is None for p in values):
            err(("drawing", "circles", i), "a circle is fixed: its centre and radius are "
                                           "numbers or parameters, not variables")
            continue
        out.circles.append(tuple(values))
    axes = raw.get("axes")
    if axes is not None and None not in axes:
        names = set(variables) | set(angle_names(angles))
        for i, axis in enumerate(axes):
            if axis not in names:
                err(("drawing", "axes", i), f"'{axis}' is neither a variable nor an angle "
                                            f"({', '.join(angle_names(angles)) or 'none declared'})")
        out.axes = list(axes)
    return out


def drawing_json(drawing: Drawing | None, variables: list[str]) -> dict | None:
    """``mechanism.drawing`` of the report: expressions re-emitted as text."""
    if drawing is None:
        return None

    def text(p: Poly) -> str:
        return format_poly(p, variables)

    return {"points": {name: [text(x), text(y)] for name, (x, y) in drawing.points.items()},
            "links": [list(link) for link in drawing.links],
            "ground": list(drawing.ground),
            "circles": [[text(p) for p in circle] for circle in drawing.circles],
            "lines": [{"through": [text(x), text(y)], "direction": [text(dx), text(dy)]}
                      for (x, y), (dx, dy) in drawing.lines],
            "axes": drawing.axes}


def mechanism_json(mechanism) -> dict:
    """What the report's ``mechanism`` needs for pictures: ``angles`` and ``drawing``."""
    return {"angles": [list(pair) for pair in mechanism.angles],
            "drawing": drawing_json(getattr(mechanism, "drawing", None), mechanism.variables)}


def parse_expression(text: str, variables: list[str]) -> Poly:
    """An expression of a report's drawing back into a polynomial (the whitelist
    parser: a report is data, never code)."""
    return parse_polynomial(str(text), variables, source="spec")
