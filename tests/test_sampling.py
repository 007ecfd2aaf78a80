"""The real sample points of the modes (what the mode plots draw): true points of
their modes, along every branch through the singular points, bounded."""

import math
from fractions import Fraction
from pathlib import Path

import pytest

from mmode.report.document import to_json
from mmode.pipeline import analysis
from mmode.algebra import numeric
from mmode.stages import sampling
from mmode.errors import SingularTimeout
from mmode.algebra.polynomials import Poly
from mmode.algebra.expressions import parse_polynomial
from mmode.singular import LIVE, Runner, find_singular
from mmode.spec.reader import load_spec

ROOT = Path(__file__).resolve().parent.parent
MECHANISMS = ROOT / "mechanisms"


def analysed(spec: Path, timeout=60, runner=LIVE):
    """Every stage of the pipeline, the sampling included: the report."""
    return analysis.analyze(load_spec(spec), analysis.Options(
        find_singular(), timeout=timeout, runner=runner, pictures=True))


# Over 1 s each here, and of a kind the quick run samples on another spec (curves
# meeting at points: the paper's two mechanisms): in CI only.
SAMPLED_IN_CI_ONLY = ("watt-six-bar-double-parallelogram", "slider-crank-two-circles-r4",
                      "slider-crank-osculating-slot")


def with_curves_or_surfaces():
    """The library's specs whose published modes include a curve or a surface."""
    out = []
    for spec in sorted(MECHANISMS.glob("*.yaml")):
        dims = load_spec(spec).expected.get("mode_dimensions", [])
        if any(d in (1, 2) for d in dims):
            marks = [pytest.mark.slow] if spec.stem in SAMPLED_IN_CI_ONLY else []
            out.append(pytest.param(spec, id=spec.stem, marks=marks))
    return out


@pytest.mark.singular
@pytest.mark.parametrize("spec", with_curves_or_surfaces())
def test_every_sample_is_a_point_of_its_mode(spec):
    report = to_json(analysed(spec))
    variables = report["variables"]
    sampled = 0
    for mode in report["modes"]:
        if mode["dimension"] not in (1, 2) or mode["real_motion"] is not True:
            continue
        samples = mode["real_samples"]
        assert samples, f"V{mode['id']} moves in the reals but has no sample"
        assert len(samples) <= sampling.MAX_SAMPLES
        generators = [parse_polynomial(g, variables) for g in mode["generators"]]
        worst = max(abs(g.evaluate(p)) for g in generators for p in samples)
        assert worst < 1e-8, f"V{mode['id']}: a sample is {worst:g} off its mode"
        assert all(len(p) == len(variables) for p in samples)
        sampled += 1
    assert sampled


def tangent(generators, q):
    """The mode's tangent direction at q: the kernel of its Jacobian (numerically,
    by SVD; the modes of the 4-bar are smooth curves)."""
    import numpy as np
    n = len(q)
    rows = []
    for g in generators:
        row = []
        for i in range(n):
            d = Poly(n, {tuple(k - (j == i) for j, k in enumerate(e)): c * e[i]
                         for e, c in g.terms.items() if e[i]})
            row.append(d.evaluate(q))
        rows.append(row)
    _, sv, vt = np.linalg.svd(np.array(rows, dtype=float))
    assert sv[n - 2] > 1e-6 and (len(sv) < n or sv[-1] < 1e-9)  # corank 1: a smooth curve
    return vt[-1]


@pytest.mark.singular
def test_every_branch_through_the_4bar_singular_points_is_sampled():
    """The paper's 4-bar: 3 singular points, 2 modes through each (Sec. 3.2); each mode
    has samples close to each of its singular points on both sides of it."""
    report = to_json(analysed(MECHANISMS / "four-bar-equal-links.yaml"))
    variables = report["variables"]
    # the foldings (by hand: all s_i = 0 and c_i = +-1 with c1 + c2 + c3 = 1), in
    # (c1, s1, c2, s2, c3, s3)
    paper = [(1, 0, -1, 0, 1, 0), (1, 0, 1, 0, -1, 0), (-1, 0, 1, 0, 1, 0)]
    found = sorted(tuple(float(x) for x in p["numeric"]) for p in report["singular_points"])
    assert found == sorted(tuple(float(x) for x in q) for q in paper)
    for q in paper:
        through = []
        for mode in report["modes"]:
            generators = [parse_polynomial(g, variables) for g in mode["generators"]]
            if max(abs(g.evaluate([float(x) for x in q])) for g in generators) > 1e-12:
                continue
            through.append(mode["id"])
            direction = tangent(generators, [float(x) for x in q])
            sides = set()
            for p in mode["real_samples"]:
                offset = [a - b for a, b in zip(p, q)]
                if 1e-6 < math.hypot(*offset) < 0.05:
                    sides.add(sum(a * b for a, b in zip(offset, direction)) > 0)
            assert sides == {True, False}, f"V{mode['id']} near {q}: sides {sides}"
        assert len(through) == 2, (q, through)


@pytest.mark.singular
def test_a_time_limit_keeps_what_was_found_and_reports_nothing_missing():
    """The sampling run stops half way: the samples of the finished sections stay,
    the report's status and not_computed are untouched (a picture, not a result)."""
    def stopped_half_way(singular, script, *, step, timeout, **kw):
        result = LIVE.run(singular, script, step=step, timeout=timeout, **kw)
        if "-sample" not in step:
            return result
        assert timeout <= sampling.SAMPLE_SECONDS  # min(--timeout, 60 s), like the certificate
        keys = [k for k in result.values if k.startswith("s.")]  # in the order printed
        kept = {k: v for k, v in result.values.items() if k not in keys[len(keys) // 2:]}
        raise SingularTimeout(step, timeout, kept)

    a = analysed(MECHANISMS / "four-bar-equal-links.yaml", timeout=300,
                 runner=Runner(run=stopped_half_way))
    assert a.status == "ok" and a.not_computed == [] and a.message is None
    assert all(m.real_samples for m in a.modes)


@pytest.mark.singular
def test_modes_without_a_real_point_get_no_samples():
    """The 3-RPR's two rigid assemblies are isolated (dimension 0): not sampled; its
    circle of translations is (x^2 + y^2 = 20 with c = 1, s = 0, by hand)."""
    a = analysed(MECHANISMS / "3rpr-congruent-locked.yaml")
    by_dimension = {m.dimension: m for m in a.modes}
    assert by_dimension[0].real_samples is None
    circle = by_dimension[1].real_samples
    assert circle and all(abs(x * x + y * y - 20) < 1e-8 and abs(c - 1) < 1e-12
                          for x, y, c, s in circle)
    # around the whole circle, not one arc: every quadrant holds samples
    assert {(x > 0, y > 0) for x, y, _, _ in circle} == {(True, True), (True, False),
                                                       (False, True), (False, False)}


def test_an_angle_plane_cuts_the_unit_circle_at_that_angle_and_half_a_turn_on():
    for t in (-1.4, -0.3, 0.0, 0.7, 1.5, 2.9):
        plane = sampling.Coordinate(0, 1).plane(2, t)
        # s*(1 - u^2) - c*2u = 0 meets c^2 + s^2 = 1 at angle atan(2u/(1-u^2)) = 2 atan u
        (a, b) = (plane.terms.get((1, 0), 0), plane.terms.get((0, 1), 0))
        angle = math.atan2(-a, b)  # the line a*c + b*s = 0 through (cos, sin) of angle
        assert abs((angle - t + math.pi / 2) % math.pi - math.pi / 2) < 0.02  # mod pi


def test_the_least_norm_step_drops_redundant_rows():
    # x + y = 2 given twice and 2x + 2y = 4: the least-norm solution is (1, 1)
    step = numeric.least_norm([[1.0, 1.0], [1.0, 1.0], [2.0, 2.0]], [2.0, 2.0, 4.0])
    assert step == pytest.approx([1.0, 1.0])


def test_a_double_root_is_told_from_simple_ones():
    # (T - 1)^2 (T + 2) = T^3 - 3T + 2 has a double root; (T - 1)(T + 2) none
    assert not numeric.squarefree([Fraction(2), Fraction(-3), Fraction(0), Fraction(1)])
    assert numeric.squarefree([Fraction(-2), Fraction(1), Fraction(1)])
    assert numeric.squarefree([Fraction(1, 3), Fraction(7, 2)])


def test_spread_is_even_at_every_length():
    values = sampling._spread(16)
    assert sorted(values) == pytest.approx([(i + 0.4142) / 16 for i in range(16)])
    first = sorted(values[:4])
    assert max(b - a for a, b in zip(first, first[1:])) == pytest.approx(0.25)
