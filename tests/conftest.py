"""Shared fixtures; tests marked `singular` need the real Singular binary.

Without Singular those tests are skipped on a developer's machine, but fail
under CI (CI=true), so a green CI always means they ran.
"""

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = Path(__file__).resolve().parent / "fixtures"

# The library's mechanisms whose analysis takes tens of seconds here. Their tests are
# slow; and the tests reading one's shared analysis (helpers.analyze_json, cached per
# process) are one pytest-xdist group, so that one worker computes it, once.
HEAVY_SPECS = ("tsai-3upu", "tsai-3upu-unit-quaternion", "kong-3rer-15-modes")


def heavy_marks(stem: str, slow: bool = False) -> list:
    """The marks of a test on the spec ``stem``: slow and its group if it is heavy,
    else slow if ``slow`` (e.g. a case that runs into its time limit), else none."""
    if stem in HEAVY_SPECS:
        return [pytest.mark.slow, pytest.mark.xdist_group(stem)]
    return [pytest.mark.slow] if slow else []


def pytest_collection_modifyitems(config, items):
    if shutil.which("Singular") or os.environ.get("MMODE_SINGULAR"):
        return
    if os.environ.get("CI"):
        return  # let them fail loudly: CI must run them
    skip = pytest.mark.skip(reason="Singular is not installed")
    for item in items:
        if "singular" in item.keywords:
            item.add_marker(skip)


@pytest.fixture
def fixture_path():
    return lambda name: FIXTURES / name


@pytest.fixture(autouse=True)
def singular_only_where_marked(request, monkeypatch):
    """A test that runs a script on the real Singular must say so with the `singular`
    marker (CI relies on it to know what ran); fakes for error paths need no marker.
    Warm processes started ahead of need do not count until a script reaches one."""
    if "singular" in request.node.keywords:
        return
    real = shutil.which("Singular")
    if not real:
        return
    real = os.path.realpath(real)
    from mmode.singular import children as processes
    from mmode import singular

    def refuse():
        pytest.fail("this test runs a script on the real Singular: mark it "
                    "@pytest.mark.singular")

    start, take = processes.start, singular.WarmStarts.take

    def guarded_start(argv, **kwargs):
        if os.path.realpath(argv[0]) == real and argv[-1].endswith(".sing"):
            refuse()
        return start(argv, **kwargs)

    def guarded_take(self):
        proc = take(self)
        if proc is not None and os.path.realpath(self.singular.path) == real:
            refuse()
        return proc

    monkeypatch.setattr(processes, "start", guarded_start)
    monkeypatch.setattr(singular.WarmStarts, "take", guarded_take)
