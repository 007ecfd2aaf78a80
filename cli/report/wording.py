"""The report's sentences and words shared by its formats (terminal, Markdown, HTML):
the summary, what a mode holds constant, how many of a cone's lines are real."""

from __future__ import annotations

from mmode.report.derived import angle_name, transition_graph
from mmode.report.escaping import printable
from mmode.model.report import Report
from mmode.report.operation_modes import (operation_modes, part_classes, rotation_groups,
                        singular_configurations)


REAL_NOTES = {
    "no": "no real point at all (certified: a nearest real point would be among finitely "
          "many critical or singular points, and none is real): not a configuration of "
          "the real mechanism",
    "singular only": "real points were found only on the mode's singular locus",
    "not shown": "undecided: no real smooth point was found and the certificate did "
                 "not decide (its time limit, or an unlucky random centre)",
}


GLOSSARY = ("c-space = all configurations (the solutions of the equations); mode = an "
            "irreducible component of it, one way the mechanism moves (DOF: its "
            "dimension); tangential = two modes share a tangent direction where they "
            "meet, so the mechanism can change mode smoothly")


def plural(count: int, word: str, many: str | None = None) -> str:
    """'1 run', '2 runs'."""
    return f"{count} {word if count == 1 else (many or word + 's')}"


def _ids(items) -> str:
    items = list(items)
    return ", ".join(items[:-1]) + " and " + items[-1] if len(items) > 1 else "".join(items)


def summary(report: Report) -> list[str]:
    """The analysis in a few sentences: the modes and their DOF, where they meet, which
    meetings are tangential."""
    if report.ideal.get("empty"):
        return ["The c-space is empty: the mechanism cannot be assembled."]
    modes = report.modes
    if not modes:
        return ["No mode was computed (" + (report.message or "see below") + ")."]
    dofs = [m.dimension for m in modes]
    if rotation_groups(report):
        first = _operation_modes_sentence(report)
    elif len(modes) == 1:
        first = f"1 operation mode, of {plural(dofs[0], 'DOF', 'DOF')}"
    elif len(set(dofs)) == 1:
        first = f"{len(modes)} operation modes, each of {plural(dofs[0], 'DOF', 'DOF')}"
    else:
        first = (f"{len(modes)} operation modes, of " + _ids(
            f"{d} ({', '.join(f'V{m.id}' for m in modes if m.dimension == d)})"
            for d in sorted(set(dofs), reverse=True)) + " DOF")
    real = [m for m in modes if m.real_motion]
    if len(real) == len(modes):
        first += ", all of them motions of the real mechanism" if len(modes) > 1 else \
            ", a motion of the real mechanism"
    else:
        others = [f"V{m.id}" for m in modes if not m.real_motion]
        first += (f"; {_ids(others)} {'is' if len(others) == 1 else 'are'} not (or not "
                  "shown to be) a motion of the real mechanism")
    out = [first + "."]
    points = {p.id: p for p in report.singular_points}
    graph = transition_graph(report)
    by_pair: dict = {}
    for e in graph["edges"]:
        by_pair.setdefault(tuple(e["modes"]), []).append(e)
    for (a, b), edges in by_pair.items():
        where = []
        for e in edges:
            p = points.get(e["at"])
            place = (f"along the {report.singular_set[int(e['at'][1:]) - 1].dimension}-"
                     f"dimensional part {e['at']} of the singular set" if e["at"].startswith("S")
                     else e["at"])
            how = {True: f"tangential, i = {e['value']}",
                   False: f"transversal, i = {e['value']}"}.get(e["tangential"], "")
            notes = ", ".join(filter(None, [
                "" if e["at"].startswith("S") or p is None or p.real else "complex", how]))
            where.append(place + (f" ({notes})" if notes else ""))
        at = [w for w in where if not w.startswith("along")]
        along = [w for w in where if w.startswith("along")]
        dof = {f"V{m.id}": m.dimension for m in modes}
        change = (f" (the DOF changes there, {dof[a]} to {dof[b]})" if dof[a] != dof[b]
                  else "")
        out.append(f"{a} and {b} meet " + " and ".join(
            filter(None, ["at " + _ids(at) if at else "", _ids(along)])) + change + ".")
    if len(modes) > 1 and not by_pair:
        out.append("No two modes meet" + (" (as far as computed)." if report.not_computed
                                          else "."))
    tangential = [e for e in graph["edges"] if e["tangential"]
                  and (e["at"] not in points or points[e["at"]].real)]
    if tangential:
        places: dict = {}
        for e in tangential:
            places.setdefault(f"{e['modes'][0]}-{e['modes'][1]}", []).append(e["at"])
        out.append("Tangential meetings, where the mechanism can change mode smoothly: "
                   + "; ".join(f"{pair} at {_ids(at)}" for pair, at in places.items()) + ".")
    undecided = [e["at"] for e in graph["edges"] if e["tangential"] is None]
    if graph["edges"] and all(e["real"] is False for e in graph["edges"]):
        out.append("The modes meet only at complex points: the real mechanism cannot pass "
                   "from one mode to another.")
    elif not tangential and any(e["tangential"] is False and e["real"] is not False
                                for e in graph["edges"]):
        out.append(f"No {'determined' if undecided else 'real'} meeting is tangential: to "
                   "change mode the mechanism must pass through a meeting point where the "
                   "modes cross.")
    if undecided:
        out.append(f"Tangential or transversal: not determined at {_ids(undecided)} "
                   "(where modes meet along a curve or surface, or a time limit cut it off).")
    alone = [p for p in report.singular_points if len(p.modes) == 1 and not p.generic_point_of]
    for p in alone:
        out.append(f"V{p.modes[0]} is singular at {p.id}"
                   f"{'' if p.real else ' (complex)'}, a point of that mode only.")
    if len(report.singular_set) > 1 and rotation_groups(report):
        classes = part_classes(report)
        if len(classes) < len(report.singular_set):
            out.append(f"The {len(report.singular_set)} curves and surfaces of the singular "
                       f"set are {plural(len(classes), 'set')} of configurations (q and -q are the "
                       "same pose): " + "; ".join(" = ".join(f"S{k}" for k in c)
                                                  for c in classes if len(c) > 1) + ".")
    isolated = [p for p in report.singular_points if not p.generic_point_of]
    if isolated and rotation_groups(report):
        configurations = singular_configurations(report)
        out.append(f"The {plural(len(isolated), 'isolated singular point')} "
                   f"{'is' if len(configurations) == 1 else 'are'} "
                   f"{plural(len(configurations), 'configuration')} of the mechanism "
                   "(q and -q are the same pose).")
    if not report.singular_points and not report.singular_set and report.status == "ok":
        out.append("The c-space has no singular point.")
    return out


def _operation_modes_sentence(report: Report) -> str:
    """'5 operation modes (6 primes over Q: q and -q are the same pose), each of 3 DOF'."""
    ops = operation_modes(report)
    if ops is None:
        return (f"{plural(len(report.modes), 'prime')} over Q; which of them are one "
                "operation mode (q and -q are the same pose) was not computed")
    first = (f"{plural(len(ops), 'operation mode')} ({plural(len(report.modes), 'prime')} "
             "over Q: q and -q are the same pose)")
    dofs = [o["dimension"] for o in ops]
    if len(ops) == 1:
        return first + f", of {plural(dofs[0], 'DOF', 'DOF')}"
    if len(set(dofs)) == 1:
        return first + f", each of {plural(dofs[0], 'DOF', 'DOF')}"
    labels = {d: ", ".join(f"O{o['id']}" for o in ops if o["dimension"] == d) for d in dofs}
    return first + ", of " + _ids(f"{d} ({labels[d]})"
                                  for d in sorted(set(dofs), reverse=True)) + " DOF"


def rotations_line(report: Report) -> str | None:
    """'Rotations: (q0, q1, q2, q3), q and -q the same pose; unit constraint ... added
    by mmode', or None without rotations."""
    groups = rotation_groups(report)
    if not groups:
        return None
    said = []
    for g in groups:
        text = f"({', '.join(g['variables'])})"
        if g.get("added") is True:
            text += f", unit constraint {g['unit_constraint']} added by mmode"
        elif g.get("added") is False:
            text += f", unit constraint {g['unit_constraint']} (an equation of the spec)"
        said.append(text)
    return "Rotations (q and -q are the same pose): " + "; ".join(said)


def symmetries_line(report: Report) -> str | None:
    """'Symmetries of the equations: a group of order 12, generated by ...', or None
    where they were not computed."""
    sym = report.symmetries
    if not sym:
        return None
    tested = sym.get("candidates_tested", 0)
    said = (f"{tested} candidate{'s' if tested != 1 else ''} tested exactly" if tested
            else "no candidate")
    if sym.get("search_cut"):
        said += "; the search was cut at its bounds, the group may be larger"
    if sym.get("order", 1) == 1:
        return f"Symmetries of the equations: none found ({said})"
    # The search proposes maps by the variables' roles: what it finds is a subgroup
    # (every element proven), not always the whole group; a declaration adds to it.
    return (f"Symmetries of the equations (signed permutations of the variables mapping "
            f"the ideal onto itself): found a group of order {sym['order']}, generated by "
            + "; ".join(sym.get("generators", [])) + f" ({said}; the whole group may be "
            "larger)")


def same_pose(report: Report) -> dict:
    """Per singular point id, the other points that are the same configuration (the
    whole class under the sign changes, not only the images under each)."""
    out = {p.id: [] for p in report.singular_points}
    for configuration in singular_configurations(report):
        for point in configuration["points"]:
            out[point] = [q for q in configuration["points"] if q != point]
    return out


def carried_words(carried_from: dict) -> str:
    """The sentence of a point whose local facts were carried by a sign change (the text
    and HTML reports): from where, by which sign change, and what was computed here
    anyway (the pairs left to the modular route)."""
    group = ", ".join(carried_from["negated"])
    left = ", ".join(f"V{i}-V{j}" for i, j in carried_from.get("not_carried") or ())
    again = (f"not computed again, except the intersection multiplicities of {left}: "
             "left to the modular route, computed at these points" if left
             else "not computed again")
    return (f"Local facts carried from {', '.join(carried_from['points'])} by the sign "
            f"change ({group}) -> -({group}), which maps those points onto these and "
            f"permutes the modes ({again})")


def held_constant(report: Report, mode) -> str:
    """What a mode keeps fixed, in the linkage's terms where it can be read off its
    generators: joint angles (both c and s fixed: locked at that angle) and other
    variables at a rational value; '' if nothing."""
    import math
    from mmode.report.derived import constant_values
    from mmode.algebra.polynomials import fraction_text
    values = constant_values(mode.generators, report.variables)
    said, paired = [], set()
    for c, s in report.angles:
        if c in values and s in values:
            degrees = math.degrees(math.atan2(values[s], values[c]))
            said.append(f"{angle_name((c, s))} = {degrees:.4g}°")
            paired |= {c, s}
    said += [f"{printable(v)} = {fraction_text(x)}" for v, x in values.items()
             if v not in paired]
    return ", ".join(said)


def _real_lines_words(component, variables, point) -> str:
    """', all real' / ', 1 of them real' / ', none real: complex' for a cone component's
    lines, ', real' for a linear space at a real point, '' where not determined."""
    from dataclasses import asdict
    from mmode.report.derived import real_lines
    if component.dimension > 1:
        # A linear space (degree 1) over the point's field, which is real at a real point.
        return ", real" if component.degree == 1 and point.real else ""
    count = real_lines(asdict(component), variables, point.field.degree, point.real)
    if count is None:
        return ""
    if count == component.degree:
        return ", real" if count == 1 else ", all real"
    if count == 0:
        return ", none real (complex conjugate)" if component.degree > 1 else ", complex"
    return f", {count} of them real"
