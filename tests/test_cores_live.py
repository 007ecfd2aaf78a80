"""The report does not depend on the number of cores: the same JSON (timings aside)
with --cores 1 and --cores 2, live, on every golden case and every library spec but
the three heavy ones (conftest.HEAVY_SPECS: a minute each, twice; their replays run
with 1, 2, 3, 4 and 16 cores in test_cores.py)."""

from __future__ import annotations

import io
import json

import pytest

from conftest import HEAVY_SPECS, ROOT
from mmode.commands.run import run_analyze

SPECS = sorted(p for p in (ROOT / "mechanisms").glob("*.yaml") if p.stem not in HEAVY_SPECS) \
    + sorted((ROOT / "tests" / "golden").glob("*/spec.yaml"))


def _report(spec, cores: int) -> dict:
    out = io.StringIO()
    status = run_analyze(spec, output_format="json", out=out, cores=cores)
    assert status in (0, 6), f"{spec}: exit status {status}"
    data = json.loads(out.getvalue())
    data.pop("timings")  # how long, not what
    return data


@pytest.mark.slow
@pytest.mark.singular
@pytest.mark.parametrize("spec", SPECS, ids=lambda p: p.parent.name if p.name == "spec.yaml"
                         else p.stem)
def test_one_core_and_two_give_the_same_report(spec):
    assert _report(spec, 1) == _report(spec, 2)
