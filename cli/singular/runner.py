"""The seam through which stages run Singular: :data:`LIVE` runs it (a live runner
with limits, a deadline and warm starts: :meth:`Runner.live`); :class:`Replay`
answers from recorded output (the golden cases' recordings), so the readers and the
report formatters are tested without Singular and without patching private names.

A live run is :func:`mmode.singular.process.run_singular`'s raw output read here, in
Singular's dialect (:func:`result_of`): the process knows nothing of markers."""

from __future__ import annotations

import hashlib
import json
import signal
import threading
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Callable

from mmode.errors import ResourceLimit, SingularFailed, SingularOutOfMemory, SingularTimeout
from mmode.singular.dialect import RunResult, parse_output, partial_values
from mmode.singular.discovery import Singular
from mmode.singular.process import NO_LIMITS, Cancelled, Completed, Launch, run_singular


def result_of(done: Completed, script: str, singular: Singular,
              launch: Launch = NO_LIMITS) -> RunResult:
    """A raw run read: SingularTimeout (the limit stopped it, or the CPU-time backstop
    did), SingularOutOfMemory, SingularFailed (an error line, no end marker, output
    that is not UTF-8), else its marked results."""
    step = done.step
    if done.timed_out:
        raise SingularTimeout(step, done.timeout, partial_values(done.stdout),
                              whole_run=done.whole_run)
    # Singular exits 14 with "no more memory" when the address-space limit is hit.
    if done.returncode == 14 and "no more memory" in done.stderr + done.stdout:
        raise SingularOutOfMemory(step, launch.memory_limit, partial_values(done.stdout))
    if done.returncode == -signal.SIGXCPU:  # the backstop fired before the wall clock
        raise SingularTimeout(step, done.timeout, partial_values(done.stdout))
    if not done.utf8:
        raise SingularFailed(step, "its output is not UTF-8 (shown with replacement "
                             "characters)", argv=done.argv, returncode=done.returncode,
                             stdout=done.stdout, stderr=done.stderr, binary=singular.path)
    return parse_output(step, done.argv, done.returncode, done.stdout, done.stderr,
                        done.seconds, script, singular.path)


def run(singular: Singular, script: str, *, step: str, timeout: float,
        keep_dir: Path | None = None, cancel: threading.Event | None = None,
        launch: Launch = NO_LIMITS) -> RunResult:
    """Run one generated script and return its marked results (see :func:`result_of`);
    with ``cancel`` set from another thread, the run is killed and Cancelled raised."""
    done = run_singular(singular, script, step=step, timeout=timeout, launch=launch,
                        keep_dir=keep_dir, cancel=cancel)
    return result_of(done, script, singular, launch)


def first(singular: Singular, scripts: dict[str, str], *, timeout: float,
          keep_dir: Path | None = None, head_start: float = 0.0,
          launch: Launch = NO_LIMITS) -> tuple[str, RunResult]:
    """Run scripts concurrently (a portfolio); return the first that succeeds
    as (label, result) and kill the others.  Fails only if all fail.

    With ``head_start`` each script after the first starts only if none has succeeded
    within that many seconds of the one before (at once when all started have
    failed); each has the whole ``timeout`` from its own start."""
    cancel = threading.Event()
    outcome: dict[str, object] = {}
    done = threading.Condition()

    def won() -> bool:
        return any(isinstance(r, RunResult) for r in outcome.values())

    def work(label, script):
        try:
            result = run(singular, script, step=label, timeout=timeout,
                         keep_dir=keep_dir, cancel=cancel, launch=launch)
        except BaseException as e:  # noqa: BLE001 - handed to the caller below
            result = e
        with done:
            outcome[label] = result
            if isinstance(result, RunResult):
                cancel.set()
            done.notify_all()

    threads = [threading.Thread(target=work, args=item, daemon=True) for item in scripts.items()]
    started = []
    try:
        for t in threads:
            if started and head_start > 0:
                with done:
                    done.wait_for(lambda: won() or len(outcome) == len(started), head_start)
                    if won():
                        break
            t.start()
            started.append(t)
        with done:
            while not won() and len(outcome) < len(started):
                done.wait()
    finally:  # Ctrl-C too: every runner kills its process group on cancel
        cancel.set()
        for t in started:
            t.join()
    for label, result in outcome.items():
        if isinstance(result, RunResult):
            return label, result
    errors = [r for r in outcome.values() if not isinstance(r, Cancelled)]
    # Of runs that all timed out, the one that got furthest has the partial results.
    timeouts = sorted((e for e in errors if isinstance(e, ResourceLimit)),
                      key=lambda e: len(e.values), reverse=True)
    raise (timeouts or errors)[0]



@dataclass(frozen=True)
class Runner:
    """``run(singular, script, *, step, timeout, keep_dir=None, cancel=None)`` runs one
    script (as :func:`run`); ``first(singular, scripts, *, timeout, keep_dir=None,
    head_start=0.0)`` races several and returns (label, result) of the first to succeed
    (as :func:`first`).  ``launch``: the limits, deadline and warm starts the live
    functions were bound to (:meth:`live`); the stages read its deadline for their
    own Python work."""

    run: Callable[..., RunResult] = run
    first: Callable[..., tuple[str, RunResult]] = first
    launch: Launch = NO_LIMITS

    @classmethod
    def live(cls, launch: Launch) -> "Runner":
        """The live runner whose runs start with ``launch``."""
        return cls(partial(run, launch=launch), partial(first, launch=launch), launch)


LIVE = Runner()


def script_digest(script: str) -> str:
    """The SHA-256 of a script without its header lines that name the binary and
    mmode's version (a replay renders them otherwise): what the recording answered."""
    body = [line for line in script.splitlines()
            if not line.startswith(("// Generated by mmode", "// Re-run by hand"))]
    return hashlib.sha256("\n".join(body).encode()).hexdigest()


@dataclass(frozen=True)
class Replay:
    """Answers each step from ``folder/<step>.out`` (what ``--keep-scripts`` keeps).
    ``winners``: the steps whose results the recorded analysis used (its report's
    ``timings.runs``); a race then picks the same runner as the recording did.
    ``digests``: each recorded step's script (``script_digest``): a step asked with
    another script (a template or a stage changed since) is a failed step, so a
    stale recording cannot pass for a current one."""

    folder: Path
    winners: frozenset[str] = field(default_factory=frozenset)
    digests: dict = field(default_factory=dict, compare=False)
    launch: Launch = NO_LIMITS  # no limits: nothing runs

    @classmethod
    def of_recording(cls, folder: Path) -> "Replay":
        """The replay of a folder written by ``tests/recordings.py``."""
        report = json.loads((folder / "report.json").read_text())
        scripts = folder / "scripts.json"
        digests = json.loads(scripts.read_text()) if scripts.is_file() else {}
        return cls(folder, frozenset(report["timings"]["runs"]), digests)

    def run(self, singular, script: str, *, step: str, timeout: float, keep_dir=None,
            cancel=None) -> RunResult:
        if self.winners and step not in self.winners:
            raise Cancelled(step)  # the recording's race was won by another runner
        recorded = self.folder / f"{step}.out"
        if not recorded.is_file():
            raise SingularFailed(step, f"no recorded output {recorded}")
        if self.digests and self.digests.get(step) != script_digest(script):
            raise SingularFailed(step, "the recorded output is of another script (a "
                                 "template or stage changed since): refresh it with "
                                 "python tests/recordings.py")
        return parse_output(step, ["replay", str(recorded)], 0, recorded.read_text(), "",
                            0.0, script, "replay")

    def first(self, singular, scripts: dict[str, str], *, timeout: float,
              keep_dir=None, head_start: float = 0.0) -> tuple[str, RunResult]:
        errors = []
        for label, script in scripts.items():
            try:
                return label, self.run(singular, script, step=label, timeout=timeout)
            except (Cancelled, SingularFailed) as e:
                errors.append(e)
        raise next((e for e in errors if isinstance(e, SingularFailed)), errors[0])
