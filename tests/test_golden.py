"""Every spec with an `expected` block is a test case: mechanisms/*.yaml and
tests/golden/<case>/spec.yaml.  Expected facts come from the literature or
from computations by hand written into each spec's description."""

import pytest

from conftest import ROOT, heavy_marks
from helpers import analyze_json
from mmode.batch.expectations import compare
from mmode.spec.reader import load_spec

CASES = sorted(list((ROOT / "mechanisms").glob("*.yaml")) +
               list((ROOT / "tests" / "golden").glob("*/spec.yaml")))


def _case_id(path):
    return path.parent.name if path.name == "spec.yaml" else path.stem


# Small cases over Q on which the delta-adic standard basis, mmode's most general
# route, is quick: it must give the same published/hand values as the fast routes.
DELTA_ADIC_CASES = [c for c in CASES if _case_id(c) in (
    "cusp-and-two-lines", "four-bar-equal-links", "parabola-and-tangent-line",
    "four-bar-parallelogram", "cone-surface-and-tangent-curve-at-sqrt2")]


def _with_marks(path):
    """Cases that run into their time limit, or take over 10 s (HEAVY_SPECS), are slow
    (they still run in CI)."""
    limit = (load_spec(path).expected or {}).get("time_limit")
    return pytest.param(path, id=_case_id(path), marks=heavy_marks(_case_id(path), bool(limit)))


@pytest.mark.singular
@pytest.mark.parametrize("spec", [_with_marks(c) for c in CASES])
def test_expected_facts(spec):
    _check_expected_facts(spec)


@pytest.mark.singular
@pytest.mark.parametrize("spec", DELTA_ADIC_CASES, ids=_case_id)
def test_expected_multiplicities_by_the_delta_adic_route(spec):
    report = _check_expected_facts(spec, multiplicity="delta-adic")
    methods = {i["method"] for p in report["singular_points"]
               for i in p["intersection_multiplicities"]}
    assert methods and all("delta-adic" in m for m in methods), methods


@pytest.mark.singular
@pytest.mark.parametrize("spec", DELTA_ADIC_CASES, ids=_case_id)
def test_expected_multiplicities_modulo_primes_then_confirmed(spec):
    report = _check_expected_facts(spec, multiplicity="modular")
    ims = [i for p in report["singular_points"] for i in p["intersection_multiplicities"]]
    assert ims and all(len(i["modular_primes"]) == 2 and i["confirmed"] for i in ims)


@pytest.mark.singular
def test_auto_route_confirms_modular_values_over_a_number_field():
    # At the cone points (+-sqrt 2, 0, 0) the surface is singular and not transversal to
    # the curve: the delta-adic basis, modulo two primes, then confirmed over Q(sqrt 2).
    spec = ROOT / "tests" / "golden" / "cone-surface-and-tangent-curve-at-sqrt2" / "spec.yaml"
    points = [p for p in analyze_json(spec)["singular_points"] if p["field"]["degree"] == 2]
    ims = [i for p in points for i in p["intersection_multiplicities"]]
    assert ims and all(i["value"] == 3 and len(i["modular_primes"]) == 2 and i["confirmed"]
                       for i in ims)


@pytest.mark.singular
def test_unlucky_primes_are_dropped():
    # Modulo 31991 and 31873, the first primes tried, the two curves are tangent at
    # x = +-sqrt 2; the length of O/delta differs there, so those primes must not count.
    spec = ROOT / "tests" / "golden" / "line-and-curve-tangent-modulo-two-primes" / "spec.yaml"
    report = _check_expected_facts(spec, multiplicity="modular")
    ims = [i for p in report["singular_points"] for i in p["intersection_multiplicities"]]
    assert ims and all(i["value"] == 1 and not i["tangential"] for i in ims)
    assert not any({31991, 31873} & set(i["modular_primes"]) for i in ims)


def _check_expected_facts(spec, **options):
    expected = load_spec(spec).expected
    assert expected, f"{spec} has no expected block"
    limit = expected.get("time_limit")
    report = (analyze_json(spec, partial_ok=True, timeout=limit, max_time=limit, **options)
              if limit
              else analyze_json(spec, **options))
    mismatches = compare(expected, report)
    assert not mismatches, "; ".join(map(str, mismatches))
    return report
