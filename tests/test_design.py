"""mmode design (issue 25, one parameter): the exact special values of a range
parameter, an analysis at each and inside each interval, bad input.

Expected values are independent of mmode: the 4-bar's from Kapovich-Millson (a
polygon with sides 1, l2, 1, 1 is singular exactly where a signed sum of the sides
vanishes), the slot's from plane geometry (two circles with centres sqrt(2) apart are
tangent where sqrt(2) = r +- 1; see the specs' descriptions), checked with sympy."""

import json
from fractions import Fraction as F
from itertools import product
from pathlib import Path

import pytest
import sympy

from conftest import ROOT
from mmode.cli import cli
from mmode.commands.design import run_design_command
from mmode.design.reading import load_design, simplest_between
from mmode.design.values import samples, special_values
from mmode.errors import SpecError

DESIGNS = ROOT / "mechanisms" / "designs"
FOUR_BAR = DESIGNS / "four-bar-coupler-range.yaml"
SLOT = DESIGNS / "slot-circles-radius.yaml"


def kapovich_millson(low, high):
    """Coupler lengths l2 in (low, high) where 1 +- l2 +- 1 +- 1 = 0, and l2 = 0, where
    the coupler has no length (by hand: link 2's angle is then free, and the c-space is
    two circles, the two closures of the rigid triangle c1 + c3 = 1, s1 + s3 = 0)."""
    values = {F(0)} if low < 0 < high else set()
    for a, b, c in product((1, -1), repeat=3):
        l2 = -(1 + a * 1 + b * 1) * c  # 1 + c*l2 + a + b = 0
        if low < l2 < high:
            values.add(F(l2))
    return sorted(values)


@pytest.mark.parametrize("low, high, expected", [
    (F(0), F(1), F(1, 2)), (F(1), F(3), F(2)), (F(3), F(10), F(4)), (F(1, 8), F(1), F(1, 2)),
    (F(-3, 2), F(-1, 3), F(-1)), (F(7, 3), F(12, 5), F(19, 8)), (F(1), F(2), F(3, 2)),
    (F(-1), F(1), F(0)), (F(9, 8), F(3, 2), F(4, 3))])
def test_the_simplest_rational_between(low, high, expected):
    got = simplest_between(low, high)
    assert low < got < high
    # no rational of a smaller denominator lies between
    assert not any(low < F(n, d) < high for d in range(1, got.denominator)
                   for n in range(int(low * d) - 1, int(high * d) + 2))
    if expected is not None:
        assert got == expected


def test_algebraic_values_are_ordered_and_separated_exactly():
    """The slot's factors (hand-derived: r^2 + 2r - 1, r^2 - 2r - 1, r^2 - 4r + 2, r^2 - 2,
    r^2 - 3, and r), checked against sympy's exact real roots."""
    factors = {"pair.1.2.meeting": [[-1, 2, 1], [-1, -2, 1]],
               "mode.2.singular": [[2, -4, 1], [-2, 0, 1], [0, 1]],
               "pair.1.2.bad": [[-3, 0, 1]]}
    values, ends = special_values(factors, F(0), F(4))
    r = sympy.Symbol("r")
    expected = sorted((root for polys in factors.values() for f in polys
                       for root in sympy.real_roots(sum(c * r**i for i, c in enumerate(f)))
                       if 0 < root < 4), key=lambda e: float(e))
    assert len(values) == len(expected) == 6
    for v, root in zip(values, expected):
        assert v.low < root < v.high  # exact comparisons in sympy
        assert sympy.simplify(sympy.sympify(v.text()) - root) == 0
    for v, w in zip(values, values[1:]):
        assert v.high <= w.low
    assert ends == [F(0)]
    for left, right, sample in samples(values, F(0), F(4)):
        lo = 0 if isinstance(left, F) else sympy.sympify(left.text())
        hi = 4 if isinstance(right, F) else sympy.sympify(right.text())
        assert lo < sympy.Rational(sample.numerator, sample.denominator) < hi


def _spec(tmp_path, parameters, equations="[c1 + l2*c2 + c3 - 1, s1 + l2*s2 + s3]"):
    spec = tmp_path / "d.yaml"
    spec.write_text("name: t\nvariables: [c1, s1, c2, s2, c3, s3]\n"
                    "angles: [[c1, s1], [c2, s2], [c3, s3]]\n"
                    f"parameters:\n{parameters}\nequations: {equations}\n")
    return spec


@pytest.mark.parametrize("parameters, equations, message", [
    ("  l2: {from: 1, to: 1}", None,
     "5:7: parameters.l2: the range is empty: from (1) must be less than to (1)"),
    ("  l2: {from: 3, to: 1/2}", None,
     "5:7: parameters.l2: the range is empty: from (3) must be less than to (1/2)"),
    ("  l2: {from: 0, to: 2, step: 1/4}", None,
     "5:7: parameters.l2: a range with a step is a grid for 'mmode sweep'; 'mmode design' "
     "takes the open interval {from: A, to: B}"),
    ("  l2: [1, 2]", None,
     "5:7: parameters.l2: a list of values is a grid for 'mmode sweep'; 'mmode design' "
     "takes the open interval {from: A, to: B}"),
    ("  l2: {from: 0, to: x}", None,
     "5:21: parameters.l2.to: 'x' is not an exact rational (write 1/2, -3, 5/4 or 0.25)"),
    ("  l2: 2", None, "5:3: parameters: nothing to design: give one parameter an open range, "
                      "e.g. l2: {from: 0, to: 10}"),
    ("  l2: {from: 0, to: 10}\n  k: {from: 1, to: 2}", None,
     "6:3: parameters: 2 parameters with ranges: 'mmode design' takes one parameter for now "
     "(two or more are not supported yet)"),
    ("  l2: {from: 0, to: 10}", "[c1 + c2 + c3 - 1, s1 + s2 + s3]",
     "5:3: parameters.l2: the design parameter is in no equation (nothing depends on it)"),
    ("  l2: {from: 0, to: 10}", "[c1 + c2/l2 + c3 - 1, s1 + l2*s2 + s3]",
     "6:13: equations[0]: not polynomial in the design parameter 'l2': division by a "
     "non-constant is not polynomial (column 8 of the equation)"),
])
def test_bad_design_input_is_one_clear_line(tmp_path, capsys, parameters, equations, message):
    spec = _spec(tmp_path, parameters, *(() if equations is None else (equations,)))
    with pytest.raises(SpecError) as e:
        load_design(spec)
    assert e.value.problems == [f"{spec}:{message}"]
    # and through the command: one line, exit 2, nothing on stdout, no Singular run
    assert run_design_command(spec, quiet=True, no_cache=True) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.strip().splitlines() == [f"mmode: {spec}:{message}"]


def test_the_spec_is_checked_as_every_spec_is(tmp_path):
    spec = _spec(tmp_path, "  l2: {from: 0, to: 10}", "[c1 + l2*c2 + c3 - 1, s1 + q*s2]")
    with pytest.raises(SpecError) as e:
        load_design(spec)
    assert e.value.problems == [f"{spec}:6:12: equations[1]: undefined symbol 'q' "
                                "(column 6 of the equation)"] or \
        all(p.startswith(f"{spec}:6:") for p in e.value.problems)


def _discriminant(spec_path):
    from mmode.design.discriminant import compute
    from mmode.singular import find_singular
    from mmode.stages.context import Options
    spec = load_design(spec_path)
    return spec, compute(spec, Options(singular=find_singular(None), timeout=60))


@pytest.mark.singular
@pytest.mark.parametrize("low, high", [(F(0), F(10)), (F(3, 7), F(29, 7)),
                                       (F(-5, 3), F(17, 13))])
def test_the_four_bars_special_values_are_kapovich_millsons(tmp_path, low, high):
    """Also on ranges whose ends are no nice values: 1 and 3 lie on no grid."""
    from mmode.algebra.polynomials import fraction_text
    spec_path = tmp_path / "fb.yaml"
    spec_path.write_text(FOUR_BAR.read_text().replace(
        "{from: 0, to: 10}", f"{{from: {fraction_text(low)}, to: {fraction_text(high)}}}"))
    spec, disc = _discriminant(spec_path)
    values, _ = special_values(disc.factors, spec.low, spec.high)
    assert all(v.rational for v in values)
    assert [v.value for v in values] == kapovich_millson(low, high)
    # by hand: the whole c-space's discriminant is (l2-1)(l2-3)(l2+1)(l2+3)
    assert sorted(disc.factors["whole.singular"]) == sorted([[-1, 1], [-3, 1], [1, 1], [3, 1]])
    assert [m["dimension"] for m in disc.modes] == [1]


@pytest.mark.singular
def test_the_slot_values_are_algebraic_and_exact():
    spec, disc = _discriminant(SLOT)
    values, _ = special_values(disc.factors, spec.low, spec.high)
    s2 = sympy.sqrt(2)
    expected = {s2 - 1: "pair.1.2.meeting", s2 + 1: "pair.1.2.meeting",
                2 - s2: "mode.2.singular", 2 + s2: "mode.2.singular", s2: "mode.2.singular"}
    found = {sympy.nsimplify(sympy.sympify(v.text())): v for v in values}
    for value, reason in expected.items():
        v = found[sympy.nsimplify(value)]
        assert v.low < value < v.high and reason in v.reasons
        r = sympy.Symbol("r")
        assert sympy.Poly(sum(c * r**i for i, c in enumerate(v.minpoly)), r) == \
            sympy.Poly(sympy.minimal_polynomial(value, r), r)
    extra = [v for value, v in found.items() if value not in
             {sympy.nsimplify(e) for e in expected}]
    # the one candidate beside them: sqrt(3), where the generic meeting's basis does not
    # specialise (the slot spec's description says why)
    assert [v.text() for v in extra] == ["sqrt(3)"] and extra[0].reasons == ["pair.1.2.bad"]


@pytest.mark.singular
@pytest.mark.slow
def test_design_of_the_four_bar_end_to_end(tmp_path, capsys):
    status = run_design_command(FOUR_BAR, output_format="json", no_cache=True, quiet=True,
                                specs_dir=tmp_path / "specs")
    assert status == 0
    data = json.loads(capsys.readouterr().out)
    assert [s["values"] for s in data["special_values"]] == [{"l2": "1"}, {"l2": "3"}]
    assert [s["numeric"] for s in data["special_values"]] == [{"l2": 1.0}, {"l2": 3.0}]
    at1, at3 = (s["facts"] for s in data["special_values"])
    # the paper's Sec. 3.2: three modes meeting transversally at three points
    assert at1["modes"] == 3 and at1["singular_points"] == 3
    assert sorted(m["value"] for m in at1["meetings"]) == [1, 1, 1]
    assert not any(m["tangential"] for m in at1["meetings"])
    # the folded configuration is the only real one
    assert at3["real_motions"] == 0 and at3["real_singular_points"] == 1
    assert [c["interval"]["l2"] for c in data["cells"]] == [["0", "1"], ["1", "3"],
                                                            ["3", "10"]]
    for cell in data["cells"]:
        assert cell["facts"]["modes"] == 1 and cell["facts"]["singular_points"] == 0
        assert cell["report"]["status"] == "ok"
    assert [c["facts"]["real_motions"] for c in data["cells"]] == [1, 1, 0]
    assert all(s["what_changes"] for s in data["special_values"])
    assert data["tangential"].startswith("Smooth transitions: no tangential meeting")


def test_the_command_is_registered():
    assert "design" in cli.commands


# -- Markdown, HTML and the picture (issue 25, item 5) --------------------------------

HOSTILE = "<script>alert(1)</script> a*b*c and x_1_y"


def _result(modes, real=True, tangential=False):
    """An analysis report with ``modes`` modes of DOF 1 and, with ``tangential``, one
    point where the first two meet with i = 2 (what facts() reads, nothing more)."""
    from mmode.batch.run import SpecResult
    points = [{"id": "q1", "real": True, "intersection_multiplicities": [
        {"modes": [1, 2], "value": 2, "tangential": True}]}] if tangential else []
    report = {"status": "ok", "modes": [{"dimension": 1, "real_motion": real}] * modes,
              "singular_points": points}
    return SpecResult(spec=Path("x.yaml"), status="ok", exit_code=0, seconds=0.1, report=report)


def _design(tmp_path):
    """A design over (0, 2) with two irrational special values, by construction: the
    root of t^3 + 3t - 1 (about 0.3222, Cardano) and -1 + sqrt(2) (about 0.4142); the
    second has two modes meeting tangentially on the interval after it.  No Singular."""
    from mmode.design.discriminant import Discriminant
    from mmode.design.run import Design, Row, describe
    spec_path = _spec(tmp_path, "  l2: {from: 0, to: 2}")
    spec_path.write_text(spec_path.read_text().replace("name: t", f"name: '{HOSTILE}'"))
    spec = load_design(spec_path)
    factors = {"whole.singular": [[-1, 3, 0, 1]], "pair.1.2.meeting": [[-1, 2, 1]]}
    disc = Discriminant(1, [{"dimension": 1, "prime": ["c1 + l2*c2 + c3 - 1"]}], factors)
    values, _ = special_values(factors, spec.low, spec.high)
    rows = []
    results = iter([_result(1), _result(2, real=False), _result(2, tangential=True)])
    for left, right, sample in samples(values, spec.low, spec.high):
        if not isinstance(left, F):
            rows.append(Row(special=left))
        rows.append(Row(left=left, right=right, sample=sample, result=next(results)))
    describe(rows)
    return Design(spec, disc, rows, [])


def test_the_constructed_design_is_what_the_tests_below_assume(tmp_path):
    design = _design(tmp_path)
    specials = [r.special for r in design.rows if r.special is not None]
    t = sympy.Symbol("t")
    cardano = sympy.real_roots(t**3 + 3 * t - 1)[0]
    assert len(specials) == 2
    assert all(abs(s.numeric - float(e)) < 1e-9
               for s, e in zip(specials, [cardano, sympy.sqrt(2) - 1]))
    assert specials[0].low < cardano < specials[0].high
    assert specials[1].text() == "-1 + sqrt(2)"
    assert "3*t" in specials[0].text()  # a formula with * in it: emphasis if not code


def _markdown_tokens(text):
    from markdown_it import MarkdownIt
    tokens = MarkdownIt("commonmark").enable("table").parse(text)
    return tokens, [t for tok in tokens if tok.children for t in tok.children]


def test_design_markdown_has_formulas_as_code_never_emphasis(tmp_path):
    from mmode.design.formats import markdown
    text = markdown(_design(tmp_path))
    tokens, inline = _markdown_tokens(text)
    assert not [t for t in inline if t.type in ("em_open", "strong_open")], text
    assert not [t for t in tokens + inline if t.type in ("html_inline", "html_block")], text
    code = [t.content for t in inline if t.type == "code_inline"]
    assert "l2^2 + 2*l2 - 1" in code and "-1 + sqrt(2)" in code and "l2 = -1 + sqrt(2)" in code
    assert any("t^3 + 3*t - 1" in c for c in code)
    # the table: a header and 5 rows (3 intervals, 2 values), 7 columns each
    rows = [t for t in tokens if t.type == "tr_open"]
    assert len(rows) == 6
    assert "Smooth transitions: two modes meet tangentially (i >= 2) at all of " \
           "`-1 + sqrt(2) < l2 < 2`" in text
    # the spec's name is text, shown as typed: its * and _ no emphasis, its < no HTML
    heading = next(inline for tok, inline in zip(tokens, tokens[1:]) if tok.type == "heading_open")
    assert "".join(c.content for c in heading.children) == f"mmode design: {HOSTILE}"


def test_design_html_parses_has_the_picture_and_escapes_the_spec(tmp_path):
    import base64
    from html.parser import HTMLParser
    from mmode.design.formats import html

    class Tags(HTMLParser):
        def __init__(self):
            super().__init__()
            self.tags, self.text, self.open = [], [], []

        def handle_starttag(self, tag, attrs):
            self.tags.append((tag, dict(attrs)))

        def handle_data(self, data):
            self.text.append(data)

    page = html(_design(tmp_path))
    tags = Tags()
    tags.feed(page)
    tags.close()
    names = [t for t, _ in tags.tags]
    assert "script" not in names and "<script>" not in page
    assert "&lt;script&gt;alert(1)&lt;/script&gt; a*b*c and x_1_y" in page
    assert all(a["src"].startswith("data:") for t, a in tags.tags if "src" in a)
    img = [a for t, a in tags.tags if t == "img" and a.get("id") == "design-figure"]
    assert len(img) == 1
    svg = base64.b64decode(img[0]["src"].split(",", 1)[1]).decode()
    assert svg.lstrip().startswith(("<?xml", "<svg")) and "l2 = -1 + sqrt(2)" in svg
    text = " ".join("".join(tags.text).split())
    assert "l2^2 + 2*l2 - 1" in text and "-1 + sqrt(2) < l2 < 2 (at 1)" in text
    assert "Smooth transitions: two modes meet tangentially" in text
    assert names.count("tr") == 1 + 2 + 1 + 5  # the values' table and the rows'


def test_the_picture_marks_each_value_and_colours_each_interval_by_its_type(tmp_path):
    import json as json_
    from mmode.design.run import design_json
    from mmode.report.figures import COLOURS, TANGENTIAL, design_figure, design_type
    data = json_.loads(json_.dumps(design_json(_design(tmp_path))))
    types = [design_type(c["facts"]) for c in data["cells"]]
    assert types == ["1 mode, DOF 1, real", "2 modes, DOF 1,1, no real motion",
                     "2 modes, DOF 1,1, real"]
    svg = design_figure(data)
    for label in ("l2 = -1 + sqrt(2)", "l2 = root of t^3 + 3*t - 1 in", *types):
        assert label in svg, label
    # three types, three colours (the first three of the palette), none for a fourth
    for colour in COLOURS[:3]:
        assert f"fill: {colour}" in svg
    assert f"fill: {COLOURS[3]}" not in svg
    assert "(tangential)" not in svg and TANGENTIAL not in svg  # no value is tangential
    assert "value not analysed (irrational)" in svg


def test_plot_must_be_svg_said_before_anything_runs(tmp_path, capsys):
    spec = _spec(tmp_path, "  l2: {from: 0, to: 10}")
    assert run_design_command(spec, quiet=True, no_cache=True,
                              plot_file=tmp_path / "line.png") == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.strip().splitlines() == [
        f"mmode: --plot {tmp_path / 'line.png'}: the picture is written as SVG: give a file "
        "name ending in .svg"]


def test_the_command_offers_every_format_and_plot():
    params = {p.name: p for p in cli.commands["design"].params}
    assert list(params["output_format"].type.choices) == ["terminal", "json", "markdown", "html"]
    assert "plot_file" in params


@pytest.mark.singular
@pytest.mark.slow
def test_the_four_bar_in_markdown_and_html_with_its_picture(tmp_path, capsys):
    from mmode.report.figures import design_type
    cache = tmp_path / "cache"
    plot = tmp_path / "line.svg"
    assert run_design_command(FOUR_BAR, output_format="markdown", quiet=True,
                              cache_dir=cache, plot_file=plot) == 0
    markdown_ = capsys.readouterr().out
    _, inline = _markdown_tokens(markdown_)
    assert not [t for t in inline if t.type in ("em_open", "strong_open")]
    assert "| `l2 = 1` | 3 | 1,1,1 | 3 | 3 | 3 x i=1 | ok |" in markdown_  # the paper's 3 modes
    svg = plot.read_text()
    assert "l2 = 1" in svg and "l2 = 3" in svg
    # Kapovich-Millson: one smooth real mode below 3, none beyond (the loop cannot close)
    assert design_type({"modes": 1, "dof": [1], "real_motions": 1}) in svg
    assert design_type({"modes": 1, "dof": [1], "real_motions": 0}) in svg
    assert run_design_command(FOUR_BAR, output_format="html", quiet=True,
                              cache_dir=cache) == 0  # the analyses from the cache
    page = capsys.readouterr().out
    assert page.startswith("<!DOCTYPE html>") and 'id="design-figure"' in page
    assert "3 &lt; l2 &lt; 10" in page


@pytest.mark.singular
@pytest.mark.slow
def test_the_readmes_design_run_is_what_the_command_prints(capsys):
    """Each line of the README's trimmed design run (but the `...`) is a line of the
    4-bar's terminal report, in its order; the values themselves are Kapovich-Millson's."""
    text = (ROOT / "README.md").read_text()
    block = text.split("## Designing", 1)[1].split("```text\n", 1)[1].split("\n```", 1)[0]
    command, *shown = block.splitlines()
    assert command == "$ mmode design mechanisms/designs/four-bar-coupler-range.yaml"
    assert run_design_command(FOUR_BAR, quiet=True, no_cache=True) == 0
    printed = capsys.readouterr().out.splitlines()
    assert f"Special values of l2 in the range: " \
           f"{', '.join(map(str, kapovich_millson(F(0), F(10))))}" in shown
    at = 0
    for line in shown:
        if line == "...":
            continue
        assert line in printed[at:], line
        at = printed.index(line, at) + 1


def test_a_design_with_values_not_analysed_is_incomplete_not_ok(tmp_path):
    # the two irrational values of the constructed design are found exactly but not
    # analysed: the design is not done (issue 22's rule: ok only when all is done)
    from mmode.design.run import design_json
    design = _design(tmp_path)
    assert len(design.not_computed) == 2
    assert all(line.startswith("the analysis at l2 = ") and line.endswith("(irrational)")
               for line in design.not_computed)
    data = design_json(design)
    assert data["status"] == "incomplete" and data["not_computed"] == design.not_computed
    design.discriminant.open.append("pair.1.2")
    assert design.not_computed[-1] == ("the special values of the meeting of generic modes "
                                       "1 and 2, singular for every value of l2")


@pytest.mark.parametrize("ranges, problem", [
    ("  l2: {from: 0, to: 1, from: 1/2}", ":5:24: parameters.l2.from: duplicate key"),
    ("  ? [a, b]\n  : {from: 0, to: 1}", ":5:5: parameters: keys must be plain names"),
    ("  l2: {? [1]: 0, to: 1}", ":5:10: parameters.l2: keys must be plain names")])
def test_design_reads_keys_as_analyze_does(tmp_path, ranges, problem):
    # before: a complex key was an internal error, a duplicate one silently won
    path = _spec(tmp_path, ranges)
    with pytest.raises(SpecError) as e:
        load_design(path)
    assert e.value.problems == [f"{path}{problem}"]


def test_a_design_whose_analyses_did_not_all_end_ok_is_incomplete(tmp_path):
    # reviewer: --timeout 0.3 left rows 'incomplete' while the JSON said status ok
    from mmode.design.run import design_json
    design = _design(tmp_path)
    row = next(r for r in design.rows if r.result is not None)
    row.result.status = "timeout"
    data = design_json(design)
    assert data["status"] == "incomplete"
    assert data["not_computed"][-1] == ("the analysis at 0 < l2 < root of t^3 + 3*t - 1 in "
                                        "(1/4, 3/8) (status timeout)")
