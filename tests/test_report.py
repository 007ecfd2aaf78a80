"""Free text from a spec (name, source, description, paths) never reaches a terminal or
a Markdown document raw: control, bidi and invisible characters are shown escaped, and
Markdown structure cannot be opened from inside that text."""

import io
import json

import pytest

from conftest import ROOT
from mmode.report.document import to_json, from_json
from mmode.cli import run_analyze
from mmode.report.escaping import markdown_text, printable
from mmode.report.markdown import MarkdownFormatter
from mmode.report.formats import JsonFormatter
from mmode.report.terminal import TerminalFormatter
from mmode.model.report import Report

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
Glossary: c-space = all configurations (the solutions of the equations); mode = an irreducible component of it, one way the mechanism moves (DOF: its dimension); tangential = two modes share a tangent direction where they meet, so the mechanism can change mode smoothly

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
Glossary: c-space = all configurations (the solutions of the equations); mode = an irreducible component of it, one way the mechanism moves (DOF: its dimension); tangential = two modes share a tangent direction where they meet, so the mechanism can change mode smoothly  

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


# -- formatters on recorded reports (tests/fixtures/reports: real Singular output) -----

import re  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
from dataclasses import replace  # noqa: E402

from conftest import FIXTURES  # noqa: E402
from mmode.cli import run_report  # noqa: E402  # noqa: E402
from mmode.errors import BadOption  # noqa: E402  # noqa: E402
from mmode.model.report import SingularSetPart
from mmode.report.derived import real_lines, transition_graph  # noqa: E402

REPORTS = FIXTURES / "reports"
RECORDED = sorted(p.stem for p in REPORTS.glob("*.json"))


def recorded(name: str) -> Report:
    return from_json(json.loads((REPORTS / f"{name}.json").read_text()), name)


@pytest.mark.parametrize("name", RECORDED)
def test_a_recorded_report_reads_back_to_its_own_text(name):
    assert JsonFormatter().format(recorded(name)) == (REPORTS / f"{name}.json").read_text()


@pytest.mark.singular
def test_analyze_json_read_back_is_identical(tmp_path):
    out = io.StringIO()
    assert run_analyze(ROOT / "mechanisms/four-bar-equal-links.yaml", output_format="json",
                       out=out) == 0
    text = out.getvalue()
    assert JsonFormatter().format(from_json(json.loads(text))) == text


def test_the_transition_graphs_of_the_paper():
    """Sec. 3.1: the slider-crank's two modes meet tangentially (i = 2) at q+ and q-;
    Sec. 3.2: the 4-bar's three modes meet pairwise, transversally (i = 1)."""
    slider = to_json(recorded("slider-crank-two-circles"))["transition_graph"]
    assert slider["nodes"] == [{"id": "V1", "dof": 1, "real_motion": True},
                               {"id": "V2", "dof": 1, "real_motion": True}]
    assert [(e["modes"], e["value"], e["tangential"]) for e in slider["edges"]] == [
        (["V1", "V2"], 2, True)] * 2
    four = to_json(recorded("four-bar-equal-links"))["transition_graph"]
    assert sorted((tuple(e["modes"]), e["value"], e["tangential"]) for e in four["edges"]) == [
        (("V1", "V2"), 1, False), (("V1", "V3"), 1, False), (("V2", "V3"), 1, False)]
    assert {e["at"] for e in four["edges"]} == {"q1", "q2", "q3"}


def test_numeric_values_are_numbers_beside_the_strings():
    point = to_json(recorded("slider-crank-two-circles"))["singular_points"][0]
    assert point["numeric"][:2] == ["0.5", "-0.866025403784"]
    assert point["numeric_values"][:2] == [[0.5, 0.0], [-0.866025403784, 0.0]]


@pytest.mark.parametrize("text, value", [("0.5", [0.5, 0.0]), ("-2i", [0.0, -2.0]),
                                         ("1.5-0.25i", [1.5, -0.25]), ("i", [0.0, 1.0]),
                                         ("1e-05+2e+03i", [1e-05, 2000.0]),
                                         ("inf", [None, 0.0])])
def test_numeric_value(text, value):
    from mmode.report.derived import numeric_value
    assert numeric_value(text) == value


def test_joint_angles_in_degrees():
    # q1.1 = (1/2, -sqrt(3)/2, 1/2, sqrt(3)/2, 1, 0): theta1 = -60, theta2 = 60 degrees.
    report = recorded("slider-crank-two-circles")
    angles = to_json(report)["singular_points"][0]["joint_angles"]
    assert [(a["angle"], a["degrees"]) for a in angles] == [("θ1", -60.0), ("θ2", 60.0)]
    text = TerminalFormatter().format(report)
    assert re.search(r"^q1\.1 +-60 +60$", text, re.M)
    complex_point = replace(report.singular_points[0], real=False)
    report.singular_points = [complex_point]
    assert "complex point: no real angle" in TerminalFormatter().format(report)
    assert to_json(report)["singular_points"][0]["joint_angles"][0]["degrees"] is None


def test_the_change_point_cone_is_two_real_lines():
    """s_coupler^2 + 6 s_coupler s_rocker + 3 s_rocker^2: discriminant 36 - 12 = 24 > 0."""
    text = TerminalFormatter().format(recorded("four-bar-change-point"))
    assert "degree 2 (2 lines, conjugate over Q; all real)" in text


@pytest.mark.parametrize("form, real", [("x^2 + y^2", 0), ("x^2 - 2*y^2", 2),
                                        ("x^3 - 2*y^3", 1), ("x^2 + x*y + y^2", 0)])
def test_real_lines_of_a_cone_component(form, real):
    component = {"generators": ["z - x - y", form], "dimension": 1, "embedded": False,
                 "degree": int(form[2])}
    assert real_lines(component, ["x", "y", "z"], 1, True) == real


def test_the_watt_six_bar_modes_read_apart():
    """Shown in full (wrapped), V1 and V2 no longer read alike, and each mode's
    generators are there exactly as Singular gave them."""
    report = recorded("watt-six-bar-double-parallelogram")
    text = TerminalFormatter(width=100).format(report)
    table = text.split("Motion modes (4, irreducible over Q)\n", 1)[1].split("\n\n", 1)[0]
    table = "\n".join(line for line in table.split("\n") if not line.startswith("  V"))
    rows = re.split(r"\n(?=V\d )", table.split("\n", 2)[2])
    shown = [" ".join(" ".join(line[25:].split()) for line in row.split("\n")) for row in rows]
    assert shown == [", ".join(m.generators) for m in report.modes]
    assert len(set(shown)) == 4
    assert "..." not in table and max(len(line) for line in table.split("\n")) <= 100
    wide = TerminalFormatter(width=None).format(report)
    assert re.findall(r"^V\d   .*$", wide, re.M) == [
        f"V{m.id}    1    yes     yes   " + ", ".join(m.generators) for m in report.modes]


def test_empty_sections_say_none():
    text = TerminalFormatter().format(recorded("slider-crank"))
    assert "\nSingular points\nnone: every mode is smooth and no two modes meet\n" in text
    assert "The c-space has no singular point." in text


def test_the_summary_and_glossary_come_first():
    text = TerminalFormatter().format(recorded("slider-crank-two-circles"))
    assert text.index("Glossary: c-space = ") < text.index("Summary") < text.index("Motion modes")
    assert ("Summary\n2 operation modes, each of 1 DOF, all of them motions of the real "
            "mechanism.\nV1 and V2 meet at q1.1 (tangential, i = 2) and q1.2 (tangential, "
            "i = 2).\nTangential meetings, where the mechanism can change mode smoothly: "
            "V1-V2 at q1.1 and q1.2.\n") in text


def test_markdown_has_the_transition_graph_as_mermaid():
    markdown_it = pytest.importorskip("markdown_it")
    md = markdown_it.MarkdownIt("commonmark").enable("table")
    fences = {}
    for name in ("slider-crank-two-circles", "four-bar-equal-links"):
        tokens = md.parse(MarkdownFormatter().format(recorded(name)))
        fences[name] = [t.content for t in tokens if t.type == "fence" and t.info == "mermaid"]
    assert fences["slider-crank-two-circles"] == [
        'graph LR\n  V1(["V1: 1 DOF"])\n  V2(["V2: 1 DOF"])\n'
        '  V1 ===|"q1.1: i = 2, tangential"| V2\n  V1 ===|"q1.2: i = 2, tangential"| V2\n']
    assert '  V2 ---|"q3: i = 1"| V3\n' in fences["four-bar-equal-links"][0]


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_colour_only_on_a_terminal_and_not_with_no_color(monkeypatch):
    report = recorded("slider-crank-two-circles")
    monkeypatch.delenv("NO_COLOR", raising=False)
    coloured = TerminalFormatter.for_stream(_Tty()).format(report)
    assert "\x1b[1mSummary\x1b[0m" in coloured and "\x1b[32mtangential\x1b[0m" in coloured
    assert "\x1b" not in TerminalFormatter.for_stream(io.StringIO()).format(report)
    monkeypatch.setenv("NO_COLOR", "1")
    assert "\x1b" not in TerminalFormatter.for_stream(_Tty()).format(report)


def test_mmode_report_renders_every_format(tmp_path):
    for fmt in ("terminal", "markdown", "json", "html"):
        out = io.StringIO()
        assert run_report(REPORTS / "four-bar-equal-links.json", output_format=fmt,
                          out=out) == 0
        assert "4-bar linkage with equal links" in out.getvalue()


def mmode(*args, **kw):
    return subprocess.run([sys.executable, "-m", "mmode", *args], capture_output=True,
                          text=True, **kw)


def test_mmode_report_refuses_what_is_no_report(tmp_path):
    (tmp_path / "a.json").write_text("{")
    (tmp_path / "b.json").write_text('{"x": 1}')
    (tmp_path / "c.json").write_text('{"schema_version": 7, "modes": []}')
    for name, message in [
            ("a.json", "mmode: {}: not JSON (Expecting property name enclosed in double "
                       "quotes: line 1 column 2 (char 1))"),
            ("b.json", "mmode: {}: not an mmode analysis report (no schema_version)"),
            ("c.json", "mmode: {}: schema_version 7, this mmode reads version 1"),
            ("none.json", "mmode: {}: cannot read it: No such file or directory")]:
        r = mmode("report", str(tmp_path / name))
        assert (r.returncode, r.stderr) == (2, message.format(tmp_path / name) + "\n")


def test_a_spec_on_stdin_is_named_stdin_in_messages():
    r = mmode("analyze", "-", input="name: x\nvariables: [x]\nequations:\n  - x + z\n")
    assert (r.returncode, r.stderr) == (
        2, "mmode: <stdin>:4:5: equations[0]: undefined symbol 'z' (column 5 of the "
           "equation)\n")


@pytest.mark.singular
def test_a_spec_on_stdin_is_analysed():
    spec = (ROOT / "mechanisms/four-bar-equal-links.yaml").read_text()
    r = mmode("analyze", "-", "--format", "json", input=spec)
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["mechanism"]["file"] == "<stdin>" and len(data["modes"]) == 3


def test_every_json_key_is_in_the_reference():
    """docs/report.md's JSON table names every key of the recorded reports (the keys of
    timings.runs are the steps' names, which it describes as such)."""
    readme = (ROOT / "docs/report.md").read_text().split("## JSON", 1)[1].split("\n## ", 1)[0]
    keys = set()

    def walk(value, parent=None):
        if isinstance(value, dict):
            for k, v in value.items():
                if parent not in ("runs", "mode_multiplicities", "points"):  # names of joints
                    keys.add(k)
                walk(v, k)
        elif isinstance(value, list):
            for v in value:
                walk(v, parent)

    for name in RECORDED:
        walk(json.loads((REPORTS / f"{name}.json").read_text()))
    assert sorted(k for k in keys if f"`{k}`" not in readme and f"`{k}[]`" not in readme) == []


def test_a_report_of_another_kind_is_bad_input():
    with pytest.raises(BadOption, match="not a complete mmode analysis report"):
        from_json({"schema_version": 1, "modes": [{"id": 1}]})


def test_the_schema_has_an_id_and_the_spec_reference_shows_the_modeline():
    from mmode.spec.reader import SPEC_SCHEMA
    schema = json.loads((ROOT / "mechanisms/spec.schema.json").read_text())
    assert schema["$id"] == SPEC_SCHEMA["$id"] == "urn:mmode:spec-schema:1"
    readme = (ROOT / "docs/spec.md").read_text()
    assert "# yaml-language-server: $schema=../mechanisms/spec.schema.json\n" in readme


def test_what_a_mode_keeps_fixed_is_said_in_joint_angles():
    """The paper's 4-bar: V1 = V(s2, c2 - 1, ...) keeps theta2 = 0; the Watt six-bar's V1
    (both couplers parallel to the ground) and V2 (only the second) read apart."""
    four = TerminalFormatter().format(recorded("four-bar-equal-links"))
    assert "  V1 keeps θ2 = 0° throughout its motion\n" in four
    watt = TerminalFormatter().format(recorded("watt-six-bar-double-parallelogram"))
    assert "  V1 keeps θ_coupler1 = 0°, θ_coupler2 = 0° throughout its motion\n" in watt
    assert "  V2 keeps θ_coupler2 = 0° throughout its motion\n" in watt


def test_markdown_tables_end_before_the_text_after_them():
    markdown_it = pytest.importorskip("markdown_it")
    md = markdown_it.MarkdownIt("commonmark").enable("table")
    html = md.render(MarkdownFormatter().format(recorded("four-bar-equal-links")))
    assert "<td>V1 keeps" not in html and "<p>V1 keeps θ2 = 0° throughout its motion" in html
    assert html.count("<tr>") == 1 + 3 + 1 + 3 + 1 + 3  # modes, points, joint angles


def test_a_parts_meetings_are_data_and_old_reports_read_them_off_the_words():
    report = recorded("four-bar-equal-links")
    report.singular_set = [SingularSetPart(["x"], 1, ["singular locus of mode 2"],
                                           meetings=[[1, 3]])]
    edges = {(tuple(e["modes"]), e["at"]) for e in transition_graph(report)["edges"]}
    assert (("V1", "V3"), "S1") in edges  # from the typed field, not the words
    data = json.loads(json.dumps(to_json(report)))
    del data["singular_set"][0]["meetings"]  # as written before the field existed
    data["singular_set"][0]["sources"] = ["modes 2 and 3 meet"]
    again = from_json(data)
    assert again.singular_set[0].meetings == [[2, 3]]


def test_the_summary_of_modes_meeting_along_surfaces():
    """Kong's 3-RER: modes of 4 and 3 DOF meeting along 2-dimensional parts, where no
    intersection multiplicity is defined (a constructed report: no Singular)."""
    report = recorded("four-bar-equal-links")
    report.modes[2].dimension = 3
    report.singular_set = [SingularSetPart(["x"], 2, ["modes 1 and 3 meet"], meetings=[[1, 3]])]
    report.singular_points = report.singular_points[:1]
    from mmode.report.wording import summary
    text = "\n".join(summary(report))
    assert "3 operation modes, of 3 (V3) and 1 (V1, V2) DOF" in text
    assert ("V1 and V3 meet along the 2-dimensional part S1 of the singular set (the DOF "
            "changes there, 1 to 3).") in text
    assert "Tangential or transversal: not determined at S1" in text
    assert "No determined meeting is tangential" in text  # V1-V2 at q1: transversal



@pytest.mark.parametrize("change, message", [
    (lambda d: d["modes"][0]["generators"].__setitem__(0, "x\x1b]0;PWNED\x07"),
     "modes.0.generators.0 holds characters mmode never writes there"),
    (lambda d: d["singular_points"][0].__setitem__("id", "<script>alert(1)</script>"),
     "singular_points.0.id holds characters mmode never writes there"),
    (lambda d: d["modes"][0].__setitem__("generators", "not a list"),
     None),  # a type mmode never writes: one line, exit 2
])
def test_a_crafted_report_is_refused_in_one_line(tmp_path, change, message):
    data = json.loads((REPORTS / "four-bar-equal-links.json").read_text())
    change(data)
    path = tmp_path / "crafted.json"
    path.write_text(json.dumps(data))
    for fmt in ("terminal", "markdown", "html"):
        r = mmode("report", str(path), "--format", fmt)
        assert r.returncode == 2, (fmt, r.stderr)
        assert r.stderr.count("\n") == 1 and r.stderr.startswith(f"mmode: {path}: ")
        if message:
            assert r.stderr == f"mmode: {path}: not an mmode analysis report: {message}\n"


def test_nan_and_deep_nesting_are_no_report(tmp_path):
    nan = tmp_path / "nan.json"
    nan.write_text('{"schema_version": 1, "modes": [], "x": NaN}')
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100000 + "]" * 100000)
    r = mmode("report", str(nan))
    assert (r.returncode, r.stderr) == (2, f"mmode: {nan}: not JSON (NaN is no number a "
                                           "report holds)\n")
    r = mmode("report", str(deep))
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


def test_meetings_at_complex_points_are_no_real_transitions():
    from mmode.report.derived import transition_graph
    report = recorded("slider-crank-two-circles")
    for point in report.singular_points:
        point.real = False  # as if the circles touched at complex points only
    edges = transition_graph(report)["edges"]
    assert edges and all(e["real"] is False and e["tangential"] for e in edges)
    text = TerminalFormatter().format(report)
    assert "The modes meet only at complex points: the real mechanism cannot pass from " \
           "one mode to another." in text
    assert "Tangential meetings, where the mechanism can change mode smoothly" not in text
    assert "q1.1 (complex, tangential, i = 2)" in text


@pytest.mark.singular
def test_a_rigid_assembly_is_not_said_to_keep_anything_throughout_its_motion(tmp_path):
    spec = tmp_path / "spec.yaml"  # the unit circle, and the two isolated points (3, 0), (3, 1)
    spec.write_text('name: t\nvariables: [x, y]\n'
                    'equations: ["(x^2+y^2-1)*(x-3)", "y*(y-1)*(x^2+y^2-1)"]\n')
    r = mmode("analyze", str(spec))
    assert r.returncode == 0
    assert "yes (rigid)" in r.stdout and "throughout its motion" not in r.stdout


# --- wordings no recording shows (tests/test_recorded.py pins those that one does) ---

GOLDEN_REPORTS = ROOT / "tests" / "golden"


def _golden(case: str) -> Report:
    path = GOLDEN_REPORTS / case / "recorded" / "report.json"
    return from_json(json.loads(path.read_text()), case)


@pytest.mark.parametrize("form, degree, words", [
    # the lines through the origin of z = x + y, f(x, y) = 0, counted by hand:
    ("x^2 - 2*y^2", 2, ", all real"),                       # x = +-sqrt 2 y
    ("x^3 - 2*y^3", 3, ", 1 of them real"),                 # x = 2^(1/3) w y, w^3 = 1
    ("x^2 + y^2", 2, ", none real (complex conjugate)"),    # x = +-i y
])
def test_the_words_for_a_cone_components_real_lines(form, degree, words):
    from types import SimpleNamespace

    from mmode.model.report import Component, Field
    from mmode.report.wording import _real_lines_words
    component = Component(["z - x - y", form], 1, 1, False, degree)
    point = SimpleNamespace(real=True, field=Field(1, None, None, None))
    assert _real_lines_words(component, ["x", "y", "z"], point) == words


def test_the_words_for_a_linear_space_and_an_undecided_component():
    from types import SimpleNamespace

    from mmode.model.report import Component, Field
    from mmode.report.wording import _real_lines_words
    real = SimpleNamespace(real=True, field=Field(1, None, None, None))
    conjugate = SimpleNamespace(real=False, field=Field(2, "a^2 + 1", "i", "1i"))
    plane = Component(["z"], 2, 1, False, 1)  # the plane z = 0: one linear space
    line = Component(["z", "x - y"], 1, 1, False, 1)
    conic = Component(["z", "x^2 - 2*y^2"], 1, 1, False, 2)
    assert _real_lines_words(plane, ["x", "y", "z"], real) == ", real"
    assert _real_lines_words(plane, ["x", "y", "z"], conjugate) == ""
    assert _real_lines_words(line, ["x", "y", "z"], real) == ", real"
    # over Q(a) at a complex point: a line of the point's field is not real there, and
    # a degree-2 component over Q(a) is not counted (not read off)
    assert _real_lines_words(line, ["x", "y", "z"], conjugate) == ""
    assert _real_lines_words(conic, ["x", "y", "z"], conjugate) == ""


def test_no_two_modes_meet_as_far_as_computed():
    from mmode.report.wording import summary
    report = _golden("unit-quaternion-two-poles")  # two modes that never meet
    assert "No two modes meet." in summary(report)
    report.not_computed = ["the local analysis (modes, tangent cone, multiplicities) at q1"]
    assert "No two modes meet (as far as computed)." in summary(report)


def test_a_unit_constraint_of_the_spec_is_said_to_be_one():
    from mmode.report.wording import rotations_line
    report = _golden("unit-quaternion-two-poles")
    assert rotations_line(report) == (
        "Rotations (q and -q are the same pose): (q0, q1, q2, q3), unit constraint "
        "q0^2 + q1^2 + q2^2 + q3^2 - 1 added by mmode")
    for group in report.mechanism["rotations"]:
        group["added"] = False
    assert rotations_line(report) == (
        "Rotations (q and -q are the same pose): (q0, q1, q2, q3), unit constraint "
        "q0^2 + q1^2 + q2^2 + q3^2 - 1 (an equation of the spec)")


def test_formulas_in_markdown_are_code_never_emphasis():
    # a*b*c outside code is emphasis to Markdown (x*y*z renders as x<em>y</em>z)
    from markdown_it import MarkdownIt
    from mmode.report.markdown import MarkdownFormatter
    seen_code = 0
    for path in sorted(GOLDEN_REPORTS.glob("*/recorded/report.json")):
        report = from_json(json.loads(path.read_text()), path.parent.parent.name)
        tokens = MarkdownIt("commonmark").enable("table").parse(MarkdownFormatter().format(report))
        inline = [t for tok in tokens if tok.children for t in tok.children]
        assert not [t for t in inline if t.type in ("em_open", "strong_open")], path
        seen_code += sum(t.type == "code_inline" and "H(n) =" in t.content for t in inline)
    assert seen_code > 0  # the Hilbert-Samuel polynomials among them


@pytest.mark.parametrize("change, key", [
    (lambda d: d["singular_points"][0].__setitem__("id", "x" * 300000), "singular_points.0.id"),
    (lambda d: d["singular_points"][0].__setitem__("id", "point one"), "singular_points.0.id"),
    (lambda d: d["singular_points"][0]["intersection_multiplicities"][0].__setitem__(
        "modes", [1, 99]), "singular_points.0.intersection_multiplicities.0.modes"),
    (lambda d: d["singular_points"][0]["intersection_multiplicities"][0].__setitem__(
        "modes", "12"), "singular_points.0.intersection_multiplicities.0.modes"),
    (lambda d: d["singular_points"][0].__setitem__("modes", [True]),
     "singular_points.0.modes"),
    (lambda d: d["singular_points"][0].__setitem__("mode_multiplicities", {"99": 2}),
     "singular_points.0.mode_multiplicities"),
    (lambda d: d["singular_points"][0].__setitem__("multiplicity", "x"),
     "singular_points.0.multiplicity"),
    (lambda d: d["singular_points"][0].__setitem__("orbit", "x"), "singular_points.0"),
    (lambda d: d["singular_points"][0].__setitem__("sources", [1]), "singular_points.0"),
    (lambda d: d["modes"][0].__setitem__("dimension", -5), "modes.0"),
    (lambda d: d["modes"][1].__setitem__("id", d["modes"][0]["id"]),
     "modes (two with one id)")])
def test_a_report_naming_what_it_does_not_hold_is_refused(change, key):
    # before: accepted, then a KeyError in a formatter, or 25 s of HTML for a long id
    data = json.loads((GOLDEN_REPORTS / "planes-meeting-in-a-line" / "recorded" /
                       "report.json").read_text())
    change(data)
    with pytest.raises(BadOption) as e:
        from_json(data, "r.json")
    assert str(e.value) == (f"r.json: not a complete mmode analysis report ({key}: not a "
                            "value of the shape mmode writes there)")
