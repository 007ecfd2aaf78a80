"""The real stages: which modes move in the reals, which have real points.

certify_real_motions: Decomposition, LocalResults -> RealFacts (a real point on a
section where the mode is smooth); certify_real_points: -> RealFacts (the modes
left open and the isolated modes, by the points nearest to a random centre).
Realness is decided exactly (root counts of minimal polynomials over Q).
"""

from __future__ import annotations

import random
from fractions import Fraction

from mmode.algebra import numberfield as nf
from mmode.stages.context import Context, Stopped, as_values
from mmode.errors import ResourceLimit, SingularFailed, StepTimeout
from mmode.stages.records import Decomposition, LocalResults, RealFacts, frozen_map
from mmode.stages.points import candidates, random_planes, univariate
from mmode.algebra.polynomials import Poly, to_singular

REAL_POINTS_SECONDS = 60.0  # the bound of the real-points certificate's own run


def certify_real_motions(ctx: Context, dec: Decomposition,
                         local: LocalResults | None) -> RealFacts:
    """Modes not yet seen to move in the reals (through a real point where they are
    smooth): look for a real smooth point on a few sections by random planes and by
    planes v_k = small values (cos and sin stay in [-1, 1], so these meet real
    motions that a generic plane far out misses)."""
    seen = local.real_motions if local is not None else frozenset()
    real = {m.id: True if m.id in seen else None for m in dec.modes}
    todo = [(k, m) for k, m in enumerate(dec.modes) if m.dimension > 0 and not real[m.id]]
    if not todo:
        return RealFacts(real_motion=frozen_map(real))
    n = len(ctx.names)
    rng = random.Random(11)
    values = (Fraction(1, 3), Fraction(-2, 7), Fraction(1, 2), Fraction(0))

    def coordinate_planes(d, shift):
        return [to_singular(Poly.var(n, (shift + t) % n) - Poly.const(n, values[(shift + t) % 4]),
                            ctx.names) for t in range(d)]

    # Planes v_k = small values first: their sections are small (rational data of
    # height 1), where a random plane's can cost ten times more.
    tries = {k: [coordinate_planes(mode.dimension, t) for t in range(min(n, 4))] +
             [random_planes(ctx, rng, mode.dimension)] for k, mode in todo}
    try:
        _rounds(ctx, todo, tries, real, n)
    except (ResourceLimit, SingularFailed) as e:  # the real motions found so far are kept
        raise Stopped(e, RealFacts(real_motion=frozen_map(real))) from None
    return RealFacts(real_motion=frozen_map(real))


def _rounds(ctx: Context, todo, tries, real: dict, n: int) -> None:
    # One round of sections per try, each for the modes still undecided: most modes
    # show a real point on the first, and a warm Singular makes a round cheap.
    for round_ in range(max(len(t) for t in tries.values())):
        owner = [(k, mode) for k, mode in todo if not real[mode.id] and round_ < len(tries[k])]
        if not owner:
            break
        sections = [{"prime": ctx.text(mode.ideal), "hyperplanes": tries[k][round_],
                     "singular": [ctx.text(c) for c, _ in mode.singular_locus]}
                    for k, mode in owner]
        v = ctx.run("points.sing.j2", "real", primes=[], sections=[], mode_sections=sections,
                    candidates=ctx.text(candidates(n)))
        deadline = ctx.deadline(ctx.options.timeout)
        for s, (_, mode) in enumerate(owner, start=1):
            # a plane containing a whole component gives no zero-dimensional prime: skipped
            minpolys = [v[key] for key in (f"msection.{s}.{m}.minpoly"
                                           for m in range(1, v.int(f"msection.{s}.count") + 1))
                        if key in v]
            try:
                found = any(nf.real_root_count(univariate(ctx.parse(text, ("T",))[0], n),
                                               deadline) > 0 for text in minpolys)
            except TimeoutError:
                raise StepTimeout("real motions: the real roots", ctx.options.timeout) from None
            if found and v[f"msection.{s}.avoids_singular_locus"] == "1":
                real[mode.id] = True


def certify_real_points(ctx: Context, dec: Decomposition, facts: RealFacts) -> RealFacts:
    """Decide the modes the sections left open, and the real points of isolated
    modes: every nonempty real part of a mode holds a real point nearest to a
    random centre, a critical point of the distance on the smooth part or a point
    of the singular locus (treated alike, recursively); these are finitely many,
    and their minimal polynomials' real roots are counted exactly.  No real root:
    the mode has no real point, so it is no motion of the real mechanism."""
    motion = dict(facts.real_motion)
    points = {m.id: True if motion.get(m.id) else None for m in dec.modes}
    todo = [(k, m) for k, m in enumerate(dec.modes) if points[m.id] is None]
    if not todo:
        return RealFacts(frozen_map(motion), frozen_map(points))
    n = len(ctx.names)
    rng = random.Random(29)
    modes = [{"prime": ctx.text(mode.ideal),
              "singular": [ctx.text(c) for c, _ in mode.singular_locus],
              "centre": [to_singular(Poly.const(n, Fraction(rng.randint(-9, 9))), ctx.names)
                         for _ in range(n)]}
             for k, mode in todo]
    bound = min(ctx.options.timeout, REAL_POINTS_SECONDS)
    deadline = ctx.deadline(bound)  # the Singular run and the root counts together
    message = None
    try:
        # An extra, not a stage of the result: bounded on its own, never the run's end.
        v = ctx.run("realpoints.sing.j2", "realpoints", timeout=bound, modes=modes,
                    candidates=ctx.text(candidates(n)))
    except ResourceLimit as e:
        v = ctx.log.stopped(e)
    except SingularFailed as e:  # an extra: the modes stay undecided, the report stands
        v, message = as_values({}, "realpoints"), f"the real-points certificate failed: {e.message()}"
    cut_off, unlucky = [], []
    for k, (_, mode) in enumerate(todo, start=1):
        # the mode's last line: a run stopped before it leaves the mode undecided (the
        # one key read leniently); the rest of a finished mode's keys strictly
        if v.get(f"nearest.{k}.done") != "1":
            cut_off.append(mode.id)  # not finished: left undecided, and said so
            continue
        if not v.flag(f"nearest.{k}.generic"):
            unlucky.append(mode.id)  # an unlucky centre: left undecided, and said so
            continue
        keys = [f"nearest.{k}.{m}" for m in range(1, v.int(f"nearest.{k}.count") + 1)]

        def real_roots(key, printed=True):
            # a nearest point's minimal polynomial is always printed; the one of its
            # share in the singular locus only where it has one (none: no real root)
            if not printed and key not in v:
                return 0
            return nf.real_root_count(univariate(ctx.parse(v[key], ("T",))[0], n), deadline)

        try:
            counts = [(real_roots(f"{key}.minpoly"),
                       real_roots(f"{key}.singular_minpoly", printed=False))
                      for key in keys]
        except TimeoutError:  # left undecided, as when the run does not finish
            cut_off.append(mode.id)
            continue
        points[mode.id] = any(total for total, _ in counts)
        if mode.dimension > 0 and any(total > singular for total, singular in counts):
            motion[mode.id] = True  # a real nearest point off the singular locus
        elif mode.dimension > 0 and not points[mode.id]:
            motion[mode.id] = False
    notes = ()
    if cut_off:
        notes = ("whether " + ", ".join(f"V{m}" for m in cut_off) +
                 f" {'has' if len(cut_off) == 1 else 'have'} real points (the "
                 f"real-points certificate did not finish within {bound:g} s)",)
    if unlucky:
        notes += ("whether " + ", ".join(f"V{m}" for m in unlucky) +
                  f" {'has' if len(unlucky) == 1 else 'have'} real points (the points "
                  "nearest to the certificate's centre are not finitely many there)",)
    return RealFacts(frozen_map(motion), frozen_map(points), notes, message)
