"""The comparison of `expected:` blocks with reports, on reports written by hand."""

import pytest
import sympy

from conftest import ROOT
from mmode.batch.expectations import CoordinateError, Mismatch, compare, coordinate_value
from mmode.spec.reader import load_spec

SPECS = sorted(list((ROOT / "mechanisms").glob("*.yaml")) +
               list((ROOT / "tests" / "golden").glob("*/spec.yaml")))


def test_every_expected_coordinate_in_the_repository_reads_as_sympy_reads_it():
    texts = {c for spec in SPECS for p in (load_spec(spec).expected or {}).get("points", [])
             for c in p["coordinates"]}
    assert len(texts) > 15
    for text in texts:
        assert abs(coordinate_value(text) - complex(sympy.N(sympy.sympify(text), 30))) < 1e-12


@pytest.mark.parametrize("text", ["__import__('os').system('x')", "sqrt", "x", "1/0",
                                  "9**9**9", "(1,2)", "sqrt(1, 2)", "1" * 300, "2 if 1 else 3",
                                  "[1]", "lambda: 1"])
def test_anything_else_is_refused(text):
    with pytest.raises(CoordinateError):
        coordinate_value(text)


def _point(numeric, *, modes=(1, 2), multiplicity=2, cone=((1, 1), (1, 1)), ims=((1, True),)):
    return {"numeric": list(numeric), "generic_point_of": None, "real": True,
            "modes": list(modes), "multiplicity": multiplicity,
            "tangent_cone": {"components": [{"multiplicity": m, "degree": d, "dimension": 1,
                                             "embedded": False} for m, d in cone]},
            "intersection_multiplicities": [{"value": v, "tangential": t} for v, t in ims]}


REPORT = {  # a slider-crank-like report: two smooth curves tangent at (1/2, +-sqrt(3)/2)
    "ideal": {"radical": True, "prime": False},
    "modes": [{"dimension": 1, "smooth": True, "real_motion": True, "real_points": True},
              {"dimension": 1, "smooth": True, "real_motion": True, "real_points": True}],
    "singular_set": [],
    "singular_points": [_point(["0.5", "0.866025403784"], ims=((2, True),)),
                        _point(["0.5", "-0.866025403784"], ims=((2, True),))],
}


def test_a_report_that_meets_every_expectation_has_no_mismatch():
    expected = {"radical": True, "prime": False, "modes": 2, "mode_dimensions": [1, 1],
                "modes_smooth": [True, True], "singular_points": 2, "real_motions": 2,
                "complex_only_modes": 0, "real_singular_points": 2,
                "singular_set_dimensions": [], "time_limit": 5,
                "points": [{"coordinates": ["1/2", "sqrt(3)/2"], "modes": 2,
                            "multiplicity": 2, "tangent_cone_components": [1, 1],
                            "tangent_cone_lines": 2, "intersection_multiplicities": [2],
                            "tangential_pairs": 1}]}
    assert compare(expected, REPORT) == []


def test_each_difference_is_named_with_what_was_expected_and_what_was_got():
    expected = {"modes": 3, "radical": False,
                "points": [{"coordinates": ["1/2", "sqrt(3)/2"],
                            "intersection_multiplicities": [1], "tangential_pairs": 0},
                           {"coordinates": ["0", "1"]}]}
    assert compare(expected, REPORT) == [
        Mismatch("modes", 3, 2), Mismatch("radical", False, True),
        Mismatch("points[1].intersection_multiplicities", [1], [2]),
        Mismatch("points[1].tangential_pairs", 0, 1),
        Mismatch("points[2].coordinates", ["0", "1"], "0 isolated singular points there")]
    assert str(Mismatch("modes", 3, 2)) == "modes: expected 3, got 2"


def test_an_unreadable_expected_coordinate_is_a_mismatch_not_a_crash():
    (m,) = compare({"points": [{"coordinates": ["os.system('x')", "1"]}]}, REPORT)
    assert m.key == "points[1].coordinates" and "unreadable" in m.got


def _exact_point(coordinates, numeric, degree=1):
    point = _point(numeric)
    point["coordinates"] = list(coordinates)
    point["field"] = {"degree": degree}
    return point


def test_exact_expectations_are_compared_exactly():
    # a rational point within 1e-8 of (sqrt(2), 0): numerically the same, exactly not
    near = dict(REPORT, singular_points=[_exact_point(["14142135623731/10000000000000", "0"],
                                                      ["1.41421356237", "0"])])
    (mismatch,) = compare({"points": [{"coordinates": ["sqrt(2)", "0"]}]}, near)
    assert mismatch.key == "points[1].coordinates"
    # the same point given as a decimal expectation: a numeric comparison, met
    assert compare({"points": [{"coordinates": ["1.4142135623731", "0"]}]}, near) == []
    # a quadratic field's point in mmode's radicals, met by every exact spelling of it
    real = dict(REPORT, singular_points=[_exact_point(["1/2", "-1/2*sqrt(3)"],
                                                      ["0.5", "-0.866025403784"], 2)])
    for spelling in ("-sqrt(3)/2", "-sqrt(3/4)", "-sqrt(12)/4", "-1/(2/sqrt(3))"):
        assert compare({"points": [{"coordinates": ["1/2", spelling]}]}, real) == [], spelling
    assert compare({"points": [{"coordinates": ["1/2", "sqrt(3)/2"]}]}, real) != []
    imaginary = dict(REPORT, singular_points=[_exact_point(["-1/2 + i*sqrt(3)/2", "0"],
                                                           ["-0.5+0.866025403784i", "0"], 2)])
    assert compare({"points": [{"coordinates": ["-1/2 + I*sqrt(3)/2", "0"]}]},
                   imaginary) == []
    assert compare({"points": [{"coordinates": ["(-1 + sqrt(-3))/2", "0"]}]},
                   imaginary) == []


@pytest.mark.parametrize("a, b", [("sqrt(8)", "2*sqrt(2)"), ("(1 + sqrt(2))^2", "3 + 2*sqrt(2)"),
                                  ("sqrt(2)*sqrt(6)", "2*sqrt(3)"), ("1/sqrt(-4)", "-I/2"),
                                  ("sqrt(3) + sqrt(2)", "sqrt(2) + sqrt(3)"),
                                  ("sqrt(2) + sqrt(3)", "sqrt(5)"), ("I*I", "-1"),
                                  ("sqrt(50)/5", "sqrt(2)")])
def test_exact_equality_agrees_with_sympy(a, b):
    from mmode.batch.expectations import exact_value
    assert exact_value(a) is not None and exact_value(b) is not None
    same = sympy.simplify(sympy.sympify(a) - sympy.sympify(b)) == 0
    assert (exact_value(a) == exact_value(b)) == same
