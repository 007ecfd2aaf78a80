"""Singular loci of modes: the route from the input equations' Jacobian (for a radical
ideal, with a check by the mode's own generators where a component lies on another
mode) against the route after elimpart, on hand examples and on the library."""

from types import SimpleNamespace

import pytest

from conftest import ROOT
from mmode.stages import context
from mmode.pipeline.assemble import build_report
from mmode.stages.decompose import decompose
from mmode.stages.records import Outputs
from mmode.singular import find_singular
from mmode.spec.reader import load_spec


def _decomposed(spec, route, monkeypatch, algorithm="auto"):
    """The decompose stage with the singular-locus route forced in its script: the
    report of its output alone (modes, parts; the ideal), and the routes printed."""
    render = context.render_script
    monkeypatch.setattr(context, "render_script",
                        lambda template, **kw: render(template, slocus=route, **kw))
    ctx = context.Context(load_spec(spec), context.Options(find_singular(), timeout=120,
                                                           algorithm=algorithm))
    routes = {}
    record = ctx.log.record

    def keep_routes(result):
        routes.update({k: v for k, v in result.values.items() if k.endswith(".sing.route")})
        return record(result)

    ctx.log.record = keep_routes
    dec = decompose(ctx)
    monkeypatch.setattr(context, "render_script", render)
    report = build_report(ctx, Outputs(decomposition=dec))
    return SimpleNamespace(modes=report.modes, ideal=report.ideal,
                           singular_set=[p for p in report.singular_set if p.dimension > 0],
                           orbits=[SimpleNamespace(prime=list(p.ideal))
                                   for p in dec.zero_dimensional]), routes


def _loci(a):
    """Each mode (by its generators) with whether it is smooth and its singular locus."""
    return {tuple(m.generators): (m.smooth, [(c.generators, c.dimension)
                                              for c in m.singular_locus])
            for m in a.modes}


def _spec(tmp_path, name, variables, equations):
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nvariables: [{', '.join(variables)}]\nequations:\n"
                    + "".join(f"  - {e}\n" for e in equations))
    return path


@pytest.mark.singular
def test_a_singular_locus_inside_another_mode_is_found_by_the_modes_own_generators(
        tmp_path, monkeypatch):
    # By hand: I = (x (y^2 - x^3)) is radical with modes V(y^2 - x^3) (a cusp cylinder,
    # singular exactly along the z-axis x = y = 0) and the plane V(x), which contains
    # that axis; the plane is smooth.  The input equation's gradient
    # (y^2 - 4 x^3, 2 x y, 0) vanishes on either mode only on the z-axis, which lies on
    # both: only the check with each mode's own generators tells the cylinder
    # (gradient (-3 x^2, 2 y, 0), zero on the axis) from the plane (gradient (1, 0, 0)).
    spec = _spec(tmp_path, "cusp-cylinder-and-plane", ["x", "y", "z"], ["x*y^2 - x^4"])
    a, routes = _decomposed(spec, "input", monkeypatch)
    assert set(routes.values()) == {"input"}
    loci = _loci(a)
    assert loci[("x",)] == (True, [])
    assert loci[("x^3 - y^2",)] == (False, [(["y", "x"], 1)])
    b, routes = _decomposed(spec, "elimpart", monkeypatch)
    assert set(routes.values()) == {"elimpart"} and _loci(b) == loci


@pytest.mark.singular
def test_a_singular_locus_off_the_other_modes_and_a_smooth_meeting(tmp_path, monkeypatch):
    # By hand: I = ((y^2 - x^3)(x - 5)): the cusp cylinder is singular along the z-axis,
    # which misses the plane x = 5; they meet in the lines x = 5, y^2 = 125 (one prime
    # over Q), where the cylinder's gradient (-75, 2 y, 0) is not zero: not singular.
    spec = _spec(tmp_path, "cusp-cylinder-and-far-plane", ["x", "y", "z"],
                 ["(y^2 - x^3)*(x - 5)"])
    a, routes = _decomposed(spec, "input", monkeypatch)
    assert set(routes.values()) == {"input"}
    loci = _loci(a)
    assert loci[("x - 5",)] == (True, [])
    assert loci[("x^3 - y^2",)] == (False, [(["y", "x"], 1)])
    meets = [p for p in a.singular_set if p.sources == ["modes 1 and 2 meet"]]
    assert [(p.generators, p.dimension) for p in meets] == [(["x - 5", "y^2 - 125"], 1)]
    b, _ = _decomposed(spec, "elimpart", monkeypatch)
    assert _loci(b) == loci


@pytest.mark.singular
def test_a_non_radical_ideal_keeps_the_elimpart_route(tmp_path, monkeypatch):
    # (x^2 (y - x^2)) is not radical: the input Jacobian says nothing there.
    spec = _spec(tmp_path, "double-line-and-parabola", ["x", "y"], ["x^2*(y - x^2)"])
    a, routes = _decomposed(spec, "input", monkeypatch)
    assert a.ideal["radical"] is False and set(routes.values()) == {"elimpart"}


# The Tsai in both forms is left out: elimpart's minors of its big mode (over a million
# in the unit-quaternion form) do not finish; that is why the input route exists.
# The spatial_linkage twins of hand-derived specs (bennett-4r-dh, three-rps-parallel,
# ...) have those specs' ideals (tests/test_spatial.py): the routes are compared once.
LIBRARY = sorted(p for p in (ROOT / "mechanisms").glob("*.yaml")
                 if p.stem not in ("tsai-3upu", "tsai-3upu-unit-quaternion")
                 and not p.stem.endswith(("-dh", "-parallel")))


@pytest.mark.singular
@pytest.mark.slow
@pytest.mark.parametrize("spec", LIBRARY, ids=lambda p: p.stem)
def test_both_routes_give_the_same_singular_loci_on_the_library(spec, monkeypatch):
    a, _ = _decomposed(spec, "input", monkeypatch)
    b, routes = _decomposed(spec, "elimpart", monkeypatch)
    assert set(routes.values()) <= {"elimpart"}
    assert _loci(a) == _loci(b)
    assert ([(p.generators, p.sources) for p in a.singular_set]
            == [(p.generators, p.sources) for p in b.singular_set])
    assert [o.prime for o in a.orbits] == [o.prime for o in b.orbits]
