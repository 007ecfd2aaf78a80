"""Values derived from a report's records rather than stored in them: the joint angles,
the numeric coordinates as numbers, the real lines of a tangent cone, the variables a
mode fixes, the mode-transition graph.  ``document.to_json`` writes them into
the JSON, and reading a report back recomputes them."""

from __future__ import annotations

import math
from fractions import Fraction
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from mmode.model.report import Report, SingularPoint


def angle_name(pair) -> str:
    """theta with the suffix the pair shares (c_crank, s_crank: theta_crank; c1, s1:
    theta1), else theta(c, s)."""
    c, s = pair
    if len(c) > 1 and c[1:] == s[1:]:
        return "θ" + c[1:]
    return f"θ({c}, {s})"


def numeric_value(text: str) -> list:
    """[re, im] of a numeric coordinate as the report writes it ('0.5', '-2i',
    '1.5-0.25i', 'inf'); a value past the floats is null."""
    text = text.strip()
    if text.endswith("i"):
        body = text[:-1]
        split = max(body.rfind("+", 1), body.rfind("-", 1))
        while split > 0 and body[split - 1] in "eE":  # an exponent's sign
            split = max(body.rfind("+", 1, split - 1), body.rfind("-", 1, split - 1))
        re_text, im_text = (body[:split], body[split:]) if split > 0 else ("0", body)
        if im_text in ("", "+", "-"):
            im_text += "1"
    else:
        re_text, im_text = text, "0"
    values = [float(re_text), float(im_text)]
    return [v if math.isfinite(v) else None for v in values]


def joint_angles(report: Report, point: SingularPoint) -> list[dict]:
    """Per declared angle: its name and atan2(s, c) in degrees at a real point (null at
    a complex one, where there is no real angle)."""
    out = []
    for c, s in report.angles:
        z_c = numeric_value(point.numeric[report.variables.index(c)])
        z_s = numeric_value(point.numeric[report.variables.index(s)])
        real = point.real and None not in z_c + z_s
        degrees = round(math.degrees(math.atan2(z_s[0], z_c[0])), 6) if real else None
        out.append({"angle": angle_name((c, s)), "cos": c, "sin": s,
                    "degrees": 0.0 if degrees == 0 else degrees})
    return out


def real_lines(component: dict, variables, field_degree: int, point_real: bool):
    """How many of a 1-dimensional tangent-cone component's lines over C are real, or
    None where that is not read off here (a component over Q(a) of degree > 1, one of
    higher dimension, an embedded one).  A prime of degree k over Q is, after its linear
    generators, an irreducible binary form of degree k: its real roots are counted
    exactly (Sturm)."""
    if component["dimension"] != 1 or component["embedded"] or not component["degree"]:
        return None
    if component["degree"] == 1:
        return 1 if point_real else None  # a line over the point's own field
    if field_degree != 1:
        return None
    from mmode.algebra.numberfield import real_root_count
    from mmode.algebra.polynomials import ExprError
    from mmode.algebra.expressions import parse_polynomial
    try:
        polys = [parse_polynomial(g, variables, source="singular")
                 for g in component["generators"]]
    except ExprError:
        return None
    form = _binary_form(polys, len(variables))
    if form is None or form.degree() != component["degree"]:
        return None
    (u, _), k = sorted(form.variables_used()), component["degree"]
    # f(t, 1): the lines through (t, 1); v = 0 is one more line when f(1, 0) = 0.
    coeffs = [Fraction(0)] * (k + 1)
    for e, c in form.terms.items():
        coeffs[e[u]] += c
    at_infinity = 1 if coeffs[k] == 0 else 0
    return real_root_count(coeffs) + at_infinity


def _binary_form(polys, n: int):
    """The form in two variables left of a homogeneous prime after its linear
    generators are solved for their pivots, or None."""
    from mmode.algebra.polynomials import Poly
    linear = [p for p in polys if p.degree() == 1 and not p.constant_value()]
    pivots: dict[int, Poly] = {}  # variable -> the linear form it equals
    for p in linear:
        p = _substitute(p, pivots, n)
        if p.is_zero():
            continue
        var = min(p.variables_used())
        c = next(c for e, c in p.terms.items() if e[var] == 1)
        value = (Poly.var(n, var) - p.scale(1 / c))
        pivots = {k: _substitute(f, {var: value}, n) for k, f in pivots.items()}
        pivots[var] = value
    rest = [f for f in (_substitute(p, pivots, n) for p in polys if p.degree() > 1)
            if not f.is_zero()]
    if not rest:
        return None
    form = min(rest, key=Poly.degree)
    return form if len(form.variables_used()) == 2 else None


def _substitute(p, values: dict, n: int):
    """p with each variable in ``values`` replaced by its Poly."""
    from mmode.algebra.polynomials import Poly
    out = Poly(n)
    for e, c in p.terms.items():
        term = Poly.const(n, c)
        rest = list(e)
        for var, value in values.items():
            if e[var]:
                term = term * value ** e[var]
                rest[var] = 0
        monomial = Poly(n, {tuple(rest): Fraction(1)})
        out = out + term * monomial
    return out


def constant_values(generators, variables) -> dict:
    """The variables a mode's generators fix to a rational value (a generator
    a*v + b), by name."""
    from mmode.algebra.polynomials import ExprError
    from mmode.algebra.expressions import parse_polynomial
    values = {}
    for g in generators:
        try:
            p = parse_polynomial(g, variables, source="singular")
        except ExprError:
            continue
        used = p.variables_used()
        if p.degree() == 1 and len(used) == 1:
            (v,) = used
            coefficient = next(c for e, c in p.terms.items() if e[v] == 1)
            values[variables[v]] = -p.terms.get((0,) * len(variables), Fraction(0)) / coefficient
    return values


def transition_graph(report: Report) -> dict:
    """Modes as nodes, the points and singular-set parts where two meet as edges, with
    the intersection multiplicity and whether the meeting is tangential."""
    nodes = [{"id": f"V{m.id}", "dof": m.dimension, "real_motion": m.real_motion}
             for m in report.modes]
    edges, seen = [], set()

    def add(pair, at, im, real):
        key = (tuple(pair), at)
        if key in seen:
            return
        seen.add(key)
        # real: whether the meeting point is a real configuration (None along a part)
        edges.append({"modes": [f"V{pair[0]}", f"V{pair[1]}"], "at": at,
                      "value": im.value if im else None,
                      "tangential": im.tangential if im else None, "real": real})

    generic = {p.generic_point_of: p for p in report.singular_points if p.generic_point_of}
    for k, part in enumerate(report.singular_set, start=1):
        point = generic.get(k)
        found = {tuple(im.modes): im for im in point.intersection_multiplicities} if point else {}
        pairs = list(found) + [tuple(pair) for pair in part.meetings]
        for pair in pairs:
            add(pair, f"S{k}", found.get(pair), None)
    for p in report.singular_points:
        if p.generic_point_of:
            continue
        found = {tuple(im.modes): im for im in p.intersection_multiplicities}
        pairs = list(found) + [(a, b) for i, a in enumerate(p.modes) for b in p.modes[i + 1:]]
        for pair in pairs:
            add(pair, p.id, found.get(tuple(pair)), p.real)
    return {"nodes": nodes, "edges": edges}
