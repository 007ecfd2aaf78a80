"""Starting and stopping Singular processes so that none outlives mmode.

Three walls, from the first to the last resort:

- every process mmode starts is registered here, and :func:`kill_all` kills every
  registered process group; the CLI calls it when it ends, however it ends short
  of SIGKILL (normal exit, an error, Ctrl-C, SIGTERM, SIGHUP);
- on Linux each process is started through ``setpriv --pdeathsig KILL``, so the
  kernel kills it when mmode dies, SIGKILL included.  The kernel ties that signal
  to the *thread* that forked, so every process is started from one long-lived
  thread (:class:`_Spawner`), never from a worker thread that ends;
- each process has an address-space limit (``--memory-limit``) and a CPU-time
  limit a little above its run's time limit, so even a process that escaped the
  other two stops by itself.

What a Singular forks ends with its run: when a run ends, however it ends
(:func:`end_run`), its process group is killed, and on Linux a sweep kills every
process that still carries the run's mark (``MMODE_RUN`` in its environment, which
children inherit) wherever it went: another group, a session of its own (``setsid``),
reparented.  mmode is made a child subreaper (PR_SET_CHILD_SUBREAPER) when it first
starts a Singular, so such orphans become its children, and the sweep reaps them
(the ones it killed, and the run's own that ended by themselves) instead of init.
A descendant that empties its environment and leaves the session escapes the
sweep; the inherited CPU-time limit still ends it.
"""

from __future__ import annotations

import itertools
import math
import os
import secrets
import queue
import shutil
import signal
import subprocess
import sys
import threading
import time

try:
    import resource
except ImportError:  # not on Windows; mmode needs POSIX anyway
    resource = None

CPU_SLACK_SECONDS = 10  # CPU time granted beyond a run's wall-clock limit


def memory_total() -> int | None:
    """The memory mmode may use, in bytes: the machine's, or its container's (cgroup
    v2 memory.max, v1 memory.limit_in_bytes) where that is less."""
    try:
        total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        total = None
    for path in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            with open(path) as f:
                text = f.read().strip()
        except OSError:
            continue
        if text.isdigit() and (total is None or int(text) < total):
            total = int(text)
    return total


def default_memory_limit(processes: int) -> int | None:
    """Three quarters of the machine's memory, shared by the Singular processes that
    may run at once (two racing, or one per core for the points)."""
    total = memory_total()
    if not total:
        return None
    return max(256 << 20, total * 3 // 4 // max(2, processes))


class _Spawner:
    """One daemon thread that starts every process (see the module docstring)."""

    def __init__(self):
        self.requests: queue.Queue = queue.Queue()
        self.thread: threading.Thread | None = None
        self.lock = threading.Lock()
        self.pdeathsig_prefix: list[str] | None = None

    def popen(self, argv: list[str], **kwargs) -> subprocess.Popen:
        with self.lock:
            if self.thread is None or not self.thread.is_alive():
                self.thread = threading.Thread(target=self._serve, name="mmode-spawner",
                                               daemon=True)
                self.thread.start()
        done = threading.Event()
        slot: list = []
        self.requests.put((argv, kwargs, slot, done))
        done.wait()
        result = slot[0]
        if isinstance(result, BaseException):
            raise result
        return result

    def _serve(self) -> None:
        while True:
            argv, kwargs, slot, done = self.requests.get()
            try:
                proc = subprocess.Popen(self._prefix() + argv, **kwargs)
                register(proc)
                slot.append(proc)
            except BaseException as e:  # noqa: BLE001 - handed to the caller
                slot.append(e)
            done.set()

    def _prefix(self) -> list[str]:
        if self.pdeathsig_prefix is None:
            self.pdeathsig_prefix = _probe_setpriv()
        return self.pdeathsig_prefix


def _probe_setpriv() -> list[str]:
    """``setpriv --pdeathsig KILL --`` where util-linux has it (2.33 and later)."""
    if not sys.platform.startswith("linux"):
        return []
    setpriv = shutil.which("setpriv", path=os.defpath + os.pathsep + "/usr/bin:/bin")
    if not setpriv:
        return []
    prefix = [setpriv, "--pdeathsig", "KILL", "--"]
    try:
        ok = subprocess.run(prefix + ["true"], stdin=subprocess.DEVNULL,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            timeout=5).returncode == 0
    except (OSError, subprocess.SubprocessError):
        ok = False
    return prefix if ok else []


_SPAWNER = _Spawner()
_LIVE: set[subprocess.Popen] = set()
_LIVE_LOCK = threading.Lock()


def register(proc: subprocess.Popen) -> None:
    with _LIVE_LOCK:
        _LIVE.add(proc)


def forget(proc: subprocess.Popen) -> None:
    with _LIVE_LOCK:
        _LIVE.discard(proc)


# Marks no other process can carry by chance: a pid repeats across PID namespaces (a
# container's mmode seen in the host's /proc), a random part does not.
_NONCE = secrets.token_hex(8)


def owner_mark() -> str:
    """``MMODE_OWNER=<pid>-<nonce>``: in every child's environment, and what kill_all
    sweeps for (MMODE_PARENT stays for a person: it is only the pid)."""
    return f"MMODE_OWNER={os.getpid()}-{_NONCE}"


def start(argv: list[str], *, memory_limit: int | None, cpu_seconds: float | None,
          **kwargs) -> subprocess.Popen:
    """Start argv in a session of its own, tied to mmode's life, with its limits."""
    name, value = owner_mark().split("=", 1)
    kwargs["env"] = {**(kwargs.get("env") or os.environ), name: value}
    proc = _SPAWNER.popen(argv, start_new_session=True, **kwargs)
    set_limits(proc, memory_limit=memory_limit, cpu_seconds=cpu_seconds)
    return proc


def set_limits(proc: subprocess.Popen, *, memory_limit: int | None,
               cpu_seconds: float | None) -> None:
    """Address-space and CPU-time limits of a running process (Linux's prlimit)."""
    if resource is None or not hasattr(resource, "prlimit"):
        return
    # Each limit on its own, within the hard limit mmode itself was given (ulimit -v on
    # a CI runner): one refused must not cost the other.
    if memory_limit:
        _limit(proc, resource.RLIMIT_AS, memory_limit, memory_limit)
    # An infinite limit (the Python API's timeout=math.inf) is none: ceil would overflow.
    if cpu_seconds and math.isfinite(cpu_seconds):
        soft = math.ceil(cpu_seconds) + CPU_SLACK_SECONDS
        _limit(proc, resource.RLIMIT_CPU, soft, soft + 5)


def _limit(proc, which: int, soft: int, hard: int) -> None:
    _, ceiling = resource.getrlimit(which)
    if ceiling != resource.RLIM_INFINITY:
        soft, hard = min(soft, ceiling), min(hard, ceiling)
    try:
        resource.prlimit(proc.pid, which, (soft, hard))
    except (ProcessLookupError, PermissionError, ValueError, OSError):
        pass  # it has exited already, or the system refuses: the other walls stand


_TOKENS = itertools.count(1)
_SUBREAPER = threading.Lock()
_subreaper_set = False


def new_token() -> str:
    """A mark for one Singular process and what it forks (``MMODE_RUN``): unique in
    this mmode, and among the mmode processes running (it holds the pid)."""
    _become_subreaper()
    return f"{os.getpid()}-{_NONCE}-{next(_TOKENS)}"


# Set by the command line (entry.main) only: a Python caller of the API (a notebook's
# kernel) must not become the reaper of every orphan of its other subprocesses.
REAP_ORPHANS = False


def _become_subreaper() -> None:
    """Orphaned descendants become mmode's children, not init's (Linux 3.4 and later)."""
    global _subreaper_set
    with _SUBREAPER:
        if _subreaper_set or not REAP_ORPHANS or not sys.platform.startswith("linux"):
            return
        _subreaper_set = True
        try:
            import ctypes
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER; refused: the sweep still kills
        except (OSError, AttributeError):
            pass


def end_run(proc: subprocess.Popen) -> None:
    """A run has ended (its process reaped, or about to be): SIGKILL to its process
    group, then the sweep of what carries its mark elsewhere."""
    forget(proc)
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    token = getattr(proc, "mmode_token", None)
    if token:
        sweep(f"MMODE_RUN={token}", session=proc.pid)


def sweep(mark: str, session: int | None = None) -> None:
    """Kill every process (but this one) whose environment holds ``mark`` (a
    ``NAME=value`` entry), until none is left (one that forked meanwhile is found on
    the next pass); reap those that are mmode's children, and the zombies among
    mmode's children in ``session`` (a run's, once its leader is reaped).  Linux
    only (/proc); elsewhere the process group and the rlimits stand."""
    if not os.path.isdir("/proc/self"):
        return
    entry, me = mark.encode(), os.getpid()
    for _ in range(10):
        found = []
        for name in os.listdir("/proc"):
            if not name.isdigit() or int(name) == me:
                continue
            pid = int(name)
            stat = _stat(pid)
            if stat is None:
                continue
            state, ppid, sid = stat
            if state == "Z":
                if ppid == me and session is not None and sid == session != pid:
                    _reap(pid)
            elif entry in _environ(pid):
                found.append((pid, ppid))
        if not found:
            return
        for pid, _ in found:
            try:
                os.kill(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        for pid, ppid in found:
            if ppid == me and pid != session:  # a run's leader is its Popen's to reap
                _reap(pid, wait=1.0)


def _stat(pid: int) -> tuple[str, int, int] | None:
    """(state, parent pid, session) of a process, None if it is gone."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            fields = f.read().rsplit(b")", 1)[1].split()
        return fields[0].decode(), int(fields[1]), int(fields[3])
    except (OSError, IndexError, ValueError):
        return None


def _environ(pid: int) -> list[bytes]:
    try:
        with open(f"/proc/{pid}/environ", "rb") as f:
            return f.read().split(b"\0")
    except OSError:  # gone, or another user's
        return []


def _reap(pid: int, wait: float = 0.0) -> None:
    """Collect a child's exit (within ``wait`` seconds), if it is ours to collect."""
    deadline = time.monotonic() + wait
    while True:
        try:
            done, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:
            return
        if done or time.monotonic() >= deadline:
            return
        time.sleep(0.005)


def kill_group(proc: subprocess.Popen, grace: float = 1.0) -> None:
    """SIGTERM to the process group, then SIGKILL: forked helpers die too."""
    try:
        os.killpg(proc.pid, signal.SIGTERM)
    except ProcessLookupError:
        forget(proc)
        return
    if grace:
        try:
            proc.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            pass
    # The leader may be gone while children in its group are not.
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    forget(proc)


def communicate(proc: subprocess.Popen):
    """proc.communicate() to its end; if anything interrupts the wait (Ctrl-C, a
    signal), the process group is killed before the interruption goes on."""
    try:
        return proc.communicate()
    except BaseException:
        kill_group(proc)
        proc.communicate()
        raise
    finally:
        forget(proc)


def kill_all(grace: float = 0.0) -> None:
    """Kill every process group mmode started and has not seen end: SIGKILL, or with
    ``grace`` SIGTERM first and SIGKILL to those still there after ``grace`` seconds
    (an ``mmode analyze`` child then cleans up its own temporary folders)."""
    with _LIVE_LOCK:
        live = list(_LIVE)
        _LIVE.clear()
    if grace:
        for proc in live:
            try:
                os.killpg(proc.pid, signal.SIGTERM)
            except (ProcessLookupError, PermissionError):
                pass
        deadline = time.monotonic() + grace
        for proc in live:
            try:
                proc.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
    for proc in live:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    for proc in live:
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass
    # What the Singulars of this mmode forked, wherever it went (see end_run).
    sweep(owner_mark())


class Terminated(BaseException):
    """SIGTERM or SIGHUP arrived: unwinds like KeyboardInterrupt, so the same
    cleanup runs; the CLI exits with 128 + the signal's number."""

    def __init__(self, signum: int):
        self.signum = signum
        super().__init__(signal.Signals(signum).name)


def _raise_terminated(signum, frame):
    raise Terminated(signum)


class termination_handlers:
    """While active (main thread only), SIGTERM and SIGHUP raise :class:`Terminated`."""

    SIGNALS = tuple(getattr(signal, name) for name in ("SIGTERM", "SIGHUP")
                    if hasattr(signal, name))

    def __enter__(self):
        self.previous = {}
        self.unraisable = sys.unraisablehook
        sys.unraisablehook = _stop_where_it_cannot_unwind
        if threading.current_thread() is threading.main_thread():
            for sig in self.SIGNALS:
                if signal.getsignal(sig) is signal.SIG_IGN:
                    continue  # nohup and friends asked for it to be ignored
                self.previous[sig] = signal.signal(sig, _raise_terminated)
        return self

    def __exit__(self, *exc):
        for sig, handler in self.previous.items():
            signal.signal(sig, handler)
        sys.unraisablehook = self.unraisable
        return False


def _stop_where_it_cannot_unwind(unraisable) -> None:
    """A stop signal's exception raised where Python cannot propagate it (a weakref
    callback, a __del__) is printed as "Exception ignored" and dropped: the run would
    go on.  Stop here instead, as the boundary would have: no Singular left, one line,
    exit 128 + N (130 for Ctrl-C)."""
    error = unraisable.exc_value
    if isinstance(error, Terminated):
        line, status = f"terminated by {signal.Signals(error.signum).name}", 128 + error.signum
    elif isinstance(error, KeyboardInterrupt):
        line, status = "interrupted", 130
    else:
        sys.__unraisablehook__(unraisable)
        return
    try:
        kill_all()
        sys.stderr.write(f"mmode: {line}\n")
        sys.stderr.flush()
    finally:
        os._exit(status)
