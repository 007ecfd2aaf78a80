"""Running Singular: the one place a Singular process starts (argv, time and memory
limits, process groups, warm starts, the race, cancellation).

Facts this relies on (../shared/notes/singular-driving.md): ``-q`` silently turns
``--no-shell`` off, so it is never passed; a timed-out run is stopped by killing its
whole process group, since library code may fork.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from mmode.singular import children as processes
from mmode.errors import ResourceLimit, SingularNotFound, SingularOutOfMemory, SingularTimeout
from mmode.singular.dialect import PRELUDE, RunResult, parse_output, partial_values
from mmode.singular.discovery import Singular

def command(singular: Singular, script_name: str | None) -> list[str]:
    """The argv of a run (of the script by that name; None: a script on stdin).  A fixed
    random seed: a kept script re-run by hand gives the same output."""
    argv = [singular.path, "--no-shell", "--no-rc", "-t", "--cntrlc=q", "--random=1",
            "--cpus=1", "--ticks-per-sec=1000"]
    return argv + [script_name] if script_name else argv


class WarmStarts:
    """Singular processes started before their scripts exist, each already reading
    :data:`PRELUDE` (loading the libraries: about 40 ms a start) while mmode imports,
    parses and renders.  The script then goes to the process's stdin.  An idle process
    holds only a pipe: when mmode exits, however it exits, it reads end-of-file and
    quits; :meth:`close` kills the idle ones at once."""

    def __init__(self, singular: Singular, size: int):
        self.singular, self.size = singular, size
        self.idle: list[subprocess.Popen] = []
        self.starting = 0
        self.lock = threading.Lock()
        self.changed = threading.Condition(self.lock)
        self.closed = False
        self.home = tempfile.TemporaryDirectory(prefix="mmode-warm-")

    def fill(self) -> None:
        """Start processes until ``size`` are idle or starting (the lock is not held
        while one starts, so a run can take an idle one meanwhile)."""
        while True:
            with self.lock:
                if self.closed or len(self.idle) + self.starting >= self.size:
                    return
                self.starting += 1
            proc = None
            try:
                proc = self._spawn()
            finally:
                with self.lock:
                    keep = proc is not None and not self.closed
                    if keep:
                        self.idle.append(proc)
                if proc is not None and not keep:  # closed meanwhile
                    processes.kill_group(proc)
                    proc.communicate()
                with self.lock:  # only now: close() waits for this
                    self.starting -= 1
                    self.changed.notify_all()
            if proc is None:  # it cannot start: the cold start will say why
                return

    def fill_in_background(self) -> None:
        """fill() from a thread: starting a process costs the caller ~20 ms."""
        threading.Thread(target=self._fill_quietly, daemon=True).start()

    def _fill_quietly(self) -> None:
        try:
            self.fill()
        except Exception:  # noqa: BLE001 - a warm start is an optimisation only
            pass

    def _spawn(self) -> subprocess.Popen | None:
        try:
            # No CPU limit yet: take() sets the run's when a script arrives.
            proc = processes.start(
                command(self.singular, None), memory_limit=self.singular.memory_limit,
                cpu_seconds=None, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=subprocess.PIPE, cwd=self.home.name, env=_environment(self.home.name),
                text=True)
        except (OSError, ValueError):
            return None  # the cold start reports what is wrong
        try:
            proc.stdin.write(PRELUDE)
            proc.stdin.flush()
        except BaseException as e:  # it died at once, or Ctrl-C: not used, not left
            processes.kill_group(proc)
            proc.communicate()
            if isinstance(e, (OSError, ValueError)):
                return None
            raise
        return proc

    def take(self) -> subprocess.Popen | None:
        """A live pre-started process, or None if none is idle (then a cold start).
        It is replaced when a run ends (:meth:`fill_in_background`), not now: a new
        process loading libraries would compete for the cores with the run."""
        with self.lock:
            while self.idle:
                proc = self.idle.pop(0)
                if proc.poll() is None:
                    return proc
                processes.forget(proc)
                proc.communicate()
        return None

    def close(self) -> None:
        """Kill the idle processes, and any still starting, before returning."""
        with self.lock:
            self.closed = True
            idle, self.idle = self.idle, []
        for proc in idle:
            processes.kill_group(proc)
            proc.communicate()
        with self.lock:
            while self.starting:
                self.changed.wait()
        self.home.cleanup()


def _environment(home: str) -> dict[str, str]:
    # A minimal environment: SINGULARPATH and friends could swap libraries.  MMODE_PARENT
    # lets a person (and the tests) tell which mmode a Singular belongs to.
    return {"PATH": os.defpath, "HOME": home, "LANG": "C.UTF-8",
            "MMODE_PARENT": str(os.getpid())}


class Cancelled(Exception):
    """A run stopped because another run of a portfolio finished first."""


def run_singular(singular: Singular, script: str, *, step: str, timeout: float,
                 keep_dir: Path | None = None,
                 cancel: threading.Event | None = None) -> RunResult:
    """Run one generated script and return its marked results.

    Raises SingularTimeout (process group killed), SingularOutOfMemory or
    SingularFailed; with ``cancel`` set from another thread, kills the run and
    raises Cancelled.  ``singular.deadline`` (``--max-time``) shortens ``timeout``.
    """
    limit = timeout
    if singular.deadline is not None:
        timeout = min(timeout, singular.deadline - time.monotonic())
        if timeout <= 0:
            raise SingularTimeout(step, 0.0, {}, whole_run=True)
    with tempfile.TemporaryDirectory(prefix="mmode-") as workdir:
        # Singular runs in the fresh folder; --keep-scripts gets copies, best effort: a
        # full disk there must not cost the analysis (one warning says so).
        folder = Path(workdir)
        script_path = folder / f"{step}.sing"
        script_path.write_text(script)
        _keep(keep_dir, script_path.name, script)
        # The command that re-runs the kept script by hand, and that a cold start runs.
        argv = command(singular, script_path.name)
        proc = None
        if singular.warm is not None and script.startswith(PRELUDE):
            proc = singular.warm.take()
        start = time.monotonic()
        if proc is not None:
            processes.set_limits(proc, memory_limit=None, cpu_seconds=timeout)
            _feed(proc, script[len(PRELUDE):])
        if proc is None:
            try:
                proc = processes.start(argv, memory_limit=singular.memory_limit,
                                       cpu_seconds=timeout, stdin=subprocess.DEVNULL,
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                       cwd=folder, env=_environment(workdir), text=True)
            except OSError as e:
                raise SingularNotFound(f"cannot start {singular.path}: {e.strerror}") from None
        cancelled = _stop_on(cancel, proc)
        try:
            stdout, stderr = proc.communicate(timeout=max(0.0, start + timeout - time.monotonic()))
        except subprocess.TimeoutExpired:
            processes.kill_group(proc)
            stdout, stderr = proc.communicate()
            _keep_output(step, stdout, stderr, keep_dir)
            raise SingularTimeout(step, timeout, partial_values(stdout),
                                  whole_run=timeout < limit) from None
        except BaseException:
            processes.kill_group(proc)
            proc.communicate()
            raise
        finally:
            processes.forget(proc)
            if singular.warm is not None:  # a core is free again: start the next one
                try:
                    singular.warm.fill_in_background()
                except RuntimeError:  # no thread to be had: the next run starts cold
                    pass
        seconds = time.monotonic() - start
        if cancelled.is_set():
            stdout += "// mmode: stopped here, another run of the portfolio finished first\n"
            _keep_output(step, stdout, stderr, keep_dir)
            raise Cancelled(step)
        _keep_output(step, stdout, stderr, keep_dir)
    if _out_of_memory(proc.returncode, stdout, stderr):
        raise SingularOutOfMemory(step, singular.memory_limit, partial_values(stdout))
    if proc.returncode == -signal.SIGXCPU:  # the backstop fired before the wall clock
        raise SingularTimeout(step, timeout, partial_values(stdout))
    return parse_output(step, argv, proc.returncode, stdout, stderr, seconds, script,
                         singular.path)


def _out_of_memory(returncode: int, stdout: str, stderr: str) -> bool:
    # Singular exits 14 with "no more memory" when the address-space limit is hit.
    return returncode == 14 and "no more memory" in stderr + stdout


def _stop_on(cancel: threading.Event | None, proc: subprocess.Popen) -> threading.Event:
    """Kill proc's process group as soon as ``cancel`` is set while it runs (a thread
    waits on the event: no polling delay for the race's winner; callers set it when
    they are done, in a ``finally``).  The returned event says whether that happened."""
    stopped = threading.Event()
    if cancel is None:
        return stopped

    def watch():
        cancel.wait()
        if proc.poll() is None:
            stopped.set()
            processes.kill_group(proc)

    threading.Thread(target=watch, daemon=True).start()
    return stopped


def _feed(proc: subprocess.Popen, text: str) -> None:
    """Write the rest of a script to a warm process's stdin from a thread of its own
    (a script longer than the pipe holds must not wait for communicate()), then close
    it; communicate() is left only stdout and stderr to read."""
    pipe, proc.stdin = proc.stdin, None

    def write():
        try:
            pipe.write(text)
            pipe.close()
        except (OSError, ValueError):  # the process died or was killed: nothing to feed
            pass

    threading.Thread(target=write, daemon=True).start()


def run_first(singular: Singular, scripts: dict[str, str], *, timeout: float,
              keep_dir: Path | None = None,
              head_start: float = 0.0) -> tuple[str, RunResult]:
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
            result = run_singular(singular, script, step=label, timeout=timeout,
                                  keep_dir=keep_dir, cancel=cancel)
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


def _keep_output(step: str, stdout: str, stderr: str, keep: Path | None):
    _keep(keep, f"{step}.out", stdout)
    _keep(keep, f"{step}.err", stderr)


_KEEP_FAILED = threading.Event()  # said once a run: every later write would fail alike


def _keep(keep: Path | None, name: str, text: str) -> None:
    """Write a kept file; if it cannot be written, warn once on stderr and go on."""
    if not keep:
        return
    path = Path(keep) / name
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    except OSError as e:
        if not _KEEP_FAILED.is_set():
            _KEEP_FAILED.set()
            where = "".join(c if c.isprintable() else ascii(c)[1:-1] for c in str(path))
            sys.stderr.write(f"mmode: warning: --keep-scripts: cannot write {where}: "
                             f"{e.strerror or e} (the scripts are not all kept)\n")


