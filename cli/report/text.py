"""The layout the terminal and Markdown reports share (``_TextFormatter``); each of
them says how a heading, a table and code are written."""

from __future__ import annotations

from mmode.report.derived import angle_name, joint_angles
from mmode.report.escaping import printable
from mmode.report.interface import Formatter
from mmode.model.report import Report
from mmode.report.operation_modes import operation_modes, part_classes, rotation_groups
from mmode.report.wording import (GLOSSARY, REAL_NOTES, _real_lines_words, carried_words, held_constant,
                      plural, rotations_line, same_pose, summary, symmetries_line)


def _verdict(im) -> str:
    if im.value is None and im.intersection_length < 0:
        return "the modes meet along a curve or surface here, not in an isolated point"
    if im.value is None:
        return "not determined"
    if im.tangential:
        return (f"tangential: the modes share a tangent direction (i = {im.value} > "
                f"{im.rees_bound}); a smooth transition between them is possible")
    return f"transversal (i = {im.value}); the mechanism must stop to change mode"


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


MOBILITY_LABEL = "Mobility (kernel of the equations' Jacobian at the point)"


def mobility_words(report: Report, point) -> str | None:
    """The instantaneous DOF beside the DOF of the modes through the point ("2
    instantaneous DOF; modes V1, V2 of 1 DOF each pass"); None where not computed."""
    dof = point.instantaneous_dof
    if dof is None:
        return None
    words = f"{dof} instantaneous DOF"
    if point.instantaneous_dof_radical is not None:
        words += (f", {point.instantaneous_dof_radical} of the radical (the equations do not "
                  "generate it)")
    dims = [(m, report.modes[m - 1].dimension) for m in point.modes]
    if len(dims) == 1:
        words += f"; mode V{dims[0][0]} of {dims[0][1]} DOF passes"
    elif dims and len({d for _, d in dims}) == 1:
        words += (f"; modes {', '.join(f'V{m}' for m, _ in dims)} of {dims[0][1]} DOF "
                  "each pass")
    elif dims:
        words += f"; modes {', '.join(f'V{m} ({d} DOF)' for m, d in dims)} pass"
    return words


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
        symmetries = symmetries_line(report)
        if symmetries:
            out += ["", self.text(symmetries)]
        if report.modes:
            out += ["", self.subheading.format(f"Motion modes ({len(report.modes)}, "
                                               "irreducible over Q)")]
            rows = []
            for m in report.modes:
                rows.append([f"V{m.id}", str(m.dimension),
                             "?" if m.smooth is None else ("yes" if m.smooth else "no"),
                             self._real(m, report.status),
                             self.code.format(", ".join(m.generators))])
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
            stop = "the step that failed" if report.status == "failed" else "the limit"
            out.append("none" + ("" if report.status == "ok" and not report.not_computed
                                 else f" found before {stop} (see Not computed)")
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
                row = [p.id, self.code.format("(" + ", ".join(p.coordinates) + ")")]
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
                mobility = mobility_words(report, p)
                if mobility:
                    out.append(f"{MOBILITY_LABEL}: {mobility}")
                mults = ", ".join(f"e(V{m}) = {e}" for m, e in p.mode_multiplicities.items())
                if p.multiplicity is not None:
                    of = (f" along S{p.generic_point_of} (of V ∩ L at the point)"
                          if p.generic_point_of and p.section_planes else "")
                    out.append(f"Multiplicity of V{of}: {p.multiplicity} (Hilbert-Samuel, counts the "
                               f"top-dimensional modes through the point); {mults}")
                if p.field.degree > 1:
                    roots = ", ".join(self.code.format(
                        f"{q.field.generator} = "
                        f"{q.field.root if q.field.degree == 2 else q.field.root_numeric}")
                        + f" at {q.id}" for q in points if q.orbit == p.orbit)
                    out.append(f"Field: Q({p.field.generator}), "
                               f"{self.code.format(p.field.minpoly + ' = 0')} ({roots}); the results "
                               "hold at each conjugate point")
                if p.carried_from:
                    out.append(carried_words(p.carried_from))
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
                        out.append("  Hilbert-Samuel polynomial: " + self.code.format(
                            f"H(n) = {im.hilbert_samuel_polynomial}"))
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
