"""The published values of the paper's Section 3, on the real Singular.

Expected values are the paper's (../shared/paper), with the two corrections
its NOTES.md documents, and a third found here: the paper's tangent cone
generators at q+ of the slider-crank carry the sign of sqrt(3) that belongs
to q-.  Linearising by hand at q+ = (1/2, -r, 1/2, r, 1, 0), r = sqrt(3)/2:
a2 + sqrt(3) b2 = 0, a1 - sqrt(3) b1 = 0, a1 + a2 = z, b1 + b2 = y give
2 a2 - z + sqrt(3) y = 0 and 6 b2 + sqrt(3) z - 3 y = 0, i.e. the paper's
generators with sqrt(3) -> -sqrt(3).  So they are checked at q- as printed
and at q+ with the sign corrected.
"""

import pytest
import sympy as sp

from conftest import ROOT
from helpers import analyze_json

pytestmark = pytest.mark.singular

SLIDER = ROOT / "mechanisms" / "slider-crank-two-circles.yaml"
FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
S3 = sp.sqrt(3)


def exact(text):
    return sp.sympify(text.replace("^", "**"))


def point_at(report, coordinates):
    for p in report["singular_points"]:
        if all(sp.simplify(exact(c) - v) == 0 for c, v in zip(p["coordinates"], coordinates)):
            return p
    raise AssertionError(f"no singular point at {coordinates}")


def same_ideal(ours, theirs, variables, root=None):
    """Ideal equality by sympy's own Groebner bases (an independent CAS)."""
    syms = sp.symbols(variables)
    local = dict(zip(variables, syms))
    sub = {sp.Symbol("a"): exact(root)} if root else {}

    def parse(gens):
        return [sp.expand(sp.sympify(g.replace("^", "**"), locals=local).subs(sub)) for g in gens]

    opts = {"extension": S3} if root else {}
    return (sp.groebner(parse(ours), *syms, order="grevlex", **opts).exprs ==
            sp.groebner(parse(theirs), *syms, order="grevlex", **opts).exprs)


@pytest.fixture(scope="module")
def slider():
    return analyze_json(SLIDER, decomposition="minAssChar")


@pytest.fixture(scope="module")
def four_bar():
    return analyze_json(FOUR_BAR)


def test_slider_crank_modes(slider):
    assert slider["ideal"]["radical"] is True and slider["ideal"]["prime"] is False
    assert [(m["dimension"], m["smooth"]) for m in slider["modes"]] == [(1, True), (1, True)]


def test_slider_crank_points_are_q_plus_and_q_minus(slider):
    points = slider["singular_points"]
    assert len(points) == 2 and all(p["real"] for p in points)
    half = sp.Rational(1, 2)
    for sign in (1, -1):  # q+ and q-
        p = point_at(slider, [half, -sign * S3 / 2, half, sign * S3 / 2, 1, 0])
        assert p["field"]["degree"] == 2
        assert sorted(p["modes"]) == [1, 2]


@pytest.mark.parametrize("sign", [1, -1])
def test_slider_crank_tangent_cone_and_multiplicity(slider, sign):
    half = sp.Rational(1, 2)
    p = point_at(slider, [half, -sign * S3 / 2, half, sign * S3 / 2, 1, 0])
    assert p["multiplicity"] == 2
    cone = p["tangent_cone"]
    assert [(c["dimension"], c["multiplicity"]) for c in cone["components"]] == [(1, 2)]
    r = "-sqrt(3)" if sign == 1 else "sqrt(3)"  # the paper's sqrt(3) belongs to q-
    paper = ["c1 + c2 - x", "s1 + s2 - y", f"2*c2 - x - ({r})*y",
             f"6*s2 - ({r})*x - 3*y", "y^2"]
    assert same_ideal(cone["generators"], paper, slider["variables"], p["field"]["root"])
    (im,) = p["intersection_multiplicities"]
    assert im["value"] == 2 and im["tangential"] is True


def test_four_bar_modes_and_points(four_bar):
    assert four_bar["ideal"]["radical"] is True
    assert [(m["dimension"], m["smooth"]) for m in four_bar["modes"]] == [(1, True)] * 3
    assert len(four_bar["singular_points"]) == 3


def test_four_bar_at_q0(four_bar):
    p = point_at(four_bar, [1, 0, -1, 0, 1, 0])
    assert len(p["modes"]) == 2
    # Paper: C_q0 V = L1 u L2 with L1 = V(a1, b1 + b2, a2, a3, b3) and, as corrected
    # in NOTES.md, L2 = V(a1, b1, a2, a3, b2 + b3).
    lines = [["c1", "s1 + s2", "c2", "c3", "s3"], ["c1", "s1", "c2", "c3", "s2 + s3"]]
    comps = p["tangent_cone"]["components"]
    assert [(c["dimension"], c["multiplicity"]) for c in comps] == [(1, 1), (1, 1)]
    for line in lines:
        assert sum(same_ideal(c["generators"], line, four_bar["variables"]) for c in comps) == 1
    (im,) = p["intersection_multiplicities"]
    assert im["value"] == 1 and im["tangential"] is False


@pytest.mark.parametrize("spec", [SLIDER, FOUR_BAR], ids=["slider-crank", "four-bar"])
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_decomposition_routes_agree(spec):
    """Every route returns the same primes (canonical reduced bases) and points."""
    reports = [analyze_json(spec, decomposition=alg) for alg in ("minAssGTZ", "minAssChar", "auto")]
    modes = [[m["generators"] for m in r["modes"]] for r in reports]
    points = [[p["coordinates"] for p in r["singular_points"]] for r in reports]
    assert modes[0] == modes[1] == modes[2]
    assert points[0] == points[1] == points[2]


# Left out: the Tsai in both forms (only the split finishes their decomposition) and
# Kong's 15-mode 3-RER (three whole analyses of its 19 modes and 78 parts would cost CI
# minutes; its primes are checked against the hand derivation by its expected block).
LEFT_OUT = ("tsai-3upu", "tsai-3upu-unit-quaternion", "kong-3rer-15-modes")
LIBRARY = sorted(p for p in (ROOT / "mechanisms").glob("*.yaml") if p.stem not in LEFT_OUT)
ROUTE_SECONDS = 20  # minAssChar on the Bricard 6R and minAssGTZ on r = 1/4 take far longer


@pytest.mark.slow
@pytest.mark.parametrize("spec", LIBRARY, ids=[p.stem for p in LIBRARY])
def test_decomposition_routes_agree_on_the_library(spec):
    """minAssGTZ and minAssChar, each where it finishes within ROUTE_SECONDS, give the
    default route's primes and points (the Tsai 3-UPU, where only the split finishes,
    is left out; the paper's two mechanisms are compared above without a bound)."""
    auto = analyze_json(spec)
    finished = []
    for algorithm in ("minAssGTZ", "minAssChar"):
        report = analyze_json(spec, partial_ok=True, decomposition=algorithm,
                              timeout=ROUTE_SECONDS)
        if report["status"] == "ok":
            finished.append(algorithm)
            assert [m["generators"] for m in report["modes"]] == \
                [m["generators"] for m in auto["modes"]], algorithm
            assert [p["coordinates"] for p in report["singular_points"]] == \
                [p["coordinates"] for p in auto["singular_points"]], algorithm
    assert finished, "neither minAssGTZ nor minAssChar finished"


@pytest.mark.slow
@pytest.mark.xdist_group("tsai-3upu")  # the golden case's worker: its analysis, shared
def test_tsai_3upu_has_the_translational_mode():
    """Walter & Husty: besides the translational mode, four other operation modes.
    The translational mode is the identity rotation with the translation free:
    x1 = x2 = x3 = 0 (and x0 = 1 in the chart x0 + x1 = 1)."""
    # the golden case's analysis (the same call: run once per test session)
    report = analyze_json(ROOT / "mechanisms" / "tsai-3upu.yaml")
    assert len(report["modes"]) == 5
    gens = [sorted(m["generators"]) for m in report["modes"]]
    assert sorted(["x0 - 1", "x1", "x2", "x3"]) in gens
