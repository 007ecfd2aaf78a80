"""The confirm_multiplicities stage: the pairs the local analysis deferred.

At a point over a number field the exact delta-adic basis can take minutes, so
the local analysis leaves those pairs (``PointLocal.deferred``) to this stage:
their standard basis modulo two primes where the minimal polynomial has a root
(strong evidence), then the exact basis over the point's field in a bounded run
of its own, which confirms or corrects.
"""

from __future__ import annotations

import threading
from dataclasses import replace
from fractions import Fraction

from mmode.algebra import numberfield as nf
from mmode.stages.context import Context, Stopped
from mmode.errors import ResourceLimit, SingularFailed
from mmode.stages.records import Confirmations, Decomposition, LocalResults, Orbit, PointLocal, Points, frozen_map
from mmode.stages import local as local_stage  # its formulations and script, as the local stage ran them
from mmode.stages.formulations import race
from mmode.stages.intersections import read_pair
from mmode.stages.local import point_context, point_values

CONFIRM_SECONDS = 60.0  # the bound of the exact confirmation of a modular value


def needed(local: LocalResults | None) -> bool:
    return local is not None and any(facts.deferred for facts in local.at.values())


def confirm_multiplicities(ctx: Context, dec: Decomposition, points: Points,
                           local: LocalResults, gens=None) -> Confirmations:
    """The deferred pairs' values at each orbit: {orbit index: {(i, j): value}}, in the
    formulations the local stage ran (``gens``: the few generators made once)."""
    forms = local_stage.local_formulations(ctx, dec, gens)
    skipped = set(local.least.values())
    kept = [k for k in range(len(points.orbits)) if k not in skipped]
    out: dict[int, dict] = {}
    for number, k in enumerate(kept, start=1):  # the step labels number these orbits
        facts = local.at.get(k)
        if facts is None or not facts.deferred:
            continue
        try:
            out[k] = _confirm(ctx, dec, points.orbits[k], facts, number, forms, k + 1)
        except Stopped as s:
            out[k] = s.output
            raise Stopped(s.cause, Confirmations(frozen_map(out)),
                          _left(points, local, kept[number:])) from None
        except SingularFailed as e:  # unreadable output: the orbits confirmed are kept
            raise Stopped(e, Confirmations(frozen_map(out)),
                          _left(points, local, kept[number - 1:])) from None
    return Confirmations(frozen_map(out))


def _left(points: Points, local: LocalResults, orbits: list[int]) -> list[str]:
    """The note for the orbits whose deferred pairs the stage did not reach."""
    ids = [p.id for k in orbits if k in local.at and local.at[k].deferred
           for p in points.orbits[k].points]
    return (["the intersection multiplicities left to the modular route at "
             + ", ".join(ids)] if ids else [])


def _confirm(ctx: Context, dec: Decomposition, orbit: Orbit, facts: PointLocal, number: int,
             forms: list[dict], seed: int) -> dict:
    todo = [im for im in facts.intersections if tuple(im.modes) in facts.deferred]
    pairs = [tuple(im.modes) for im in todo]
    dims = {m.id: m.dimension for m in dec.modes}
    n, codim = len(ctx.names), len(orbit.section)

    def delta_adic_run(label: str, modular: list, timeout: float):
        step = ctx.log.next_step(f"{label}{number}")
        # The point's tangent cone is known already: only the pairs are computed.
        point = point_context(ctx, orbit, "confirm", number=seed, modular=modular,
                              pairs_only=True)
        runs = [(name, lambda form=form, name=name: local_stage.local_script(
                    ctx, dec, name, pairs, [dict(point, formulation=form)]))
                for k, form in enumerate(forms)
                for name in [step if k == 0 else f"{step}-{form['label']}"]]
        stop = threading.Event()
        try:
            k, outcome = race(ctx.options.runner.run, ctx.options.singular, runs,
                              timeout=timeout, keep_dir=ctx.options.keep_dir, stop=stop,
                              together=ctx.options.cores)
        finally:
            stop.set()
        if isinstance(outcome, BaseException):
            if isinstance(outcome, ResourceLimit):
                ctx.log.stopped(outcome)
            raise outcome
        return point_values(ctx.log.record(outcome), 1), dict(forms[k], place=k)

    def pair(v, im):
        return read_pair(v, f"pair.{im.modes[0]}.{im.modes[1]}", *im.modes, dims, n, codim)

    try:
        v, form = delta_adic_run("modular", _modular_data(dec, ctx, orbit), ctx.options.timeout)
    except ResourceLimit as e:
        raise Stopped(e, {tuple(im.modes): replace(
            im, method="not computed: the delta-adic basis modulo primes hit the time limit")
            for im in todo}) from None
    except SingularFailed as e:
        return {tuple(im.modes): replace(im, method="not computed: the delta-adic basis "
                                         f"modulo primes failed ({e.message()})")
                for im in todo}
    found = []
    for im in todo:
        found.append(pair(v, im))
    out = {tuple(im.modes): im for im in found}
    bound = min(ctx.options.timeout, CONFIRM_SECONDS)
    try:
        v, form = delta_adic_run("exact", [], bound)
    except ResourceLimit:
        for im in found:
            im.method += (f"; the exact confirmation over the point's field did not finish "
                          f"in {bound:.0f} s")
        return out
    except SingularFailed as e:  # an extra: the modular value stands, unconfirmed
        for im in found:
            im.method += f"; the exact confirmation over the point's field failed ({e.message()})"
        return out
    primes = " and ".join(map(str, found[0].modular_primes))
    for im in found:
        try:
            exact = pair(v, im)
        except SingularFailed as e:
            im.method += f"; the exact confirmation over the point's field failed ({e.message()})"
            continue
        if exact.value is not None and exact.value == im.value:
            how = f"modulo {primes}" if primes else "by Rees' theorem"
            im.method = (exact.method + f" (exact, over the point's field), confirming the "
                         f"value found {how}")
            im.confirmed = True
        else:
            im.method = (exact.method + f" (exact) gives {exact.value}, against {im.value} "
                         f"modulo {primes}: the exact value is reported")
            im.value, im.confirmed = exact.value, False
        # The exact basis gives the polynomial too: report that one, not the modular one.
        im.hilbert_samuel_polynomial = exact.hilbert_samuel_polynomial
        im.hilbert_samuel_note = exact.hilbert_samuel_note
        if im.value is not None:
            im.tangential = not im.cones_meet_only_at_origin
    return out


def _modular_data(dec: Decomposition, ctx: Context, orbit: Orbit) -> list[dict]:
    """Two primes where the orbit's minimal polynomial has a simple root r, and the
    point's coordinates g_i(r) mod p; primes dividing a denominator are skipped."""
    # Singular prints integral generators: a denominator of the ideal over Q shows up as
    # a coefficient, so primes dividing any coefficient are skipped (not only
    # denominators); the input equations' too, as the substitution and the modes'
    # generators modulo p are made from them.
    polys = [p for m in dec.modes for p in m.ideal] + list(ctx.mechanism.equations)
    denominators = {abs(x) for p in polys for c in p.terms.values()
                    for x in (c.numerator, c.denominator) if x}
    denominators |= {abs(x) for g in orbit.coordinates for c in g
                     for x in (Fraction(c).numerator, Fraction(c).denominator) if x}
    return [{"prime": p, "coordinates": [str(nf.value_mod(g, r, p)) for g in orbit.coordinates]}
            for p, r in nf.modular_primes(orbit.minpoly, denominators)]
