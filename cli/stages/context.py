"""What every stage receives besides the outputs it reads: the mechanism, the
options, and the engine handle that runs templates through the runner.

The one mutable thing here is the run log (step numbers, each run's time,
Singular's stage clocks and version): every run appends to it, the report reads
it.  It is a log of the runs, not a stage's result.
"""

from __future__ import annotations

import re
import shlex
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from mmode.version import __version__
from mmode.errors import ResourceLimit, SingularFailed
from mmode.algebra.polynomials import ExprError, Poly, format_poly, to_singular
from mmode.algebra.expressions import parse_ideal
from mmode.singular.render import render_script
from mmode.singular import (LIVE, RunResult, Runner, Singular, Values, command, cpu_count,
                            values_of, version_text)
from mmode.spec.reader import Mechanism


@dataclass
class Options:
    singular: Singular
    algorithm: str = "auto"
    timeout: float = 300.0
    keep_dir: Path | None = None
    progress: Callable[[str], None] | None = None  # one line per step, for a person waiting
    multiplicity: str = "auto"  # "delta-adic" or "modular": that route everywhere (cross-checks)
    pictures: bool = False  # sample the modes' real points for the plots (a stage of its own)
    # How Singular runs: live (Runner.live(Launch(...)): limits, --max-time, warm starts),
    # or a replay of recorded output (tests).
    runner: Runner = LIVE
    # The Singular processes that may run at once: --cores / $MMODE_CORES, resolved once
    # where the options are made (this default: the machine's, for library callers).
    # It decides how fast, never what is reported: no stage reads the machine's count,
    # and nothing a script computes depends on it (batches and seeds do not).
    cores: int = field(default_factory=cpu_count)


@dataclass
class RunLog:
    """Every run's time (by step), Singular's own stage clocks, and its version."""

    timings: dict = field(default_factory=dict)
    stage_seconds: dict = field(default_factory=dict)
    singular_version: str = ""  # as the first run printed it
    steps: int = 0
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def next_step(self, label: str) -> str:
        with self.lock:
            self.steps += 1
            return f"{self.steps:02d}-{label}"

    def record(self, result: RunResult) -> Values:
        """A finished run: its time and clocks logged, its values returned."""
        with self.lock:
            self.timings[result.step] = round(result.seconds, 3)
        self.note(result.values)
        return as_values(result.values, result.step)

    def stopped(self, e: ResourceLimit) -> Values:
        """A run a limit stopped: logged as a finished one, its printed values returned."""
        with self.lock:
            self.timings[e.step] = getattr(e, "seconds", None)
        self.note(e.values)
        return as_values(e.values, e.step)

    def note(self, values: dict) -> None:
        """The Singular version and the stage times a run printed (finished or not)."""
        with self.lock:
            version = values.get("singular.version")
            if version and version.isdigit() and not self.singular_version:
                self.singular_version = version_text(int(version))
            for key, value in values.items():
                # Singular's rtimer, in ms; p1.time.* and so on: one point of several
                name = re.sub(r"^(p\d+\.)?time\.", "", key)
                if name != key and value.isdigit():
                    self.stage_seconds[name] = (self.stage_seconds.get(name, 0)
                                                + int(value) / 1000)


def as_values(values: dict | None, step: str) -> Values:
    """Printed values as a typed reader (a missing key is a failed step)."""
    if isinstance(values, Values) and values.step:
        return values
    return values_of(step, dict(values or {}))


@dataclass
class Context:
    """The mechanism, the options and the run log, with the ways a stage runs Singular."""

    mechanism: Mechanism
    options: Options
    log: RunLog = field(default_factory=RunLog)

    @property
    def names(self) -> list[str]:
        """The internal variable names v1..vn every script is written in."""
        return [f"v{i + 1}" for i in range(len(self.mechanism.variables))]

    def text(self, gens) -> list[str]:
        """Polynomials as Singular reads them, in the internal names."""
        return [to_singular(p, self.names) for p in gens]

    def script(self, template: str, step: str, **context) -> str:
        rerun = shlex.join(command(self.options.singular, f"{step}.sing"))
        return render_script(template, step=step, mmode_version=__version__, rerun=rerun,
                             names=self.names, **context)

    def run(self, template: str, label: str, timeout: float | None = None,
            **context) -> Values:
        """One step: the template rendered, run through the runner, logged."""
        step = self.log.next_step(label)
        result = self.options.runner.run(self.options.singular,
                                         self.script(template, step, **context),
                                         step=step, timeout=timeout or self.options.timeout,
                                         keep_dir=self.options.keep_dir)
        return self.log.record(result)

    def parse(self, text: str, extra: tuple[str, ...] = (), step: str = "parse") -> list[Poly]:
        """Polynomials Singular printed, in the internal names (and ``extra``)."""
        if text.strip() == "0":
            return []
        try:
            return parse_ideal(text, self.names + list(extra), source="singular")
        except ExprError as e:
            raise SingularFailed(step, f"unreadable polynomial in Singular's output: {e}") \
                from None

    def deadline(self, seconds: float) -> float:
        """When Python work begun now must stop: ``seconds`` from now, or the whole
        analysis' --max-time if that comes first."""
        end = time.monotonic() + seconds
        limit = self.options.runner.launch.deadline
        return end if limit is None else min(end, limit)

    @property
    def generator(self) -> str:
        """The name number fields are written in: ``a``, unless a variable has that
        name (then ``6*s2 - a*a`` could not be told apart): then the first of alpha,
        a0, a1, ... that none has."""
        taken = set(self.mechanism.variables)
        candidates = ["a", "alpha"] + [f"a{k}" for k in range(len(taken) + 1)]
        return next(c for c in candidates if c not in taken)

    def show(self, polys, extra: tuple[str, ...] = ()) -> list[str]:
        """Polynomials in the user's names (Singular's parameter a shown as generator)."""
        shown = [self.generator if e == "a" else e for e in extra]
        return [format_poly(p, self.mechanism.variables + shown, params=len(extra))
                for p in polys]


class Stopped(Exception):
    """A stage cut short by ``cause`` (a limit, a failed run): what it found before is
    ``output`` (or None), and ``not_computed`` says what it did not reach.  Only the
    pipeline catches it, and applies one policy to every stage (see analysis.analyze)."""

    def __init__(self, cause: BaseException, output=None, not_computed=()):
        super().__init__(str(cause))
        self.cause, self.output, self.not_computed = cause, output, tuple(not_computed)
