"""Free text from a spec (name, source, description, paths) never reaches a terminal or
a Markdown document raw: control, bidi and invisible characters are shown escaped, and
Markdown structure cannot be opened from inside that text."""

import io
import json

import pytest

from conftest import ROOT
from mmode.cli import run_analyze
from mmode.report import (JsonFormatter, MarkdownFormatter, TerminalFormatter,
                          markdown_text, printable)
from mmode.results import Report

# An OSC window title, a screen clear, a right-to-left override, a one-byte C1 CSI, DEL
# and a newline that would split the heading.
NAME = "evil\x1b]0;pwned\x07\x1b[2J\u202etxt\x9b31m\x7f\nline 2"
# Bidi isolates, a CR before the newline, colour codes, a zero-width joiner, HTML and a
# numeric entity that a Markdown renderer would turn into U+202E.
SOURCE = "Doe, \u2066et al.\u2069\r\n\x1b[31mred\u200d\x1b[0m | <b>bold</b> &#x202e;\n"
# Lines that would open Markdown blocks: heading, fence, indented code after a blank
# line, ordered list, table, HTML comment, link reference definition, closing #.
DESCRIPTION = ("first\n# not a heading\n```\ncode\n    indented\n\n1986. not a list\n"
               "| a | b |\n|---|---|\n<!-- hidden -->\n[x]: http://evil\ntrailing #")
SINGULAR_PATH = "/opt/\x1b[2JSingular"


def hostile_report() -> Report:
    return Report(
        status="ok",
        mechanism={"name": NAME, "source": SOURCE, "description": DESCRIPTION,
                   "file": "specs/\x1b]0;x\x07\u202e.yaml"},
        variables=["x", "y"], equations=["-x^2 + y"],
        ideal={"radical": True, "prime": True, "dimension": 1},
        modes=[], singular_set=[], singular_points=[],
        singular={"path": SINGULAR_PATH, "version": "4.3.1"},
        timings={"runs": {"decompose": 0.25}, "stages": {}}, methods={})


def assert_no_control_characters(text: str):
    bad = [hex(ord(c)) for c in text if c != "\n" and not c.isprintable()]
    assert bad == []
    assert not any(b < 0x20 and b != 0x0A or b == 0x7F for b in text.encode("utf-8"))


@pytest.mark.parametrize("char, shown", [
    ("\x00", r"\x00"), ("\x07", r"\x07"), ("\x1b", r"\x1b"), ("\t", r"\t"), ("\r", r"\r"),
    ("\n", r"\n"), ("\x7f", r"\x7f"), ("\x85", r"\x85"), ("\x9b", r"\x9b"),
    ("\xa0", r"\xa0"), ("\xad", r"\xad"), ("\u061c", r"\u061c"),
    ("\u200b", r"\u200b"), ("\u200c", r"\u200c"), ("\u200d", r"\u200d"),
    ("\u200e", r"\u200e"), ("\u200f", r"\u200f"),
    ("\u202a", r"\u202a"), ("\u202b", r"\u202b"), ("\u202c", r"\u202c"),
    ("\u202d", r"\u202d"), ("\u202e", r"\u202e"),
    ("\u2066", r"\u2066"), ("\u2067", r"\u2067"), ("\u2068", r"\u2068"), ("\u2069", r"\u2069"),
    ("\u2028", r"\u2028"), ("\u2029", r"\u2029"), ("\u2060", r"\u2060"), ("\ufeff", r"\ufeff"),
    ("\ue000", r"\ue000"), ("\udcff", r"\udcff"), ("\U000e0041", r"\U000e0041"),
])
def test_every_unsafe_character_is_shown_as_an_escape(char, shown):
    assert printable(f"a{char}b") == f"a{shown}b"


def test_ordinary_text_is_left_alone():
    text = "Müller, “Sec. 3.1” – V1 ∪ V2, α_i (5) 3 (1897) 113-148; C:\\path"
    assert printable(text) == text
    assert printable(text, multiline=True) == text


def test_newlines_stay_only_in_multiline_text():
    assert printable("a\nb\n\n") == r"a\nb\n\n"
    assert printable("a\nb\n\n", multiline=True) == "a\nb"
    assert printable("a\r\nb", multiline=True) == "a\\r\nb"


def test_markdown_text_escapes_what_opens_markdown_structure():
    assert markdown_text("a|b <i>&amp; `c` [l](u) \\") == r"a\|b \<i>\&amp; \`c\` \[l](u) \\"
    assert markdown_text("C# x #") == r"C# x \#"
    assert markdown_text("# a\n# b\n  > q\n- l\n+ l\n* l\n=\n___\n~~~\n12) x\n7. y\nz 7. w",
                         multiline=True) == (
        "# a\n\\# b\n\\> q\n\\- l\n\\+ l\n\\* l\n\\=\n\\___\n\\~~~\n12\\) x\n7\\. y\nz 7. w")


def test_terminal_report_shows_hostile_text_escaped():
    out = TerminalFormatter().format(hostile_report())
    assert out == r"""mmode: evil\x1b]0;pwned\x07\x1b[2J\u202etxt\x9b31m\x7f\nline 2
Source: Doe, \u2066et al.\u2069\r
  \x1b[31mred\u200d\x1b[0m | <b>bold</b> &#x202e;
Description: first
  # not a heading
  ```
  code
      indented

  1986. not a list
  | a | b |
  |---|---|
  <!-- hidden -->
  [x]: http://evil
  trailing #
Variables: x, y
Glossary: c-space: the configuration space, every solution of the constraint equations; mode: an irreducible component of it, one way the mechanism moves (DOF: its dimension); tangential: two modes meet with a common tangent direction, so the mechanism can pass smoothly from one to the other

Summary
No mode was computed (see below).

Constraint ideal: radical, prime (radical: no component counted twice; prime: a single mode); c-space dimension 1

Singular 4.3.1 (/opt/\x1b[2JSingular); 1 run, 0.25 s in Singular
"""
    assert_no_control_characters(out)


def test_markdown_report_shows_hostile_text_escaped():
    out = MarkdownFormatter().format(hostile_report())
    assert out == r"""# mmode: evil\\x1b]0;pwned\\x07\\x1b\[2J\\u202etxt\\x9b31m\\x7f\\nline 2
Source: Doe, \\u2066et al.\\u2069\\r  
  \\x1b\[31mred\\u200d\\x1b\[0m \| \<b>bold\</b> \&#x202e;  
Description: first  
  \# not a heading  
  \`\`\`  
  code  
  indented  

  1986\. not a list  
  \| a \| b \|  
  \|---\|---\|  
  \<!-- hidden -->  
  \[x]: http://evil  
  trailing \#  
Variables: x, y  
Glossary: c-space: the configuration space, every solution of the constraint equations; mode: an irreducible component of it, one way the mechanism moves (DOF: its dimension); tangential: two modes meet with a common tangent direction, so the mechanism can pass smoothly from one to the other  

## Summary
No mode was computed (see below).  

Constraint ideal: radical, prime (radical: no component counted twice; prime: a single mode); c-space dimension 1  

Singular 4.3.1 (/opt/\\x1b\[2JSingular); 1 run, 0.25 s in Singular  
"""
    assert_no_control_characters(out)


def test_markdown_report_keeps_its_structure_when_rendered():
    """An independent CommonMark + GFM-tables parser sees only mmode's own structure."""
    markdown_it = pytest.importorskip("markdown_it")
    md = markdown_it.MarkdownIt("commonmark").enable("table")
    tokens = md.parse(MarkdownFormatter().format(hostile_report()))
    kinds = {t.type for t in tokens}
    assert kinds <= {"heading_open", "heading_close", "paragraph_open", "paragraph_close",
                     "inline"}
    headings = [tokens[k + 1].content for k, t in enumerate(tokens) if t.type == "heading_open"]
    assert headings[1:] == ["Summary"]  # mmode's own
    inline = [c for t in tokens if t.type == "inline" for c in t.children]
    assert {c.type for c in inline} <= {"text", "hardbreak", "softbreak"}
    rendered = "".join(c.content for c in inline)
    assert_no_control_characters(rendered)
    assert r"evil\x1b]0;pwned\x07\x1b[2J\u202etxt" in rendered
    assert "&#x202e;" in rendered and "<!-- hidden -->" in rendered


def test_json_report_is_ascii_and_keeps_the_exact_text():
    report = hostile_report()
    out = JsonFormatter().format(report)
    assert all(" " <= c <= "~" or c == "\n" for c in out)
    assert json.loads(out)["mechanism"] == report.mechanism


@pytest.mark.singular
def test_hostile_spec_end_to_end(tmp_path, capsys):
    template = (ROOT / "tests/golden/parabola-and-tangent-line/spec.yaml").read_text()
    assert template.startswith("name: parabola and its tangent line\ndescription: >-\n")
    hostile = template.replace(
        "name: parabola and its tangent line\n",
        'name: "parabola\\e]0;pwned\\a\\e[2J\\u202e enil"\n'
        'source: "\\e[31mred\\u202e\\nsecond line"\n', 1).replace(
        "description: >-\n", "description: >-\n  \u202e ``` # not a heading\n", 1)
    spec = tmp_path / "hostile.yaml"
    spec.write_text(hostile, encoding="utf-8")
    outputs = {}
    for fmt in ("terminal", "markdown", "json"):
        out = io.StringIO()
        assert run_analyze(spec, output_format=fmt, out=out) == 0
        outputs[fmt] = out.getvalue()
        assert "\x1b" not in outputs[fmt] and "\u202e" not in outputs[fmt]
        assert_no_control_characters(outputs[fmt])
    assert capsys.readouterr().err == ""
    assert outputs["terminal"].startswith(
        "mmode: parabola\\x1b]0;pwned\\x07\\x1b[2J\\u202e enil\n"
        "Source: \\x1b[31mred\\u202e\n  second line\n")
    assert outputs["markdown"].startswith(
        "# mmode: parabola\\\\x1b]0;pwned\\\\x07\\\\x1b\\[2J\\\\u202e enil\n")
    mechanism = json.loads(outputs["json"])["mechanism"]
    assert mechanism["name"] == "parabola\x1b]0;pwned\x07\x1b[2J\u202e enil"
    assert mechanism["source"] == "\x1b[31mred\u202e\nsecond line"
