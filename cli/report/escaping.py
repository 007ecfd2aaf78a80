"""User text made safe to print: on a terminal (``printable``) and in Markdown
(``markdown_text``)."""

from __future__ import annotations

import re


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
