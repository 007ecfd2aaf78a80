"""assemble: every stage's output -> the Report (results.py).

The one place the stages' records become the report's objects, and where the
prose about several stages is written: which parts the points stage did not
split, the sections' comparison, the methods.
"""

from __future__ import annotations

from dataclasses import replace

from mmode.stages import group
from mmode.stages import rotations
from mmode.stages.context import Context
from mmode.spec.drawing import mechanism_json
from mmode.stages.records import Decomposition, LocalResults, Outputs, PointLocal, Points
from mmode.algebra.polynomials import format_poly
from mmode.model.report import Component, Mode, Report, SingularPoint, SingularSetPart
from mmode.pipeline.sections import compare_sections

KEPT_AS_PARTS = ("the coordinates of the points of the dimension-0 parts and the local "
                 "analysis there")


def build_report(ctx: Context, outs: Outputs, status: str = "ok",
                 message: str | None = None) -> Report:
    """The report of what the stages found (``status``/``message``: how the run ended)."""
    m, dec = ctx.mechanism, outs.decomposition
    images = outs.images
    points_found = outs.points is not None
    not_computed = list(dec.not_computed if dec else ())
    not_computed += outs.stopped.get("decomposition", ())
    shown_as_parts = [KEPT_AS_PARTS] if dec and dec.zero_dimensional and not points_found else []
    if "decomposition" in outs.stopped:  # said before the operation modes counted after it
        not_computed += shown_as_parts
    not_computed += outs.symmetries.not_computed if outs.symmetries else ()
    not_computed += outs.stopped.get("symmetries", ())
    not_computed += images.not_computed if images else ()
    not_computed += outs.stopped.get("images", ())
    not_computed += outs.stopped.get("points", ())
    if "decomposition" not in outs.stopped:
        not_computed += shown_as_parts
    local = outs.local
    not_computed += local.not_computed if local else ()
    not_computed += outs.real.not_computed if outs.real else ()
    for name in ("generators", "local", "confirmations", "real", "mobility",
                 "samples"):  # stages that stopped
        not_computed += outs.stopped.get(name, ())
    real = outs.real
    return Report(
        status=status,
        mechanism={"name": m.name, "source": m.source, "file": m.path, **mechanism_json(m),
                   **({"rotations": rotations.mechanism_rotations(m)} if m.rotations else {})},
        variables=list(m.variables),
        equations=[format_poly(p, m.variables) for p in m.equations],
        ideal=_ideal(ctx, dec), modes=_modes(ctx, outs), singular_set=_parts(ctx, outs),
        singular_points=singular_points(ctx, outs),
        singular={"path": ctx.options.singular.path, "version": ctx.log.singular_version},
        timings={"runs": ctx.log.timings,
                 "stages": {k: round(v, 3) for k, v in ctx.log.stage_seconds.items()}},
        methods={"decomposition": decomposition_method(ctx.options.algorithm),
                 "singular_locus": _singular_locus_method(dec),
                 "points": "primitive element and shape lemma over Q"},
        message=message or (real.message if real else None), not_computed=not_computed,
        angles=[list(pair) for pair in m.angles],
        symmetries=group.symmetries_report(m, outs.symmetries))


RACED = ("minimal associated primes: minAssChar raced against minAssGTZ (or minAssSplit, "
         "a split on variables that enter linearly, where there are such); the primes are "
         "the same whichever answers first (the run's name in timings says which did)")


def decomposition_method(requested: str) -> str:
    """What the report says of the decomposition: what was asked, never which racer won
    (that is scheduling: it is in the run's name)."""
    return RACED if requested == "auto" else f"minimal associated primes: {requested}"


def _ideal(ctx: Context, dec: Decomposition | None) -> dict:
    if dec is None:
        return {}
    if dec.dimension < 0:
        return {"dimension": dec.dimension, "empty": True, "radical": True, "prime": False}
    radical = dec.radical
    return {"dimension": dec.dimension, "empty": False, "radical": radical,
            "prime": None if radical is None else radical and len(dec.modes) == 1,
            "generators": ctx.show(dec.radical_ideal)}


def _modes(ctx: Context, outs: Outputs) -> list[Mode]:
    dec = outs.decomposition
    if dec is None:
        return []
    seen = outs.local.real_motions if outs.local else frozenset()
    real = outs.real
    samples = outs.samples.by_mode if outs.samples else {}
    images = outs.images.modes if outs.images else {}
    return [Mode(id=mode.id, dimension=mode.dimension, smooth=mode.smooth,
                 generators=ctx.show(mode.ideal),
                 singular_locus=[Component(ctx.show(g), d) for g, d in mode.singular_locus],
                 real_motion=(real.real_motion.get(mode.id) if real
                              else (True if mode.id in seen else None)),
                 real_points=real.real_points.get(mode.id) if real else None,
                 real_samples=samples.get(mode.id),
                 images=list(images.get(mode.id, ())))
            for mode in dec.modes]


def _parts(ctx: Context, outs: Outputs) -> list[SingularSetPart]:
    dec = outs.decomposition
    if dec is None:
        return []
    parts = list(dec.parts)
    images = dict(outs.images.parts) if outs.images else {}
    if outs.points is None:  # no stage split them into points: they are shown as parts
        parts += dec.zero_dimensional
        orbits = outs.images.orbits if outs.images else {}
        for j in orbits:  # their images, as parts (numbered after the others)
            images[len(dec.parts) + j] = tuple({"negated": x["negated"],
                                                "part": len(dec.parts) + x["orbit"]}
                                               for x in orbits[j])
    return [SingularSetPart(ctx.show(part.ideal), part.dimension, list(part.sources),
                            list(part.ideal), images=list(images.get(i, ())),
                            meetings=[list(pair) for pair in part.meetings])
            for i, part in enumerate(parts, start=1)]


def in_force(outs: Outputs) -> dict[int, PointLocal]:
    """The local results at each orbit with the confirm stage's values put in."""
    local = outs.local or LocalResults()
    confirmed = outs.confirmations.at if outs.confirmations else {}
    out = {}
    for k, facts in local.at.items():
        better = confirmed.get(k, {})
        if better:
            facts = replace(facts, intersections=tuple(
                better.get(tuple(im.modes), im) for im in facts.intersections))
        out[k] = facts
    return out


def singular_points(ctx: Context, outs: Outputs) -> list[SingularPoint]:
    """The points shown: each orbit's, a part's generic point from the section shown."""
    points: Points = outs.points
    if points is None:
        return []
    local = outs.local or LocalResults()
    at = in_force(outs)
    shown = compare_sections(points, at, dict(local.least), ctx.mechanism.variables)
    orbit_images = outs.images.orbits if outs.images else {}
    mobility = outs.mobility.at if outs.mobility else {}
    out = []
    for number, orbit in enumerate(points.orbits, start=1):
        if orbit.check:
            continue  # a second section: compared with the first, not shown
        k = number - 1
        view = shown.get(k)
        kept = view.orbit if view else k
        facts, source = at.get(kept), points.orbits[kept]
        located = source.points
        for r, p in enumerate(located):
            point_id = p.id if kept == k else (f"q{number}" if len(located) == 1
                                              else f"q{number}.{r + 1}")
            point = SingularPoint(
                id=point_id, orbit=number, coordinates=list(p.coordinates),
                numeric=list(p.numeric), real=p.real, field=p.field,
                sources=list(source.sources), generic_point_of=source.generic_of,
                section=(view.section if view else source.route) or None,
                section_planes=[[ctx.mechanism.variables[i], c] for i, c in source.section],
                second_section_agrees=view.second_section_agrees if view else None,
                orbit_images=[] if source.generic_of else list(orbit_images.get(number, ())))
            if kept in mobility:  # of the point shown (the orbit kept)
                point.instantaneous_dof = mobility[kept].dof
                point.instantaneous_dof_radical = mobility[kept].dof_radical
            if facts is not None:
                point.modes = list(facts.modes)
                point.multiplicity = facts.multiplicity
                point.mode_multiplicities = dict(facts.mode_multiplicities)
                point.tangent_cone = facts.tangent_cone
                point.intersection_multiplicities = list(facts.intersections)
                change = facts.carried_from
                if change is not None:
                    point.carried_from = {
                        "orbit": change.source + 1,
                        "points": [q.id for q in points.orbits[change.source].points],
                        "negated": list(change.group)}
                    if facts.deferred:  # the confirm stage computes them at this point:
                        # not carried, and the report must not say they were
                        point.carried_from["not_carried"] = [list(x) for x in facts.deferred]
            out.append(point)
    return out


def _singular_locus_method(dec: Decomposition | None) -> str:
    routes = {m.id: m.singular_locus_route for m in dec.modes} if dec else {}
    by_input = sorted(i for i, route in routes.items() if route == "input")
    if not by_input:
        return "Jacobian criterion per mode, after elimpart"
    shown = ", ".join(f"V{i}" for i in by_input)
    rest = "; after elimpart for the others" if len(by_input) < len(dec.modes) else ""
    return (f"Jacobian criterion with the input equations' minors for {shown} (the "
            "constraint ideal is radical; parts that lie on another mode checked with the "
            f"mode's own generators){rest}")
