"""Formatters: one interface, one class per ``--format``."""

from __future__ import annotations

import json
import re
from enum import Enum

from .results import Report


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
        ideal = report.ideal
        if ideal.get("empty"):
            out += ["", "The constraint ideal is the unit ideal: the c-space is empty."]
            return "\n".join(out + self.footer(report)) + "\n"
        if ideal.get("radical") is not None:
            out.append(f"Constraint ideal: {'radical' if ideal['radical'] else 'not radical'}, "
                       f"{'prime' if ideal['prime'] else 'not prime'}; "
                       f"c-space dimension {ideal['dimension']}")
        if report.modes:
            out += ["", self.subheading.format(f"Motion modes ({len(report.modes)}, "
                                               "irreducible over Q)")]
            rows = []
            for m in report.modes:
                gens = ", ".join(m.generators)
                rows.append([f"V{m.id}", str(m.dimension),
                             "?" if m.smooth is None else ("yes" if m.smooth else "no"),
                             self._real(m, report.status),
                             gens if len(gens) <= 64 else gens[:61] + "..."])
            out += self.table(["mode", "DOF", "smooth", "real", "generators"], rows)
            shown = {self._real(m, report.status) for m in report.modes}
            for word, meaning in REAL_NOTES.items():
                if word in shown:
                    out.append(f"  real = {word}: {meaning}")
            for m in report.modes:
                for c in m.singular_locus:
                    out.append(f"  singular locus of V{m.id}: dimension {c.dimension}: "
                               + self.code.format(", ".join(c.generators)))
        for k, part in enumerate(report.singular_set, start=1):
            out.append(f"Singular set part {k}, dimension {part.dimension} "
                       f"({'; '.join(part.sources)}): "
                       + self.code.format(", ".join(part.generators)))
        points = report.singular_points
        if points:
            generic = sum(p.generic_point_of is not None for p in points)
            title = f"Singular points ({len(points) - generic} isolated" + (
                f", {generic} generic points of singular-set parts)" if generic else ")")
            out += ["", self.subheading.format(title)]
            rows = []
            with_a = any(p.field.degree > 2 for p in points)
            for p in points:
                row = [p.id, "(" + ", ".join(p.coordinates) + ")"]
                if with_a:
                    row.append(f"a = {p.field.root_numeric}" if p.field.degree > 2 else "")
                rows.append(row + ["yes" if p.real else "no",
                                   ", ".join(f"V{m}" for m in p.modes),
                                   "" if p.multiplicity is None else str(p.multiplicity),
                                   _meetings(p)])
            header = ["point", "coordinates"] + (["where"] if with_a else [])
            out += self.table(header + ["real", "modes", "mult", "meetings (i_q)"], rows)
            seen_orbits = set()
            for p in points:
                if p.orbit in seen_orbits:
                    continue
                seen_orbits.add(p.orbit)
                out += ["", self.subheading.format(self._orbit_title(points, p))]
                if p.generic_point_of:
                    part = report.singular_set[p.generic_point_of - 1]
                    out.append(f"A generic point of the {part.dimension}-dimensional part "
                               f"{p.generic_point_of} of the singular set (random hyperplane "
                               "section): what holds here holds along that part")
                mults = ", ".join(f"e(V{m}) = {e}" for m, e in p.mode_multiplicities.items())
                if p.multiplicity is not None:
                    out.append(f"Multiplicity of V: {p.multiplicity} (Hilbert-Samuel, counts the "
                               f"top-dimensional modes through the point); {mults}")
                if p.field.degree > 1:
                    roots = ", ".join(f"a = {q.field.root if q.field.degree == 2 else q.field.root_numeric}"
                                      f" at {q.id}" for q in points if q.orbit == p.orbit)
                    out.append(f"Field: Q(a), {p.field.minpoly} = 0 ({roots}); the results "
                               "hold at each conjugate point")
                if p.tangent_cone:
                    tc = p.tangent_cone
                    out.append("Tangent cone (coordinates centred at the point): "
                               + self.code.format(", ".join(tc.generators)))
                    comps = [c for c in tc.components if not c.embedded]
                    desc = " ∪ ".join(
                        ("(L%d)^%d" % (k, c.multiplicity) if c.multiplicity > 1 else f"L{k}")
                        for k, c in enumerate(comps, start=1))
                    field = "Q" if p.field.degree == 1 else "Q(a)"
                    lines = sum(c.degree for c in comps if c.dimension == 1)
                    over_c = (f"; {lines} line{'s' if lines != 1 else ''} over C" if lines and
                              all(c.dimension == 1 for c in comps) else "")
                    out.append(f"  = {desc}: {len(comps)} component"
                               f"{'s' if len(comps) != 1 else ''} over {field}{over_c}")
                    for k, c in enumerate(comps, start=1):
                        conj = (f", degree {c.degree} ({c.degree} conjugate lines)"
                                if c.dimension == 1 and c.degree > 1 else
                                (f", degree {c.degree}" if c.degree and c.degree > 1 else ""))
                        out.append(f"  L{k}: dimension {c.dimension}, multiplicity "
                                   f"{c.multiplicity}{conj}: "
                                   + self.code.format(", ".join(c.generators)))
                for im in p.intersection_multiplicities:
                    value = "?" if im.value is None else str(im.value)
                    out.append(f"i_q({_pair_label(im, report)}) = {value}: {_verdict(im)}")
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

    def _orbit_title(self, points, p) -> str:
        ids = [q.id for q in points if q.orbit == p.orbit]
        return "At " + ", ".join(ids)

    def footer(self, report: Report) -> list[str]:
        runs = report.timings["runs"]
        # The path comes from --singular, $MMODE_SINGULAR or PATH: the user's text too.
        lines = ["", f"Singular {self.text(report.singular['version'])} "
                     f"({self.text(report.singular['path'])}); "
                     f"{len(runs)} runs, {sum(runs.values()):.2f} s in Singular"]
        if report.status != "ok":
            lines.append(f"INCOMPLETE: {self.text(report.message or '')}")
        if report.not_computed:
            lines.append("Not computed (what is not shown here is unknown, not absent): "
                         + self.text("; ".join(report.not_computed)))
        return lines


class TerminalFormatter(_TextFormatter):
    heading = "{}"
    subheading = "{}"

    def table(self, header, rows) -> list[str]:
        widths = [max(len(str(r[k])) for r in [header] + rows) for k in range(len(header))]
        fmt = "  ".join("{:<%d}" % w for w in widths)
        return [fmt.format(*header).rstrip(), fmt.format(*["-" * w for w in widths])] + \
            [fmt.format(*r).rstrip() for r in rows]


class MarkdownFormatter(_TextFormatter):
    heading = "# {}"
    subheading = "## {}"
    code = "`{}`"

    def text(self, text: str, multiline: bool = False) -> str:
        return markdown_text(text, multiline)

    def table(self, header, rows) -> list[str]:
        esc = [[str(c).replace("|", "\\|") for c in r] for r in rows]
        return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + \
            ["| " + " | ".join(r) + " |" for r in esc]

    def format(self, report: Report) -> str:
        # Markdown needs blank lines around tables and between paragraphs.
        text = super().format(report)
        return "\n".join(line if not line or line.startswith(("|", "#")) else line + "  "
                         for line in text.splitlines()) + "\n"


class OutputFormat(str, Enum):
    terminal = "terminal"
    json = "json"
    markdown = "markdown"

    def formatter(self) -> Formatter:
        return {"terminal": TerminalFormatter, "json": JsonFormatter,
                "markdown": MarkdownFormatter}[self.value]()
