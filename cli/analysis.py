"""The analysis pipeline: an ordered list of plain stages over one state object.

decompose -> find_points -> analyse_points -> certify_real_motions ->
certify_real_points.  Each stage
renders a template, runs Singular (a portfolio of decompositions raced in
parallel; the Galois orbits of points in at most one run per core, concurrently)
and parses the marked results.  A stage that times out leaves what earlier stages
found, and ``not_computed`` says what it did not reach.
"""

from __future__ import annotations

import math
import random
import re
import shlex
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from . import __version__
from . import local
from . import numberfield as nf
from .errors import MmodeError, ResourceLimit, SingularFailed, SpecError, StepTimeout
from .polynomials import ExprError, Poly, format_poly, parse_ideal, to_singular
from .render import render_script
from .drawing import mechanism_json
from .results import Component, Field, Mode, Report, SingularPoint, SingularSetPart
from .singular import LIVE, RunResult, Runner, Singular, command, cpu_count, version_text
from .spec import Mechanism

PORTFOLIO = ("minAssChar", "minAssGTZ")  # raced by --decomposition auto (with minAssSplit)
REAL_POINTS_SECONDS = 60.0  # the bound of the real-points certificate's own run
CONFIRM_SECONDS = 60.0  # the bound of the exact confirmation of a modular value


@dataclass
class Options:
    singular: Singular
    algorithm: str = "auto"
    timeout: float = 300.0
    keep_dir: Path | None = None
    progress: Callable[[str], None] | None = None  # one line per step, for a person waiting
    multiplicity: str = "auto"  # "delta-adic" or "modular": that route everywhere (cross-checks)
    pictures: bool = False  # sample the modes' real points for the plots (a stage of its own)
    runner: Runner = LIVE  # how Singular runs: live, or a replay of recorded output (tests)


@dataclass
class Orbit:
    """A zero-dimensional prime over Q: its points are v_i = g_i(a), minpoly(a) = 0."""

    prime: list[Poly]
    sources: list[str]
    minpoly: list[Fraction] = field(default_factory=list)  # monic, integral, in a
    coordinates: list[list[Fraction]] = field(default_factory=list)
    points: list[SingularPoint] = field(default_factory=list)
    generic_of: int | None = None  # a generic point of this singular-set part
    # The coordinate planes v_k = c through a generic point, [(k, c)]: its local
    # analysis is within that section (empty: an isolated point, or random planes).
    section: list = field(default_factory=list)
    route: str = ""  # how the generic point was chosen, for the report
    check: bool = False  # the second section of its part: compared, then dropped


@dataclass
class Analysis:
    """The state every stage receives and returns."""

    mechanism: Mechanism
    options: Options
    status: str = "ok"
    message: str | None = None
    ideal: dict = field(default_factory=dict)
    radical: list[Poly] = field(default_factory=list)
    mode_ideals: list[list[Poly]] = field(default_factory=list)
    mode_singular_ideals: list[list[list[Poly]]] = field(default_factory=list)
    modes: list[Mode] = field(default_factory=list)
    singular_set: list[SingularSetPart] = field(default_factory=list)
    orbits: list[Orbit] = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    step_counter: int = 0
    algorithm_used: str = ""
    stage_seconds: dict = field(default_factory=dict)
    # What a run stopped by the time limit did not reach, so that the report never
    # shows "do not meet" or a complete singular locus where nothing was computed.
    not_computed: list[str] = field(default_factory=list)
    singular_version: str = ""  # as the first run printed it
    singular_locus_routes: dict = field(default_factory=dict)  # mode id -> "input" | "elimpart"

    @property
    def names(self) -> list[str]:
        return [f"v{i + 1}" for i in range(len(self.mechanism.variables))]

    def next_step(self, label: str) -> str:
        self.step_counter += 1
        return f"{self.step_counter:02d}-{label}"

    def script(self, template: str, step: str, **context) -> str:
        rerun = shlex.join(command(self.options.singular, f"{step}.sing"))
        return render_script(template, step=step, mmode_version=__version__, rerun=rerun,
                             names=self.names, **context)

    def run(self, template: str, label: str, timeout: float | None = None,
            **context) -> dict[str, str]:
        step = self.next_step(label)
        result = self.options.runner.run(self.options.singular,
                                         self.script(template, step, **context),
                                         step=step, timeout=timeout or self.options.timeout,
                                         keep_dir=self.options.keep_dir)
        return self.record(result)

    def record(self, result: RunResult) -> dict[str, str]:
        self.timings[result.step] = round(result.seconds, 3)
        self.note_values(result.values)
        return result.values

    def note_values(self, values: dict) -> None:
        """The Singular version and the stage times a run printed (finished or not)."""
        version = values.get("singular.version")
        if version and version.isdigit() and not self.singular_version:
            self.singular_version = version_text(int(version))
        for key, value in values.items():
            # Singular's rtimer, in ms; p1.time.* and so on: one point of several
            name = re.sub(r"^(p\d+\.)?time\.", "", key)
            if name != key and value.isdigit():
                self.stage_seconds[name] = self.stage_seconds.get(name, 0) + int(value) / 1000

    def parse(self, text: str, extra: tuple[str, ...] = ()) -> list[Poly]:
        if text.strip() == "0":
            return []
        try:
            return parse_ideal(text, self.names + list(extra), source="singular")
        except ExprError as e:
            raise SingularFailed("parse", f"unreadable polynomial in Singular's output: {e}") \
                from None

    def deadline(self, seconds: float) -> float:
        """When Python work begun now must stop: ``seconds`` from now, or the whole
        analysis' --max-time if that comes first."""
        end = time.monotonic() + seconds
        limit = self.options.singular.deadline
        return end if limit is None else min(end, limit)

    @property
    def generator(self) -> str:
        """The name number fields are written in: ``a``, unless a variable has that
        name (then ``6*s2 - a*a`` could not be told apart): then the first of alpha,
        a0, a1, ... that none has."""
        taken = set(self.mechanism.variables)
        candidates = ["a", "alpha"] + [f"a{k}" for k in range(len(taken) + 1)]
        return next(c for c in candidates if c not in taken)

    def show(self, polys: list[Poly], extra: tuple[str, ...] = ()) -> list[str]:
        # Singular's parameter is always a; the reader sees self.generator
        shown = [self.generator if e == "a" else e for e in extra]
        return [format_poly(p, self.mechanism.variables + shown, params=len(extra))
                for p in polys]


def _int(values, key, default=None):
    try:
        return int(values[key])
    except (KeyError, ValueError):
        if default is not None:
            return default
        raise SingularFailed("parse", f"missing or bad result '{key}'") from None


def decompose(a: Analysis) -> Analysis:
    """Motion modes, radicality, singular loci of modes, where modes meet.

    On a time limit, the modes already printed are kept (smoothness and the
    rest may then be unknown) and the timeout goes on to stop the pipeline."""
    try:
        return _decompose(a)
    except ResourceLimit as e:
        a.note_values(e.values)
        a.timings[e.step] = e.seconds
        if e.values.get("modes.count"):
            a.algorithm_used = a.algorithm_used or e.step.rsplit("-", 1)[-1]
            try:
                _read_decomposition(a, e.values)
            except (KeyError, SingularFailed):
                a.modes, a.mode_ideals, a.mode_singular_ideals = [], [], []
                a.not_computed[:] = ["the motion modes"]
            _keep_orbits_as_parts(a)
        else:
            a.not_computed.append("the motion modes")
        raise


def _keep_orbits_as_parts(a: Analysis) -> None:
    """No stage will split the zero-dimensional primes into points now: keep them as
    parts of the singular set, of dimension 0."""
    # a generic point of a part is no part of its own
    a.orbits = [orbit for orbit in a.orbits if orbit.generic_of is None]
    for orbit in a.orbits:
        a.singular_set.append(SingularSetPart(a.show(orbit.prime), 0, orbit.sources,
                                              orbit.prime))
    if a.orbits:
        a.not_computed.append("the coordinates of the points of the dimension-0 parts "
                              "and the local analysis there")
    a.orbits = []


def _decompose(a: Analysis) -> Analysis:
    equations = _ideal_text(a, a.mechanism.equations)
    split = linear_split(a.mechanism.equations, a.names)
    common = {"equations": equations, "split": split}

    def sub_algorithm(algorithm: str) -> str:
        # Each runner of the race keeps its algorithm for the intersections and singular
        # loci too, so the race picks the faster whole pipeline (minAssChar halves the
        # 4-bar's intersections); the split's pieces go to minAssGTZ.
        return algorithm if algorithm in PORTFOLIO else "minAssGTZ"

    if a.options.algorithm == "auto":
        # No algorithm wins everywhere (minAssChar is 300x faster on the slider-crank,
        # minAssGTZ is the one that finishes on a Bricard 6R, and only the split on
        # linear variables decomposes the Tsai 3-UPU): race them.
        step = a.next_step("decompose")
        # Two runners for two cores: where the split applies it replaces minAssGTZ,
        # which did not finish on any such system here (the Tsai 3-UPU).
        algorithms = ("minAssSplit", "minAssChar") if split else PORTFOLIO
        scripts = {f"{step}-{alg}": a.script("decompose.sing.j2", f"{step}-{alg}",
                                             algorithm=alg, sub_algorithm=sub_algorithm(alg),
                                             **common)
                   for alg in algorithms}
        label, result = a.options.runner.first(a.options.singular, scripts,
                                               timeout=a.options.timeout,
                                               keep_dir=a.options.keep_dir)
        a.algorithm_used = label.rsplit("-", 1)[1]
        v = a.record(result)
    else:
        a.algorithm_used = a.options.algorithm
        if a.options.algorithm == "minAssSplit" and not split:
            raise SpecError([f"{a.mechanism.path}: --decomposition minAssSplit needs variables "
                             "that enter the equations linearly"])
        v = a.run("decompose.sing.j2", "decompose", algorithm=a.options.algorithm,
                  sub_algorithm=sub_algorithm(a.options.algorithm), **common)
    _read_decomposition(a, v)
    return a


def _read_decomposition(a: Analysis, v: dict) -> None:
    dim = _int(v, "ideal.dim")
    a.ideal = {"dimension": dim, "empty": dim < 0}
    if dim < 0:
        a.ideal.update(radical=True, prime=False)
        return
    count = _int(v, "modes.count")
    raw = []
    for k in range(1, count + 1):
        gens = a.parse(v[f"mode.{k}.gens"])
        smooth = v.get(f"mode.{k}.smooth")  # missing: the run stopped before slocus
        raw.append((k, gens, _int(v, f"mode.{k}.dim"), None if smooth is None else smooth == "1"))
    # Canonical order, on the mathematics: larger modes first, then by their reduced
    # Groebner bases in the internal variables v1..vn (not the user's names, so that
    # renaming a variable cannot renumber the modes).
    raw.sort(key=lambda m: (-m[2], len(m[1]), _ideal_text(a, m[1])))
    new_id = {k: i + 1 for i, (k, *_rest) in enumerate(raw)}
    a.radical = a.parse(v.get("ideal.radical_gens", "0"))
    radical = v.get("ideal.radical") == "1" if "ideal.radical" in v else None
    if radical is None:
        a.not_computed.append("whether the constraint ideal is radical")
    a.ideal.update(radical=radical, prime=None if radical is None else radical and count == 1,
                   generators=a.show(a.radical))
    parts: dict[tuple, tuple[list[Poly], int, list[str]]] = {}

    def add_part(gens, dimension, source):
        key = tuple(sorted(_ideal_text(a, gens)))
        if key not in parts:
            parts[key] = (gens, dimension, [])
        parts[key][2].append(source)

    for k, gens, dimension, smooth in raw:
        i = new_id[k]
        locus, singular_ideals = [], []
        found = "" if smooth is None else _missing_from(v, f"mode.{k}.sing", smooth)
        if found is not None:
            a.not_computed.append(f"the singular locus of V{i}" + found)
        printed = []
        for m in range(1, _int(v, f"mode.{k}.sing.count", 0) + 1):
            if f"mode.{k}.sing.{m}.dim" not in v:
                break  # the run stopped here (time limit)
            printed.append((a.parse(v[f"mode.{k}.sing.{m}.gens"]),
                            _int(v, f"mode.{k}.sing.{m}.dim")))
        # Canonical order: the two routes for singular loci (from the input equations or
        # after elimpart, see decompose.sing.j2) find the same primes in other orders.
        for sgens, sdim in sorted(printed, key=lambda t: (-t[1], _ideal_text(a, t[0]))):
            locus.append(Component(a.show(sgens), sdim))
            singular_ideals.append(sgens)
            add_part(sgens, sdim, f"singular locus of mode {i}")
        if v.get(f"mode.{k}.sing.route"):
            a.singular_locus_routes[i] = v[f"mode.{k}.sing.route"]
        a.mode_ideals.append(gens)
        a.mode_singular_ideals.append(singular_ideals)
        a.modes.append(Mode(id=i, dimension=dimension, smooth=smooth,
                            generators=a.show(gens), singular_locus=locus))
    for k in range(1, count + 1):
        for j in range(k + 1, count + 1):
            lo, hi = sorted((new_id[k], new_id[j]))
            found = _missing_from(v, f"meet.{k}.{j}", False)
            if found is not None:
                a.not_computed.append(f"where V{lo} and V{hi} meet" + found)
            for m in range(1, _int(v, f"meet.{k}.{j}.count", 0) + 1):
                key = f"meet.{k}.{j}.{m}"
                if f"{key}.dim" not in v:
                    break  # the run stopped here (time limit)
                add_part(a.parse(v[f"{key}.gens"]), _int(v, f"{key}.dim"),
                         f"modes {lo} and {hi} meet")
    # Canonical order, whatever order Singular returned the primes in.
    for gens, dimension, sources in sorted(parts.values(),
                                           key=lambda t: (sorted(t[2]), _ideal_text(a, t[0]))):
        if dimension == 0:
            a.orbits.append(Orbit(gens, sources))
        else:
            a.singular_set.append(SingularSetPart(a.show(gens), dimension, sources, gens))


def _missing_from(v: dict, prefix: str, none_expected: bool) -> str | None:
    """None if the list of primes under prefix was printed whole (or is known empty:
    none_expected); else what part of it the run printed before it stopped."""
    if none_expected:
        return None
    if f"{prefix}.count" not in v:
        return ""
    count = int(v[f"{prefix}.count"])
    done = next((m - 1 for m in range(1, count + 1) if f"{prefix}.{m}.dim" not in v), count)
    return None if done == count else f" ({done} of its {count} components printed)"


def linear_split(equations: list[Poly], names: list[str]) -> dict | None:
    """Variables that enter every equation at most linearly and never multiply each
    other (a translation, say), with as many equations holding them: the data of
    the split on their determinant, or None."""
    n = len(names)
    candidates = [j for j in range(n) if all(e[j] <= 1 for p in equations for e in p.terms)]

    def conflict(i, j):
        return any(e[i] and e[j] for p in equations for e in p.terms)

    # Fewest conflicts first: a greedy pass in plain order can pick a variable
    # that spoils a better set (the Tsai chart's x0).
    conflicts = {j: sum(conflict(j, k) for k in candidates if k != j) for j in candidates}
    candidates.sort(key=conflicts.get)
    chosen: list[int] = []
    for j in candidates:
        if not any(conflict(j, k) for k in chosen):
            chosen.append(j)
    rows = [r for r, p in enumerate(equations, start=1)
            if any(e[j] for e in p.terms for j in chosen)]
    if not chosen or len(rows) < len(chosen):
        return None
    chosen.sort()
    return {"variables": [names[j] for j in chosen], "rows": rows[:len(chosen)]}


def _candidates(n: int, small: bool = False) -> list[Poly]:
    """Linear forms to try as primitive elements: the variables, then mixtures; or
    (small) the variables, then v_i +- v_j, then v_i +- 2 v_j and 2 v_i +- v_j (i < j),
    among which points.sing.j2 takes the one of the smallest field."""
    forms = [Poly.var(n, i) for i in range(n)]
    if small:
        pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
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


def _random_planes(a: Analysis, rng: random.Random, count: int) -> list[str]:
    n = len(a.names)
    planes = [Poly(n, {tuple(int(i == k) for i in range(n)): Fraction(rng.randint(1, 9))
                       for k in range(n)}) + Poly.const(n, rng.randint(-9, 9) or 1)
              for _ in range(count)]
    return _ideal_text(a, planes)


def _ideal_text(a: Analysis, gens) -> list[str]:
    return [to_singular(p, a.names) for p in gens]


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


def find_points(a: Analysis) -> Analysis:
    """Each zero-dimensional prime: primitive element, minimal polynomial, coordinates;
    and a generic point of each positive-dimensional part of the singular set, on two
    sections by coordinate planes at small values (dense random planes if none)."""
    if not a.orbits and not a.singular_set:
        return a
    n = len(a.names)
    rng = random.Random(7)
    sections = [{"prime": _ideal_text(a, part.ideal), "dimension": part.dimension,
                 "values": section_values(part.dimension),
                 "tries": [_random_planes(a, rng, part.dimension) for _ in range(4)]}
                for part in a.singular_set]
    others = ([_ideal_text(a, part.ideal) for part in a.singular_set]
              + [_ideal_text(a, o.prime) for o in a.orbits])
    other_parts = list(range(1, len(a.singular_set) + 1)) + [0] * len(a.orbits)
    try:
        v = a.run("points.sing.j2", "points",
                  primes=[_ideal_text(a, o.prime) for o in a.orbits], sections=sections,
                  modes=[_ideal_text(a, m) for m in a.mode_ideals] if sections else [],
                  others=others if sections else [], other_parts=other_parts,
                  mode_sections=[], candidates=_ideal_text(a, _candidates(n)),
                  small_forms=_ideal_text(a, _candidates(n, small=True)))
    except ResourceLimit:
        if a.singular_set:
            a.not_computed.append("generic points of the positive-dimensional parts of the "
                                  "singular set and the local analysis there")
        _keep_orbits_as_parts(a)
        raise
    isolated = len(a.orbits)
    shapes = {k: v[f"prime.{k}.shape"] for k in range(1, isolated + 1)}
    checks = []
    for k, part in enumerate(a.singular_set, start=1):
        for orbit, shape in _section_orbits(a, v, k, part):
            if orbit.check:
                checks.append((orbit, shape))
            else:
                a.orbits.append(orbit)
                shapes[len(a.orbits)] = shape
    for orbit, shape in checks:  # after every part's first point: the ids stay q1, q2, ...
        a.orbits.append(orbit)
        shapes[len(a.orbits)] = shape
    deadline = a.deadline(a.options.timeout)
    try:
        for index, orbit in enumerate(a.orbits, start=1):
            shape = a.parse(shapes[index], ("T",))
            minpoly_t, coords = _read_shape(shape, n)
            scale = nf.integral_scaling(minpoly_t)
            orbit.minpoly = nf.rescale(minpoly_t, scale)
            # T = a / scale
            orbit.coordinates = [[c / scale ** k for k, c in enumerate(g)] for g in coords]
            orbit.points = _points_of(a, orbit, index, deadline)
            for point in orbit.points:
                point.generic_point_of = orbit.generic_of
                point.section = orbit.route or None
                point.section_planes = [[a.mechanism.variables[i], c] for i, c in orbit.section]
    except TimeoutError:
        _keep_orbits_as_parts(a)
        raise StepTimeout("points: the real roots", a.options.timeout) from None
    return a


def _section_orbits(a: Analysis, v: dict, k: int, part) -> list:
    """The generic point(s) of singular-set part k that points.sing.j2 chose: one or
    two coordinate sections, else one section by random planes; with their shapes."""
    found = _int(v, f"section.{k}.count", 0)
    shown = a.mechanism.variables
    where = f"a generic point of singular-set part {k} ({'; '.join(part.sources)})"
    out = []
    planes = []
    for j in range(1, max(found, 1) + 1):
        orbit = Orbit(a.parse(v[f"section.{k}.{j}.gens"]), [where])
        orbit.generic_of = k
        if found:
            indices = [int(i) - 1 for i in v[f"section.{k}.{j}.variables"].split(",") if i]
            values = [int(c) for c in v[f"section.{k}.{j}.values"].split(",")]
            orbit.section = list(zip(indices, values))
            planes.append(", ".join(f"{shown[i]} = {c}" for i, c in orbit.section))
        orbit.check = j == 2
        out.append((orbit, v[f"section.{k}.{j}.shape"]))
    if not found:
        out[0][0].route = ("random hyperplane section (no section by coordinate planes at "
                           "small values was finite, reduced, with as many points as a "
                           "generic fibre, on exactly the modes containing S): the local analysis is in all variables")
    elif found == 1:
        out[0][0].route = (f"coordinate section {planes[0]} (no second section among the "
                           f"values tried passed the checks: not checked on another)")
    else:
        out[0][0].route = f"coordinate section {planes[0]}; checked on a second section {planes[1]}"
        out[1][0].route = f"coordinate section {planes[1]}"
    return out


def _read_shape(shape: list[Poly], n: int):
    """Split a shape-lemma basis m(T), v_i - g_i(T) into m and the g_i (coefficient lists)."""
    minpoly, coords = None, [None] * n
    for p in shape:
        used = p.variables_used() - {n}
        if not used:
            minpoly = _univariate(p, n)
            continue
        (i,) = used
        lead = p.terms[tuple(1 if k == i else 0 for k in range(n + 1))]
        rest = Poly(n + 1, {e: -c / lead for e, c in p.terms.items() if e[i] == 0})
        coords[i] = _univariate(rest, n)
    if minpoly is None or any(c is None for c in coords):
        raise SingularFailed("points", "the primitive-element basis is not in shape form")
    return minpoly, coords


def _univariate(p: Poly, index: int) -> list[Fraction]:
    out = [Fraction(0)] * (max((e[index] for e in p.terms), default=0) + 1)
    for e, c in p.terms.items():
        out[e[index]] += c
    return out


def _poly_in_a(coeffs) -> Poly:
    return Poly(1, {(k,): Fraction(c) for k, c in enumerate(coeffs) if c})


def _points_of(a: Analysis, orbit: Orbit, index: int,
               deadline: float | None = None) -> list[SingularPoint]:
    degree = len(orbit.minpoly) - 1
    points = []
    if degree == 1:
        value = -orbit.minpoly[0]
        coords = [nf.evaluate(g, value) for g in orbit.coordinates]
        field_ = Field(1, None, None, None)
        return [SingularPoint(id=f"q{index}", orbit=index,
                              coordinates=[nf._fraction(Fraction(c)) for c in coords],
                              numeric=[_num(_float(c)) for c in coords], real=True,
                              field=field_, sources=orbit.sources)]
    minpoly_text = format_poly(_poly_in_a(orbit.minpoly), [a.generator])
    for r, (root, real) in enumerate(nf.roots_with_realness(orbit.minpoly, deadline)):
        numeric = [nf.evaluate([complex(_float(c)) for c in g], root)
                   for g in orbit.coordinates]
        if degree == 2:
            sign = 0 if _near(root, nf.quadratic_root_text_value(orbit.minpoly, 0)) else 1
            exact = [nf.quadratic_value_text(g, orbit.minpoly, sign) for g in orbit.coordinates]
            root_text = nf.quadratic_root_text(orbit.minpoly, sign)
        else:
            exact = [format_poly(_poly_in_a(g), [a.generator]) for g in orbit.coordinates]
            root_text = f"root {r + 1} of {minpoly_text}"
        points.append(SingularPoint(
            id=f"q{index}.{r + 1}", orbit=index, coordinates=exact,
            numeric=[_num(z) for z in numeric], real=real,
            field=Field(degree, minpoly_text, root_text, _num(root), a.generator),
            sources=orbit.sources))
    return points


def _float(c) -> float:
    """A coordinate as a float, +-inf past 1e308 (the exact value is reported beside)."""
    try:
        return float(c)
    except OverflowError:
        return math.inf if c > 0 else -math.inf


def _near(x, y) -> bool:
    return abs(complex(x) - complex(y)) < 1e-9 * max(1.0, abs(complex(y)))


def _num(z) -> str:
    z = complex(z)
    tiny = 1e-13 * max(1.0, abs(z))  # Aberth's rounding noise, not a value
    z = complex(0.0 if abs(z.real) < tiny else z.real, 0.0 if abs(z.imag) < tiny else z.imag)
    if z.imag == 0:
        return f"{z.real:.12g}"
    if z.real == 0:
        return f"{z.imag:.12g}i"
    return f"{z.real:.12g}{'+' if z.imag >= 0 else '-'}{abs(z.imag):.12g}i"


def _run_point_batches(a: Analysis, pairs, contexts: list[dict], batches: list[list[int]],
                       forms: list[dict] | None = None):
    """Run each batch of points (indices into a.orbits) in a Singular process of its own,
    concurrently, each raced by the other formulations (local.race: at once on cores
    to spare, else once it has had a slice of time); yield (batch, values printed, the
    error or None, the formulation that printed them) in order."""
    forms = forms or [None]
    jobs = []
    for b, batch in enumerate(batches, start=1):
        label = ("point" + "+".join(str(k + 1) for k in batch) if len(batch) <= 4
                 else f"points-batch{b}")
        step = a.next_step(label)
        runs = []
        for place, form in enumerate(forms):
            name = step if place == 0 else f"{step}-{form['label']}"
            points = [dict(contexts[k], formulation=form) if form else contexts[k]
                      for k in batch]
            runs.append((name, lambda name=name, points=points:
                         _local_script(a, name, pairs, points)))
        jobs.append((batch, runs))
    if not jobs:
        return

    outcomes: list = [None] * len(jobs)
    # Cores to spare (fewer batches than cores) race formulations from the start.
    together = max(1, cpu_count() // len(jobs))
    # Set when the caller is done or gone (Ctrl-C, an error): the runs still going are
    # killed, not left running on their own.
    cancel = threading.Event()
    # At most one batch per core at a time (there can be more batches than cores).
    cores = threading.BoundedSemaphore(cpu_count())

    def run(k, runs):
        try:
            with cores:
                if cancel.is_set():  # the caller is gone: it reads no outcome
                    return
                outcomes[k] = local.race(a.options.runner.run, a.options.singular, runs,
                                         timeout=a.options.timeout,
                                         keep_dir=a.options.keep_dir, stop=cancel,
                                         together=together)
        except BaseException as e:  # noqa: BLE001 - handed to the caller below
            outcomes[k] = (0, e)

    # Plain threads (concurrent.futures would cost ~10 ms of imports on every run).
    threads = [threading.Thread(target=run, args=(k, runs), daemon=True)
               for k, (_, runs) in enumerate(jobs)]
    started = []
    try:
        for t in threads:
            t.start()
            started.append(t)
        for k, (batch, _) in enumerate(jobs):
            threads[k].join()
            place, outcome = outcomes[k]
            form = dict(forms[place], place=place) if forms[place] else None
            if isinstance(outcome, ResourceLimit):  # keep the points that finished
                a.timings[outcome.step] = outcome.seconds
                a.note_values(outcome.values)
                yield batch, outcome.values, outcome, form
            elif isinstance(outcome, MmodeError):
                yield batch, {}, outcome, form
            elif isinstance(outcome, BaseException):
                raise outcome
            else:
                yield batch, a.record(outcome), None, form
    finally:
        cancel.set()
        for t in started:
            t.join()


def _local_script(a: Analysis, step: str, pairs, points: list[dict]) -> str:
    """local.sing.j2 for these points, all in the first point's formulation."""
    return a.script(
        "local.sing.j2", step, radical=_ideal_text(a, a.radical),
        modes=[_ideal_text(a, m) for m in a.mode_ideals],
        mode_dims=[m.dimension for m in a.modes], pairs=pairs, points=points,
        equations=_ideal_text(a, a.mechanism.equations),
        input_radical=bool(a.ideal.get("radical")), form=points[0]["formulation"])


def certify_real_motions(a: Analysis) -> Analysis:
    """Modes not yet seen to move in the reals (through a real point where they are
    smooth): look for a real smooth point on a few sections by random planes and by
    planes v_k = small values (cos and sin stay in [-1, 1], so these meet real
    motions that a generic plane far out misses)."""
    todo = [(k, m) for k, m in enumerate(a.modes) if m.dimension > 0 and not m.real_motion]
    if not todo:
        return a
    n = len(a.names)
    rng = random.Random(11)
    values = (Fraction(1, 3), Fraction(-2, 7), Fraction(1, 2), Fraction(0))

    def coordinate_planes(d, shift):
        return [to_singular(Poly.var(n, (shift + t) % n) - Poly.const(n, values[(shift + t) % 4]),
                            a.names) for t in range(d)]

    # Planes v_k = small values first: their sections are small (rational data of
    # height 1), where a random plane's can cost ten times more.
    tries = {k: [coordinate_planes(mode.dimension, t) for t in range(min(n, 4))] +
             [_random_planes(a, rng, mode.dimension)] for k, mode in todo}
    # One round of sections per try, each for the modes still undecided: most modes
    # show a real point on the first, and a warm Singular makes a round cheap.
    for round_ in range(max(len(t) for t in tries.values())):
        owner = [(k, mode) for k, mode in todo if not mode.real_motion and round_ < len(tries[k])]
        if not owner:
            break
        sections = [{"prime": _ideal_text(a, a.mode_ideals[k]),
                     "hyperplanes": tries[k][round_],
                     "singular": [_ideal_text(a, c) for c in a.mode_singular_ideals[k]]}
                    for k, _ in owner]
        v = a.run("points.sing.j2", "real", primes=[], sections=[], mode_sections=sections,
                  candidates=_ideal_text(a, _candidates(n)))
        deadline = a.deadline(a.options.timeout)
        for s, (_, mode) in enumerate(owner, start=1):
            # a plane containing a whole component gives no zero-dimensional prime: skipped
            minpolys = [v[key] for key in (f"msection.{s}.{m}.minpoly"
                                           for m in range(1, _int(v, f"msection.{s}.count") + 1))
                        if key in v]
            try:
                real = any(nf.real_root_count(_univariate(a.parse(text, ("T",))[0], n),
                                              deadline) > 0 for text in minpolys)
            except TimeoutError:
                raise StepTimeout("real motions: the real roots", a.options.timeout) from None
            if real and v[f"msection.{s}.avoids_singular_locus"] == "1":
                mode.real_motion = True
    return a


def certify_real_points(a: Analysis) -> Analysis:
    """Decide the modes the sections left open, and the real points of isolated
    modes: every nonempty real part of a mode holds a real point nearest to a
    random centre, a critical point of the distance on the smooth part or a point
    of the singular locus (treated alike, recursively); these are finitely many,
    and their minimal polynomials' real roots are counted exactly.  No real root:
    the mode has no real point, so it is no motion of the real mechanism."""
    for mode in a.modes:
        if mode.real_motion:
            mode.real_points = True
    todo = [(k, m) for k, m in enumerate(a.modes) if m.real_points is None]
    if not todo:
        return a
    n = len(a.names)
    rng = random.Random(29)
    modes = [{"prime": _ideal_text(a, a.mode_ideals[k]),
              "singular": [_ideal_text(a, c) for c in a.mode_singular_ideals[k]],
              "centre": [to_singular(Poly.const(n, Fraction(rng.randint(-9, 9))), a.names)
                         for _ in range(n)]}
             for k, mode in todo]
    bound = min(a.options.timeout, REAL_POINTS_SECONDS)
    deadline = a.deadline(bound)  # the Singular run and the root counts together
    try:
        # An extra, not a stage of the result: bounded on its own, never the run's end.
        v = a.run("realpoints.sing.j2", "realpoints", timeout=min(a.options.timeout,
                                                                    REAL_POINTS_SECONDS),
                  modes=modes, candidates=_ideal_text(a, _candidates(n)))
    except ResourceLimit as e:
        a.note_values(e.values)
        a.timings[e.step] = e.seconds
        v = e.values
    except SingularFailed as e:  # an extra: the modes stay undecided, the report stands
        v = {}
        a.message = f"the real-points certificate failed: {e.message()}"
    cut_off = []
    for k, (_, mode) in enumerate(todo, start=1):
        count = _int(v, f"nearest.{k}.count", -1)
        keys = [f"nearest.{k}.{m}" for m in range(1, count + 1)]
        if v.get(f"nearest.{k}.done") != "1":
            cut_off.append(mode.id)  # not finished: left undecided, and said so
            continue
        if v.get(f"nearest.{k}.generic") != "1":
            continue  # an unlucky centre: left undecided
        def real_roots(key):
            if key not in v:
                return 0
            return nf.real_root_count(_univariate(a.parse(v[key], ("T",))[0], n), deadline)

        try:
            counts = [(real_roots(f"{key}.minpoly"), real_roots(f"{key}.singular_minpoly"))
                      for key in keys]
        except TimeoutError:  # left undecided, as when the run does not finish
            cut_off.append(mode.id)
            continue
        mode.real_points = any(total for total, _ in counts)
        if mode.dimension > 0 and any(total > singular for total, singular in counts):
            mode.real_motion = True  # a real nearest point off the singular locus
        elif mode.dimension > 0 and not mode.real_points:
            mode.real_motion = False
    if cut_off:
        a.not_computed.append("whether " + ", ".join(f"V{m}" for m in cut_off) +
                              f" {'has' if len(cut_off) == 1 else 'have'} real points (the "
                              f"real-points certificate did not finish within {bound:g} s)")
    return a


STAGE_NAMES = {
    "decompose": "motion modes, singular loci, where modes meet",
    "find_points": "singular points",
    "analyse_points": "tangent cones and intersection multiplicities",
    "certify_real_motions": "real motions",
    "certify_real_points": "real points of the remaining modes",
    "sample_for_pictures": "real points of the modes, for the plots",
}
analyse_points = local.analyse_points
# The Hilbert-Samuel helpers, where their tests import them from.
_hilbert_samuel, _hilbert_samuel_from_series = (local._hilbert_samuel,
                                                local._hilbert_samuel_from_series)


def sample_for_pictures(a: Analysis) -> Analysis:
    """The modes' real points for the plots, only where pictures are asked for (about
    0.3-3 s a mechanism: not to be paid by every analysis)."""
    if not a.options.pictures:
        return a
    from .sampling import sample_real_modes
    return sample_real_modes(a)


from . import rotations  # noqa: E402 - the stage after decompose (it counts after a limit too)
STAGE_NAMES["count_operation_modes"] = rotations.STAGE_NAME
STAGES = (rotations.also_after_a_limit(decompose), rotations.count_operation_modes, find_points,
          analyse_points, certify_real_motions, certify_real_points, sample_for_pictures)


def analyze(mechanism: Mechanism, options: Options) -> Report:
    """Run every stage; on a time limit keep what finished and mark the report."""
    a = Analysis(mechanism, options)
    say = options.progress or (lambda text: None)
    for stage in STAGES:
        if stage is sample_for_pictures and not options.pictures:
            continue  # no progress line for a stage nobody asked for
        name = STAGE_NAMES[stage.__name__]
        say(f"{name} ...")
        start = time.perf_counter()
        beating = _heartbeat(say, name, start) if options.progress else None
        try:
            a = stage(a)
        except ResourceLimit as e:
            a.status, a.message = e.status, str(e)
            break
        finally:
            if beating is not None:
                beating.set()
            say(f"{name}: {time.perf_counter() - start:.2f} s")
    return build_report(a)


HEARTBEAT_SECONDS = 10.0


def _heartbeat(say, name: str, start: float) -> threading.Event:
    """Every HEARTBEAT_SECONDS of a long stage, a line that it is still running (a
    person waiting on the Tsai's decomposition saw nothing for a minute)."""
    done = threading.Event()

    def beat():
        while not done.wait(HEARTBEAT_SECONDS):
            say(f"{name}: still running, {time.perf_counter() - start:.0f} s")

    threading.Thread(target=beat, daemon=True).start()
    return done


def _singular_locus_method(a: Analysis) -> str:
    by_input = sorted(i for i, route in a.singular_locus_routes.items() if route == "input")
    if not by_input:
        return "Jacobian criterion per mode, after elimpart"
    shown = ", ".join(f"V{i}" for i in by_input)
    rest = "; after elimpart for the others" if len(by_input) < len(a.modes) else ""
    return (f"Jacobian criterion with the input equations' minors for {shown} (the "
            "constraint ideal is radical; parts that lie on another mode checked with the "
            f"mode's own generators){rest}")


def build_report(a: Analysis) -> Report:
    m = a.mechanism
    return Report(
        status=a.status,
        mechanism={"name": m.name, "source": m.source, "file": m.path, **mechanism_json(m),
                   **({"rotations": rotations.mechanism_rotations(m)} if m.rotations else {})},
        variables=list(m.variables),
        equations=[format_poly(p, m.variables) for p in m.equations],
        ideal=a.ideal, modes=a.modes, singular_set=a.singular_set,
        singular_points=[p for o in a.orbits for p in o.points],
        singular={"path": a.options.singular.path, "version": a.singular_version},
        timings={"runs": a.timings,
                 "stages": {k: round(v, 3) for k, v in a.stage_seconds.items()}},
        methods={"decomposition": a.algorithm_used or a.options.algorithm,
                 "singular_locus": _singular_locus_method(a),
                 "points": "primitive element and shape lemma over Q"},
        message=a.message, not_computed=a.not_computed,
        angles=[list(pair) for pair in m.angles])
