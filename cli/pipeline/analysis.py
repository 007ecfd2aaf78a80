"""The pipeline: the stages in order, and the one policy for a step that fails.

Each stage is a plain function from the mechanism's context and the outputs of
the stages before it to a frozen record of its own (facts.py), changing nothing
it received:

    decompose            -> Decomposition      (decompose.py)
    find_symmetries      -> Symmetries         (group.py, the equations' signed permutations)
    count_operation_modes -> OperationImages   (rotations.py, with rotations:)
    find_points          -> Points             (points.py)
    few_generators       -> Generators         (local.py, once for every point script)
    analyse_points       -> LocalResults       (local.py)
    confirm_multiplicities -> Confirmations    (confirm.py, pairs over number fields)
    certify_real_motions, certify_real_points -> RealFacts   (real.py)
    instantaneous_dof    -> Mobility           (mobility.py, at the singular points)
    sample_for_pictures  -> Samples            (sampling.py, only for plots)

then ``assemble.build_report`` makes the Report.  ``analyze`` runs them, owns the
progress lines and the time limits, and treats every failed step alike: what the
stages before it found is kept (and what the failing stage found before it
stopped, handed over in ``context.Stopped``), the report says which step failed
and why (status ``timeout``, ``out-of-memory`` or ``failed``), and the stages
after it do not run, except the cheap ones marked ``after_a_limit``.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from mmode.stages import confirm
from mmode.stages import group
from mmode.stages import mobility
from mmode.stages import real
from mmode.stages import rotations
from mmode.pipeline.assemble import build_report
from mmode.stages.context import Context, Options, Stopped
from mmode.stages.decompose import decompose
from mmode.errors import ResourceLimit, SingularFailed, SpecError
from mmode.stages.records import Outputs, Samples, frozen_map
from mmode.stages.local import analyse_points, few_generators
from mmode.stages.points import find_points
from mmode.model.report import Report
from mmode.spec.reader import Mechanism

__all__ = ["Options", "Stage", "STAGES", "analyze", "run_stages", "build_report"]


@dataclass(frozen=True)
class Stage:
    """One stage: its progress name, the Outputs field it fills, how it is called on
    the outputs so far, whether it has anything to do, and whether it still runs
    after a limit stopped an earlier stage (cheap stages that keep a partial report
    useful)."""

    name: str
    title: str
    output: str
    run: Callable[[Context, Outputs], object]
    wanted: Callable[[Context, Outputs], bool] = lambda ctx, outs: True
    after_a_limit: bool = False
    quiet_when_idle: bool = False  # no progress line when it has nothing to do
    missed: str = ""  # what the report says is missing when it fails after a limit


def _sample(ctx: Context, outs: Outputs) -> Samples:
    from mmode.stages.sampling import ModeToSample, SampleInput, sample_real_modes
    dec, facts = outs.decomposition, outs.real
    seen = outs.local.real_motions if outs.local else frozenset()
    modes = tuple(ModeToSample(m.dimension,
                               facts.real_motion.get(m.id) if facts else
                               (True if m.id in seen else None),
                               facts.real_points.get(m.id) if facts else None)
                  for m in dec.modes)
    from mmode.pipeline.assemble import singular_points
    singular = tuple((p.numeric, p.modes, p.real) for p in singular_points(ctx, outs))
    found = sample_real_modes(SampleInput(ctx, modes, tuple(m.ideal for m in dec.modes),
                                          singular))
    return Samples(frozen_map({dec.modes[k].id: s for k, s in found.items()}))


STAGES = (
    Stage("decompose", "motion modes, singular loci, where modes meet", "decomposition",
          lambda ctx, o: decompose(ctx)),
    Stage("find_symmetries", group.STAGE_NAME, "symmetries",
          lambda ctx, o: group.find_symmetries(ctx), missed=group.NOT_COMPUTED),
    Stage("count_operation_modes", rotations.STAGE_NAME, "images",
          lambda ctx, o: rotations.count_operation_modes(
              ctx, o.decomposition, zero_dimensional_as_parts="decomposition" in o.stopped),
          wanted=lambda ctx, o: o.decomposition is not None, after_a_limit=True,
          missed="the operation modes"),
    Stage("find_points", "singular points", "points",
          lambda ctx, o: find_points(ctx, o.decomposition),
          missed="the singular points and the local analysis there"),
    Stage("few_generators", "few generators of the radical and the modes, for the local "
          "steps", "generators", lambda ctx, o: few_generators(ctx, o.decomposition, o.points),
          wanted=lambda ctx, o: bool(o.points and o.points.orbits), quiet_when_idle=True),
    Stage("analyse_points", "tangent cones and intersection multiplicities", "local",
          lambda ctx, o: analyse_points(ctx, o.decomposition, o.points, o.generators,
                                        o.images)),
    Stage("confirm_multiplicities", "intersection multiplicities over number fields, "
          "modulo primes and exactly", "confirmations",
          lambda ctx, o: confirm.confirm_multiplicities(ctx, o.decomposition, o.points,
                                                        o.local, o.generators),
          wanted=lambda ctx, o: confirm.needed(o.local), quiet_when_idle=True),
    Stage("certify_real_motions", "real motions", "real",
          lambda ctx, o: real.certify_real_motions(ctx, o.decomposition, o.local)),
    Stage("certify_real_points", "real points of the remaining modes", "real",
          lambda ctx, o: real.certify_real_points(ctx, o.decomposition, o.real)),
    Stage("instantaneous_dof", mobility.STAGE_NAME, "mobility",
          lambda ctx, o: mobility.instantaneous_dof(ctx, o.decomposition, o.points),
          wanted=lambda ctx, o: mobility.wanted(o.points), quiet_when_idle=True,
          missed="the instantaneous DOF at the singular points"),
    Stage("sample_for_pictures", "real points of the modes, for the plots", "samples",
          _sample, wanted=lambda ctx, o: ctx.options.pictures, quiet_when_idle=True),
)
STAGE_NAMES = {stage.name: stage.title for stage in STAGES}


def analyze(mechanism: Mechanism, options: Options) -> Report:
    """Run every stage; on a failed step keep what finished and mark the report."""
    ctx = Context(mechanism, options)
    outs, status, message = run_stages(ctx)
    return settle_status(build_report(ctx, outs, status, message))


INCOMPLETE = "incomplete"
# The spec is wrong in a way only Singular's results show (a rotations: group the
# c-space is not invariant under): what finished is reported, exit status 2.
BAD_INPUT = "bad-input"


def unproven(report: Report) -> list[str]:
    """The values the report prints that are not proven: an intersection multiplicity
    found modulo primes whose exact confirmation did not finish (strong evidence, not
    a proof), or one that no route computed at an isolated meeting point."""
    out = []
    for p in report.singular_points:
        for im in p.intersection_multiplicities or ():
            pair = f"V{im.modes[0]} and V{im.modes[1]} at {p.id}"
            if im.value is not None and im.modular_primes and im.confirmed is None:
                out.append(f"the exact intersection multiplicity of {pair} (found modulo "
                           f"{' and '.join(map(str, im.modular_primes))}, not confirmed "
                           "exactly)")
            elif im.value is None and im.intersection_length > 0 \
                    and im.method != "deferred":
                out.append(f"the intersection multiplicity of {pair} ({im.method})")
    return out


def settle_status(report: Report) -> Report:
    """``ok`` only when nothing is under not_computed and every value printed is
    proven; else ``incomplete`` (exit status EXIT_INCOMPLETE), the reasons listed under
    not_computed (the values not proven added there).  A run a step stopped keeps its
    own status (timeout, out-of-memory, failed): that says more."""
    missing = [line for line in unproven(report) if line not in report.not_computed]
    if missing:
        report = replace(report, not_computed=list(report.not_computed) + missing)
    if report.status != "ok" or not report.not_computed:
        return report
    count = len(report.not_computed)
    said = f"{count} thing{'s' if count > 1 else ''} not computed or not proven (see " \
        "not_computed)"
    return replace(report, status=INCOMPLETE,
                   message=f"{report.message}; {said}" if report.message else said)


def run_stages(ctx: Context, stages=STAGES) -> tuple[Outputs, str, str | None]:
    """(the outputs, the status, the message): "ok", or how the failing step ended."""
    say = ctx.options.progress or (lambda text: None)
    outs, failure = Outputs(), None
    for stage in stages:
        if failure is not None and not stage.after_a_limit:
            continue
        # after a failed step the cheap stages still run, without progress lines
        quiet = failure is not None
        if not stage.wanted(ctx, outs):
            if not stage.quiet_when_idle and not quiet:
                say(f"{stage.title} ...")
                say(f"{stage.title}: 0.00 s")
            continue
        outs, error = _run_one(ctx, stage, outs, (lambda text: None) if quiet else say)
        if failure is None:
            failure = error
        elif error is not None:  # an extra after a limit: said, not the run's end
            outs = _note(outs, stage.output, (f"{stage.missed or stage.title} ({_text(error)})",))
    if failure is None:
        return outs, "ok", None
    status = (failure.status if isinstance(failure, ResourceLimit) else
              BAD_INPUT if isinstance(failure, SpecError) else "failed")
    return outs, status, _text(failure)


def _run_one(ctx: Context, stage: Stage, outs: Outputs, say):
    """Run one stage: (the outputs with its output, the error that stopped it or None)."""
    say(f"{stage.title} ...")
    start = time.perf_counter()
    beating = _heartbeat(say, stage.title, start) if ctx.options.progress else None
    error = None
    try:
        outs = replace(outs, **{stage.output: stage.run(ctx, outs)})
    except Stopped as s:
        error = s.cause
        if s.output is not None:
            outs = replace(outs, **{stage.output: s.output})
        outs = _note(outs, stage.output, s.not_computed, always=True)
    except (ResourceLimit, SingularFailed) as e:  # nothing of it kept: said so
        error = e
        outs = _note(outs, stage.output, (stage.missed or f"the {stage.title}",))
    finally:
        if beating is not None:
            beating.set()
        say(f"{stage.title}: {time.perf_counter() - start:.2f} s")
    return outs, error


def _note(outs: Outputs, field: str, notes, always: bool = False) -> Outputs:
    """``notes`` added to what stage output ``field`` did not reach (``always``: the
    field listed even with none, as a stage that stopped)."""
    if not notes and not always:
        return outs
    stopped = dict(outs.stopped)
    stopped[field] = tuple(stopped.get(field, ())) + tuple(notes)
    return replace(outs, stopped=frozen_map(stopped))


def _text(error: BaseException) -> str:
    return error.message() if isinstance(error, SingularFailed) else str(error)


HEARTBEAT_SECONDS = 10.0


def _heartbeat(say, name: str, start: float) -> threading.Event:
    """Every HEARTBEAT_SECONDS of a long stage, a line that it is still running (a
    person waiting on the Tsai's decomposition saw nothing for a minute)."""
    done = threading.Event()

    def beat():
        while not done.wait(HEARTBEAT_SECONDS):
            say(f"{name}: still running, {time.perf_counter() - start:.0f} s")

    threading.Thread(target=beat, daemon=True).start()
    return done
