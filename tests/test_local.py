"""The local analysis starts from simple generators and races other formulations
(issue 11): exchanged points of a symmetric mechanism get the same results by the
first formulation, every formulation gives the same results, and a stalled one is
overtaken by the next."""

import re

import pytest

from conftest import ROOT
from helpers import analyze_json
from mmode.pipeline import analysis
from mmode.stages import formulations
from mmode.stages import local
from mmode.stages.context import Context
from mmode.stages.records import Decomposition
from mmode.algebra.polynomials import Poly
from mmode.singular import find_singular
from mmode.spec.reader import load_spec

pytestmark = pytest.mark.singular

SLOT = ROOT / "mechanisms" / "slider-crank-osculating-slot.yaml"
ORDER3 = ROOT / "tests" / "golden" / "contact-order-3-dyad-in-a-slot" / "spec.yaml"
SWAP = [2, 3, 0, 1, 4, 5]  # (c1, s1) <-> (c2, s2)


def _permuted(p: Poly, perm) -> Poly:
    return Poly(p.nvars, {tuple(e[perm[k]] for k in range(p.nvars)): c
                          for e, c in p.terms.items()})


def _facts(point):
    cone = point["tangent_cone"]
    return (point["multiplicity"], sorted(point["mode_multiplicities"].values()),
            sorted((c["dimension"], c["multiplicity"], c["degree"]) for c in cone["components"]),
            [(i["modes"], i["value"], i["tangential"], i["intersection_length"],
              i["hilbert_samuel_polynomial"]) for i in point["intersection_multiplicities"]])


@pytest.mark.parametrize("spec", [SLOT, ORDER3], ids=["order-4", "order-3"])
def test_exchanged_points_get_the_same_results_and_neither_stalls(spec):
    mechanism = load_spec(spec)
    # The equations are invariant under the swap of the two links.
    assert {_permuted(p, SWAP) for p in mechanism.equations} == set(mechanism.equations)
    report = analyze_json(spec)
    real = {tuple(p["numeric"]): p for p in report["singular_points"] if p["real"]}
    assert len(real) == 2
    first, second = real
    assert tuple(first[SWAP[k]] for k in range(6)) == second  # exchanged by the swap
    assert _facts(real[first]) == _facts(real[second])
    # The route taken: the first formulation (simple generators) finished at both;
    # no other formulation had to join the race (their runs carry their names).
    points = [step for step in report["timings"]["runs"] if re.search(r"-point\d", step)]
    assert points and not any(re.search(r"-point[\d+]+-\w+$", step) for step in points)


FORMULATIONS = local.formulations


def _analysis_of(spec):
    """Just enough of an analysis for local.formulations (whether I is radical only
    changes a text)."""
    ctx = Context(load_spec(spec), analysis.Options(find_singular()))
    return ctx, Decomposition(radical=True)


@pytest.mark.parametrize("spec", [
    pytest.param(SLOT, marks=pytest.mark.slow),  # one formulation stalls for its 20 s
    ROOT / "tests" / "golden" / "cusp-and-tangent-circle" / "spec.yaml",
    ROOT / "tests" / "golden" / "cone-and-curve-tangent-to-a-ruling" / "spec.yaml",
    ROOT / "tests" / "golden" / "cone-surface-and-tangent-curve-at-sqrt2" / "spec.yaml"],
    ids=lambda p: p.parent.name if p.name == "spec.yaml" else p.stem)
def test_every_formulation_gives_the_same_results(spec, monkeypatch):
    """Each formulation alone (no race), where it finishes within 20 s; the stalls
    measured (issue 11): the Groebner bases in all variables at the slot's second point."""
    results = {}
    for k in range(len(FORMULATIONS(*_analysis_of(spec)))):
        monkeypatch.setattr(local, "formulations", _alone(k))
        report = analyze_json(spec, partial_ok=True, keep_scripts=None, timeout=20)
        points = sorted(report["singular_points"], key=lambda p: p["numeric"])
        done = [p for p in points if p["tangent_cone"] is not None]
        results[k] = {tuple(p["numeric"]): (_facts(p), p["tangent_cone"]["generators"])
                      for p in done}
    reference = max(results.values(), key=len)
    assert reference and all(len(r) >= len(reference) - 1 for r in results.values())
    for k, r in results.items():  # every point a formulation finished agrees
        assert all(reference[q] == facts for q, facts in r.items()), k


# Generic points of curves of the singular set, analysed within a coordinate section
# (V ∩ L, L the section's planes): every formulation alone, Lazard's method among them
# (its Hilbert series from the untranslated ideal, section planes included), must give
# the values derived by hand in the specs' descriptions:
CUSP_EDGE = ROOT / "tests" / "golden" / "cusp-cylinder-and-a-plane-through-its-edge" / "spec.yaml"
CIRCLE = ROOT / "tests" / "golden" / "two-rotation-modes-meeting-along-a-circle" / "spec.yaml"


def _cusp_edge_by_hand(point):
    """(y^2 - x^3)(y - x) on a plane z = c.  At (0, 0, c): the cusp (e = 2) and the
    line y = x (e = 1), the cone y^2 (y - x): the line y = 0 twice, y = x once; the cusp
    (t^2, t^3) on y - x has order 2, so i = 2 = 2 * 1 (Rees: the cones meet only at 0),
    transversal.  At (1, 1, c): the cusp is smooth with normal (-3, 2), the line's
    normal (-1, 1): two lines 3x - 2y = 0 and x - y = 0, i = 1.  In coordinates centred
    at the point, z (the section's plane) is in every component."""
    if point["numeric"][:2] == ["0", "0"]:
        return 3, [1, 2], {(("x - y", "z"), 1), (("y", "z"), 2)}, [(2, False)]
    assert point["numeric"][:2] == ["1", "1"]
    return 2, [1, 1], {(("3*x - 2*y", "z"), 1), (("x - y", "z"), 1)}, [(1, False)]


def _circle_by_hand(point):
    """q0 (q1 + q2 + q3) = 0 on the unit sphere, t = q1 q2, cut by t = 0: near a point
    with q1 != 0 that is q2 = 0, and at (0, -+s, 0, +-s, 0) (s = sqrt(2)/2) the great
    circle q0 = 0 has the tangent q0 = 0, q1 = q3 (centred: q1 - q3), the circle q1 + q3
    = 0 the tangent q1 = q3 = 0 (q1 dq1 + q3 dq3 = 0 with dq1 + dq3 = 0): two smooth
    branches, distinct lines, i = 1.  (On (0, 0, -+s, +-s, 0) q1 and q2 exchange.)"""
    q0, q1, q2, q3, t = (complex(x) for x in point["numeric"])
    assert abs(q0) + abs(t) < 1e-9 and abs(abs(q3) - 2 ** -0.5) < 1e-9
    a, b = ("q1", "q2") if abs(q2) < 1e-9 else ("q2", "q1")
    return 2, [1, 1], {(tuple(sorted(["t", b, f"{a} - q3", "q0"])), 1),
                       (tuple(sorted(["t", b, a, "q3"])), 1)}, [(1, False)]


@pytest.mark.parametrize("spec, by_hand, count", [  # about 2.5 s each
    (CUSP_EDGE, _cusp_edge_by_hand, 3), (CIRCLE, _circle_by_hand, 4)],
    ids=["cusp-and-plane-along-two-lines", "two-spheres-along-a-circle"])
def test_every_formulation_gives_the_hand_values_within_a_section(spec, by_hand, count,
                                                                   monkeypatch):
    forms = FORMULATIONS(*_analysis_of(spec))
    assert len(forms) == count and forms[-1]["lazard"]  # 4: the circle substitutes t
    for k, form in enumerate(forms):
        monkeypatch.setattr(local, "formulations", _alone(k))
        report = analyze_json(spec, keep_scripts=None, timeout=60)
        assert report["status"] == "ok" and not report["not_computed"], form["label"]
        points = [p for p in report["singular_points"] if p["generic_point_of"]]
        # every part got a generic point, each on a coordinate section
        assert {p["generic_point_of"] for p in points} == set(
            range(1, len(report["singular_set"]) + 1))
        for p in points:
            assert p["section_planes"], (form["label"], p["id"])
            cone = p["tangent_cone"]
            got = (p["multiplicity"], sorted(p["mode_multiplicities"].values()),
                   {(tuple(sorted(c["generators"])), c["multiplicity"])
                    for c in cone["components"]},
                   [(im["value"], im["tangential"]) for im in p["intersection_multiplicities"]])
            assert got == by_hand(p), (form["label"], p["id"])


def _rotated(k):
    return lambda *args: (lambda forms: forms[k:] + forms[:k])(FORMULATIONS(*args))


def _alone(k):
    return lambda *args: [dict(FORMULATIONS(*args)[k], place=0)]


def test_the_stall_of_issue_11_is_overtaken(monkeypatch):
    """With the reduced Groebner bases first (the route before issue 11), the slot's
    second point does not finish (it did not in 100 s); the next formulation joins the
    race after its slice and finishes first: i = 4 at both points, and the report
    says which formulation gave which."""
    monkeypatch.setattr(local, "formulations", _rotated(1))  # Groebner bases first
    report = analyze_json(SLOT, keep_scripts=None)
    assert report["status"] == "ok" and not report["not_computed"]
    by_point = {tuple(p["numeric"]): p["intersection_multiplicities"][0]
                for p in report["singular_points"]}
    assert {im["value"] for im in by_point.values()} == {4}
    # the next formulation's run answered (its name says which; the report's method is
    # the mathematics, the same whichever formulation finished)
    assert any(re.search(r"-point[\d+]+-\w+$", step) for step in report["timings"]["runs"])


STALL = ('option(noredefine); option(noloadLib); option(redSB); option(redTail);\n'
         'int k = 0; while (1) { k = k + 1; }\nquit;\n')


def test_a_stalled_formulation_is_overtaken_by_the_next(monkeypatch):
    """The first formulation's run stands in for a stall (a real Singular in an endless
    loop); after its slice the second joins and finishes: its results are reported and
    the method says which formulation gave them."""
    real = local.local_script

    def stall_first(ctx, dec, step, pairs, points):
        if points[0]["formulation"]["place"] == 0:
            return STALL
        return real(ctx, dec, step, pairs, points)

    monkeypatch.setattr(local, "local_script", stall_first)
    monkeypatch.setattr(formulations, "SLICE_SECONDS", 0.2)
    mechanism = load_spec(SLOT)
    report = analysis.analyze(mechanism, analysis.Options(find_singular(), timeout=60))
    assert report.status == "ok" and not report.not_computed
    ims = [im for p in report.singular_points for im in p.intersection_multiplicities]
    assert [im.value for im in ims] == [4, 4]
    assert all(step.endswith(("-groebner", "-basis", "-lazard"))
               for step in report.timings["runs"] if re.search(r"-point\d", step))


@pytest.mark.parametrize("multiplicity", ["delta-adic", "modular"])
@pytest.mark.parametrize("spec, value", [(SLOT, 4), (ORDER3, 3)], ids=["order-4", "order-3"])
def test_the_slot_contacts_by_the_delta_adic_routes(spec, value, multiplicity):
    """The independent routes (the delta-adic basis, exactly or modulo two primes then
    confirmed) give the hand values at the slots' real points too."""
    report = analyze_json(spec, multiplicity=multiplicity)
    ims = [i for p in report["singular_points"] if p["real"]
           for i in p["intersection_multiplicities"]]
    assert [i["value"] for i in ims] == [value, value]
    assert all("delta-adic" in i["method"] for i in ims)
    if multiplicity == "modular":
        assert all(i["confirmed"] for i in ims)


@pytest.mark.singular
def test_a_failed_few_generators_run_only_costs_time():
    """The few generators made once are a speed-up: where their run fails, every point
    script makes its own and the analysis is the same (the golden case's facts)."""
    from mmode.errors import SingularFailed
    from mmode.singular import LIVE, Runner

    def failing(singular, script, *, step, **kw):
        if step.endswith("-local-generators"):
            raise SingularFailed(step, "garbage in its output")
        return LIVE.run(singular, script, step=step, **kw)

    spec = ROOT / "tests" / "golden" / "cusp-and-tangent-circle" / "spec.yaml"
    report = analysis.analyze(load_spec(spec), analysis.Options(
        find_singular(), timeout=60, runner=Runner(failing, LIVE.first)))
    assert report.status == "ok" and not report.not_computed
    ims = [im.value for p in report.singular_points for im in p.intersection_multiplicities]
    assert ims and all(v is not None for v in ims)
    expected = analyze_json(spec)
    assert sorted(ims) == sorted(im["value"] for p in expected["singular_points"]
                                 for im in p["intersection_multiplicities"])


@pytest.mark.singular
def test_the_whole_run_limit_in_the_few_generators_lists_every_point():
    """Where --max-time ends the run in the few generators' step, no point got its local
    analysis: each of them is listed under "not computed", not only the generators."""
    from mmode.errors import SingularTimeout
    from mmode.singular import LIVE, Runner

    def out_of_time(singular, script, *, step, **kw):
        if step.endswith("-local-generators"):
            raise SingularTimeout(step, 0.0, {}, whole_run=True)
        return LIVE.run(singular, script, step=step, **kw)

    spec = ROOT / "tests" / "golden" / "cusp-and-tangent-circle" / "spec.yaml"
    report = analysis.analyze(load_spec(spec), analysis.Options(
        find_singular(), timeout=60, runner=Runner(out_of_time, LIVE.first)))
    assert report.status == "timeout"
    listed = [line for line in report.not_computed if line.startswith("the local analysis")]
    ids = [p.id for p in report.singular_points]
    assert ids and len(listed) == len({line for line in listed})
    assert all(any(i in line for line in listed) for i in ids)
    assert len(report.not_computed) == len(listed)  # the generators: a speed-up, unlisted
    assert any(step.endswith("-local-generators") for step in report.timings["runs"])
    assert not any(im.value is not None for p in report.singular_points
                   for im in p.intersection_multiplicities)
