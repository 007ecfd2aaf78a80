"""Real sample points of the 1- and 2-dimensional modes: what the mode plots draw.

Not a grid: each sample is a real point of an exact section of the mode by planes
(an angle theta = t, i.e. the line s*cos t - c*sin t = 0 of its (c, s) plane, or a
coordinate v = t), solved in Singular (shape basis), its real roots counted
exactly and found numerically, then refined by Newton's method on the mode's
generators.  Sections are also taken close to every real singular point, on both
sides and along every coordinate, so that each branch through it shows.  A picture,
not a result: the stage is bounded on its own and a limit keeps what was found.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass
from fractions import Fraction

from mmode.algebra import numeric
from mmode.errors import ResourceLimit, SingularFailed
from mmode.stages.points import candidates, read_shape
from mmode.algebra.polynomials import Poly

SAMPLE_SECONDS = 60.0  # like the real-points certificate: min(--timeout, this)
MAX_SAMPLES = 400  # per mode
NEAR_SHARE = 0.4  # of MAX_SAMPLES at most for the points close to singular points
CURVE_SECTIONS = 120  # sections along a curve, shared by its coordinates
MIN_STEPS = 16  # sections per coordinate at least (angle: half a turn)
SURFACE_STEPS = 14  # per side of the sections of a surface by a pair of planes
NEAR_ANGLES = (0.2, 0.05, 0.01)  # radians either side of a singular point
NEAR_FRACTIONS = (0.1, 0.03, 0.01)  # of a coordinate's range, either side


@dataclass(frozen=True)
class Coordinate:
    """What a plane fixes: an angle (indices of c and s) or one variable."""

    c: int
    s: int | None = None  # None: the variable c itself

    def value(self, point) -> float:
        if self.s is None:
            return point[self.c]
        return math.atan2(point[self.s], point[self.c])

    def plane(self, n: int, t: float) -> Poly:
        """The plane that fixes this coordinate at (a rational near) t."""
        if self.s is None:
            return Poly.var(n, self.c) - Poly.const(n, Fraction(t).limit_denominator(500))
        # theta = t or t + pi: s*(1 - u^2) - c*2u = 0 with u = tan(t/2) rational
        t = (t + math.pi / 2) % math.pi - math.pi / 2  # in [-pi/2, pi/2): |u| <= 1
        u = Fraction(math.tan(t / 2)).limit_denominator(100)
        return Poly.var(n, self.s).scale(1 - u * u) - Poly.var(n, self.c).scale(2 * u)


@dataclass(frozen=True)
class ModeToSample:
    dimension: int
    real_motion: bool | None
    real_points: bool | None


@dataclass(frozen=True)
class SampleInput:
    """What sampling reads of the analysis: the modes' dimensions, realness and
    ideals, and the real singular points (numeric coordinates, the modes through
    them); and the context it runs Singular through."""

    ctx: object  # context.Context
    modes: tuple  # ModeToSample, in mode order
    mode_ideals: tuple
    singular_points: tuple = ()  # (numeric coordinates as text, modes through it, real)

    names = property(lambda self: self.ctx.names)
    mechanism = property(lambda self: self.ctx.mechanism)
    options = property(lambda self: self.ctx.options)
    run = property(lambda self: self.ctx.run)
    deadline = property(lambda self: self.ctx.deadline)
    parse = property(lambda self: self.ctx.parse)
    text = property(lambda self: self.ctx.text)


def sample_real_modes(a: SampleInput) -> dict:
    """Real sample points (at most MAX_SAMPLES) of every real curve and surface mode,
    {mode index: points}, in the user's variable order."""
    todo = [k for k, m in enumerate(a.modes) if m.dimension in (1, 2)
            and m.real_motion is not False and m.real_points is not False]
    if not todo:
        return {}
    deadline = a.deadline(min(a.options.timeout, SAMPLE_SECONDS))
    coordinates = _coordinates(a)
    singular = _real_singular_points(a)
    found: dict[int, tuple[list, list]] = {k: ([], []) for k in todo}  # near, along
    # First pass: angles (bounded), points close to singular points, coarse values of
    # the other coordinates and, on surfaces, which pairs of planes cut finitely.
    plans = {k: _first_plan(a, k, coordinates, singular) for k in todo}
    values = _run(a, plans, deadline, "sample")
    _collect(a, plans, values, found, deadline)
    # Second pass: the other coordinates over the range the first pass saw.
    plans = {k: _second_plan(a, k, coordinates, singular, found[k], values, plans[k])
             for k in todo}
    plans = {k: p for k, p in plans.items() if p["sections"]}
    if plans and time.monotonic() < deadline:
        _collect(a, plans, _run(a, plans, deadline, "sample2"), found, deadline)
    return {k: _choose(*found[k]) for k in todo}


def _coordinates(a: SampleInput) -> list[Coordinate]:
    """The declared angles, then every variable in no angle."""
    index = {v: i for i, v in enumerate(a.mechanism.variables)}
    out, used = [], set()
    for c, s in a.mechanism.angles:
        out.append(Coordinate(index[c], index[s]))
        used |= {index[c], index[s]}
    return out + [Coordinate(i) for i in range(len(a.names)) if i not in used]


def _real_singular_points(a: SampleInput) -> list[tuple[list[float], set[int]]]:
    """(numeric coordinates, ids of the modes through it; empty: not known)."""
    out = []
    for numeric_, modes, real in a.singular_points:
        if real:
            try:
                out.append(([float(x) for x in numeric_], set(modes)))
            except ValueError:
                continue  # inf, or a number past the floats
    return out


def _on_mode(a: SampleInput, k: int, singular):
    """The real singular points on mode k (all of them where the local analysis did
    not say which modes pass: a section that misses costs little)."""
    return [q for q, modes in singular if not modes or k + 1 in modes]


def _spread(count: int) -> list[float]:
    """count fractions in (0, 1), coarse to fine: any first part is evenly spread.
    Offset from the rational values (0, 1/2) where singular points like to sit."""
    bits = max(1, (count - 1).bit_length())
    order = sorted(range(count), key=lambda i: int(f"{i:0{bits}b}"[::-1], 2))
    return [(i + 0.4142) / count for i in order]


def _near_values(coordinate: Coordinate, q: list[float], width: float) -> list[float]:
    centre = coordinate.value(q)
    steps = NEAR_ANGLES if coordinate.s is not None else [f * width for f in NEAR_FRACTIONS]
    return [centre + sign * d for d in steps for sign in (1, -1)]


def _first_plan(a: SampleInput, k: int, coordinates, singular) -> dict:
    n, mode = len(a.names), a.modes[k]
    near, along, probes = [], [], []
    points = _on_mode(a, k, singular)
    if mode.dimension == 1:
        for q in points:
            for coordinate in coordinates:
                width = 2.0 if coordinate.s is None else math.pi
                near += [[coordinate.plane(n, t)] for t in _near_values(coordinate, q, width)]
        angles = [c for c in coordinates if c.s is not None]
        others = [c for c in coordinates if c.s is None]
        steps = _steps(len(coordinates))
        along = _round_robin(
            [[[c.plane(n, -math.pi / 2 + math.pi * f)] for f in _spread(steps)]
             for c in angles] +
            [[[c.plane(n, t)] for t in _coarse()] for c in others])
    else:
        pairs = [(i, j) for i in range(len(coordinates)) for j in range(i + 1, len(coordinates))]
        pairs = pairs[:15]
        probes = [[coordinates[i].plane(n, 0.3131), coordinates[j].plane(n, -0.2718)]
                  for i, j in pairs]
    return {"near": near, "sections": near + along, "probes": probes,
            "pairs": pairs if mode.dimension == 2 else []}


def _steps(coordinates: int) -> int:
    return max(MIN_STEPS, CURVE_SECTIONS // max(1, coordinates))


def _coarse() -> list[float]:
    """Values of an unbounded coordinate, from small to large, to find its range."""
    return [0.0123] + [sign * x for x in (0.31, 1.07, 3.3, 9.7, 31.0) for sign in (1, -1)]


def _round_robin(lists):
    """The lists' items taking turns (first of each, then second of each, ...)."""
    longest = max((len(x) for x in lists), default=0)
    return [x[i] for i in range(longest) for x in lists if i < len(x)]


def _second_plan(a: SampleInput, k: int, coordinates, singular, found, values, first) -> dict:
    n, mode = len(a.names), a.modes[k]
    near, sections = [], []
    points = _on_mode(a, k, singular)
    seen = [p for group in found for p in group] + points
    if mode.dimension == 1:
        for c in coordinates:
            if c.s is not None or not seen or len(found[1]) >= MAX_SAMPLES // 2:
                continue
            lo, hi = _range(c, seen)
            sections.append([[c.plane(n, lo + (hi - lo) * f)]
                             for f in _spread(_steps(len(coordinates)))])
        return {"near": [], "sections": _round_robin(sections), "probes": []}
    finite = [pair for p, pair in enumerate(first["pairs"], start=1)
              if values.get(f"probe.{first['index']}.{p}") == "0"][:2]
    for i, j in finite:
        ci, cj = coordinates[i], coordinates[j]
        ri = _range(ci, seen) if ci.s is None else (-math.pi, math.pi)
        rj = _range(cj, seen) if cj.s is None else (-math.pi, math.pi)
        # an angle plane fixes theta mod pi: half a turn covers the whole turn
        ri = (-math.pi / 2, math.pi / 2) if ci.s is not None else ri
        rj = (-math.pi / 2, math.pi / 2) if cj.s is not None else rj
        grid = [(fi, fj) for fi in _spread(SURFACE_STEPS) for fj in _spread(SURFACE_STEPS)]
        sections.append([[ci.plane(n, ri[0] + (ri[1] - ri[0]) * fi),
                          cj.plane(n, rj[0] + (rj[1] - rj[0]) * fj)] for fi, fj in grid])
        for q in points:
            wi, wj = ri[1] - ri[0], rj[1] - rj[0]
            near += [[ci.plane(n, ti), cj.plane(n, tj)]
                     for ti in _near_values(ci, q, wi)[:4] for tj in _near_values(cj, q, wj)[:4]]
    return {"near": near, "sections": near + _round_robin(sections), "probes": []}


def _range(c: Coordinate, points) -> tuple[float, float]:
    """The values a variable takes on the points seen, widened a little (and at
    least to a width of 2, if it took one value only: a coarse guess)."""
    if not points:
        return (-3.0, 3.0)
    values = [c.value(p) for p in points]
    lo, hi = min(values), max(values)
    pad = max(0.05 * (hi - lo), 1e-3)
    return (lo - pad, hi + pad) if hi > lo else (lo - 1.0, hi + 1.0)


def _run(a: SampleInput, plans: dict, deadline: float, label: str) -> dict:
    """One Singular run for all the modes' sections, within what is left of the
    stage's time; a limit or a failure keeps whatever was printed."""
    modes, turns = [], []
    for m, (k, plan) in enumerate(plans.items(), start=1):
        plan["index"] = m
        modes.append({"prime": a.text(a.mode_ideals[k]),
                      "probes": [a.text(planes) for planes in plan["probes"]]})
        turns.append([(m, s, a.text(planes))
                      for s, planes in enumerate(plan["sections"], start=1)])
    sections = _round_robin(turns)
    left = deadline - time.monotonic()
    if left <= 0.5:
        return {}
    try:
        return a.run("sample.sing.j2", label, timeout=left, modes=modes, sections=sections,
                     candidates=a.text(candidates(len(a.names))))
    except ResourceLimit as e:  # a picture: what was found is kept, nothing is missing
        a.ctx.log.stopped(e)
        return e.values
    except SingularFailed:
        return {}


def _collect(a: SampleInput, plans: dict, values: dict, found: dict, deadline: float) -> None:
    """The real points of every solved section, refined, into found[k] (near, along)."""
    n = len(a.names)
    seen = {k: {tuple(round(v, 7) for v in p) for group in found[k] for p in group}
            for k in plans}
    for k, plan in plans.items():
        system = numeric.System(a.mode_ideals[k], n)
        near_count = len(plan["near"])
        for s in range(1, len(plan["sections"]) + 1):
            if s > near_count and len(found[k][1]) >= MAX_SAMPLES:
                break  # the sections come coarse to fine: enough of them is an even spread
            text = values.get(f"s.{plan['index']}.{s}")
            if text is None:
                continue
            if time.monotonic() > deadline:
                return
            try:
                minpoly, coords = _shape(a, text, n)
                roots = numeric.real_roots(minpoly, deadline) if numeric.squarefree(minpoly) else []
            except (SingularFailed, TimeoutError, OverflowError, ZeroDivisionError):
                continue
            for root in roots:
                point = system.refine([numeric.evaluate(g, root) for g in coords])
                key = point and tuple(round(v, 7) for v in point)
                if point is not None and key not in seen[k]:
                    seen[k].add(key)  # dependent planes cut the same points
                    found[k][0 if s <= near_count else 1].append(point)


_TERM = re.compile(r"([+-]?)(?:(\d+)(?:/(\d+))?\*?)?(?:(v)(\d+)|(T)(?:\^(\d+))?)?")


def _shape(a: SampleInput, text: str, n: int):
    """(m(T), [g_i(T)]) of a shape basis m(T), c*v_i - c*g_i(T) as Singular prints it.
    Its coefficients run to hundreds of digits: a reader of this one form is ten
    times faster than the general parser, which is the fallback for anything else."""
    # the points stage's reader of the same bases, for any other form
    minpoly, coords = None, [None] * n
    for part in text.split(","):
        terms, position = [], 0
        while position < len(part):
            m = _TERM.match(part, position)
            if not m or m.end() == position or (m.group(2) is None and m.group(4) is None
                                                and m.group(6) is None):
                return read_shape(a.parse(text, ("T",)), n)
            sign, num, den, v, i, t, power = m.groups()
            c = Fraction(int(num or 1), int(den or 1)) * (-1 if sign == "-" else 1)
            terms.append((c, int(i) - 1 if v else None, int(power or 1) if t else 0))
            position = m.end()
        linear = [(c, i) for c, i, _ in terms if i is not None]
        g = [Fraction(0)] * (max(k for _, i, k in terms if i is None) + 1 if
                             any(i is None for _, i, _ in terms) else 1)
        for c, i, k in terms:
            if i is None:
                g[k] += c
        if not linear:
            minpoly = g
        elif len(linear) == 1 and 0 <= linear[0][1] < n:
            (c, i), = linear
            # floats are all the coordinates need (Newton polishes them); exact
            # quotients of these integers would cost more than the rest together
            coords[i] = [(-x.numerator * c.denominator) / (x.denominator * c.numerator)
                         for x in g]
        else:
            return read_shape(a.parse(text, ("T",)), n)
    if minpoly is None or any(c is None for c in coords):
        raise SingularFailed("sample", "the primitive-element basis is not in shape form")
    return minpoly, coords


def _choose(near: list, along: list) -> list[list[float]]:
    """At most MAX_SAMPLES distinct points: those close to singular points (up to
    their share), then the others in the order found (coarse to fine)."""
    out, seen = [], set()

    def take(points, limit):
        for p in points:
            if len(out) >= limit:
                return
            key = tuple(round(v, 7) for v in p)
            if key not in seen:
                seen.add(key)
                out.append(p)

    take(_thin(near, int(MAX_SAMPLES * NEAR_SHARE)), MAX_SAMPLES)
    take(along, MAX_SAMPLES)
    return out


def _thin(points: list, limit: int) -> list:
    if len(points) <= limit:
        return points
    step = len(points) / limit
    return [points[int(i * step)] for i in range(limit)]
