"""Generic points of singular curves and surfaces: sections by coordinate planes at
small values (checked: finite, reduced, deg S points, on exactly S's modes), two of
them compared; dense random planes, retried when they miss, only as the fallback."""

import re
from fractions import Fraction
from types import SimpleNamespace

import pytest
import sympy as sp

from conftest import ROOT, heavy_marks
from helpers import analyze_json
from mmode.algebra import numberfield as nf
from mmode.pipeline.assemble import singular_points
from mmode.errors import SingularFailed
from mmode.batch.expectations import compare_along
from mmode.stages.records import Located, LocalResults, Orbit, Outputs, PointLocal, Points
from mmode.stages.points import candidates as _candidates, section_values
from mmode.algebra.polynomials import to_singular
from mmode.singular.render import render_script
from mmode.model.report import Field, IntersectionMultiplicity
from mmode.singular import LIVE, find_singular
from mmode.spec.reader import load_spec

NAMES = ["v1", "v2", "v3"]


def _forms(small):
    return [to_singular(p, NAMES) for p in _candidates(len(NAMES), small=small)]


def _run_points(prime, dimension, tries=(), values=None, modes=(), others=(),
                other_parts=(), primes=(), small=False):
    sections = [] if prime is None else [
        {"prime": prime, "dimension": dimension, "tries": list(tries),
         "values": section_values(dimension) if values is None else values}]
    # small: as find_points asks (the field chosen among small forms), else the first
    # of the variables that separates the points
    script = render_script("points.sing.j2", step="sections", mmode_version="test", names=NAMES,
                           primes=list(primes), sections=sections, modes=list(modes),
                           others=list(others), other_parts=list(other_parts),
                           mode_sections=[], candidates=_forms(False) if small else NAMES,
                           small_forms=_forms(True) if small else None)
    return LIVE.run(find_singular(), script, step="sections", timeout=60).values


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


# --- the primitive element: the smallest field among small linear forms ---

def _field(shape_text, generators):
    """From a shape basis m(T), v_i - g_i(T): the monic integral minimal polynomial of
    a = D*T (as mmode writes it, lowest degree first), and the g_i reduced modulo m,
    checked (sympy, exactly) to give deg m distinct zeros of the generators."""
    T, *vs = sp.symbols("T " + " ".join(NAMES))
    basis = [sp.sympify(g) for g in shape_text.split(",")]
    (m,) = [g for g in basis if g.free_symbols <= {T}]
    coords = {v: sp.solve(g, v)[0] for g in basis for v in vs if v in g.free_symbols}
    assert sp.degree(sp.gcd(m, sp.diff(m, T)), T) == 0  # squarefree: distinct points
    for g in generators:
        assert sp.rem(sp.expand(sp.sympify(g).subs(coords)), m, T) == 0, g
    coeffs = [sp.Rational(c) for c in reversed(sp.Poly(m, T).all_coeffs())]
    monic = nf.rescale(coeffs, nf.integral_scaling(coeffs))
    return [int(c) for c in monic], {str(v): c for v, c in coords.items()}, m


@pytest.mark.singular
def test_the_primitive_element_of_the_smallest_field_is_taken():
    # Isolated points (by hand): v1 = 1000 +- sqrt 2, v2 = 2 v1 - 1000 = 1000 +- 2 sqrt 2.
    # The first variable, v1, separates them, with minimal polynomial a^2 - 2000 a +
    # 999998 (v1 - 1000 = +-sqrt 2), the first rule's; v1 - 1000 (its shift to mean 0)
    # and v1 - v2 = -+sqrt 2 have a^2 - 2, the least of the forms (v1 + v2 = 2000 +- 3
    # sqrt 2 is bigger; 2 v1 - v2 = 1000 separates nothing).  A rational point keeps the
    # first variable.
    prime = ["v1^2-2000*v1+999998", "v2-2*v1+1000", "v3"]
    point = ["v1-1", "v2+2", "v3"]
    old = _run_points(None, 0, primes=[prime, point])
    new = _run_points(None, 0, primes=[prime, point], small=True)
    assert _field(old["prime.1.shape"], prime)[0] == [999998, -2000, 1]
    assert _field(new["prime.1.shape"], prime)[0] == [-2, 0, 1]
    assert new["prime.2.shape"] == old["prime.2.shape"]
    assert _field(new["prime.2.shape"], point)[0] == [-1, 1]  # T = v1 = 1


@pytest.mark.singular
def test_a_constant_far_from_zero_is_shifted_away():
    # Issue 10's review: v1 = 1000 +- sqrt 2, v2 = -1000.  Every form but the multiples
    # of v1 involves the constant v2 or v3 (skipped: a shift of a multiple of v1), and v1
    # has m = a^2 - 2000 a + 999998 (sum 2000, product 10^6 - 2); its mean is 1000, and
    # v1 - 1000 = +-sqrt 2 has a^2 - 2: v1 = a + 1000.
    # v1 = (2001 +- sqrt 5)/2 (m = T^2 - 2001 T + 1000999: 2001^2 - 4 * 1000999 = 5) has
    # mean 2001/2, between the shifts -1001 and -1000: v1 - 1001 = (-1 +- sqrt 5)/2 has
    # T^2 + T - 1 (sum -1, product (1 - 5)/4), v1 - 1000 = (1 +- sqrt 5)/2 T^2 - T - 1;
    # the same size, the earlier (the lower shift) is kept: v1 = a + 1001.
    sqrt2 = ["v1^2-2000*v1+999998", "v2+1000", "v3"]
    golden = ["v1^2-2001*v1+1000999", "v2+1000", "v3"]
    values = _run_points(None, 0, primes=[sqrt2, golden], small=True)
    T = sp.Symbol("T")
    monic, coords, _ = _field(values["prime.1.shape"], sqrt2)
    assert monic == [-2, 0, 1]
    assert coords == {"v1": T + 1000, "v2": -1000, "v3": 0}
    monic, coords, _ = _field(values["prime.2.shape"], golden)
    assert monic == [-1, 1, 1]
    assert coords == {"v1": T + 1001, "v2": -1000, "v3": 0}


@pytest.mark.singular
def test_a_constant_half_is_shifted_away_too():
    # By hand: v1 = 1/2 +- sqrt 2 (4 v1^2 - 4 v1 - 7 = 0), v2 = 1/2, v3 = 0.  The forms
    # with v2 or v3 are skipped (a constant variable), so v1 alone is left: as it is,
    # a = 2 v1 = 1 +- 2 sqrt 2 gives a^2 - 2 a - 7, and so do its integer shifts next
    # to the mean 1/2 (v1 - 1: a^2 + 2 a - 7).  The skipped v1 - v2 = +-sqrt 2, which is
    # v1 shifted by its mean, gives a^2 - 2: the field must be that, v1 = a + 1/2.
    prime = ["4*v1^2-4*v1-7", "2*v2-1", "v3"]
    values = _run_points(None, 0, primes=[prime], small=True)
    T = sp.Symbol("T")
    monic, coords, _ = _field(values["prime.1.shape"], prime)
    assert monic == [-2, 0, 1]
    assert coords == {"v1": T + sp.Rational(1, 2), "v2": sp.Rational(1, 2), "v3": 0}


@pytest.mark.singular
def test_a_golden_orbit_far_from_the_origin_is_written_over_a_small_field():
    # The golden case's description: the line y = -1000 and the parabola y = (x -
    # 1000)^2 - 1002 cross at x = 1000 +- sqrt 2; x - 1000 = +-sqrt 2 generates the
    # field with a^2 - 2 (x itself: a^2 - 2000 a + 999998), so a = +-sqrt 2 there.
    report = analyze_json(ROOT / "tests" / "golden" /
                          "line-and-parabola-crossing-far-from-the-origin" / "spec.yaml")
    points = {tuple(p["coordinates"]): p["field"] for p in report["singular_points"]}
    assert set(points) == {("1000 + sqrt(2)", "-1000"), ("1000 - sqrt(2)", "-1000")}
    assert {f["minpoly"] for f in points.values()} == {"a^2 - 2"}
    assert points[("1000 + sqrt(2)", "-1000")]["root"] == "sqrt(2)"
    assert points[("1000 - sqrt(2)", "-1000")]["root"] == "-sqrt(2)"


@pytest.mark.singular
def test_a_form_off_its_mean_can_give_the_smallest_field():
    # The Tsai chart's second section of part 5, in three variables: v2 = u + 1, v1 =
    # -u - 2, v3 = 0 with 7 u^2 + 21 u - 72 = 0 (7 (u + 1)^2 + 7 (u + 1) - 86 = 7 u^2 + 21 u -
    # 72: v2's minimal polynomial is 7 T^2 + 7 T - 86, discriminant 2457, no square).  Sizes
    # as mmode writes the field (a = 7 T): v2 gives a^2 + 7 a - 602 and its shifts to the
    # mean (-1/2: by 0, 1) a^2 -+ 7 a - 602; v1 = -(v2) - 1 the same; v1 + v2 = -1
    # separates nothing; v1 - v2 = -2 u - 3 gives a^2 - 2457; then v1 + 2 v2 = u gives
    # a^2 + 21 a - 504, the least (its shifts to the mean -3/2, by 1 or 2, are 602 again):
    # a form is kept unshifted although another one tried differs from it by a constant.
    prime = ["7*v2^2+7*v2-86", "v1+v2+1", "v3"]
    values = _run_points(None, 0, primes=[prime], small=True)
    T = sp.Symbol("T")
    monic, coords, _ = _field(values["prime.1.shape"], prime)
    assert monic == [-504, 21, 1]
    assert coords == {"v1": -T - 2, "v2": T + 1, "v3": 0}


@pytest.mark.singular
def test_a_section_far_from_zero_gets_the_shifted_field():
    # The curve v1 = 1000 +- sqrt(2 + v3^2), v2 = -1000 - v3 (irreducible: 2 + v3^2 is
    # no square in Q(v3)); its independent variable is v3 (leading terms v1^2, v2).  The
    # section v3 = 0 gives v1 = 1000 +- sqrt 2, v2 = -1000 (a^2 - 2 after the shift by
    # the mean 1000), the second, v3 = 1 (no section has rational points: 2 + c^2 is no
    # square for c = 0, +-1, +-2, +-3), v1 = 1000 +- sqrt 3, v2 = -1001: a^2 - 3.
    prime = ["v1^2-2000*v1+999998-v3^2", "v2+1000+v3"]
    values = _run_points(prime, 1, small=True)
    assert (values["section.1.1.values"], values["section.1.2.values"]) == ("0", "1")
    T = sp.Symbol("T")
    monic, coords, _ = _field(values["section.1.1.shape"], prime + ["v3"])
    assert (monic, coords) == ([-2, 0, 1], {"v1": T + 1000, "v2": -1000, "v3": 0})
    monic, coords, _ = _field(values["section.1.2.shape"], prime + ["v3-1"])
    assert (monic, coords) == ([-3, 0, 1], {"v1": T + 1000, "v2": -1001, "v3": 1})


def test_the_small_forms_pair_every_variable_within_the_cap():
    # points.sing.j2 tries 24 distinct forms: with 7 variables, 7 alone and 17 of the
    # pairs.  By hand, the pairs by j - i: (1,2), (2,3), ..., (6,7) with + and -, 12
    # forms reaching every variable, then (1,3)+-, (2,4)+-, (3,5)+- and (4,6)+.
    names = [f"v{i}" for i in range(1, 8)]
    forms = [to_singular(p, names) for p in _candidates(7, small=True)][:24]
    assert forms[:7] == [f"(1)*v{i}" for i in range(1, 8)]
    pairs = [(1, 2), (2, 3), (3, 4), (4, 5), (5, 6), (6, 7), (1, 3), (2, 4), (3, 5), (4, 6)]
    expected = [f"(1)*v{i}+({s})*v{j}" for i, j in pairs for s in (1, -1)][:17]
    assert forms[7:] == expected


@pytest.mark.singular
def test_a_section_point_gets_the_smallest_field():
    # The unit-quaternion Tsai's section (issue 10) in three variables: the curve 8 v1^2 =
    # 9 + v3, 24 v2^2 = v3 - 1, cut by v3 = 0 (tried first, kept second: v3 = -1 gives
    # points of degree 2, v1 = +-1, 12 v2^2 = -1).  On v3 = 0, four points v1 =
    # +-3/(2 sqrt 2), v2 = +-i/(2 sqrt 6), over Q(sqrt 2, sqrt -6); no variable separates
    # them.  For x = v1 + v2: x^2 = 13/12 + 2 v1 v2, so (x^2 -
    # 13/12)^2 = 4 (9/8)(-1/24) = -3/16 and x^4 - 13/6 x^2 + 49/36 = 0; a = 6x:
    # a^4 - 78 a^2 + 1764.  (v1 + 2 v2 gives a^4 - 276 a^2 + 34596, 2 v1 + v2 a^4 -
    # 1284 a^2 + 427716, v1 - v2 the same as v1 + v2: the earlier is kept.)
    prime = ["8*v1^2-9-v3", "24*v2^2+1-v3"]
    values = _run_points(prime, 1, small=True)
    assert (values["section.1.1.values"], values["section.1.2.values"]) == ("-1", "0")
    monic, coords, m = _field(values["section.1.2.shape"], prime + ["v3"])
    assert monic == [1764, 0, -78, 0, 1]
    T = sp.Symbol("T")
    assert [sp.rem(sp.expand(coords[v] ** 2), m, T) for v in ("v1", "v2", "v3")] == [
        sp.Rational(9, 8), sp.Rational(-1, 24), 0]


@pytest.mark.singular
def test_where_no_small_form_separates_the_first_mixture_that_does_is_taken():
    # The 25 points of the grid {-2..2}^2 (v3 = 0): every v_i +- v_j, v_i +- 2 v_j and
    # 2 v_i +- v_j takes some value twice (e.g. v1 + 2 v2 at (2, 0) and (0, 1)), and so do
    # the mixtures 2 v1 + 3 v2 (at (-2, 1), (1, -1)) and 2 v1 + 4 v2; 2 v1 + 5 v2 (+ 17 v3)
    # separates them (2 (a - a') = 5 (b' - b) needs |a - a'| = 5).
    grid = [" * ".join(f"(v{i}{-k:+d})" for k in range(-2, 3)) for i in (1, 2)] + ["v3"]
    values = _run_points(None, 0, primes=[grid], small=True)
    T = sp.Symbol("T")
    m = sp.sympify(values["prime.1.shape"].split(",")[0])
    expected = sp.prod(T - 2 * a - 5 * b for a in range(-2, 3) for b in range(-2, 3))
    assert sp.Poly(m, T).monic().as_expr() == sp.expand(expected)


@pytest.mark.singular
def test_where_no_small_form_separates_a_constant_far_from_zero_is_shifted_away_too():
    # The grid above moved to v1 = 998..1002: separating is unchanged by a translation,
    # so again no small form separates and 2 v1 + 5 v2 (+ 17 v3) is the first mixture
    # that does, now with the values 2000 + 2 a + 5 b (mean 2000).  Shifted by it, the
    # points are over the grid's own T-values 2 a + 5 b (v1 = 1000 + a).
    grid = [" * ".join(f"(v1{-1000 - k:+d})" for k in range(-2, 3)),
            " * ".join(f"(v2{-k:+d})" for k in range(-2, 3)), "v3"]
    values = _run_points(None, 0, primes=[grid], small=True)
    T = sp.Symbol("T")
    monic, _, _ = _field(values["prime.1.shape"], grid)
    expected = sp.prod(T - 2 * a - 5 * b for a in range(-2, 3) for b in range(-2, 3))
    assert monic == [int(c) for c in reversed(sp.Poly(expected, T).all_coeffs())]


# --- small fields: no generic point over a field with big coefficients ---

def _small_field_cases():
    cases = []
    for path in sorted((ROOT / "mechanisms").glob("*.yaml")):
        limit = (load_spec(path).expected or {}).get("time_limit")
        # over 10 s here (the Tsai chart: 60 s; Kong's 15 modes: 15 s): slow, run in CI
        marks = heavy_marks(path.stem, bool(limit))
        # (the unit-quaternion Tsai's section of part 8 was over a^4 + 2172 a^2 + 5673924
        # while the first separating form was taken; now a^4 - 78 a^2 + 1764)
        cases.append(pytest.param(path, limit, id=path.stem, marks=marks))
    # and the golden cases of this kind (a small 3-RPS-like one among them)
    cases += [pytest.param(p, None, id=p.parent.name) for p in ALONG_CASES]
    return cases


@pytest.mark.singular
@pytest.mark.parametrize("spec, limit", _small_field_cases())
def test_generic_points_are_over_small_fields(spec, limit):
    options = {"timeout": float(limit), "max_time": float(limit)} if limit else {}
    report = analyze_json(spec, partial_ok=bool(limit), **options)
    if report["singular_set"] and not any("generic points" in n for n in report["not_computed"]):
        # every positive-dimensional part got its generic point (the test is not empty)
        parts = {p["generic_point_of"] for p in report["singular_points"]}
        assert parts - {None} == set(range(1, len(report["singular_set"]) + 1))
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
def test_the_3rps_surface_is_analysed_on_a_small_coordinate_section():
    # Issue 10: on the 3-RPS, dense random planes gave the modes' common surface a quartic
    # field with 18-digit coefficients.  By hand (the spec's description): the surface is
    # q0 = 0, q1 + q2 + q3 = 0, |q| = 1, with t2 - t3 = q2^2 - q3^2 - 2 q1 (q2 - q3) and
    # t1 - t3 = q1^2 - 2 q1 q2 + 2 q2 q3 - q3^2 (legs 1 and 2).  On t2 = t3 = 0 the first
    # is (q2 - q3)(q2 + q3 - 2 q1) = -3 (q2 - q3)(q2 + q3) = 0: q2 = -q3, q1 = 0,
    # q3^2 = 1/2, t1 = -3/2 (over Q(sqrt 2)), or q2 = q3, q1 = -2 q3, q3^2 = 1/6, t1 = 9 q3^2
    # = 3/2 (over Q(sqrt 6)); either pair is a generic point (the fibre has 4 points).
    report = analyze_json(ROOT / "mechanisms" / "three-rps.yaml")
    assert [part["dimension"] for part in report["singular_set"]] == [2]
    points = [p for p in report["singular_points"] if p["generic_point_of"] == 1]
    assert points and all(p["section_planes"] == [["t2", 0], ["t3", 0]] for p in points)
    r2, r6 = 2 ** -0.5, 6 ** -0.5
    by_field = {"a^2 - 2": {(0, 0, -r2, r2, -1.5, 0, 0), (0, 0, r2, -r2, -1.5, 0, 0)},
                "a^2 - 6": {(0, -2 * r6, r6, r6, 1.5, 0, 0), (0, 2 * r6, -r6, -r6, 1.5, 0, 0)}}
    (field,) = {p["field"]["minpoly"] for p in points}
    got = {tuple(float(x) for x in p["numeric"]) for p in points}
    assert {tuple(round(x, 9) for x in q) for q in got} == {
        tuple(round(x, 9) for x in q) for q in by_field[field]}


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


def test_a_pair_only_the_second_section_has_is_a_difference():
    """The first section has no intersection multiplicity of V1 and V2, the second has
    one: before, only the first section's pairs were compared and the two 'agreed'."""
    (p,) = _shown((2, []), (2, [1]))
    assert p.second_section_agrees is False
    assert "i(V1, V2) none and 1 on x = 1" in p.section
