"""Formatters: one interface, one class per ``--format``."""

from __future__ import annotations

import json
import os
import re
import shutil
from enum import Enum

from .derived import angle_name, joint_angles, transition_graph
from .results import Report
from .rotations import (operation_modes, part_classes, rotation_groups,
                        singular_configurations)


def printable(text: str, multiline: bool = False) -> str:
    """``text`` with every character Python's repr() would escape shown as an escape.

    That is C0 and C1 controls, DEL, format characters (bidi overrides and isolates,
    zero-width joiners, BOM, ...), surrogates, private-use and unassigned code points
    and every separator but the ASCII space: none of them can then drive a terminal
    (ESC sequences, window titles) or disguise text (bidi reordering, invisible
    characters). With ``multiline`` the newlines stay (trailing ones are dropped);
    otherwise a newline is shown as ``\\n`` so that the text stays on one line.
    Backslashes are not doubled, so a typed ``\\x1b`` looks the same as an escaped
    ESC; the JSON report carries the exact text.
    """
    if multiline:
        text = text.rstrip("\n")
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or (multiline and c == "\n") else _escape(c)
                   for c in text)


def _escape(char: str) -> str:
    code = ord(char)
    named = {"\n": "\\n", "\t": "\\t", "\r": "\\r"}.get(char)
    if named:
        return named
    return (f"\\x{code:02x}" if code <= 0xFF else
            f"\\u{code:04x}" if code <= 0xFFFF else f"\\U{code:08x}")


# Markdown: user text must not open HTML or comments (<), entities (&#x202e; would
# render the character escaped above), code spans, links or images ([), table cells
# (|); backslashes are doubled so that none of these escapes can be undone.
_MD_INLINE = re.compile(r"([\\`<&|\[])")
# ... nor, at the start of a line, a heading, quote, list item, thematic break, setext
# underline or fence (the match's last character is escaped); nor, at the end of a
# line, a heading's closing #s.
_MD_BLOCK_START = re.compile(r"[#>+*=_~-]|\d+[.)]")


def markdown_text(text: str, multiline: bool = False) -> str:
    """``printable(text)`` escaped so that it cannot change the Markdown structure
    around it; the first line is taken to follow a label on the same line."""
    lines = _MD_INLINE.sub(r"\\\1", printable(text, multiline)).split("\n")
    for k, line in enumerate(lines):
        if k:  # leading spaces would make an indented code block after a blank line
            line = line.lstrip(" ")
            start = _MD_BLOCK_START.match(line)
            if start:
                line = line[:start.end() - 1] + "\\" + line[start.end() - 1:]
        if line.endswith("#"):
            line = line[:-1] + "\\#"
        lines[k] = line
    return "\n".join(lines)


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


def same_pose(report: Report) -> dict:
    """Per singular point id, the other points that are the same configuration (the
    whole class under the sign changes, not only the images under each)."""
    out = {p.id: [] for p in report.singular_points}
    for configuration in singular_configurations(report):
        for point in configuration["points"]:
            out[point] = [q for q in configuration["points"] if q != point]
    return out


def held_constant(report: Report, mode) -> str:
    """What a mode keeps fixed, in the linkage's terms where it can be read off its
    generators: joint angles (both c and s fixed: locked at that angle) and other
    variables at a rational value; '' if nothing."""
    import math
    from .derived import constant_values
    from .polynomials import fraction_text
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


def colour_enabled(stream) -> bool:
    """Colour on a terminal, unless NO_COLOR is set (https://no-color.org)."""
    return (not os.environ.get("NO_COLOR") and hasattr(stream, "isatty") and stream.isatty())


class Formatter:
    """Turns a Report into the text written to stdout."""

    def format(self, report: Report) -> str:  # pragma: no cover - interface
        raise NotImplementedError


class JsonFormatter(Formatter):
    def format(self, report: Report) -> str:
        # ensure_ascii escapes every character outside printable ASCII (C0, DEL, C1,
        # bidi, zero-width, lone surrogates) as \uXXXX: the output cannot drive a
        # terminal, and the values stay the user's exact text once parsed.
        return json.dumps(report.to_json(), indent=2, ensure_ascii=True) + "\n"


def _verdict(im) -> str:
    if im.value is None and im.intersection_length < 0:
        return "the modes meet along a curve or surface here, not in an isolated point"
    if im.value is None:
        return "not determined"
    if im.tangential:
        return (f"tangential: the modes share a tangent direction (i = {im.value} > "
                f"{im.rees_bound}); a smooth transition between them is possible")
    return f"transversal (i = {im.value}); the mechanism must stop to change mode"


def _real_lines_words(component, variables, point) -> str:
    """', all real' / ', 1 of them real' / ', none real: complex' for a cone component's
    lines, ', real' for a linear space at a real point, '' where not determined."""
    from dataclasses import asdict
    from .derived import real_lines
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


def _generic_point_lines(report: Report, p) -> list[str]:
    """What a generic point of a part of the singular set stands for, and its route."""
    part = report.singular_set[p.generic_point_of - 1]
    k = p.generic_point_of
    if not p.section_planes:  # random planes: the analysis is of V itself at the point
        return [f"A generic point of the {part.dimension}-dimensional part {k} of the "
                f"singular set ({p.section or 'random hyperplane section'}): what holds "
                "here holds along that part"]
    return [f"A generic point of the {part.dimension}-dimensional part S{k} of the singular "
            f"set, analysed within its section L by coordinate planes through it (L meets S{k} "
            f"in finitely many points, so pairs of modes meet in an isolated point of V ∩ L): "
            f"the multiplicity, the tangent cone (transversal to S{k}) and the intersection "
            f"multiplicities hold along S{k}",
            f"Route: {p.section}"]


def _meetings(point) -> str:
    """One cell: each pair's intersection multiplicity and how they meet."""
    cells = []
    for im in point.intersection_multiplicities:
        how = {True: ", tangential", False: ", transversal"}.get(im.tangential, "")
        value = "?" if im.value is None else str(im.value)
        cells.append(f"V{im.modes[0]}-V{im.modes[1]}: {value}{how}")
    return "; ".join(cells)


def _pair_label(im, report=None) -> str:
    if report is not None:
        dims = [report.modes[m - 1].dimension for m in im.modes]
        if dims[0] != dims[1]:  # kinematotropy: the DOF changes across the point
            return (f"V{im.modes[0]} ({dims[0]} DOF) and V{im.modes[1]} ({dims[1]} DOF)")
    return f"V{im.modes[0]} and V{im.modes[1]}"


class _TextFormatter(Formatter):
    """Shared layout of the terminal and Markdown reports."""

    heading = "{}"
    subheading = "{}"
    code = "{}"

    def table(self, header, rows) -> list[str]:
        raise NotImplementedError

    def text(self, text: str, multiline: bool = False) -> str:
        """Text that does not come from mmode, made safe to print in this format."""
        return printable(text, multiline)

    def paragraph(self, label: str, text: str) -> list[str]:
        """``label: text``, the text's further lines indented under it."""
        first, *more = self.text(text, multiline=True).split("\n")
        return [f"{label}: {first}"] + [f"  {line}" if line else "" for line in more]

    def format(self, report: Report) -> str:
        mechanism = report.mechanism
        out = [self.heading.format(f"mmode: {self.text(mechanism['name'])}")]
        for key in ("source", "description"):  # build_report gives no description today
            if mechanism.get(key):
                out += self.paragraph(key.capitalize(), mechanism[key])
        out.append(f"Variables: {self.text(', '.join(report.variables))}")
        if report.angles:
            out.append("Joint angles: " + ", ".join(
                f"{angle_name(pair)} = atan2({self.text(pair[1])}, {self.text(pair[0])})"
                for pair in report.angles))
        rotations = rotations_line(report)
        if rotations:
            out.append(self.text(rotations))
        out.append(f"Glossary: {GLOSSARY}")
        ideal = report.ideal
        if ideal.get("empty"):
            out += ["", "The constraint ideal is the unit ideal: the c-space is empty."]
            return "\n".join(out + self.footer(report)) + "\n"
        out += ["", self.subheading.format("Summary")] + summary(report)
        out += self.graph(report)
        if ideal.get("radical") is not None:
            out += ["", f"Constraint ideal: {'radical' if ideal['radical'] else 'not radical'}, "
                    f"{'prime' if ideal['prime'] else 'not prime'} (radical: no component "
                    "counted twice; prime: a single mode); "
                    f"c-space dimension {ideal['dimension']}"]
        if report.modes:
            out += ["", self.subheading.format(f"Motion modes ({len(report.modes)}, "
                                               "irreducible over Q)")]
            rows = []
            for m in report.modes:
                rows.append([f"V{m.id}", str(m.dimension),
                             "?" if m.smooth is None else ("yes" if m.smooth else "no"),
                             self._real(m, report.status), ", ".join(m.generators)])
            out += self.table(["mode", "DOF", "smooth", "real", "generators"], rows)
            shown = {self._real(m, report.status) for m in report.modes}
            for word, meaning in REAL_NOTES.items():
                if word in shown:
                    out.append(f"  real = {word}: {meaning}")
            for m in report.modes:
                held = held_constant(report, m)
                if held and m.dimension > 0:  # a rigid assembly has no motion to keep it in
                    out.append(f"  V{m.id} keeps {held} throughout its motion")
            for m in report.modes:
                for c in m.singular_locus:
                    out.append(f"  singular locus of V{m.id}: dimension {c.dimension}: "
                               + self.code.format(", ".join(c.generators)))
        same_part = {k: c for c in part_classes(report) for k in c}
        for k, part in enumerate(report.singular_set, start=1):
            others = [j for j in same_part[k] if j != k]
            pose = (f" (the same poses as part {', '.join(map(str, others))}: q and -q)"
                    if others else "")
            out.append(f"Singular set part {k}, dimension {part.dimension} "
                       f"({'; '.join(part.sources)}){pose}: "
                       + self.code.format(", ".join(part.generators)))
        out += self.operation_modes(report)
        points = report.singular_points
        if not points and report.modes:
            out += ["", self.subheading.format("Singular points")]
            out.append("none" + ("" if report.status == "ok" and not report.not_computed
                                 else " found before the limit (see Not computed)")
                       + ("" if report.singular_set else
                          ": every mode is smooth and no two modes meet"
                          if report.status == "ok" else ""))
        if points:
            generic = sum(p.generic_point_of is not None for p in points)
            title = f"Singular points ({len(points) - generic} isolated" + (
                f", {generic} generic points of singular-set parts)" if generic else ")")
            out += ["", self.subheading.format(title)]
            rows = []
            with_a = any(p.field.degree > 2 for p in points)
            poses = same_pose(report) if rotation_groups(report) else None
            for p in points:
                row = [p.id, "(" + ", ".join(p.coordinates) + ")"]
                if with_a:
                    row.append(f"{p.field.generator} = {p.field.root_numeric}"
                               if p.field.degree > 2 else "")
                if poses is not None:
                    row.append(", ".join(poses[p.id]) or "-")
                rows.append(row + ["yes" if p.real else "no",
                                   ", ".join(f"V{m}" for m in p.modes),
                                   "" if p.multiplicity is None else str(p.multiplicity),
                                   _meetings(p)])
            header = ["point", "coordinates"] + (["where"] if with_a else []) + \
                (["same pose"] if poses is not None else [])
            out += self.table(header + ["real", "modes", "mult", "meetings (i_q)"], rows)
            if report.angles:
                out += ["", "Joint angles in degrees (atan2(s, c) of the numeric values):"]
                rows = []
                for p in points:
                    angles = joint_angles(report, p)
                    rows.append([p.id] + (["%.4g" % a["degrees"] for a in angles] if p.real
                                          else ["complex point: no real angle"]
                                          + [""] * (len(angles) - 1)))
                out += self.table(["point"] + [a["angle"] for a in joint_angles(report, points[0])],
                                  rows)
            seen_orbits = set()
            for p in points:
                if p.orbit in seen_orbits:
                    continue
                seen_orbits.add(p.orbit)
                out += ["", self.subheading.format(self._orbit_title(points, p))]
                if p.generic_point_of:
                    out += _generic_point_lines(report, p)
                mults = ", ".join(f"e(V{m}) = {e}" for m, e in p.mode_multiplicities.items())
                if p.multiplicity is not None:
                    of = (f" along S{p.generic_point_of} (of V ∩ L at the point)"
                          if p.generic_point_of and p.section_planes else "")
                    out.append(f"Multiplicity of V{of}: {p.multiplicity} (Hilbert-Samuel, counts the "
                               f"top-dimensional modes through the point); {mults}")
                if p.field.degree > 1:
                    roots = ", ".join(f"{q.field.generator} = {q.field.root if q.field.degree == 2 else q.field.root_numeric}"
                                      f" at {q.id}" for q in points if q.orbit == p.orbit)
                    out.append(f"Field: Q({p.field.generator}), {p.field.minpoly} = 0 ({roots}); the results "
                               "hold at each conjugate point")
                if p.tangent_cone:
                    tc = p.tangent_cone
                    out.append("Tangent cone (coordinates centred at the point): "
                               + self.code.format(", ".join(tc.generators)))
                    comps = [c for c in tc.components if not c.embedded]
                    desc = " ∪ ".join(
                        ("(L%d)^%d" % (k, c.multiplicity) if c.multiplicity > 1 else f"L{k}")
                        for k, c in enumerate(comps, start=1))
                    field = "Q" if p.field.degree == 1 else f"Q({p.field.generator})"
                    lines = sum(c.degree for c in comps if c.dimension == 1)
                    over_c = (f"; {lines} line{'s' if lines != 1 else ''} over C" if lines and
                              all(c.dimension == 1 for c in comps) else "")
                    out.append(f"  = {desc}: {len(comps)} component"
                               f"{'s' if len(comps) != 1 else ''} over {field}{over_c}")
                    for k, c in enumerate(comps, start=1):
                        real = _real_lines_words(c, report.variables, p)
                        conj = (f", degree {c.degree} ({c.degree} lines, conjugate over "
                                f"{field}{real.replace(', ', '; ', 1)})"
                                if c.dimension == 1 and c.degree > 1 else
                                (f", degree {c.degree}" if c.degree and c.degree > 1 else "")
                                + (f" ({real[2:]})" if real else ""))
                        out.append(f"  L{k}: dimension {c.dimension}, multiplicity "
                                   f"{c.multiplicity}{conj}: "
                                   + self.code.format(", ".join(c.generators)))
                for im in p.intersection_multiplicities:
                    value = "?" if im.value is None else str(im.value)
                    along = (f" (within the section, transversal to S{p.generic_point_of}; "
                             f"holds along S{p.generic_point_of})"
                             if p.generic_point_of and p.section_planes else "")
                    out.append(f"i_q({_pair_label(im, report)}) = {value}{along}: "
                               f"{_verdict(im)}")
                    out.append(f"  method: {im.method}")
                    if im.hilbert_samuel_polynomial:
                        out.append(f"  Hilbert-Samuel polynomial: H(n) = "
                                   f"{im.hilbert_samuel_polynomial}")
        return "\n".join(out + self.footer(report)) + "\n"

    @staticmethod
    def _real(mode, status: str) -> str:
        """The 'real' column: a real motion, an isolated real configuration, or neither."""
        if mode.dimension == 0:
            return {True: "yes (rigid)", False: "no"}.get(mode.real_points, "?")
        if mode.real_motion:
            return "yes"
        if mode.real_motion is False:
            return "no"
        if mode.real_points:
            return "singular only"
        return "?" if status != "ok" else "not shown"

    def operation_modes(self, report: Report) -> list[str]:
        """The table of operation modes (orbits of the primes under q -> -q), where the
        spec declares rotations."""
        if not rotation_groups(report):
            return []
        ops = operation_modes(report)
        if ops is None:
            return ["", "Operation modes: not computed (which primes are the same poses, "
                    "q and -q)"]
        rows = [[f"O{o['id']}", str(o["dimension"]), ", ".join(f"V{m}" for m in o["modes"])]
                for o in ops]
        return ["", self.subheading.format(f"Operation modes ({len(ops)}; q and -q are the "
                                           "same pose)")] + \
            self.table(["operation mode", "DOF", "primes over Q"], rows)

    def graph(self, report: Report) -> list[str]:
        """The mode-transition graph, where the format can draw one."""
        return []

    def _orbit_title(self, points, p) -> str:
        ids = [q.id for q in points if q.orbit == p.orbit]
        return "At " + ", ".join(ids)

    def footer(self, report: Report) -> list[str]:
        runs = report.timings["runs"]
        # The path comes from --singular, $MMODE_SINGULAR or PATH: the user's text too.
        lines = ["", f"Singular {self.text(report.singular['version'])} "
                     f"({self.text(report.singular['path'])}); "
                     f"{plural(len(runs), 'run')}, {sum(runs.values()):.2f} s in Singular"]
        if report.status != "ok":
            lines.append(f"INCOMPLETE: {self.text(report.message or '')}")
        if report.not_computed:
            lines.append("Not computed (what is not shown here is unknown, not absent): "
                         + self.text("; ".join(report.not_computed)))
        return lines


_BOLD, _GREEN, _YELLOW, _RED, _RESET = "\x1b[1m", "\x1b[32m", "\x1b[33m", "\x1b[31m", "\x1b[0m"
_SUBHEADINGS = re.compile(r"^(Summary|Motion modes \(|Operation modes \(|Singular points|At q|Not computed|"
                          r"INCOMPLETE|Joint angles in degrees)")


class TerminalFormatter(_TextFormatter):
    """Plain text; the last column of a table is wrapped at ``width`` (None: never) between
    its items, so that every generator is shown in full."""

    heading = "{}"
    subheading = "{}"

    def __init__(self, width: int | None = 100, colour: bool = False):
        self.width, self.colour = width, colour

    @classmethod
    def for_stream(cls, stream, wide: bool = False) -> "TerminalFormatter":
        """Wrapped to the terminal (100 columns off a terminal), coloured on one."""
        tty = hasattr(stream, "isatty") and stream.isatty()
        width = None if wide else (max(60, shutil.get_terminal_size((100, 24)).columns)
                                   if tty else 100)
        return cls(width=width, colour=colour_enabled(stream))

    def table(self, header, rows) -> list[str]:
        widths = [max(len(str(r[k])) for r in [header] + rows) for k in range(len(header))]
        indent = sum(widths[:-1]) + 2 * (len(widths) - 1)
        if self.width is not None and indent + widths[-1] > self.width:
            widths[-1] = max(len(header[-1]), self.width - indent, 24)
        fmt = "  ".join("{:<%d}" % w for w in widths)
        out = [fmt.format(*header).rstrip(), fmt.format(*["-" * w for w in widths])]
        for r in rows:
            first, *more = _wrap_items(str(r[-1]), widths[-1])
            out.append(fmt.format(*r[:-1], first).rstrip())
            out += [" " * indent + line for line in more]
        return out

    def format(self, report: Report) -> str:
        text = super().format(report)
        if not self.colour:
            return text
        lines = []
        for k, line in enumerate(text.split("\n")):
            if k == 0 or _SUBHEADINGS.match(line):
                line = _BOLD + line + _RESET
            line = re.sub(r"\btangential\b", _GREEN + "tangential" + _RESET, line)
            line = re.sub(r"\btransversal\b", _YELLOW + "transversal" + _RESET, line)
            line = line.replace("INCOMPLETE", _RED + "INCOMPLETE" + _RESET)
            lines.append(line)
        return "\n".join(lines)


def _wrap_items(text: str, width: int) -> list[str]:
    """Lines of at most ``width`` characters, broken after the ', ' between items (inside
    an item that is itself too long, at a space before a sign); never cut."""
    items = text.split(", ")
    lines, line = [], ""
    for k, item in enumerate(items):
        piece = item + ("," if k < len(items) - 1 else "")
        candidate = f"{line} {piece}" if line else piece
        if len(candidate) <= width or not line:
            line = candidate
        else:
            lines.append(line)
            line = piece
        while len(line) > width:  # one long generator: break before a + or -
            cut = max(line.rfind(" + ", 0, width), line.rfind(" - ", 0, width))
            if cut <= 0:
                break
            lines.append(line[:cut])
            line = "  " + line[cut + 1:]
    lines.append(line)
    return lines


class MarkdownFormatter(_TextFormatter):
    heading = "# {}"
    subheading = "## {}"
    code = "`{}`"

    def text(self, text: str, multiline: bool = False) -> str:
        return markdown_text(text, multiline)

    def table(self, header, rows) -> list[str]:
        esc = [[str(c).replace("|", "\\|") for c in r] for r in rows]
        # The blank line ends the table: a text line right after it would be a row.
        return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + \
            ["| " + " | ".join(r) + " |" for r in esc] + [""]

    def format(self, report: Report) -> str:
        # Markdown needs blank lines around tables and hard breaks between lines
        # (not inside the fenced Mermaid block).
        lines, fenced = [], False
        for line in super().format(report).splitlines():
            if line.startswith("```"):
                fenced = not fenced
            elif line and not fenced and not line.startswith(("|", "#")):
                line += "  "
            lines.append(line)
        return "\n".join(lines) + "\n"

    def graph(self, report: Report) -> list[str]:
        if not report.modes:
            return []
        return ["", "Mode-transition graph (thick: tangential, thin: transversal, dotted: "
                "not determined; labels: where, and i_q):", ""] + mermaid(report)


def mermaid(report: Report) -> list[str]:
    """The transition graph as a Mermaid flowchart (every label is mmode's own text)."""
    graph = transition_graph(report)
    lines = ["```mermaid", "graph LR"]
    for node in graph["nodes"]:
        real = {True: "", False: ", no real motion"}.get(node["real_motion"], ", real?")
        lines.append(f'  {node["id"]}(["{node["id"]}: {plural(node["dof"], "DOF", "DOF")}{real}"])')
    for e in graph["edges"]:
        value = "?" if e["value"] is None else e["value"]
        link = {True: "===", False: "---"}.get(e["tangential"], "-.-")
        how = {True: ", tangential", False: ""}.get(e["tangential"], "")
        if e["real"] is False:  # no configuration of the real mechanism
            link, how = "-.-", how + ", complex"
        lines.append(f'  {e["modes"][0]} {link}|"{e["at"]}: i = {value}{how}"| {e["modes"][1]}')
    return lines + ["```"]


class OutputFormat(str, Enum):
    terminal = "terminal"
    json = "json"
    markdown = "markdown"
    html = "html"

    def formatter(self, stream=None, wide: bool = False, scripts_dir=None) -> Formatter:
        """The formatter for output to ``stream`` (a terminal: wrapped to it, coloured
        unless NO_COLOR); ``scripts_dir``: a --keep-scripts run folder (HTML)."""
        if self is OutputFormat.terminal:
            return TerminalFormatter.for_stream(stream, wide)
        if self is OutputFormat.html:
            from .html import HtmlFormatter
            return HtmlFormatter(scripts_dir)
        return {"json": JsonFormatter, "markdown": MarkdownFormatter}[self.value]()
