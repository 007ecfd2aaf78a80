"""Rotations counted once: q and -q are the same pose (issue 10, point 3).

Expected values are derived by hand in the golden specs' descriptions
(tests/golden/unit-quaternion-*, two-half-angle-rotations-*) and, for the Tsai
3-UPU, from Walter & Husty 2011 (6 primes over Q with |x| = 1, 5 operation modes).
"""

import io
from fractions import Fraction
import json


import pytest
import yaml

from conftest import ROOT
from helpers import analyze_json
from mmode.report.document import to_json, from_json
from mmode.pipeline import analysis
from mmode.stages import rotations
from mmode.cli import run_analyze
from mmode.errors import EXIT_BAD_INPUT, SpecError
from mmode.batch.expectations import compare
from mmode.report.markdown import MarkdownFormatter
from mmode.report.terminal import TerminalFormatter
from mmode.model.report import Report
from mmode.singular import find_singular
from mmode.spec.reader import load_spec, parse_spec_text

GOLDEN = ROOT / "tests" / "golden"
POLES = GOLDEN / "unit-quaternion-two-poles" / "spec.yaml"
CIRCLES = GOLDEN / "unit-quaternion-great-circle-and-two-small-circles" / "spec.yaml"
TWO_GROUPS = GOLDEN / "two-half-angle-rotations-equal-cosines" / "spec.yaml"
SPEC_HEAD = "name: t\nvariables: [q0, q1, q2, q3, c, s]\nangles: [[c, s]]\n"


def problems(text):
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    return e.value.problems


@pytest.mark.parametrize("rotations, expected", [
    ("[[q0, q1, q2]]", ["t.yaml:4:13: rotations[0]: a group is 4 variables (Euler parameters) "
                        "or 2 (a half-angle planar rotation), not 3"]),
    ("[[q0, q1, q2, z]]", ["t.yaml:4:26: rotations[0][3]: undefined variable 'z'"]),
    ("[[q0, q1, q1, q2]]", ["t.yaml:4:22: rotations[0][2]: 'q1' is twice in the group"]),
    ("[[q0, q1], [q1, q2]]", ["t.yaml:4:24: rotations[1][0]: 'q1' is already in rotations[0]"]),
    ("[[q0, q1, q2, c]]", ["t.yaml:4:26: rotations[0][3]: 'c' is also in angles (a variable is "
                           "an angle's cosine or sine, or a rotation parameter, not both)"]),
    ("[[q0, q1, q2, q3, c]]", ["t.yaml:4:13: rotations[0]: has more than 4 items"]),
    ("[q0]", ["t.yaml:4:13: rotations[0]: must be a list"]),
    ("[[q0]]", ["t.yaml:4:13: rotations[0]: needs at least 2 items"]),
    ("[[q0, 2q]]", ["t.yaml:4:18: rotations[0][1]: '2q' is not a valid name (a letter, then "
                    "letters, digits or _, at most 32 characters)"]),
])
def test_bad_rotation_groups(rotations, expected):
    assert problems(SPEC_HEAD + f"rotations: {rotations}\nequations: [q1]\n") == expected


def test_every_bad_group_is_reported_at_once():
    found = problems(SPEC_HEAD + "rotations: [[q0, q1, q2], [q3, z], [c, s]]\nequations: [q1]\n")
    assert found == [
        "t.yaml:4:13: rotations[0]: a group is 4 variables (Euler parameters) or 2 (a "
        "half-angle planar rotation), not 3",
        "t.yaml:4:32: rotations[1][1]: undefined variable 'z'",
        "t.yaml:4:37: rotations[2][0]: 'c' is also in angles (a variable is an angle's "
        "cosine or sine, or a rotation parameter, not both)",
        "t.yaml:4:40: rotations[2][1]: 's' is also in angles (a variable is an angle's "
        "cosine or sine, or a rotation parameter, not both)"]


def test_the_unit_constraint_is_added_when_missing():
    m = parse_spec_text(SPEC_HEAD + "rotations: [[q0, q1, q2, q3]]\nequations: [q1]\n", "t.yaml")
    assert m.rotations == [("q0", "q1", "q2", "q3")] and m.rotations_added == [True]
    assert m.equation_texts[-1] == "q0^2 + q1^2 + q2^2 + q3^2 - 1"
    assert m.rotation_places == ["t.yaml:4:13"]
    assert rotations.mechanism_rotations(m) == [
        {"variables": ["q0", "q1", "q2", "q3"],
         "unit_constraint": "q0^2 + q1^2 + q2^2 + q3^2 - 1", "added": True}]


@pytest.mark.parametrize("equation", ["q0^2 + q1^2 + q2^2 + q3^2 - 1",
                                      "2 - 2*q3^2 - 2*q2^2 - 2*q1^2 - 2*q0^2",
                                      "(q0^2 + q1^2 + q2^2 + q3^2 - 1)/3"])
def test_the_unit_constraint_is_not_added_twice(equation):
    m = parse_spec_text(SPEC_HEAD + f"rotations: [[q0, q1, q2, q3]]\nequations: [q1, '{equation}']\n",
                        "t.yaml")
    assert m.rotations_added == [False] and len(m.equations) == 3  # q1, the given one, c^2+s^2-1


@pytest.mark.parametrize("equation", ["q0^2 + q1^2 + q2^2 - 1", "q0^2 + q1^2 + q2^2 + q3^2 + 1",
                                      "q0^2 + q1^2 + q2^2 + 2*q3^2 - 1"])
def test_an_equation_that_is_not_the_unit_constraint_does_not_count(equation):
    m = parse_spec_text(SPEC_HEAD + f"rotations: [[q0, q1, q2, q3]]\nequations: ['{equation}']\n",
                        "t.yaml")
    assert m.rotations_added == [True]


@pytest.mark.singular
def test_the_two_poles_are_one_operation_mode():
    report = analyze_json(POLES)
    assert report["operation_modes"] == [{"id": 1, "modes": [1, 2], "dimension": 0}]
    assert sorted(m["generators"][-1] for m in report["modes"]) == ["q0 + 1", "q0 - 1"]
    group = ["q0", "q1", "q2", "q3"]
    assert [m["images"] for m in report["modes"]] == [[{"negated": group, "mode": 2}],
                                                      [{"negated": group, "mode": 1}]]
    assert [g["variables"] for g in report["mechanism"]["rotations"]] == [group]
    assert report["equations"][-1] == "q0^2 + q1^2 + q2^2 + q3^2 - 1"


@pytest.mark.singular
def test_a_prime_that_is_its_own_image():
    report = analyze_json(CIRCLES)
    by_generators = {tuple(m["generators"]): m["id"] for m in report["modes"]}
    great = by_generators[("q3", "q0", "q1^2 + q2^2 - 1")]
    small = [by_generators[("q3", f"2*q1 {sign} 1", "4*q0^2 + 4*q2^2 - 3")] for sign in "+-"]
    assert report["modes"][great - 1]["images"][0]["mode"] == great
    assert sorted(o["modes"] for o in report["operation_modes"]) == sorted([[great], sorted(small)])
    # (0, 1/2, s, 0) and (0, -1/2, -s, 0), s = +-sqrt(3)/2, are one configuration
    classes = [sorted(tuple(_values(report, p)) for p in c["points"])
               for c in report["singular_configurations"]]
    half, root = 0.5, round(3 ** 0.5 / 2, 6)
    assert sorted(classes) == sorted([
        sorted([(0, -half, -root, 0), (0, half, root, 0)]),
        sorted([(0, -half, root, 0), (0, half, -root, 0)])])


def _values(report, point_id):
    (point,) = [p for p in report["singular_points"] if p["id"] == point_id]
    return [round(re, 6) + 0.0 for re, _ in point["numeric_values"]]


@pytest.mark.singular
def test_two_groups_generate_the_orbits():
    report = analyze_json(TWO_GROUPS)
    modes = {m["id"]: tuple(m["generators"][:2]) for m in report["modes"]}
    orbits = sorted(sorted(modes[k] for k in o["modes"]) for o in report["operation_modes"])
    # t2 = t1: u = w or u = -w; t2 = -t1: (w0, w1) = (-u0, u1) or (u0, -u1)
    assert orbits == sorted([sorted([("u1 - w1", "u0 - w0"), ("u1 + w1", "u0 + w0")]),
                             sorted([("u1 - w1", "u0 + w0"), ("u1 + w1", "u0 - w0")])])
    classes = [sorted(tuple(_values(report, p)) for p in c["points"])
               for c in report["singular_configurations"]]
    zero = sorted((a, 0, b, 0) for a in (1, -1) for b in (1, -1))  # t1 = t2 = 0
    pi = sorted((0, a, 0, b) for a in (1, -1) for b in (1, -1))  # t1 = t2 = pi
    assert sorted(classes) == sorted([zero, pi])
    assert all(len(p["images"]) == 2 for p in report["singular_points"])


@pytest.mark.singular
def test_without_rotations_each_prime_is_an_operation_mode_and_nothing_more_runs():
    spec = GOLDEN / "planes-meeting-in-a-line" / "spec.yaml"
    report = analyze_json(spec)
    assert report["operation_modes"] == [{"id": m["id"], "modes": [m["id"]],
                                          "dimension": m["dimension"]} for m in report["modes"]]
    assert report["mechanism"].get("rotations", []) == []
    assert not any("rotations" in step for step in report["timings"]["runs"])
    assert all(m["images"] == [] for m in report["modes"])
    assert len(report["singular_configurations"]) == len(
        [p for p in report["singular_points"] if p["generic_point_of"] is None])
    text = _terminal(report)
    assert "Operation modes (" not in text and "same pose" not in text


@pytest.mark.singular
def test_equations_that_are_not_invariant_are_refused(tmp_path, capsys):
    spec = tmp_path / "t.yaml"
    spec.write_text("name: t\nvariables: [q0, q1, q2, q3]\nrotations: [[q0, q1, q2, q3]]\n"
                    "equations: [q1 - 1/2, q2, q3]\n")
    out = io.StringIO()
    status = run_analyze(str(spec), output_format="json", out=out)
    assert status == EXIT_BAD_INPUT
    line = (f"{spec}:3:13: rotations[0]: the c-space is not invariant under "
            "(q0, q1, q2, q3) -> -(q0, q1, q2, q3) (the image of V1 is no mode), so q and -q "
            "are not the same configuration of this system")
    assert capsys.readouterr().err.strip().endswith(f"mmode: {line}")
    # found only after Singular ran: what finished is kept (one mode, by hand the two
    # points q = (±√3/2, 1/2, 0, 0), a prime over Q), the operation modes not computed
    report = json.loads(out.getvalue())
    assert report["status"] == "bad-input" and report["message"] == line
    assert [m["dimension"] for m in report["modes"]] == [0]
    assert "the operation modes (which primes are the same poses under q -> -q)" in \
        report["not_computed"]


def _terminal(data):
    return TerminalFormatter(width=None).format(from_json(data))


@pytest.mark.singular
def test_the_report_counts_operation_modes_first():
    text = _terminal(analyze_json(CIRCLES))
    assert ("2 operation modes (3 primes over Q: q and -q are the same pose), each of 1 DOF, "
            "all of them motions of the real mechanism.") in text
    assert "The 4 isolated singular points are 2 configurations of the mechanism" in text
    table = text.split("Operation modes (2; q and -q are the same pose)\n")[1].split("\n\n")[0]
    rows = [line.split() for line in table.splitlines()[2:]]
    assert [row[:2] for row in rows] == [["O1", "1"], ["O2", "1"]]
    # the two small circles q1 = 1/2 and q1 = -1/2 are one operation mode, the great
    # circle another (whatever numbers the modes get)
    report = analyze_json(CIRCLES)
    small = sorted(f"V{m['id']}" for m in report["modes"]
                   if any(g in m["generators"] for g in ("2*q1 - 1", "2*q1 + 1")))
    great = [f"V{m['id']}" for m in report["modes"] if "q0" in m["generators"]]
    assert sorted(" ".join(row[2:]) for row in rows) == sorted([", ".join(small), great[0]])
    assert "same pose" in text.split("Singular points (4 isolated)")[1].splitlines()[1]
    markdown = MarkdownFormatter().format(from_json(analyze_json(CIRCLES)))
    assert "## Operation modes (2; q and -q are the same pose)" in markdown
    assert "| operation mode | DOF | primes over Q |" in markdown


@pytest.mark.singular
def test_the_report_says_which_unit_constraint_mmode_added():
    """build_report writes mechanism.rotations from the spec (the lead's line in
    analysis.build_report); given it, the report says the constraint was added."""
    mechanism = load_spec(POLES)
    report = analysis.analyze(mechanism, analysis.Options(find_singular(), timeout=60))
    report.mechanism["rotations"] = rotations.mechanism_rotations(mechanism)
    text = TerminalFormatter(width=None).format(report)
    assert ("Rotations (q and -q are the same pose): (q0, q1, q2, q3), unit constraint "
            "q0^2 + q1^2 + q2^2 + q3^2 - 1 added by mmode") in text
    assert to_json(report)["mechanism"]["rotations"][0]["added"] is True


@pytest.mark.singular
def test_json_round_trip_keeps_the_operation_modes():
    data = analyze_json(TWO_GROUPS)
    again = to_json(from_json(json.loads(json.dumps(data))))
    for key in ("operation_modes", "singular_configurations"):
        assert again[key] == data[key]
    assert again["mechanism"]["rotations"] == data["mechanism"]["rotations"]
    assert [p["images"] for p in again["singular_points"]] == \
        [p["images"] for p in data["singular_points"]]


@pytest.mark.singular
def test_expected_operation_modes_are_compared():
    report = analyze_json(POLES)
    assert compare({"operation_modes": 1, "modes": 2}, report) == []
    (mismatch,) = compare({"operation_modes": 2}, report)
    assert (mismatch.key, mismatch.expected, mismatch.got) == ("operation_modes", 2, 1)
    # without rotations, as many operation modes as primes: the 4-bar's 3 (the paper)
    assert compare({"operation_modes": 3},
                   analyze_json(ROOT / "mechanisms" / "four-bar-equal-links.yaml")) == []


def _tsai_unit_quaternion(tmp_path):
    """The Tsai 3-UPU of mechanisms/ with the chart x0 + x1 = 1 replaced by the unit
    quaternion (its description: the translational mode then splits in two)."""
    chart = yaml.safe_load((ROOT / "mechanisms" / "tsai-3upu.yaml").read_text())
    equations = [e for e in chart["equations"] if e.replace(" ", "") != "x0+x1-1"]
    assert len(equations) == 3
    spec = tmp_path / "tsai-unit.yaml"
    spec.write_text(yaml.safe_dump({"name": "Tsai 3-UPU, unit quaternion",
                                    "variables": chart["variables"],
                                    "rotations": [["x0", "x1", "x2", "x3"]],
                                    "equations": equations}, width=10_000))
    return spec


@pytest.mark.slow
@pytest.mark.singular
@pytest.mark.xdist_group("tsai-3upu-unit-quaternion")  # the golden case's worker
def test_tsai_unit_quaternion_has_six_primes_and_five_operation_modes(tmp_path):
    # The chart form's equations with the chart dropped and the rotation declared: the
    # unit constraint added by mmode, they are the library's unit-quaternion spec's
    # equations, so its analysis (the golden case's, run once per test session) is this
    # mechanism's; asserting that costs no Singular run.
    built = load_spec(_tsai_unit_quaternion(tmp_path))
    library = load_spec(ROOT / "mechanisms" / "tsai-3upu-unit-quaternion.yaml")
    assert list(built.rotations_added) == [True] and list(library.rotations_added) == [False]
    assert (built.variables, built.rotations) == (library.variables, library.rotations)
    assert sorted(sorted(e.terms.items()) for e in built.equations) == \
        sorted(sorted(e.terms.items()) for e in library.equations)
    # The whole analysis finishes, its local steps too (the default limits, as the golden
    # case runs it; it was asked to finish within 60 s per step before it was shared).
    report = analyze_json(ROOT / "mechanisms" / "tsai-3upu-unit-quaternion.yaml")
    assert report["status"] == "ok" and not report["not_computed"]
    assert len(report["modes"]) == 6
    orbits = report["operation_modes"]
    assert len(orbits) == 5
    (pair,) = [o["modes"] for o in orbits if len(o["modes"]) == 2]
    # the translational mode: x0 = 1 and x0 = -1 (x1 = x2 = x3 = 0)
    assert sorted(sorted(report["modes"][k - 1]["generators"]) for k in pair) == [
        ["x0 + 1", "x1", "x2", "x3"], ["x0 - 1", "x1", "x2", "x3"]]
    # every other prime holds q and -q both: its own image
    assert all(m["images"][0]["mode"] == m["id"] for m in report["modes"]
               if m["id"] not in pair)


@pytest.mark.singular
def test_operation_modes_not_computed_are_said_so():
    """Rotations declared (mechanism.rotations) but no images (a time limit stopped the
    analysis before the stage): the count is unknown, not one per prime."""
    data = analyze_json(POLES)
    for mode in data["modes"]:
        mode["images"] = []
    data["mechanism"]["rotations"] = [{"variables": ["q0", "q1", "q2", "q3"],
                                       "unit_constraint": "q0^2 + q1^2 + q2^2 + q3^2 - 1",
                                       "added": True}]
    report = from_json(data)
    assert to_json(report)["operation_modes"] is None
    text = TerminalFormatter(width=None).format(report)
    assert ("2 primes over Q; which of them are one operation mode (q and -q are the same "
            "pose) was not computed") in text
    assert "Operation modes: not computed" in text
    (mismatch,) = compare({"operation_modes": 1}, to_json(report))
    assert mismatch.got is None


@pytest.mark.singular
def test_the_html_report_has_the_operation_modes():
    from mmode.report.html import HtmlFormatter
    page = HtmlFormatter().format(from_json(analyze_json(CIRCLES)))
    assert '<h3 id="operation-modes">Operation modes (q and -q are the same pose)</h3>' in page
    rows = page.split('<table class="operation-modes">')[1].split("</table>")[0]
    small = sorted(f"V{m['id']}" for m in analyze_json(CIRCLES)["modes"]
                   if any(g in m["generators"] for g in ("2*q1 - 1", "2*q1 + 1")))
    assert rows.count("<tr><td>O") == 2 and f"<td>{', '.join(small)}</td>" in rows
    configurations = page.split('<p class="configurations">')[1].split("</p>")[0]
    assert configurations.count(" = ") == 2  # 4 points, 2 configurations
    plain = HtmlFormatter().format(from_json(analyze_json(
        GOLDEN / "planes-meeting-in-a-line" / "spec.yaml")))
    assert "operation-modes" not in plain and 'class="configurations"' not in plain


@pytest.mark.singular
def test_parts_of_the_singular_set_that_are_the_same_poses():
    spec = GOLDEN / "unit-quaternion-cylinders-meeting-along-lines" / "spec.yaml"
    data = analyze_json(spec)
    parts = {part["generators"][1]: k for k, part in enumerate(data["singular_set"], start=1)}
    plus, minus = parts["2*q1 - 1"], parts["2*q1 + 1"]  # q1 = 1/2 and q1 = -1/2
    assert data["singular_set"][plus - 1]["images"][0]["part"] == minus
    assert data["singular_set"][minus - 1]["images"][0]["part"] == plus
    text = _terminal(data)
    assert ("The 2 curves and surfaces of the singular set are 1 set of configurations "
            f"(q and -q are the same pose): S{min(plus, minus)} = S{max(plus, minus)}.") in text


# --- the singular points' images: their orbits mapped by Singular, exactly ---

def _replayed(case: str) -> dict:
    from mmode.singular import Replay, Singular
    folder = GOLDEN / case / "recorded"
    options = analysis.Options(Singular("replay"), runner=Replay.of_recording(folder))
    return to_json(analysis.analyze(load_spec(GOLDEN / case / "spec.yaml"), options))


def test_a_galois_orbit_goes_to_the_orbit_of_its_negated_prime():
    # By hand: the isolated points (0, 1/2, +-sqrt(3)/2, 0) are one orbit over Q, the
    # prime (q0, q3, 2 q1 - 1, 4 q2^2 - 3); q -> -q maps it to (q0, q3, 2 q1 + 1,
    # 4 q2^2 - 3), the orbit of (0, -1/2, +-sqrt(3)/2, 0); within it the conjugate with
    # q2 = -sqrt(3)/2 goes to the one with q2 = +sqrt(3)/2.
    report = _replayed("unit-quaternion-great-circle-and-two-small-circles")
    points = {p["id"]: p for p in report["singular_points"]}
    by_coordinates = {tuple(p["coordinates"]): p for p in points.values()}
    first = by_coordinates[("0", "1/2", "-sqrt(3)/2", "0")]
    image = by_coordinates[("0", "-1/2", "sqrt(3)/2", "0")]
    group = ["q0", "q1", "q2", "q3"]
    assert first["orbit_images"] == [{"negated": group, "orbit": image["orbit"]}]
    assert first["orbit"] != image["orbit"]
    assert first["images"] == [{"negated": group, "point": image["id"]}]


def test_each_rational_point_goes_to_the_point_with_its_coordinates_negated():
    # By hand: the sign change on a group negates exactly that group's coordinates;
    # every image Singular names must be the point with those exact coordinates.
    report = _replayed("two-half-angle-rotations-equal-cosines")
    variables = report["variables"]
    points = {p["id"]: p for p in report["singular_points"]}
    for p in points.values():
        assert len(p["orbit_images"]) == 2
        for orbit_image, image in zip(p["orbit_images"], p["images"]):
            negated = {variables.index(v) for v in orbit_image["negated"]}
            want = [str(-Fraction(c)) if k in negated else c
                    for k, c in enumerate(p["coordinates"])]
            assert [str(Fraction(c)) for c in points[image["point"]]["coordinates"]] == \
                [str(Fraction(c)) for c in want]
            assert points[image["point"]]["orbit"] == orbit_image["orbit"]
