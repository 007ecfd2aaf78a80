"""Generic points of singular curves and surfaces: sections by coordinate planes at
small values (checked: finite, reduced, deg S points, on exactly S's modes), two of
them compared; dense random planes, retried when they miss, only as the fallback."""

import re
from fractions import Fraction
from types import SimpleNamespace

import pytest

from conftest import ROOT
from helpers import analyze_json
from mmode.assemble import singular_points
from mmode.errors import SingularFailed
from mmode.expectations import compare_along
from mmode.facts import Located, LocalResults, Orbit, Outputs, PointLocal, Points
from mmode.points import section_values
from mmode.render import render_script
from mmode.results import Field, IntersectionMultiplicity
from mmode.singular import find_singular, run_singular
from mmode.spec import load_spec

NAMES = ["v1", "v2", "v3"]


def _run_points(prime, dimension, tries=(), values=None, modes=(), others=(),
                other_parts=()):
    section = {"prime": prime, "dimension": dimension, "tries": list(tries),
               "values": section_values(dimension) if values is None else values}
    script = render_script("points.sing.j2", step="sections", mmode_version="test", names=NAMES,
                           primes=[], sections=[section], modes=list(modes),
                           others=list(others), other_parts=list(other_parts),
                           mode_sections=[], candidates=NAMES)
    return run_singular(find_singular(), script, step="sections", timeout=60).values


def _gens(values, key):
    return sorted(values[key].replace(" ", "").split(","))


# --- the fallback: dense random planes (no coordinate values to try) ---

@pytest.mark.singular
def test_parallel_planes_are_retried():
    # On the plane v3 = 0, v1 + v2 = 1 and v1 + v2 = 2 never meet: the first try is
    # empty, and the second, v1 = 1, v2 = 2, gives the point (1, 2, 0).
    values = _run_points(["v3"], 2, [["v1+v2-1", "v1+v2-2"], ["v1-1", "v2-2"]], values=[])
    assert values["section.1.count"] == "0"
    assert _gens(values, "section.1.1.gens") == ["v1-1", "v2-2", "v3"]


@pytest.mark.singular
def test_a_plane_containing_the_part_is_retried():
    # v3 itself holds the whole part: the section stays two-dimensional.
    values = _run_points(["v3"], 2, [["v3", "v1"], ["v1+v2", "v1-v2-2"]], values=[])
    assert _gens(values, "section.1.1.gens") == ["v1-1", "v2+1", "v3"]


@pytest.mark.singular
def test_no_good_try_is_an_error_naming_the_part():
    with pytest.raises(SingularFailed) as e:
        _run_points(["v3"], 2, [["v1+v2-1", "v1+v2-2"]], values=[])
    assert "singular-set part 1" in str(e.value.message())


# --- coordinate sections ---

def test_values_are_tried_smallest_first():
    assert section_values(1) == [(0,), (1,), (-1,), (2,), (-2,), (3,), (-3,)]
    assert section_values(2)[:9] == [(0, 0), (0, 1), (1, 0), (1, 1), (0, -1), (1, -1),
                                     (-1, 0), (-1, 1), (-1, -1)]
    assert len(section_values(4)) == 60 and section_values(4)[0] == (0, 0, 0, 0)


@pytest.mark.singular
def test_a_plane_is_cut_by_coordinate_planes_at_zero_then_one():
    # S: v3 = 0 (dimension 2, independent v1, v2): v1 = v2 = 0 is the first section,
    # v1 = 0, v2 = 1 the second; no random plane is used.
    values = _run_points(["v3"], 2, [["v1-7", "v2-5"]], modes=[["v3"]], others=[["v3"]],
                         other_parts=[1])
    assert values["section.1.count"] == "2"
    assert values["section.1.1.variables"] == "1,2,"
    assert (values["section.1.1.values"], values["section.1.2.values"]) == ("0,0", "0,1")
    assert _gens(values, "section.1.1.gens") == ["v1", "v2", "v3"]
    assert _gens(values, "section.1.2.gens") == ["v1", "v2-1", "v3"]


@pytest.mark.singular
def test_a_doubled_point_is_refused_and_rational_points_come_first():
    # S: the parabola v3 = 0, v2 = -v1^2 (degree 2; v2 is independent: v1^2 leads).
    # v2 = 0 meets it in a double point (refused: not reduced), v2 = 1 in the complex
    # pair v1 = +-i (degree 2), v2 = -1 in the two rational points v1 = +-1 (kept
    # first: lower degree), then v2 = 2, -2, 3, -3 in degree-2 pairs; the second kept
    # is the first of those, v2 = 1.
    values = _run_points(["v3", "v2+v1^2"], 1, modes=[["v3"]], others=[["v3", "v2+v1^2"]],
                         other_parts=[1])
    assert values["section.1.1.variables"] == "2,"
    assert (values["section.1.1.values"], values["section.1.2.values"]) == ("-1", "1")
    assert _gens(values, "section.1.1.gens") in (["v1-1", "v2+1", "v3"],
                                                 ["v1+1", "v2+1", "v3"])
    assert _gens(values, "section.1.2.gens") == ["v1^2+1", "v2-1", "v3"]


@pytest.mark.singular
def test_points_on_another_mode_or_part_are_refused():
    # S: v3 = 0 in mode 1 (v3) only.  Mode 2 (v1) contains the points with v1 = 0,
    # and the isolated point (1, 0, 0) is a part of its own: (0, 0), (0, 1) lie on
    # mode 2, (1, 0) is that point; (1, 1) and (0, -1)... (0, -1) is on mode 2 again,
    # so the first two kept are (1, 1) and (1, -1).
    values = _run_points(["v3"], 2, modes=[["v3"], ["v1"]],
                         others=[["v3"], ["v1-1", "v2", "v3"]], other_parts=[1, 0])
    assert (values["section.1.1.values"], values["section.1.2.values"]) == ("1,1", "1,-1")


# --- two sections: the smaller value is the generic one ---

def _facts(multiplicity, values):
    ims = tuple(IntersectionMultiplicity([1, 2], v, v > 1, f"route {v}", 1, v == 1, v)
                for v in values)
    return PointLocal(modes=(1, 2), multiplicity=multiplicity,
                      mode_multiplicities={"1": 1, "2": 1},
                      tangent_cone=None, intersections=ims)


def _shown(first, second):
    """The points the report shows for a part analysed on x = 0 (first) and x = 1."""
    orbits, at = [], {}
    for k, (mult, values) in enumerate((first, second)):
        located = Located(id=f"q{k + 1}", coordinates=("0",), numeric=("0",), real=True,
                          field=Field(1, None, None, None))
        orbits.append(Orbit(prime=(), sources=(), points=(located,), generic_of=1,
                            section=((0, k),), route=f"coordinate section x = {k}",
                            check=k == 1))
        at[k] = _facts(mult, values)
    outs = Outputs(points=Points(tuple(orbits)), local=LocalResults(at=at))
    ctx = SimpleNamespace(mechanism=SimpleNamespace(variables=["x", "y", "z"]))
    return singular_points(ctx, outs)


def test_agreeing_sections_say_so():
    (p,) = _shown((2, [1]), (2, [1]))
    assert p.id == "q1" and p.second_section_agrees is True
    assert p.section == "coordinate section x = 0: the invariants agree"


def test_differing_sections_report_the_whole_point_of_the_smaller_values():
    # x = 0 happens to be special (multiplicity 3, i = 3): x = 1 gives 2 and 2, and by
    # upper semicontinuity those are (bounds of) the generic values along the part: the
    # second section's whole point is reported, in the first one's place and number.
    (p,) = _shown((3, [3]), (2, [2]))
    assert p.id == "q1" and p.orbit == 1 and p.section_planes == [["x", 1]]
    assert p.multiplicity == 2 and p.intersection_multiplicities[0].value == 2
    assert p.second_section_agrees is False
    assert p.section.startswith("coordinate section x = 1: on the first section "
                                "x = 0 they were larger (multiplicity 3 "
                                "and 2 on x = 1; i(V1, V2) 3 and 2 on x = 1)")
    assert "upper bounds of the generic values by upper semicontinuity" in p.section


def test_sections_that_disagree_both_ways_are_said_to_give_bounds_only():
    (p,) = _shown((3, [2]), (2, [3]))
    assert p.section_planes == [["x", 0]]
    assert p.multiplicity == 3 and p.intersection_multiplicities[0].value == 2
    assert p.second_section_agrees is False
    assert "neither is shown to be generic" in p.section


# --- the golden cases' `along:` values (by hand, in each spec's description) ---

# (tests/test_golden.py compares them on the default route, with every other key)
ALONG_CASES = sorted(p for p in (ROOT / "tests" / "golden").glob("*/spec.yaml")
                     if "along" in (load_spec(p).expected or {}))


@pytest.mark.singular
def test_along_mismatches_are_reported():
    report = analyze_json(ROOT / "tests" / "golden" / "surfaces-tangent-along-a-line"
                          / "spec.yaml")
    wrong = [{"dimension": 1, "modes": 2, "intersection_multiplicities": [1]}]
    (mismatch,) = compare_along(wrong, report)
    assert mismatch.key == "along[1]"
    assert compare_along([], report)[0].key == "along"


# --- small fields: no generic point over a field with big coefficients ---

def _small_field_cases():
    cases = []
    for path in sorted((ROOT / "mechanisms").glob("*.yaml")):
        limit = (load_spec(path).expected or {}).get("time_limit")
        marks = [pytest.mark.slow] if limit else []
        if path.stem == "tsai-3upu-unit-quaternion":
            # A known defect, left open in issue 10: on a coordinate section of one of its
            # surfaces the primitive element's minimal polynomial is a^4 + 2172 a^2 +
            # 5673924 (the section is small, the candidate linear form is not chosen for
            # small coefficients). Not strict: which points the 60 s limit reaches varies.
            marks.append(pytest.mark.xfail(reason="primitive element with a 7-digit "
                                                  "minimal polynomial (issue 10 open)"))
        cases.append(pytest.param(path, limit, id=path.stem, marks=marks))
    # and the golden cases of this kind (a small 3-RPS-like one among them)
    cases += [pytest.param(p, None, id=p.parent.name) for p in ALONG_CASES]
    return cases


@pytest.mark.singular
@pytest.mark.parametrize("spec, limit", _small_field_cases())
def test_generic_points_are_over_small_fields(spec, limit):
    options = {"timeout": float(limit), "max_time": float(limit)} if limit else {}
    report = analyze_json(spec, partial_ok=bool(limit), **options)
    for p in report["singular_points"]:
        if not p["generic_point_of"]:
            continue
        # A coordinate section at small values exists on every part here.
        assert p.get("section_planes"), (p["id"], p.get("section"))
        texts = [p["field"]["minpoly"] or ""] + p["coordinates"]
        big = [int(n) for t in texts for n in re.findall(r"\d+", t) if int(n) > 10 ** 6]
        assert not big, (p["id"], texts)
        assert all(abs(Fraction(c)) <= 3 for _, c in p["section_planes"])


@pytest.mark.singular
@pytest.mark.parametrize("route", ["delta-adic", "modular"])
@pytest.mark.parametrize("spec", ALONG_CASES, ids=lambda p: p.parent.name)
def test_along_the_parts_by_the_general_routes(spec, route):
    # The delta-adic basis (exactly, or modulo two primes then confirmed) within the
    # section gives the same hand values as the fast routes.
    report = analyze_json(spec, multiplicity=route)
    assert compare_along(load_spec(spec).expected["along"], report) == []
    ims = [i for p in report["singular_points"] for i in p["intersection_multiplicities"]]
    assert all("delta-adic" in i["method"] for i in ims)
