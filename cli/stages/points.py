"""The find_points stage: Decomposition -> Points.

Each zero-dimensional prime's points (primitive element, minimal polynomial,
shape lemma over Q), and a generic point of each positive-dimensional part of
the singular set on sections by coordinate planes at small values, checked for
genericity in points.sing.j2 (two sections where it can; random planes if none).
"""

from __future__ import annotations

import math
import random
from dataclasses import replace
from fractions import Fraction

from mmode.algebra import numberfield as nf
from mmode.stages.context import Context, Stopped
from mmode.errors import ResourceLimit, SingularFailed, StepTimeout
from mmode.stages.records import Decomposition, Located, Orbit, Points
from mmode.algebra.polynomials import Poly, format_poly
from mmode.model.report import Field


def find_points(ctx: Context, dec: Decomposition) -> Points:
    """Each zero-dimensional prime: primitive element, minimal polynomial, coordinates;
    and a generic point of each positive-dimensional part of the singular set, on two
    sections by coordinate planes at small values (dense random planes if none)."""
    parts, isolated = dec.parts, dec.zero_dimensional
    if not isolated and not parts:
        return Points()
    n = len(ctx.names)
    rng = random.Random(7)
    sections = [{"prime": ctx.text(part.ideal), "dimension": part.dimension,
                 "values": section_values(part.dimension),
                 "tries": [random_planes(ctx, rng, part.dimension) for _ in range(4)]}
                for part in parts]
    others = [ctx.text(part.ideal) for part in parts] + [ctx.text(o.ideal) for o in isolated]
    other_parts = list(range(1, len(parts) + 1)) + [0] * len(isolated)
    missed = (["generic points of the positive-dimensional parts of the singular set and "
               "the local analysis there"] if parts else [])
    try:
        v = ctx.run("points.sing.j2", "points",
                    primes=[ctx.text(o.ideal) for o in isolated], sections=sections,
                    modes=[ctx.text(m.ideal) for m in dec.modes] if sections else [],
                    others=others if sections else [], other_parts=other_parts,
                    mode_sections=[], candidates=ctx.text(candidates(n)),
                    small_forms=ctx.text(candidates(n, small=True)))
    except ResourceLimit as e:
        ctx.log.stopped(e)
        raise Stopped(e, None, missed) from None
    found = [(Orbit(prime=o.ideal, sources=o.sources), v[f"prime.{k}.shape"])
             for k, o in enumerate(isolated, start=1)]
    checks = []
    for k, part in enumerate(parts, start=1):
        for orbit, shape in _section_orbits(ctx, v, k, part):
            (checks if orbit.check else found).append((orbit, shape))
    found += checks  # after every part's first point: the ids stay q1, q2, ...
    deadline = ctx.deadline(ctx.options.timeout)
    orbits = []
    try:
        for index, (orbit, text) in enumerate(found, start=1):
            minpoly_t, coords = read_shape(ctx.parse(text, ("T",), step="points"), n)
            scale = nf.integral_scaling(minpoly_t)
            minpoly = tuple(nf.rescale(minpoly_t, scale))
            # T = a / scale
            coordinates = tuple(tuple(c / scale ** k for k, c in enumerate(g)) for g in coords)
            orbits.append(replace(orbit, minpoly=minpoly, coordinates=coordinates,
                                  points=_located(ctx, minpoly, coordinates, index, deadline)))
    except TimeoutError:
        raise Stopped(StepTimeout("points: the real roots", ctx.options.timeout), None,
                      missed) from None
    return Points(tuple(orbits))


def _section_orbits(ctx: Context, v, k: int, part) -> list:
    """The generic point(s) of singular-set part k that points.sing.j2 chose: one or
    two coordinate sections, else one section by random planes; with their shapes."""
    found = v.int(f"section.{k}.count", 0)
    shown = ctx.mechanism.variables
    where = f"a generic point of singular-set part {k} ({'; '.join(part.sources)})"
    sections, planes = [], []
    for j in range(1, max(found, 1) + 1):
        section = ()
        if found:
            indices = [int(i) - 1 for i in v[f"section.{k}.{j}.variables"].split(",") if i]
            values = [int(c) for c in v[f"section.{k}.{j}.values"].split(",")]
            section = tuple(zip(indices, values))
            planes.append(", ".join(f"{shown[i]} = {c}" for i, c in section))
        sections.append((section, v[f"section.{k}.{j}.gens"], v[f"section.{k}.{j}.shape"]))
    if not found:
        routes = ["random hyperplane section (no section by coordinate planes at "
                  "small values was finite, reduced, with as many points as a "
                  "generic fibre, on exactly the modes containing S): the local analysis "
                  "is in all variables"]
    elif found == 1:
        routes = [f"coordinate section {planes[0]} (no second section among the "
                  f"values tried passed the checks: not checked on another)"]
    else:
        routes = [f"coordinate section {planes[0]}; checked on a second section {planes[1]}",
                  f"coordinate section {planes[1]}"]
    return [(Orbit(prime=tuple(ctx.parse(gens, step="points")), sources=(where,),
                   generic_of=k, section=section, route=route, check=j == 2), shape)
            for j, ((section, gens, shape), route) in enumerate(zip(sections, routes),
                                                                 start=1)]


def candidates(n: int, small: bool = False) -> list[Poly]:
    """Linear forms to try as primitive elements: the variables, then mixtures; or
    (small) the variables, then v_i +- v_j, then v_i +- 2 v_j and 2 v_i +- v_j (i < j),
    among which points.sing.j2 takes the one of the smallest field (and its best shift).
    The pairs go by j - i, then i: (1, 2), (2, 3), ..., (n-1, n), (1, 3), ..., so the
    first forms within points.sing.j2's cap (24 tried) pair every variable with its
    neighbour (by i then j, 7 variables reached only the pairs of v1 and v2)."""
    forms = [Poly.var(n, i) for i in range(n)]
    if small:
        pairs = [(i, i + gap) for gap in range(1, n) for i in range(n - gap)]
        for weights in ([(1, 1), (1, -1)], [(1, 2), (1, -2), (2, 1), (2, -1)]):
            forms += [Poly.var(n, i).scale(p) + Poly.var(n, j).scale(q)
                      for i, j in pairs for p, q in weights]
        return forms
    for k in range(2, 8):
        p = Poly(n)
        for i in range(n):
            p = p + Poly.var(n, i).scale(k ** i % 97 + 1)
        forms.append(p)
    return forms


def random_planes(ctx: Context, rng: random.Random, count: int) -> list[str]:
    """count planes with small random integer coefficients, as Singular reads them."""
    n = len(ctx.names)
    planes = [Poly(n, {tuple(int(i == k) for i in range(n)): Fraction(rng.randint(1, 9))
                       for k in range(n)}) + Poly.const(n, rng.randint(-9, 9) or 1)
              for _ in range(count)]
    return ctx.text(planes)



SECTION_VALUES = (0, 1, -1, 2, -2, 3, -3)  # the order coordinate sections try values in
SECTION_TRIES = 60  # value choices tried per part before the random planes


def section_values(d: int) -> list[tuple[int, ...]]:
    """The first SECTION_TRIES choices of d values from SECTION_VALUES, smallest first
    (by the largest value's place in that list, then in order)."""
    out = []
    for top in range(len(SECTION_VALUES)):
        for place in _tuples(d, top + 1):
            if max(place) == top:
                out.append(tuple(SECTION_VALUES[i] for i in place))
                if len(out) == SECTION_TRIES:
                    return out
    return out


def _tuples(d: int, size: int):
    if d == 0:
        yield ()
        return
    for head in range(size):
        for rest in _tuples(d - 1, size):
            yield (head,) + rest



def read_shape(shape: list[Poly], n: int):
    """Split a shape-lemma basis m(T), v_i - g_i(T) into m and the g_i (coefficient lists)."""
    minpoly, coords = None, [None] * n
    for p in shape:
        used = p.variables_used() - {n}
        if not used:
            minpoly = univariate(p, n)
            continue
        (i,) = used
        lead = p.terms[tuple(1 if k == i else 0 for k in range(n + 1))]
        rest = Poly(n + 1, {e: -c / lead for e, c in p.terms.items() if e[i] == 0})
        coords[i] = univariate(rest, n)
    if minpoly is None or any(c is None for c in coords):
        raise SingularFailed("points", "the primitive-element basis is not in shape form")
    return minpoly, coords


def univariate(p: Poly, index: int) -> list[Fraction]:
    out = [Fraction(0)] * (max((e[index] for e in p.terms), default=0) + 1)
    for e, c in p.terms.items():
        out[e[index]] += c
    return out


def poly_in_a(coeffs) -> Poly:
    return Poly(1, {(k,): Fraction(c) for k, c in enumerate(coeffs) if c})



def _located(ctx: Context, minpoly, coordinates, index: int,
             deadline: float | None = None) -> tuple[Located, ...]:
    """The points of orbit ``index`` (numbered from 1): exact and numeric coordinates,
    realness (exact root counts), their field."""
    degree = len(minpoly) - 1
    points = []
    if degree == 1:
        value = -minpoly[0]
        coords = [nf.evaluate(g, value) for g in coordinates]
        field_ = Field(1, None, None, None)
        return (Located(id=f"q{index}", coordinates=tuple(nf._fraction(Fraction(c))
                                                          for c in coords),
                        numeric=tuple(_num(_float(c)) for c in coords), real=True,
                        field=field_),)
    minpoly_text = format_poly(poly_in_a(minpoly), [ctx.generator])
    # degree 2: each radical's sign is known exactly with its root (quadratic_roots);
    # else the real roots are isolated exactly (roots_with_realness)
    roots = ([(root, real) for _, root, real in nf.quadratic_roots(minpoly)]
             if degree == 2 else nf.roots_with_realness(minpoly, deadline))
    for r, (root, real) in enumerate(roots):
        numeric = [nf.evaluate([complex(_float(c)) for c in g], root)
                   for g in coordinates]
        if degree == 2:
            sign = nf.quadratic_roots(minpoly)[r][0]
            exact = [nf.quadratic_value_text(g, minpoly, sign) for g in coordinates]
            root_text = nf.quadratic_root_text(minpoly, sign)
        else:
            exact = [format_poly(poly_in_a(g), [ctx.generator]) for g in coordinates]
            root_text = f"root {r + 1} of {minpoly_text}"
        points.append(Located(
            id=f"q{index}.{r + 1}", coordinates=tuple(exact),
            numeric=tuple(_num(z) for z in numeric), real=real,
            field=Field(degree, minpoly_text, root_text, _num(root), ctx.generator)))
    return tuple(points)


def _float(c) -> float:
    """A coordinate as a float, +-inf past 1e308 (the exact value is reported beside)."""
    try:
        return float(c)
    except OverflowError:
        return math.inf if c > 0 else -math.inf


def _num(z) -> str:
    z = complex(z)
    tiny = 1e-13 * max(1.0, abs(z))  # Aberth's rounding noise, not a value
    z = complex(0.0 if abs(z.real) < tiny else z.real, 0.0 if abs(z.imag) < tiny else z.imag)
    if z.imag == 0:
        return f"{z.real:.12g}"
    if z.real == 0:
        return f"{z.imag:.12g}i"
    return f"{z.real:.12g}{'+' if z.imag >= 0 else '-'}{abs(z.imag):.12g}i"


