"""The instantaneous DOF at the singular points (issue 26, item 5): the dimension of the
kernel of the Jacobian of the spec's equations at each point (and of the radical's
generators where the equations are not radical), computed by Singular over the point's
field (stages/mobility.py, mobility.sing.j2).

Expected values: by hand (the paper's 4-bar; the golden case's description), and for
every recorded golden case sympy's exact rank over the point's field (an algebraic
field QQ<...> of sympy's own), computed here from the report's equations, radical
generators and exact coordinates, never from mmode's numbers."""

import json

import pytest
import sympy
from sympy.polys.matrices import DomainMatrix

from conftest import ROOT
from helpers import analyze_json
from recordings import GOLDEN
from mmode.model.report import Report
from mmode.report.document import from_json, to_json
from mmode.report.html import HtmlFormatter
from mmode.report.text import mobility_words
from test_recorded import RECORDED, replayed
from recordings import terminal_text

FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
DOUBLED = GOLDEN / "two-planes-and-a-circle-with-a-doubled-direction"


def _sympy_rank_deficit(polys: list[str], variables: list[str], point: dict) -> int:
    """n - rank of the Jacobian of ``polys`` at the report's point, exactly (sympy)."""
    names = {v: sympy.Symbol(v) for v in variables}
    field = point["field"]
    generator = sympy.Symbol(field["generator"])
    if field["degree"] > 2:  # written in the generator: any root (the rank is the same
        # at every conjugate point)
        root = sympy.CRootOf(sympy.sympify(field["minpoly"].replace("^", "**"),
                                           locals={field["generator"]: generator}), 0)
    local = dict(names, i=sympy.I, sqrt=sympy.sqrt)

    def parse(text):
        value = sympy.sympify(text.replace("^", "**"), locals=dict(local, **{
            field["generator"]: generator}))
        return value.subs(generator, root) if field["degree"] > 2 else value
    at = {names[v]: parse(c) for v, c in zip(variables, point["coordinates"])}
    for f in polys:  # the point is on V(polys)
        assert sympy.simplify(sympy.sympify(f.replace("^", "**"), locals=local).subs(at)) == 0
    jac = sympy.Matrix([sympy.sympify(f.replace("^", "**"), locals=local) for f in polys]
                       ).jacobian([names[v] for v in variables]).subs(at)
    rows = [[sympy.expand(x) for x in row] for row in jac.tolist()]
    dm = DomainMatrix.from_list_sympy(len(rows), len(variables), rows, extension=True)
    return len(variables) - dm.rank()


# -- the recorded golden cases (Singular's recorded output, no Singular here) ----------

def _recorded(case):
    return json.loads((case / "recorded" / "report.json").read_text())


@pytest.mark.parametrize("case", RECORDED, ids=lambda c: c.name)
def test_recorded_instantaneous_dof_is_sympys_rank_over_the_points_field(case):
    report = _recorded(case)
    radical = report["ideal"].get("radical")
    for point in report["singular_points"]:
        assert point["instantaneous_dof"] == _sympy_rank_deficit(
            report["equations"], report["variables"], point), point["id"]
        if radical is False:
            assert point["instantaneous_dof_radical"] == _sympy_rank_deficit(
                report["ideal"]["generators"], report["variables"], point), point["id"]
        else:
            assert "instantaneous_dof_radical" not in point


def test_the_doubled_direction_case_has_the_hand_derived_values():
    """By hand (the spec's description): 3 and 3 at the four points over Q(sqrt 2), 4 and
    3 at the generic point of the w-axis, where z is doubled."""
    report = to_json(replayed(DOUBLED))
    assert report["ideal"]["radical"] is False
    values = {tuple(p["coordinates"]): (p["instantaneous_dof"], p["instantaneous_dof_radical"])
              for p in report["singular_points"]}
    r = "sqrt(2)"
    assert values == {("0", f"-{r}", "0", "0"): (3, 3), ("0", r, "0", "0"): (3, 3),
                      (f"-{r}", "0", "0", "0"): (3, 3), (r, "0", "0", "0"): (3, 3),
                      ("0", "0", "0", "0"): (4, 3)}
    origin = next(p for p in report["singular_points"] if p["generic_point_of"])
    assert origin["generic_point_of"] == 1 and origin["modes"] == [1, 2]


def test_the_text_and_html_reports_say_it_beside_the_modes_dof():
    report = replayed(DOUBLED)
    text = terminal_text(report)
    assert ("4 instantaneous DOF, 3 of the radical (the equations do not generate it); "
            "modes V1, V2 of 2 DOF each pass") in text
    assert ("3 instantaneous DOF, 3 of the radical (the equations do not generate it); "
            "modes V1 (2 DOF), V3 (1 DOF) pass") in text
    assert text.count("instantaneous DOF") == 3  # once per orbit shown
    html = HtmlFormatter().format(report)
    assert html.count('<p class="mobility">') == 5  # once per point
    assert "4 instantaneous DOF, 3 of the radical" in html


def test_the_wording_for_one_mode_equal_and_unequal_dofs():
    report = from_json(json.loads((ROOT / "tests" / "fixtures" / "reports" /
                                   "four-bar-equal-links.json").read_text()))
    point = report.singular_points[0]
    assert mobility_words(report, point) is None  # a report from before: not computed
    point.instantaneous_dof, point.modes = 2, [1, 2]
    assert mobility_words(report, point) == "2 instantaneous DOF; modes V1, V2 of 1 DOF each pass"
    point.modes = [3]
    assert mobility_words(report, point) == "2 instantaneous DOF; mode V3 of 1 DOF passes"
    report.modes[0].dimension = 2
    point.modes, point.instantaneous_dof_radical = [1, 2], 2
    assert mobility_words(report, point) == (
        "2 instantaneous DOF, 2 of the radical (the equations do not generate it); "
        "modes V1 (2 DOF), V2 (1 DOF) pass")


def test_a_report_without_the_values_reads_back_without_them():
    """Reports written before this stage have no such keys: they read back, print no
    mobility line, and are written again without the keys."""
    data = json.loads((ROOT / "tests" / "fixtures" / "reports" /
                       "four-bar-equal-links.json").read_text())
    assert all("instantaneous_dof" not in p for p in data["singular_points"])
    report = from_json(data)
    assert all(p.instantaneous_dof is None for p in report.singular_points)
    assert "instantaneous DOF" not in terminal_text(report)
    stored = Report.stored(report)
    assert all("instantaneous_dof" not in p and "instantaneous_dof_radical" not in p
               for p in stored["singular_points"])


def test_a_recorded_report_with_the_values_reads_back_with_them():
    data = _recorded(DOUBLED)
    again = to_json(from_json(data))
    assert [(p["instantaneous_dof"], p["instantaneous_dof_radical"])
            for p in again["singular_points"]] == \
        [(p["instantaneous_dof"], p["instantaneous_dof_radical"])
         for p in data["singular_points"]]


# -- the real Singular ------------------------------------------------------------------

@pytest.mark.singular
def test_the_papers_four_bar_has_two_instantaneous_dof_at_each_point():
    """By hand: at (1, 0, -1, 0, 1, 0) the gradients of c1 + c2 + c3 - 1, s1 + s2 + s3 and
    c_k^2 + s_k^2 - 1 are (1,0,1,0,1,0), (0,1,0,1,0,1), (2,0,0,0,0,0), (0,0,-2,0,0,0) and
    (0,0,0,0,2,0): the first is (third - fourth + fifth) / 2, the other four are
    independent (the second alone has s-entries), so the rank is 4 and 6 - 4 = 2; the
    other two points are its images under permuting the links.  The equations are
    radical: no second value."""
    report = analyze_json(FOUR_BAR)
    assert report["ideal"]["radical"] is True
    points = report["singular_points"]
    assert len(points) == 3
    assert [p["instantaneous_dof"] for p in points] == [2, 2, 2]
    assert all("instantaneous_dof_radical" not in p for p in points)
    assert {tuple(p["coordinates"]) for p in points} >= {("1", "0", "-1", "0", "1", "0")}
    for p in points:
        assert _sympy_rank_deficit(report["equations"], report["variables"], p) == 2
        assert [report["modes"][m - 1]["dimension"] for m in p["modes"]] == [1, 1]
    text = terminal_text(from_json(report))
    for pair in ("V1, V2", "V1, V3", "V2, V3"):
        assert f"2 instantaneous DOF; modes {pair} of 1 DOF each pass" in text


@pytest.mark.singular
def test_the_doubled_direction_case_live_gives_the_hand_values():
    report = analyze_json(DOUBLED / "spec.yaml")
    values = sorted((p["instantaneous_dof"], p["instantaneous_dof_radical"])
                    for p in report["singular_points"])
    assert values == [(3, 3)] * 4 + [(4, 3)]
