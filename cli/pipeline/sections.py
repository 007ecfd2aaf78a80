"""A part's two sections compared (pure: run at assembly, on the stages' outputs).

Each positive-dimensional part of the singular set has its generic point on a
first section and, where its values are not already the least possible, on a
second.  The multiplicities and intersection multiplicities are upper
semicontinuous along the part: where the sections differ, the smaller values are
the better bounds of the generic ones, and the report says which it shows.
"""

from __future__ import annotations

from mmode.stages.records import Points, PointLocal, Shown

INF = float("inf")


def compare_sections(points: Points, at: dict[int, PointLocal], least: dict[int, int],
                     variables: list[str]) -> dict[int, Shown]:
    """For each part's first section (orbit index): which orbit's values are shown and
    the section note.  ``at``: the local results in force (confirmations applied);
    ``variables``: the user's names."""
    orbits = points.orbits
    shown: dict[int, Shown] = {}
    for k, second in least.items():
        where = orbits[second].route.replace("coordinate section ", "")
        route = orbits[k].route.split("; checked on a second section")[0]
        shown[k] = Shown(k, route + ": the values there are the least possible (every "
                         "e(V_k) = 1, every i = 1, the multiplicity the number of "
                         "top-dimensional modes through the part), so they are the "
                         "generic ones by upper semicontinuity; the second section "
                         f"{where} was not needed")
    skipped = set(least.values())
    first = {o.generic_of: k for k, o in enumerate(orbits)
             if o.generic_of is not None and not o.check}
    for s, second in enumerate(orbits):
        if not second.check or s in skipped or second.generic_of not in first:
            continue
        k = first[second.generic_of]
        orbit, p, q = orbits[k], at.get(k), at.get(s)
        if p is None or not orbit.points or p.multiplicity is None:
            continue
        if q is None or not second.points or q.multiplicity is None:
            shown[k] = Shown(k, orbit.route + ": the analysis on the second section did not "
                             "finish, so the values are not checked there")
            continue
        where = second.route.replace("coordinate section ", "")
        here = ", ".join(f"{variables[i]} = {c}" for i, c in orbit.section) or orbit.route
        pairs, differ = _compared(p, q, where)
        smaller = all((y if y is not None else INF) <= (x if x is not None else INF)
                      for x, y in pairs)
        larger = all((y if y is not None else INF) >= (x if x is not None else INF)
                     for x, y in pairs)
        same_cone = _cone_shape(q) == _cone_shape(p)
        if smaller and larger and not same_cone:
            differ.append(f"the tangent cone's components differ on {where}")
        if not differ:
            kept, text = k, ": the invariants agree"
        elif smaller and not larger:
            # the first section's point is special: the second one's whole point is shown
            kept = s
            text = (f": on the first section {here} they were larger ("
                    + "; ".join(differ) + "), a special point there; these, the smaller, "
                    "are upper bounds of the generic values by upper semicontinuity "
                    "(equal to them unless this section is special too)")
        elif larger and same_cone:
            kept, text = k, (": the second section " + where + " gave larger values (" +
                             "; ".join(differ) + "), a special point there; these are upper "
                             "bounds of the generic values by upper semicontinuity")
        else:
            kept, text = k, (": the two sections disagree (" + "; ".join(differ) + "), neither "
                             "is shown to be generic: these values are only upper bounds of "
                             "the generic ones")
        shown[k] = Shown(kept, orbits[kept].route + text, second_section_agrees=not differ)
    return shown


def _compared(p: PointLocal, q: PointLocal, where: str):
    """The (first, second) values of every invariant the two sections' points have,
    and the differences in words."""
    pairs, differ = [(p.multiplicity, q.multiplicity)], []
    if q.multiplicity != p.multiplicity:
        differ.append(f"multiplicity {p.multiplicity} and {q.multiplicity} on {where}")
    for m in sorted(set(p.mode_multiplicities) | set(q.mode_multiplicities)):
        x, y = p.mode_multiplicities.get(m), q.mode_multiplicities.get(m)
        pairs.append((x, y))
        if x != y:
            differ.append(f"e(V{m}) {x} and {y} on {where}")
    # every pair either section has (one only the second has is a difference too)
    ours = {tuple(im.modes): im.value for im in p.intersections}
    theirs = {tuple(im.modes): im.value for im in q.intersections}
    for modes in sorted(set(ours) | set(theirs)):
        x, y = ours.get(modes), theirs.get(modes)
        pairs.append((x, y))
        if x != y or (modes in ours) != (modes in theirs):
            differ.append(f"i(V{modes[0]}, V{modes[1]}) {_said(x)} and {_said(y)} on {where}")
    return pairs, differ


def _said(value) -> str:
    return "none" if value is None else str(value)


def _cone_shape(facts: PointLocal) -> tuple:
    """What the tangent cone's components are, up to the section's coordinates."""
    comps = facts.tangent_cone.components if facts.tangent_cone else []
    return (tuple(sorted(c.multiplicity for c in comps if not c.embedded)),
            tuple(sorted((c.dimension, c.degree) for c in comps if not c.embedded)))
