"""Rotations counted once: q and -q are the same pose.

A spec's ``rotations:`` groups are Euler parameters (4) or half-angle planar
parameters (2); the sign change q -> -q on a group does not move the mechanism.
The stage ``count_operation_modes`` maps every mode's prime and every
positive-dimensional part of the singular set by each sign change (one Singular
run, ``orbits.sing.j2``: standard bases compared by mutual reduction) and records
which prime each one goes to (``Mode.images``, ``SingularSetPart.images``).  The
report derives the rest from those images (the functions below the stage): the
operation modes, the orbits of the primes under the group the sign changes
generate; the parts that are the same poses; and the singular points grouped into
configurations (paired by their numeric values).
"""

from __future__ import annotations

from mmode.errors import ResourceLimit, SingularFailed, SpecError
from mmode.stages.records import OperationImages, frozen_map
from mmode.model.report import numeric_value

STAGE_NAME = "operation modes (q and -q the same pose)"


def unit_constraint_text(group) -> str:
    """sum q_i^2 - 1, as the spec's parser adds it."""
    return " + ".join(f"{name}^2" for name in group) + " - 1"


def mechanism_rotations(mechanism) -> list[dict]:
    """The report's ``mechanism.rotations``: each group, its unit constraint and whether
    mmode added it."""
    return [{"variables": list(group), "unit_constraint": unit_constraint_text(group),
             "added": added}
            for group, added in zip(mechanism.rotations, mechanism.rotations_added)]


def count_operation_modes(ctx, dec, *, zero_dimensional_as_parts: bool = False):
    """Which prime each sign change q -> -q maps each mode and singular-set part to
    (an OperationImages); only where the spec declares rotations (otherwise no
    Singular run, None).  ``zero_dimensional_as_parts``: after a limit stopped the
    decomposition, its zero-dimensional primes are reported as parts, and mapped so."""
    m = ctx.mechanism
    if not m.rotations or dec is None or not dec.modes:
        return None
    index = {name: k + 1 for k, name in enumerate(m.variables)}
    signs = [[index[name] for name in group] for group in m.rotations]
    parts = dec.parts + (dec.zero_dimensional if zero_dimensional_as_parts else ())
    orbits = () if zero_dimensional_as_parts else dec.zero_dimensional
    try:
        v = ctx.run("orbits.sing.j2", "rotations", modes=[ctx.text(g.ideal) for g in dec.modes],
                    parts=[ctx.text(part.ideal) for part in parts],
                    orbits=[ctx.text(o.ideal) for o in orbits], signs=signs)
    except ResourceLimit as e:
        # The modes stand without it; later stages say if the whole run is out of time.
        ctx.log.stopped(e)
        return OperationImages(not_computed=("the operation modes (which primes are the same "
                                             "poses under q -> -q)",))
    mode_images = {mode.id: [] for mode in dec.modes}
    part_images = {i: [] for i in range(1, len(parts) + 1)}
    orbit_images = {i: [] for i in range(1, len(orbits) + 1)}
    for k, group in enumerate(m.rotations, start=1):
        images = [_image(v, f"sign.{k}.mode.{i}") for i in range(1, len(dec.modes) + 1)]
        if 0 in images:
            place = m.rotation_places[k - 1] if k <= len(m.rotation_places) else m.path
            shown = ", ".join(group)
            raise SpecError([f"{place}: rotations[{k - 1}]: the c-space is not invariant "
                             f"under ({shown}) -> -({shown}) (the image of "
                             f"V{images.index(0) + 1} is no mode), so q and -q are not the "
                             "same configuration of this system"])
        for mode, image in zip(dec.modes, images):
            mode_images[mode.id].append({"negated": list(group), "mode": image})
        for i in part_images:
            image = _image(v, f"sign.{k}.part.{i}")
            if image:  # else the part's image was not computed (a time limit upstream)
                part_images[i].append({"negated": list(group), "part": image})
        for i in orbit_images:
            image = _image(v, f"sign.{k}.orbit.{i}")
            if image:  # the points of orbit i go to those of orbit image
                orbit_images[i].append({"negated": list(group), "orbit": image})
    return OperationImages(modes=frozen_map({k: tuple(x) for k, x in mode_images.items()}),
                           parts=frozen_map({k: tuple(x) for k, x in part_images.items()}),
                           orbits=frozen_map({k: tuple(x) for k, x in orbit_images.items()}))


def _image(v: dict, key: str) -> int:
    try:
        return int(v[key])
    except (KeyError, ValueError):
        raise SingularFailed("rotations", f"missing or bad result '{key}'") from None


# -- derived in the report (results.Report.to_json), from the modes' images --------

def rotation_groups(report) -> list[dict]:
    """The spec's rotation groups ({variables, unit_constraint, added}): as the analysis
    wrote them into ``mechanism``, else read off the modes' images (``added`` then
    unknown: None)."""
    given = report.mechanism.get("rotations")
    if given is not None:
        return given
    groups = []
    for mode in report.modes:
        for image in mode.images:
            if image["negated"] not in groups:
                groups.append(image["negated"])
    return [{"variables": list(g), "unit_constraint": unit_constraint_text(g), "added": None}
            for g in groups]


def _orbits(ids, edges) -> list[list]:
    """The classes of ``ids`` joined by ``edges`` (pairs), each sorted as ``ids`` is, in
    the order of their first member."""
    place = {x: k for k, x in enumerate(ids)}
    parent = list(range(len(ids)))

    def root(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for x, y in edges:
        if x in place and y in place:
            a, b = sorted((root(place[x]), root(place[y])))
            parent[b] = a
    classes: dict = {}
    for k, x in enumerate(ids):
        classes.setdefault(root(k), []).append(x)
    return list(classes.values())


def operation_modes(report) -> list[dict] | None:
    """The orbits of the modes' primes under the sign changes q -> -q: the operation
    modes of the real mechanism, {id, modes, dimension}; each prime alone without
    rotations; None where rotations are declared but the images were not computed
    (a time limit stopped the analysis before)."""
    groups = rotation_groups(report)
    if groups and any(len(m.images) < len(groups) for m in report.modes):
        return None
    edges = [(m.id, image["mode"]) for m in report.modes for image in m.images]
    dims = {m.id: m.dimension for m in report.modes}
    return [{"id": k, "modes": ids, "dimension": dims[ids[0]]}
            for k, ids in enumerate(_orbits([m.id for m in report.modes], edges), start=1)]


IMAGE_TOLERANCE = 1e-8  # relative; the numeric values carry 12 digits


def point_images(report) -> list[list[dict]]:
    """Per singular point, its image under q -> -q on each rotation group: the point
    whose values are its own with that group's signs changed, {negated, point}.  Where
    Singular mapped the point's orbit (its zero-dimensional prime, ``orbit_images``),
    the image is looked for in that orbit only: exactly the point when the orbit has
    one, else the conjugate whose values match; otherwise (a report without them)
    among all points, by values (the sign change permutes the singular points of a
    system it leaves invariant)."""
    groups = [g["variables"] for g in rotation_groups(report)]
    values = [[numeric_value(z) for z in p.numeric] for p in report.singular_points]
    out = []
    for p, own in zip(report.singular_points, values):
        images = []
        for group in groups:
            negated = {report.variables.index(n) for n in group if n in report.variables}
            want = [[-z[0], -z[1]] if k in negated else z for k, z in enumerate(own)]
            orbit = next((image["orbit"] for image in p.orbit_images
                          if image["negated"] == list(group)), None)
            among = [(q, theirs) for q, theirs in zip(report.singular_points, values)
                     if (q.generic_point_of is None) == (p.generic_point_of is None)
                     and (orbit is None or q.orbit == orbit)]
            if orbit is not None and len(among) == 1:
                match = among[0][0].id  # the orbit's one point: exact
            else:
                match = next((q.id for q, theirs in among if _same_values(want, theirs)),
                             None)
            if match is not None:
                images.append({"negated": list(group), "point": match})
        out.append(images)
    return out


def _same_values(xs, ys) -> bool:
    for x, y in zip(xs, ys):
        if None in x + y:
            return False
        if abs(complex(*x) - complex(*y)) > IMAGE_TOLERANCE * max(1.0, abs(complex(*y))):
            return False
    return len(xs) == len(ys)


def singular_configurations(report) -> list[dict]:
    """The isolated singular points grouped into configurations of the real mechanism
    (q and -q the same pose): {id, points, real}; each point alone without rotations."""
    points = [p for p in report.singular_points if p.generic_point_of is None]
    real = {p.id: p.real for p in points}
    edges = [(p.id, image["point"]) for p, images in zip(report.singular_points,
                                                         point_images(report))
             for image in images]
    return [{"id": k, "points": ids, "real": real[ids[0]]}
            for k, ids in enumerate(_orbits([p.id for p in points], edges), start=1)]


def part_classes(report) -> list[list[int]]:
    """The positive-dimensional parts of the singular set grouped by q -> -q (1-based
    indices of singular_set)."""
    edges = [(k, image["part"]) for k, part in enumerate(report.singular_set, start=1)
             for image in part.images]
    return _orbits(list(range(1, len(report.singular_set) + 1)), edges)
