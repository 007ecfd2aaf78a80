"""Local facts carried from an isolated orbit to its image under q -> -q (symmetry.py).

Expected values are derived by hand: in the golden spec's description
(tests/golden/half-turn-swapping-two-tangential-points) and, for the hand-made
printed results below, by applying the sign change to each polynomial by hand.
"""

import re
from fractions import Fraction

import pytest
import sympy

from conftest import ROOT
from helpers import analyze_json
from mmode.report.document import to_json, from_json
from mmode.pipeline import analysis
from mmode.stages import symmetry
from mmode.stages.records import (Decomposition, ModeFacts, OperationImages, Orbit, Part, Points,
                         frozen_map)
from mmode.algebra.polynomials import Poly
from mmode.algebra.expressions import parse_ideal
from mmode.spec.reader import load_spec

CASE = "half-turn-swapping-two-tangential-points"
SPEC = ROOT / "tests" / "golden" / CASE / "spec.yaml"
NAMES = ["v1", "v2"]


def _parse(text):
    return parse_ideal(text, NAMES + ["a"])


def _emit(polys):
    from mmode.algebra.polynomials import to_singular
    return ",".join(to_singular(p, NAMES + ["a"]) for p in polys)


def _poly(text, names=NAMES + ["a"]):
    (p,) = parse_ideal(text, names)
    return p


# --- the transfer on hand-made printed results --------------------------------

def test_printed_results_are_renamed_and_sign_changed():
    # sigma: v1 -> -v1; the modes 1 <-> 2, 3 fixed.  By hand: v1^2 - v2 is even in v1;
    # v1*v2 -> -v1*v2, printed with a positive leading coefficient as Singular does,
    # v1*v2; v1 + v2 -> -v1 + v2 = -(v1 - v2); a*v1 + v2 -> -a*v1 + v2 (a coefficient
    # with the field's generator: left as it is); pair (1, 3) -> (2, 3), its
    # minimal reduction 5 u1 + 9 u2 -> -5 u1 + 9 u2 and -3 u1 + u2 -> 3 u1 + u2.
    change = symmetry.SignChange(0, 1, (0,), ("x",), ((1, 2), (2, 1), (3, 3)))
    printed = {"point.multiplicity": "3", "mode.1.through": "1", "mode.1.multiplicity": "1",
               "mode.2.through": "0", "mode.3.through": "1", "mode.3.multiplicity": "2",
               "cone.gens": "v1^2-v2,v1*v2", "cone.count": "1",
               "cone.1.gens": "v1+v2,(a)*v1+v2", "cone.1.dim": "1",
               "pair.1.3.rees_bound": "2", "pair.1.3.value": "2",
               "pair.1.3.minimal_reduction": "5*u(1)+9*u(2),-3*u(1)+u(2)"}
    carried = symmetry.carry_values(printed, change, _parse, _emit)
    assert carried["point.multiplicity"] == "3"
    assert (carried["mode.2.through"], carried["mode.2.multiplicity"]) == ("1", "1")
    assert carried["mode.1.through"] == "0" and "mode.1.multiplicity" not in carried
    assert carried["mode.3.multiplicity"] == "2"
    assert _parse(carried["cone.gens"]) == [_poly("v1^2 - v2"), _poly("v1*v2")]
    assert _parse(carried["cone.1.gens"]) == [_poly("v1 - v2"), _poly("-a*v1 + v2")]
    assert carried["cone.1.dim"] == "1"
    assert "pair.1.3.value" not in carried
    assert (carried["pair.2.3.rees_bound"], carried["pair.2.3.value"]) == ("2", "2")
    assert carried["pair.2.3.minimal_reduction"] == "-5*u(1)+9*u(2),3*u(1)+u(2)"


def test_a_minimal_reduction_in_another_shape_is_refused():
    with pytest.raises(ValueError):
        symmetry._carry_linear_form("5*u(1)*u(2)", (0,))


def test_a_quadratic_orbit_is_carried_through_its_conjugation():
    # Hand: q(a) = (a, 1), a^2 - 3 = 0; sigma negates the first coordinate, so
    # sigma(q(a)) = (-a, 1) = q'(-a) for q'(a) = (a, 1): the same orbit written with
    # the conjugate generator (phi(a) = -a, m1 = 0).  A polynomial a*v1 at q becomes
    # (-a)*(-v1) = a*v1 at the image: the two sign changes cancel.
    source = Orbit(prime=(), sources=(), minpoly=(Fraction(-3), Fraction(0), Fraction(1)),
                   coordinates=((Fraction(0), Fraction(1)), (Fraction(1),)))
    assert symmetry.exact_image(source, source, (0,)) == (Fraction(0), Fraction(-1))
    assert symmetry.exact_image(source, source, (1,)) is None  # (a, -1) is no point of it
    change = symmetry.SignChange(0, 1, (0,), ("x",), ((1, 1),), (Fraction(0), Fraction(-1)))
    carried = symmetry.carry_values({"cone.gens": "(a)*v1+v2"}, change, _parse, _emit)
    assert _parse(carried["cone.gens"]) == [_poly("a*v1 + v2")]


def test_rational_points_are_compared_by_their_coordinates():
    # Over Q the primitive element's minimal polynomial is the point's own coordinate
    # (a - 1 at x = 1, a + 1 at x = -1): the points are compared, not the polynomials.
    at_plus = Orbit(prime=(), sources=(), minpoly=(Fraction(-1), Fraction(1)),
                    coordinates=((Fraction(1),), (Fraction(2),)))
    at_minus = Orbit(prime=(), sources=(), minpoly=(Fraction(1), Fraction(1)),
                     coordinates=((Fraction(-1),), (Fraction(2),)))
    assert symmetry.exact_image(at_plus, at_minus, (0,)) == (Fraction(0), Fraction(1))
    assert symmetry.exact_image(at_plus, at_minus, (0, 1)) is None


def _orbits_case(image_of_mode_2=1):
    x, y = Poly.var(2, 0), Poly.var(2, 1)
    one = Poly.const(2, 1)
    primes = [(x - one, y), (x + one, y)]
    dec = Decomposition(modes=(ModeFacts(1, 1, True, (y,)), ModeFacts(2, 1, True, (x * x - one,))),
                        zero_dimensional=tuple(Part(p, 0, ("V1 ∩ V2",)) for p in primes))
    points = Points(tuple(Orbit(prime=p, sources=(), minpoly=(Fraction(-c), Fraction(1)),
                                coordinates=((Fraction(c),), (Fraction(0),)))
                          for p, c in zip(primes, (1, -1))))
    group = ["x"]
    images = OperationImages(
        modes=frozen_map({1: ({"negated": group, "mode": 1},),
                          2: ({"negated": group, "mode": image_of_mode_2},)}),
        orbits=frozen_map({1: ({"negated": group, "orbit": 2},),
                           2: ({"negated": group, "orbit": 1},)}))
    return dec, points, images


def test_the_second_orbit_of_a_swapped_pair_is_carried():
    dec, points, images = _orbits_case(image_of_mode_2=2)
    (change,) = symmetry.carried_orbits(dec, points, images, ["x", "y"]).values()
    assert (change.source, change.target, change.negated) == (0, 1, (0,))
    assert dict(change.modes) == {1: 1, 2: 2}


def test_nothing_is_carried_when_the_modes_are_not_permuted():
    # The image of V2 given as V1 too (no permutation): not a symmetry of the modes.
    dec, points, images = _orbits_case(image_of_mode_2=1)
    assert symmetry.carried_orbits(dec, points, images, ["x", "y"]) == {}
    assert symmetry.carried_orbits(dec, points, None, ["x", "y"]) == {}


# --- the golden case, by hand ---------------------------------------------------

def _cone_ideal(generators, variables):
    syms = sympy.symbols(variables)
    polys = [sympy.sympify(g.replace("^", "**"), locals=dict(zip(variables, syms)))
             for g in generators]
    return sympy.groebner(polys, *syms, order="grevlex")


def _check_hand_values(report):
    variables = report["variables"]
    c, s, x = sympy.symbols(variables)
    # the modes by their generators: A: x = 1 + c, B: x = 1 - c, C: x = 1 + c s
    ideals = {m["id"]: _cone_ideal(m["generators"], variables) for m in report["modes"]}
    name = {}
    for letter, f in (("A", x - 1 - c), ("B", x - 1 + c), ("C", x - 1 - c * s)):
        (mode,) = [k for k, g in ideals.items() if g.contains(f)]
        name[mode] = letter
    points = {tuple(p["coordinates"]): p for p in report["singular_points"]}
    assert set(points) == {("0", "1", "1"), ("0", "-1", "1")}
    plus, minus = points[("0", "1", "1")], points[("0", "-1", "1")]
    # which of the two was carried depends on mmode's numbering: one of them, from the other
    carried = [p for p in (plus, minus) if p.get("carried_from")]
    assert len(carried) == 1
    (point,) = carried
    other = minus if point is plus else plus
    assert point["carried_from"] == {"orbit": other["orbit"], "points": [other["id"]],
                                     "negated": ["c", "s"]}
    for p, sign, tangent in ((plus, 1, {"A", "C"}), (minus, -1, {"B", "C"})):
        assert sorted(name[m] for m in p["modes"]) == ["A", "B", "C"]
        assert p["multiplicity"] == 3
        assert set(p["mode_multiplicities"].values()) == {1}
        cone = p["tangent_cone"]
        want = sympy.groebner([s, (x - sign * c) ** 2 * (x + sign * c)], c, s, x,
                              order="grevlex")
        assert _cone_ideal(cone["generators"], variables) == want
        comps = {_cone_ideal(k["generators"], variables): k["multiplicity"]
                 for k in cone["components"] if not k["embedded"]}
        double = sympy.groebner([s, x - sign * c], c, s, x, order="grevlex")
        single = sympy.groebner([s, x + sign * c], c, s, x, order="grevlex")
        assert comps == {double: 2, single: 1}
        values = {frozenset(name[m] for m in im["modes"]): (im["value"], im["tangential"])
                  for im in p["intersection_multiplicities"]}
        assert values == {frozenset(pair): ((3, True) if set(pair) == tangent else (1, False))
                          for pair in (("A", "B"), ("A", "C"), ("B", "C"))}
    for im in point["intersection_multiplicities"]:
        assert f"carried from {other['id']} by the sign change (c, s) -> -(c, s)" in im["method"]
    for im in other["intersection_multiplicities"]:
        assert "carried" not in im["method"]
    # the carried orbit had no local run of its own
    assert not any(f"point{point['orbit']}" in step for step in report["timings"]["runs"])


def _replayed() -> dict:
    from mmode.singular import Replay, Singular
    folder = ROOT / "tests" / "golden" / CASE / "recorded"
    options = analysis.Options(Singular("replay"), runner=Replay.of_recording(folder))
    return to_json(analysis.analyze(load_spec(SPEC), options))


def test_the_carried_point_has_the_hand_values_replayed():
    _check_hand_values(_replayed())


@pytest.mark.singular
def test_the_carried_point_has_the_hand_values():
    _check_hand_values(analyze_json(SPEC))


def test_the_text_report_says_the_facts_were_carried():
    from mmode.model.report import Report
    from mmode.report.terminal import TerminalFormatter
    data = _replayed()
    text = TerminalFormatter(width=None).format(from_json(data))
    (point,) = [p for p in data["singular_points"] if p.get("carried_from")]
    source = point["carried_from"]["points"][0]
    assert (f"Local facts carried from {source} by the sign change (c, s) -> -(c, s)"
            in text)


def test_a_quadratic_with_a_linear_term_is_carried_through_a_to_minus_1_minus_a():
    # Hand: m(a) = a^2 + a - 1 (roots (-1 +- sqrt 5)/2), q(a) = (a, 1); sigma negates
    # the first coordinate: sigma(q(a)) = (-a, 1).  The target written q'(a) = (1 + a, 1)
    # is that orbit (1 + b for b = (-1 -+ sqrt 5)/2 is (1 -+ sqrt 5)/2 = -a): q'(phi(a))
    # = sigma(q(a)) for phi(a) = -1 - a, the conjugate (not a, and not 1 - a: m1 = 1).
    m = (Fraction(-1), Fraction(1), Fraction(1))
    source = Orbit(prime=(), sources=(), minpoly=m,
                   coordinates=((Fraction(0), Fraction(1)), (Fraction(1),)))
    target = Orbit(prime=(), sources=(), minpoly=m,
                   coordinates=((Fraction(1), Fraction(1)), (Fraction(1),)))
    assert symmetry.exact_image(source, target, (0,)) == (Fraction(-1), Fraction(-1))
    # A cone generator v1 + a*v2 at q: sigma gives -v1 + a*v2, then a -> -1 - a:
    # -v1 - v2 - a*v2, with a positive rational leading coefficient v1 + (a + 1)*v2.
    change = symmetry.SignChange(0, 1, (0,), ("x",), ((1, 1),), (Fraction(-1), Fraction(-1)))
    carried = symmetry.carry_values({"cone.gens": "v1+(a)*v2"}, change, _parse, _emit)
    assert _parse(carried["cone.gens"]) == [_poly("v1 + a*v2 + v2")]



@pytest.mark.singular
def test_pairs_left_to_the_modular_route_at_a_carried_point_are_not_said_carried():
    # --multiplicity modular defers every pair (the delta-adic route modulo primes),
    # so the confirm stage computes them at each point, the carried one too: its report
    # may say its multiplicity and tangent cone were carried, not its pairs.
    from mmode.model.report import Report
    from mmode.report.terminal import TerminalFormatter
    data = analyze_json(SPEC, multiplicity="modular")
    (point,) = [p for p in data["singular_points"] if p.get("carried_from")]
    ims = point["intersection_multiplicities"]
    # by hand (the spec's description): i = 1, 1 and 3 at each point
    assert sorted(im["value"] for im in ims) == [1, 1, 3]
    assert not any("carried from" in im["method"] for im in ims)
    text = TerminalFormatter(width=None).format(from_json(data))
    (line,) = [t for t in text.splitlines() if t.startswith("Local facts carried")]
    assert line.endswith("(not computed again, except the intersection multiplicities of "
                         "V1-V2, V1-V3, V2-V3: left to the modular route, computed at these "
                         "points)")
    assert sorted(map(tuple, point["carried_from"]["not_carried"])) == [(1, 2), (1, 3), (2, 3)]


def test_a_source_stopped_by_the_time_limit_leaves_its_image_not_computed():
    # The half-turn case replayed, its one point run (q1's, the source) out of time:
    # q2's facts have nothing to be carried from, so q2 is listed as not computed, with
    # no local facts and no carried_from (not a silent hole, not q1's values).
    from mmode.errors import SingularTimeout
    from mmode.singular import Replay, Runner, Singular
    folder = ROOT / "tests" / "golden" / CASE / "recorded"
    replay = Replay.of_recording(folder)

    def run(singular, script, *, step, **kw):
        if re.search(r"-point\d", step):  # the local runs (not 03-points)
            raise SingularTimeout(step, 1.0, {})
        return replay.run(singular, script, step=step, **kw)

    options = analysis.Options(Singular("replay"), runner=Runner(run, replay.first))
    report = to_json(analysis.analyze(load_spec(SPEC), options))
    assert report["status"] == "timeout"
    points = {p["id"]: p for p in report["singular_points"]}
    assert set(points) == {"q1", "q2"}
    for p in points.values():
        assert p["multiplicity"] is None and not p["intersection_multiplicities"]
        assert "carried_from" not in p
        assert any(line.startswith("the local analysis") and line.endswith(f"at {p['id']}")
                   for line in report["not_computed"])


def test_the_html_report_says_the_facts_were_carried():
    # The HTML report shows no method text where a carried point has no pairs (a point
    # of one mode): the point's own section must say its facts were carried.
    import html as html_module
    from mmode.report.html import HtmlFormatter
    from mmode.model.report import Report
    data = _replayed()
    (point,) = [p for p in data["singular_points"] if p.get("carried_from")]
    for p in data["singular_points"]:  # the methods' notes left out: the line must stand alone
        for im in p["intersection_multiplicities"]:
            im["method"] = im["method"].split("; carried from")[0]
    page = html_module.unescape(HtmlFormatter().format(from_json(data)))
    section = page.split(f'id="point-{point["id"]}"')[1].split("<h3")[0]
    source = point["carried_from"]["points"][0]
    assert f"Local facts carried from {source} by the sign change (c, s) -> -(c, s)" in section


@pytest.mark.singular
def test_printed_results_that_cannot_be_carried_are_computed_instead(monkeypatch):
    # A source's printed results in a shape symmetry.py does not read (a ValueError, as
    # for a minimal reduction in another shape) must not end the run as an internal
    # error, nor leave a hole: the image orbit gets its own local run.  The hand values
    # of the half-turn case at both points: multiplicity 3, i = 3 for the tangent pair,
    # 1 for the other two.
    from mmode.stages import local

    def refuse(*args, **kwargs):
        raise ValueError("not a linear form in u(k): 'u(1)^2'")

    monkeypatch.setattr(local, "carry_values", refuse)
    report = analyze_json(SPEC, keep_scripts=None)
    assert report["status"] == "ok" and not report["not_computed"]
    points = report["singular_points"]
    assert len(points) == 2 and not any(p.get("carried_from") for p in points)
    for p in points:
        assert p["multiplicity"] == 3
        assert sorted(im["value"] for im in p["intersection_multiplicities"]) == [1, 1, 3]
        assert not any("carried" in im["method"] for im in p["intersection_multiplicities"])
        assert any(f"point{p['orbit']}" in step for step in report["timings"]["runs"])
