"""Running Singular: the one place a Singular process starts (argv, time and memory
limits, process groups, warm starts, cancellation).  A run's result here is raw
(:class:`Completed`: argv, exit status, output, seconds); the runner
(:mod:`mmode.singular.runner`) reads it in Singular's dialect.

Facts this relies on (../shared/notes/singular-driving.md): ``-q`` silently turns
``--no-shell`` off, so it is never passed; library code may fork, so when a run ends,
however it ends, its whole process group is killed and whatever it left behind in
other groups is swept (:func:`mmode.singular.children.sweep`).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from mmode.singular import children as processes
from mmode.errors import SingularNotFound, SingularTimeout
from mmode.singular.dialect import PRELUDE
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

    def __init__(self, singular: Singular, size: int, memory_limit: int | None = None):
        self.singular, self.size, self.memory_limit = singular, size, memory_limit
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
                    processes.end_run(proc)  # its group, and what it started elsewhere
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
            token = processes.new_token()
            proc = processes.start(
                command(self.singular, None), memory_limit=self.memory_limit,
                cpu_seconds=None, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=subprocess.PIPE, cwd=self.home.name,
                env=_environment(self.home.name, token))
            proc.mmode_token = token
        except (OSError, ValueError):
            return None  # the cold start reports what is wrong
        try:
            proc.stdin.write(PRELUDE.encode())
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
            # its group, then the sweep of its MMODE_RUN mark (a bare token, as here
            # before, matched no environment entry: a setsid'd child of a warm
            # process started after a run outlived close())
            processes.end_run(proc)
            proc.communicate()
        with self.lock:
            while self.starting:
                self.changed.wait()
        self.home.cleanup()


def _environment(home: str, token: str) -> dict[str, str]:
    # A minimal environment: SINGULARPATH and friends could swap libraries.  MMODE_PARENT
    # lets a person (and the tests) tell which mmode a Singular belongs to; MMODE_RUN
    # marks one process and what it forks, for the sweep when its run ends.
    return {"PATH": os.defpath, "HOME": home, "LANG": "C.UTF-8",
            "MMODE_PARENT": str(os.getpid()), "MMODE_RUN": token}


@dataclass(frozen=True)
class Launch:
    """How runs start, apart from the binary (:class:`Singular`): ``memory_limit``
    bytes of address space for each process (None: no limit); ``deadline`` a
    time.monotonic() after which no run may go on (``--max-time``); ``warm``
    processes started ahead of need (:class:`WarmStarts`), or None."""

    memory_limit: int | None = None
    deadline: float | None = None
    warm: WarmStarts | None = field(default=None, repr=False, compare=False)


NO_LIMITS = Launch()


@dataclass(frozen=True)
class Completed:
    """A finished run, raw: the command, the exit status, both output streams
    (decoded; ``utf8`` False where they were not UTF-8, decoded then with
    replacement characters), its seconds, and the time limit it had (``timeout``,
    shortened by the deadline; ``whole_run``: the deadline was the shorter) and
    whether that limit stopped it (``timed_out``: its process group was killed)."""

    step: str
    argv: list[str]
    returncode: int
    stdout: str
    stderr: str
    seconds: float
    timeout: float
    timed_out: bool = False
    whole_run: bool = False
    utf8: bool = True


class Cancelled(Exception):
    """A run stopped because another run of a portfolio finished first."""


def _decoded(data: bytes | None) -> tuple[str, bool]:
    """Output as text (newlines as text mode reads them) and whether it was UTF-8."""
    data = data or b""
    try:
        text, utf8 = data.decode("utf-8"), True
    except UnicodeDecodeError:
        text, utf8 = data.decode("utf-8", "replace"), False
    return text.replace("\r\n", "\n").replace("\r", "\n"), utf8


def run_singular(singular: Singular, script: str, *, step: str, timeout: float,
                 launch: Launch = NO_LIMITS, keep_dir: Path | None = None,
                 cancel: threading.Event | None = None) -> Completed:
    """Run one generated script and return what it printed (:class:`Completed`).

    A run past its time limit is killed and returned with ``timed_out``; with
    ``cancel`` set from another thread, the run is killed and Cancelled raised.
    ``launch.deadline`` (``--max-time``) shortens ``timeout`` (past it, nothing
    starts: SingularTimeout).  When the run ends, however it ends, its process group
    is killed and whatever it started elsewhere is swept.
    """
    limit = timeout
    if launch.deadline is not None:
        timeout = min(timeout, launch.deadline - time.monotonic())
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
        if launch.warm is not None and script.startswith(PRELUDE):
            proc = launch.warm.take()
        start = time.monotonic()
        if proc is not None:
            processes.set_limits(proc, memory_limit=None, cpu_seconds=timeout)
            _feed(proc, script[len(PRELUDE):])
        if proc is None:
            token = processes.new_token()
            try:
                proc = processes.start(argv, memory_limit=launch.memory_limit,
                                       cpu_seconds=timeout, stdin=subprocess.DEVNULL,
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                       cwd=folder, env=_environment(workdir, token))
            except OSError as e:
                raise SingularNotFound(f"cannot start {singular.path}: {e.strerror}") from None
            proc.mmode_token = token
        cancelled = _stop_on(cancel, proc)
        _end_with_leader(proc)
        timed_out = False
        try:
            out, err = proc.communicate(timeout=max(0.0, start + timeout - time.monotonic()))
        except subprocess.TimeoutExpired:
            timed_out = True
            processes.kill_group(proc)
            out, err = proc.communicate()
        except BaseException:
            processes.kill_group(proc)
            proc.communicate()
            raise
        finally:
            # However the run ended: what it left in its group, and elsewhere, ends too.
            processes.end_run(proc)
            if launch.warm is not None:  # a core is free again: start the next one
                try:
                    launch.warm.fill_in_background()
                except RuntimeError:  # no thread to be had: the next run starts cold
                    pass
        seconds = time.monotonic() - start
        (stdout, out_utf8), (stderr, err_utf8) = _decoded(out), _decoded(err)
        if cancelled.is_set() and not timed_out:
            stdout += "// mmode: stopped here, another run of the portfolio finished first\n"
            _keep_output(step, stdout, stderr, keep_dir)
            raise Cancelled(step)
        _keep_output(step, stdout, stderr, keep_dir)
    return Completed(step, argv, proc.returncode, stdout, stderr, seconds, timeout,
                     timed_out=timed_out, whole_run=timed_out and timeout < limit,
                     utf8=out_utf8 and err_utf8)


def _end_with_leader(proc: subprocess.Popen) -> None:
    """When Singular itself exits, end what it left (its group, its mark): a child still
    holding its stdout kept communicate() waiting to the time limit, and a finished run
    read as a timeout."""
    def watch():
        try:
            proc.wait()
        except Exception:  # noqa: BLE001 - the run's own wait says what happened
            return
        processes.end_run(proc)
    threading.Thread(target=watch, daemon=True).start()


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
    data = text.encode()

    def write():
        try:
            pipe.write(data)
            pipe.close()
        except (OSError, ValueError):  # the process died or was killed: nothing to feed
            pass

    threading.Thread(target=write, daemon=True).start()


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


