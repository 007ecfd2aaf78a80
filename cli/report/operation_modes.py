"""The views of a report under q -> -q, derived from the images the rotations stage
recorded (``Mode.images``, ``SingularSetPart.images``, ``SingularPoint.orbit_images``):
the operation modes, the orbits of the primes under the group the sign changes
generate; the parts that are the same poses; and the singular points grouped into
configurations."""

from __future__ import annotations

from mmode.report.derived import numeric_value
from mmode.stages.rotations import unit_constraint_text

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
