"""The terminal report (--format terminal): plain text, wrapped, coloured on a terminal."""

from __future__ import annotations

import os
import re
import shutil

from mmode.model.report import Report
from mmode.report.text import _TextFormatter


def colour_enabled(stream) -> bool:
    """Colour on a terminal, unless NO_COLOR is set (https://no-color.org)."""
    return (not os.environ.get("NO_COLOR") and hasattr(stream, "isatty") and stream.isatty())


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
    an item that is itself too long, at a space before a sign); never cut. A term longer
    than the line goes on a line of its own (the only lines longer than ``width``)."""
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
            cut = _sign_cut(line, width)
            if cut is None:
                break
            lines.append(line[:cut])
            line = "  " + line[cut + 1:]
    lines.append(line)
    return lines


def _sign_cut(line: str, width: int) -> int | None:
    """Where to break ``line`` before a ' + ' or ' - ': the last such place that keeps the
    first part within ``width``, else the first one (a term longer than the line then
    stands alone). The first part holds at least one character that is not the carried
    indent, so that the rest is shorter than ``line``: the wrapping always ends."""
    start = len(line) - len(line.lstrip(" ")) + 1
    cuts = [line.rfind(sign, start, width) for sign in (" + ", " - ")]
    cut = max(cuts)
    if cut < start:
        cuts = [c for c in (line.find(sign, start) for sign in (" + ", " - ")) if c >= start]
        cut = min(cuts, default=-1)
    return cut if cut >= start else None
