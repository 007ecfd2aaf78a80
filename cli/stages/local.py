"""The analyse_points stage: Decomposition, Points -> LocalResults.

At each Galois orbit of points (once for all its conjugates): the modes through it,
multiplicities, the tangent cone and its components, and the intersection
multiplicity of every pair of modes (Piipponen et al., Def. 2.4), as one
parameterised Singular proc over the points (local.sing.j2).

Every local step starts from the simplest generators there are (issue 11): the
variables the equations give as functions of the others are substituted first,
then the input equations stand for V where they generate the radical, and a few
generators for each mode.  No formulation is trusted to finish (each of those
tried stalls somewhere): the same points run in other formulations too (the
reduced Groebner bases, in all variables or substituted, Lazard's method for
the local standard bases), at once on cores to spare, else each after a slice
of time; the first run to finish is taken, and the report names it.  Pairs over
a number field that need the delta-adic basis are left to the next stage
(confirm.py), typed in ``PointLocal.deferred``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from mmode.stages.context import Context, Stopped, as_values
from mmode.errors import MmodeError, ResourceLimit, SingularFailed, SingularTimeout
from mmode.stages.records import (Decomposition, Generators, LocalResults, OperationImages, Orbit,
                    PointLocal, Points, frozen_map)
from mmode.stages.formulations import formulations
from mmode.stages.intersections import read_pair
from mmode.stages.points import poly_in_a
from mmode.algebra.polynomials import to_singular
from mmode.model.report import Component, TangentCone
from mmode.stages.point_runs import run_point_batches
from mmode.stages.symmetry import carried_note, carried_orbits, carry_values

BATCH_POINTS = 4  # beyond this many orbits per batch, each orbit runs on its own
# The orbits are shared among this many batches, whatever the machine: which orbits
# share a process is in the step names (the report's runs) and must not depend on the
# core count (--cores decides only how many batches run at once).
BATCHES = 2


@dataclass
class _Found:
    """The stage's own output while it is built (orbit index -> PointLocal)."""

    at: dict = field(default_factory=dict)
    # orbit index -> (its results as printed, the formulation): carried by a sign change
    printed: dict = field(default_factory=dict)
    real_motions: set = field(default_factory=set)
    not_computed: list = field(default_factory=list)


GENERATORS_SECONDS = 30.0  # the bound of the few generators' own run


def few_generators(ctx: Context, dec: Decomposition, points: Points) -> Generators | None:
    """The few generators of the radical and the modes that the formulations starting
    from them use (mmodeFewGenerators), made once in a run of their own for every point
    script, instead of again in each of them (the unit-quaternion Tsai's big mode: 3 s
    a script).  None past GENERATORS_SECONDS: each script then makes its own, as before
    (the formulations that need none can still win)."""
    simple = [f for f in formulations(ctx, dec) if f["simple"]]
    if not points.orbits or not simple:
        return None
    step = ctx.log.next_step("local-generators")
    script = ctx.script("local.sing.j2", step, radical=ctx.text(dec.radical_ideal),
                        modes=[ctx.text(m.ideal) for m in dec.modes],
                        mode_dims=[m.dimension for m in dec.modes], pairs=[], points=[],
                        equations=ctx.text(ctx.mechanism.equations),
                        input_radical=bool(dec.radical), form=simple[0], emit_gens=True)
    try:
        v = ctx.log.record(ctx.options.runner.run(
            ctx.options.singular, script, step=step,
            timeout=min(ctx.options.timeout, GENERATORS_SECONDS), keep_dir=ctx.options.keep_dir))
        return Generators(tuple(ctx.text(ctx.parse(v["gens.radical"], step=step))),
                          tuple(tuple(ctx.text(ctx.parse(v[f"gens.mode.{k}"], step=step)))
                                for k in range(1, len(dec.modes) + 1)))
    except SingularTimeout as e:
        if e.whole_run:  # no time left for the points either: each of them listed
            ctx.log.stopped(e)  # (the generators are a speed-up, not a result: not listed)
            found = _Found()
            _not_computed_at(points.orbits, range(len(points.orbits)), found)
            raise Stopped(e, None, tuple(found.not_computed)) from e
        ctx.log.stopped(e)
        return None
    except ResourceLimit as e:  # a speed-up only: each point script makes its own
        ctx.log.stopped(e)
        return None
    except MmodeError:  # a failed run or unreadable output: the same
        return None


def local_formulations(ctx: Context, dec: Decomposition, gens: Generators | None) -> list[dict]:
    """The formulations, those starting from few generators given the ones made once."""
    forms = formulations(ctx, dec)
    if gens is not None:
        for f in forms:
            if f["simple"]:  # the same substitution for all of them (formulations())
                f["gens"] = {"radical": list(gens.radical),
                             "modes": [list(m) for m in gens.modes]}
    return forms


def analyse_points(ctx: Context, dec: Decomposition, points: Points,
                   gens: Generators | None = None,
                   images: OperationImages | None = None) -> LocalResults:
    """At each orbit (once for all its conjugates): modes through it, multiplicities,
    tangent cone and its components, intersection multiplicities of pairs of modes.
    A part's second section runs only where its first section's values are not
    already the least possible (see least_values).  Of two isolated orbits a sign
    change q -> -q swaps (``images``, the rotations stage's), the second's facts are
    carried from the first's (symmetry.py), not computed again."""
    orbits = points.orbits
    if not orbits:
        return LocalResults()
    pairs = mode_pairs(dec)
    contexts = [point_context(ctx, orbit, ctx.options.multiplicity, number=k + 1)
                for k, orbit in enumerate(orbits)]
    forms = local_formulations(ctx, dec, gens)
    found = _Found()
    carried = carried_orbits(dec, points, images, ctx.mechanism.variables)
    first = [k for k, o in enumerate(orbits) if not o.check and k not in carried]
    least: dict[int, int] = {}
    try:
        failure = _run_points(ctx, dec, orbits, pairs, contexts, forms, first, found)
        if not failure:
            firsts = {o.generic_of: k for k, o in enumerate(orbits)
                      if not o.check and o.generic_of}
            for k, o in enumerate(orbits):
                if o.check and o.generic_of in firsts and \
                        least_values(dec, found.at.get(firsts[o.generic_of])):
                    least[firsts[o.generic_of]] = k
            failure = _run_points(ctx, dec, orbits, pairs, contexts, forms,
                                  [k for k, o in enumerate(orbits)
                                   if o.check and k not in least.values()], found)
    except SingularFailed as e:  # unreadable output: the points read before it are kept
        failure = e
        found.not_computed.append("the local analysis at the points not read before "
                                  f"step {e.step} failed")
    uncarried = _carry_all(ctx, dec, orbits, pairs, carried, found)
    if uncarried:  # printed results in a shape not carried: computed after all
        if failure:
            _not_computed_at(orbits, uncarried, found)
        else:
            try:
                failure = _run_points(ctx, dec, orbits, pairs, contexts, forms, uncarried,
                                      found)
            except SingularFailed as e:
                failure = e
                found.not_computed.append("the local analysis at the points not read "
                                          f"before step {e.step} failed")
    result = LocalResults(at=frozen_map(found.at), least=frozen_map(least),
                          real_motions=frozenset(found.real_motions),
                          not_computed=tuple(found.not_computed))
    if failure:
        deferred = [p.id for k, facts in sorted(found.at.items()) if facts.deferred
                    for p in orbits[k].points]
        if deferred:
            result = LocalResults(
                at=result.at, least=result.least, real_motions=result.real_motions,
                not_computed=result.not_computed + (
                    "the intersection multiplicities left to the modular route at "
                    + ", ".join(dict.fromkeys(deferred)),))
        raise Stopped(failure, result)
    return result


def _carry_all(ctx: Context, dec: Decomposition, orbits, pairs, carried: dict,
               found: _Found) -> list[int]:
    """The carried orbits' facts, from their sources' (listed as not computed where
    the source was not); the orbits whose sources' printed results could not be
    carried (a shape symmetry.py does not read), to be computed instead."""
    uncarried = []
    for k, change in sorted(carried.items()):
        if change.source not in found.at:
            _not_computed_at(orbits, [k], found)
            continue
        v, form = found.printed[change.source]
        extra = ("a",)
        try:
            values = carry_values(v, change, lambda text: ctx.parse(text, extra),
                                  lambda polys: ",".join(
                                      to_singular(p, ctx.names + list(extra)) for p in polys))
            facts = read_local(ctx, dec, orbits[k],
                               as_values(values, f"{getattr(v, 'step', '')} (carried)"),
                               pairs, form)
        except (ValueError, SingularFailed):
            uncarried.append(k)
            continue
        note = "; " + carried_note([p.id for p in orbits[change.source].points], change)
        for im in facts.intersections:
            if im.method != "deferred":  # the confirm stage's mark: computed there, at k
                im.method += note
        found.at[k] = replace(facts, carried_from=change)
        _add_real_motions(orbits[k], facts, found)
    return uncarried


def _add_real_motions(orbit: Orbit, facts: PointLocal, found: _Found) -> None:
    """A real point where a mode is smooth: a real motion."""
    if any(p.real for p in orbit.points):
        found.real_motions |= {m for m in facts.modes
                               if facts.mode_multiplicities[str(m)] == 1}


def mode_pairs(dec: Decomposition) -> list[tuple[int, int]]:
    count = len(dec.modes)
    return [(i, j) for i in range(1, count + 1) for j in range(i + 1, count + 1)]


def least_values(dec: Decomposition, facts: PointLocal | None) -> bool:
    """Whether a part's first section gave the least values there can be: every mode
    through it smooth there (e = 1), every pair i = 1, and the multiplicity the number
    of top-dimensional modes through it.  All are upper semicontinuous along the part,
    so these are its generic values and a second section could only agree."""
    if facts is None or facts.multiplicity is None:
        return False
    if not facts.modes or any(e != 1 for e in facts.mode_multiplicities.values()):
        return False
    if any(im.value != 1 for im in facts.intersections):
        return False
    dims = {m.id: m.dimension for m in dec.modes}
    top = max(dims[m] for m in facts.modes)
    return facts.multiplicity == sum(dims[m] == top for m in facts.modes)


def _run_points(ctx: Context, dec: Decomposition, orbits, pairs, contexts: list[dict], forms,
                indices: list[int], found: _Found):
    """Run the local analysis at these orbits (indices into orbits) and read it into
    ``found``; return the first error (the points it cut short are listed as not
    computed)."""
    # Orbits are independent: one Singular process per core, each taking its share of
    # the orbits in turn (a process start and library load cost about 40 ms each).
    # Many orbits (Kong's 3-RER: 78) run one per process instead, so that each is raced
    # on its own: every formulation stalls at some point, and in a batch one stalled
    # point held back all the others (measured: no formulation finished a batch of 39
    # in 300 s, where each point took under 0.5 s in one of them).
    workers = min(len(indices), BATCHES)  # 0 when there are no points: no run
    if len(indices) > BATCH_POINTS * workers:
        workers = len(indices)
    batches = [indices[b::workers] for b in range(workers)]
    failure = None
    retry: list[list[int]] = []
    script = _script_maker(ctx, dec, pairs)
    degrees = [o.degree for o in orbits]
    for batch, values, error, form in run_point_batches(ctx, script, contexts, batches, forms,
                                                        degrees):
        failure = failure or error
        unfinished = _read_batch(ctx, dec, orbits, pairs, batch, values, form, found)
        if isinstance(error, ResourceLimit) and len(unfinished) > 1:
            # The first hit the limit; the others never started: each gets a run of
            # its own rather than sharing that point's fate.
            retry += [[k] for k in unfinished[1:]]
            unfinished = unfinished[:1]
        _not_computed_at(orbits, unfinished, found)
    for batch, values, error, form in run_point_batches(ctx, script, contexts, retry, forms,
                                                        degrees):
        _not_computed_at(orbits, _read_batch(ctx, dec, orbits, pairs, batch, values, form,
                                             found), found)
    return failure


def _script_maker(ctx: Context, dec: Decomposition, pairs):
    def script(step: str, points: list[dict]) -> str:
        return local_script(ctx, dec, step, pairs, points)
    return script


def local_script(ctx: Context, dec: Decomposition, step: str, pairs, points: list[dict]) -> str:
    """local.sing.j2 for these points, all in the first point's formulation."""
    return ctx.script(
        "local.sing.j2", step, radical=ctx.text(dec.radical_ideal),
        modes=[ctx.text(m.ideal) for m in dec.modes],
        mode_dims=[m.dimension for m in dec.modes], pairs=pairs, points=points,
        equations=ctx.text(ctx.mechanism.equations),
        input_radical=bool(dec.radical), form=points[0]["formulation"])


def point_context(ctx: Context, orbit: Orbit, route: str = "auto", *, number: int = 1,
                  modular: list = (), pairs_only: bool = False) -> dict:
    """What local.sing.j2 needs of one point (see render.py); the formulation is
    added per run.  ``route``: --multiplicity; "confirm" for the delta-adic basis of
    the deferred pairs (confirm.py).  ``number``: the orbit's (1-based, in
    Points.orbits), the seed of its random choices in every run and stage (the
    stages pass it; the default 1 is for a caller of one orbit, e.g. bench/run.py)."""
    # Over a number field the exact delta-adic basis can take minutes (Q(sqrt 3),
    # the slider-crank): auto defers it, to run it modulo two primes, then exactly;
    # --multiplicity modular does that everywhere.
    return {"minpoly": to_singular(poly_in_a(orbit.minpoly), ["a"])
            if orbit.degree > 1 else None,
            "coordinates": [to_singular(poly_in_a(g), ["a"]) for g in orbit.coordinates],
            "force_delta_adic": route in ("delta-adic", "modular", "confirm"),
            "modular": list(modular),
            "defer_delta_adic": route == "modular" or (route == "auto" and orbit.degree > 1),
            "pairs_only": pairs_only,
            "seed": number,
            # a generic point of a part: the analysis is within its section, the
            # coordinate planes v = c (the modes' dimensions drop by their number)
            "section": [(ctx.names[k], c) for k, c in orbit.section],
            "codim": len(orbit.section)}


def _read_batch(ctx, dec, orbits, pairs, batch: list[int], values, form,
                found: _Found) -> list[int]:
    """Read the points of a batch that finished; return the others, in order."""
    unfinished = []
    for place, k in enumerate(batch, start=1):
        v = point_values(values, place)
        if v.get("point.done") == "1":
            facts = read_local(ctx, dec, orbits[k], v, pairs, form)
            found.at[k] = facts
            found.printed[k] = (v, form)
            _add_real_motions(orbits[k], facts, found)
        else:
            unfinished.append(k)
    return unfinished


def _not_computed_at(orbits, indices: list[int], found: _Found) -> None:
    for k in indices:
        if orbits[k].check:  # a second section: its part's report says it is unchecked
            continue
        found.not_computed.append("the local analysis (modes, tangent cone, multiplicities) "
                                  "at " + ", ".join(p.id for p in orbits[k].points))


def point_values(values, place: int):
    """The results of the place-th point of a local.sing.j2 run (printed as p<place>.*)."""
    prefix = f"p{place}."
    return as_values({key[len(prefix):]: value for key, value in values.items()
                      if key.startswith(prefix)}, f"{getattr(values, 'step', '')}, point {place}")


def read_local(ctx: Context, dec: Decomposition, orbit: Orbit, v, pairs,
               form: dict | None) -> PointLocal:
    """One point's local analysis as local.sing.j2 printed it."""
    extra = ("a",)
    # Every key a finished point prints is read strictly (a missing one is a failed
    # step, MissingResult): none stands for a mathematical default.
    through = tuple(m.id for m in dec.modes if v.flag(f"mode.{m.id}.through"))
    mults = {m: v.int(f"mode.{m}.multiplicity") for m in through}
    components = []
    for k in range(1, v.int("cone.count") + 1):
        components.append(Component(
            ctx.show(ctx.parse(v[f"cone.{k}.gens"], extra), extra), v.int(f"cone.{k}.dim"),
            v.int(f"cone.{k}.multiplicity"), v[f"cone.{k}.embedded"] == "1",
            v.int(f"cone.{k}.degree")))
    components.sort(key=lambda c: (c.embedded, -c.dimension, c.generators))
    cone = TangentCone(ctx.show(ctx.parse(v["cone.gens"], extra), extra), v.int("cone.dim"),
                       components)
    dims = {m.id: m.dimension for m in dec.modes}
    results, deferred = [], []
    for i, j in pairs:
        key = f"pair.{i}.{j}"
        if i not in through or j not in through:
            continue  # the script computes the pairs through the point only
        result = read_pair(v, key, i, j, dims, len(ctx.names), len(orbit.section))
        if result.method == "deferred":
            deferred.append((i, j))
        # Which of the equivalent formulations finished first is scheduling, not
        # mathematics: it is in the run's name (timings) and the kept scripts, not here.
        results.append(result)
    return PointLocal(modes=through, multiplicity=v.int("point.multiplicity"),
                      mode_multiplicities=frozen_map({str(m): e for m, e in mults.items()}),
                      tangent_cone=cone, intersections=tuple(results),
                      deferred=tuple(deferred), formulation=form)
