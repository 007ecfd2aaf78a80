"""Many specs at once: ``mmode batch`` and ``mmode check``.

Each spec is analysed by a ``mmode analyze --format json`` process of its own (its
limits, its Singular processes, its cleanup: a spec that fails, hangs or crashes
leaves the others alone), ``jobs`` at a time, each with its share of the cores
(``MMODE_CORES``) and of the memory.  Results go to a cache keyed by what decides
them (the normalised spec, the options, Singular's identity, mmode's version), so a
rerun, or a rerun after a kill, recomputes only what changed or had not finished.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from mmode.version import __version__
from mmode.singular import children as processes
from mmode.errors import (BadOption, EXIT_BAD_INPUT, EXIT_INCOMPLETE, EXIT_INTERNAL, EXIT_LIMIT,
                          EXIT_MISMATCH, EXIT_OK, EXIT_SINGULAR, SpecError)
from mmode.batch.expectations import Mismatch, compare
from mmode.batch.cache import (CacheUnusable, EntryIgnored, complete, entry_text, read_entry,
                               user_secret)

CACHE_SCHEMA = 3  # 3: entries authenticated (mmode.batch.cache)
# Read once, while the module loads (one thread): os.umask can only be read by setting it.
_UMASK = os.umask(0o022)
os.umask(_UMASK)


@dataclass(frozen=True)
class BatchOptions:
    """What every spec of a batch is analysed with."""

    timeout: float = 300.0
    max_time: float | None = None
    memory_limit: str | None = None
    decomposition: str = "auto"
    multiplicity: str = "auto"
    singular_path: str | None = None
    jobs: int = 1
    cache_dir: Path | None = None  # None: no cache
    out_dir: Path | None = None
    check: bool = False  # compare each spec's expected: block


@dataclass
class SpecResult:
    """The outcome for one spec; ``status``: ok, timeout, out-of-memory, failed,
    bad-input, internal-error, interrupted, or mismatch (check only)."""

    spec: Path
    status: str
    exit_code: int
    seconds: float
    report: dict | None = None
    message: str = ""
    cached: bool = False
    mismatches: list[Mismatch] = field(default_factory=list)
    # said once per batch on stderr, not a failure of the spec (e.g. a cache not written)
    warnings: list[str] = field(default_factory=list)

    @property
    def name(self) -> str:
        return (self.report or {}).get("mechanism", {}).get("name") or self.spec.stem

    def to_json(self) -> dict:
        return {"spec": str(self.spec), "name": self.name, "status": self.status,
                "exit_code": self.exit_code, "seconds": round(self.seconds, 3),
                "cached": self.cached, "message": self.message,
                "mismatches": [m.to_json() for m in self.mismatches],
                "summary": summary_of(self.report) if self.report else None,
                **({"warnings": self.warnings} if self.warnings else {})}


def summary_of(report: dict) -> dict:
    """The facts of one row of the summary table."""
    points = [p for p in report.get("singular_points", []) if p.get("generic_point_of") is None]
    tangential = sum(bool(i.get("tangential")) for p in report.get("singular_points", [])
                     for i in p.get("intersection_multiplicities") or [])
    return {"modes": len(report.get("modes", [])),
            "dof": sorted((m["dimension"] for m in report.get("modes", [])), reverse=True),
            "singular_points": len(points), "tangential_meetings": tangential}


def find_specs(paths) -> list[Path]:
    """The spec files named, and the *.yaml/*.yml files in the folders named (not in
    their subfolders: mechanisms/sweeps/ holds sweep specs, which are no plain specs),
    in order and once each."""
    found: list[Path] = []
    for path in map(Path, paths):
        if path.is_dir():
            found += sorted(p for p in path.iterdir() if p.suffix in (".yaml", ".yml")
                            and p.is_file())
        else:
            found.append(path)
    return list(dict.fromkeys(found))


def _severity(code: int) -> int:
    # which status a batch exits with when several differ: a bug first, then a failing
    # Singular, bad input, a difference from the expectations, a limit, an incomplete
    # analysis (it ran to its end); anything else (a signal) above them all
    order = {EXIT_INTERNAL: 6, EXIT_SINGULAR: 5, EXIT_BAD_INPUT: 4, EXIT_MISMATCH: 3,
             EXIT_LIMIT: 2, EXIT_INCOMPLETE: 1, EXIT_OK: 0}
    return order.get(code, 7)


def exit_status(results: list[SpecResult]) -> int:
    """The batch's exit status: 0 if every spec is ok, else the most severe."""
    return max((r.exit_code for r in results), key=_severity, default=EXIT_OK)


def cache_key(spec: Path, options: BatchOptions, singular_id: str) -> str | None:
    """A hash of what decides the result, or None when the spec does not parse (it is
    then run, to say why)."""
    from mmode.spec.drawing import mechanism_json
    from mmode.algebra.polynomials import to_singular
    from mmode.spec.reader import load_spec
    try:
        m = load_spec(spec)
    except SpecError:
        return None
    names = [f"v{k + 1}" for k in range(len(m.variables))]
    blob = {"schema": CACHE_SCHEMA, "mmode": __version__, "code": code_identity(),
            "singular": singular_id,
            "spec": {"name": m.name, "source": m.source, "description": m.description,
                     "variables": m.variables,
                     "equations": [to_singular(p, names) for p in m.equations],
                     # the same equations with or without rotations: not the same report
                     "rotations": [list(g) for g in m.rotations],
                     # declared symmetries: checked, and in the report's group
                     "symmetries": [s.text(m.variables) for s in m.symmetries],
                     **mechanism_json(m)},  # angles and drawing: in the report too
            "options": {"decomposition": options.decomposition,
                        "multiplicity": options.multiplicity}}
    text = json.dumps(blob, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


@functools.lru_cache(maxsize=None)
def code_identity() -> str:
    """A hash of mmode's own modules and templates: an edited template or stage (an
    editable install, a development loop) never gets the results of the old one."""
    digest = hashlib.sha256()
    from mmode.resources import templates_folder
    for folder in (Path(__file__).parents[1], Path(templates_folder())):
        for path in sorted(p for p in folder.rglob("*") if p.suffix in (".py", ".j2")):
            name = path.relative_to(folder).as_posix()
            digest.update(name.encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def check_out_names(specs: list[Path]) -> None:
    """--out writes <stem>.json: two specs of one stem would overwrite each other."""
    seen: dict[str, Path] = {}
    for spec in specs:
        if spec.stem in seen:
            raise BadOption(f"--out: {seen[spec.stem]} and {spec} would both be written to "
                            f"{spec.stem}.json: rename one, or run them apart")
        seen[spec.stem] = spec


def singular_identity(singular_path: str | None) -> str:
    """The binary's path, version and content hash: a cache is never shared across
    Singular builds."""
    from mmode.singular import find_singular
    singular = find_singular(singular_path)
    digest = hashlib.sha256()
    with open(singular.path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return f"{singular.path}:{digest.hexdigest()}"


# The part of a file's name its temporary twin keeps: with mkstemp's 8 characters and
# the dots, at most 78 bytes, within NAME_MAX (255) whatever the name's length.
TEMPORARY_STEM = 64


def write_atomically(path: Path, text: str) -> None:
    """Write text to path through a temporary file beside it, with the mode a plain
    open() would give (mkstemp's is 0600: a report others could not read).  An OSError
    names ``path`` (ENOSPC at a write names no file of its own); the temporary file is
    removed whatever fails."""
    path = Path(path)
    stem = path.name.encode()[:TEMPORARY_STEM].decode(errors="ignore")
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{stem}.", suffix=".tmp")
        with os.fdopen(fd, "w") as f:
            os.fchmod(f.fileno(), 0o666 & ~_UMASK)
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        raise OSError(e.errno, e.strerror or str(e), str(path)) from None





def default_cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "mmode"


_STATUS_OF_EXIT = {EXIT_OK: "ok", EXIT_BAD_INPUT: "bad-input", EXIT_SINGULAR: "failed",
                   EXIT_INTERNAL: "internal-error", EXIT_INCOMPLETE: "incomplete"}


def _run_child(spec: Path, options: BatchOptions, cores: int, memory: str | None,
               timeout_override: float | None, on_start=None) -> SpecResult:
    argv = [sys.executable, "-m", "mmode", "analyze", "--format", "json",
            "--timeout", str(timeout_override or options.timeout),
            "--decomposition", options.decomposition, "--multiplicity", options.multiplicity,
            "--no-progress"]
    # a spec's time_limit bounds its whole run too, not each step only
    whole = min(t for t in (options.max_time, timeout_override) if t) \
        if (options.max_time or timeout_override) else None
    if whole:
        argv += ["--max-time", str(whole)]
    if memory:
        argv += ["--memory-limit", memory]
    if options.singular_path:
        argv += ["--singular", options.singular_path]
    # The path last, after '--': a spec named --help.yaml or --wide is no option; one
    # named - is that file, not standard input (analyze reads ./- as - too: pathlib).
    argv += ["--", str(spec) if str(spec) != "-" else os.path.abspath(spec)]
    # MMODE_BATCH: which batch a child belongs to (for a person, and the tests)
    env = dict(os.environ, MMODE_CORES=str(cores), MMODE_BATCH=str(os.getpid()))
    start = time.monotonic()
    proc = processes.start(argv, memory_limit=None, cpu_seconds=None, stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    if on_start is not None:
        on_start(proc)
    stdout, stderr = processes.communicate(proc)
    return child_result(spec, proc.returncode, stdout, stderr, time.monotonic() - start)


def child_result(spec: Path, returncode: int, stdout: str, stderr: str,
                 seconds: float) -> SpecResult:
    """What one ``mmode analyze`` child's exit status and output say: its status, and
    its report wherever it wrote one (done, limited, incomplete, a failed step, a spec
    error only the results showed)."""
    lines = [line[len("mmode: "):] if line.startswith("mmode: ") else line
             for line in stderr.splitlines() if not line.startswith("mmode: keeping")]
    message = "; ".join(lines)
    report = None
    if returncode in (EXIT_OK, EXIT_LIMIT, EXIT_INCOMPLETE):
        try:
            report = json.loads(stdout)
        except ValueError:
            report = None
        if not isinstance(report, dict):
            return SpecResult(spec, "internal-error", EXIT_INTERNAL, seconds,
                              message="the analysis printed no JSON report")
    elif returncode in (EXIT_SINGULAR, EXIT_BAD_INPUT) and stdout.strip():
        try:  # a failed step, or a spec error only the results showed: what finished
            report = json.loads(stdout)
        except ValueError:
            report = None
        report = report if isinstance(report, dict) else None
    if returncode == EXIT_LIMIT:
        status = report.get("status", "timeout")
    elif returncode < 0 or returncode >= 128:
        status, message = "failed", message or f"killed by signal {abs(returncode) % 128}"
        return SpecResult(spec, status, EXIT_SINGULAR, seconds, message=message)
    else:
        status = _STATUS_OF_EXIT.get(returncode, "internal-error")
    return SpecResult(spec, status, returncode, seconds, report=report, message=message)


def _check(result: SpecResult, expected: dict | None) -> SpecResult:
    """Compare the expectations: a spec with none passes if it ran."""
    if result.report is None or not expected:
        return result
    partial_ok = bool(expected.get("time_limit")) and result.status in ("timeout", "incomplete")
    if result.status != "ok" and not partial_ok:
        return result
    result.mismatches = compare(expected, result.report)
    if result.mismatches:
        result.status, result.exit_code = "mismatch", EXIT_MISMATCH
    elif partial_ok:
        result.status, result.exit_code = "ok", EXIT_OK  # the facts hold within its limit
    return result


def analyse_one(spec: Path, options: BatchOptions, *, cores: int, memory: str | None,
                identity: str, on_start=None) -> SpecResult:
    """One spec of a batch, from the cache or by an ``mmode analyze`` process of its
    own; its JSON report written to ``out_dir``; compared with its expectations when
    checking.  ``identity``: Singular's (see :func:`singular_identity`), for the cache;
    ``on_start(proc)``, if given, is told of the ``mmode analyze`` process when it starts
    (an executor that must be able to stop it from elsewhere, e.g. a Dask worker)."""
    from mmode.spec.reader import load_spec
    expected = None
    if options.check:
        try:
            expected = load_spec(spec).expected
        except SpecError:
            pass  # the run says why
    key = cache_key(spec, options, identity) if options.cache_dir else None
    secret, warnings = _cache_secret(key)
    if secret is None:
        key = None
    cached = _cached(options.cache_dir, key, secret, warnings)
    limit = (expected or {}).get("time_limit")
    if cached is not None and not limit:
        result = SpecResult(spec, "ok", EXIT_OK, 0.0, report=cached, cached=True)
    else:
        result = _run_child(spec, options, cores, memory, limit, on_start)
        if key and result.status == "ok" and complete(result.report):
            try:  # best effort: a cache that cannot be written only costs a rerun
                write_atomically(_entry_path(options.cache_dir, key),
                                 entry_text(secret, key, result.report))
            except OSError as e:
                warnings.append(f"cache entry not written: {e.filename}: {e.strerror} "
                                "(results are not cached)")
    result.warnings += warnings
    if result.cached:  # the same analysis, first made from a file of another name
        result.report.setdefault("mechanism", {})["file"] = str(spec)
    if options.check:
        result = _check(result, expected)
    if options.out_dir and result.report is not None:
        try:
            write_atomically(options.out_dir / f"{spec.stem}.json",
                             json.dumps(result.report, indent=2, sort_keys=True) + "\n")
        except OSError as e:  # this spec's failure; the batch goes on
            _failed_write(result, f"cannot write {e.filename}: {e.strerror}")
    return result


def _failed_write(result: SpecResult, message: str) -> None:
    """A report not written to --out: the spec fails as bad input (as analyze's unwritable
    output does), unless it failed more severely already; the message says which file."""
    result.message = "; ".join(m for m in (result.message, message) if m)
    if _severity(EXIT_BAD_INPUT) > _severity(result.exit_code):
        result.status, result.exit_code = "write-failed", EXIT_BAD_INPUT


def run_batch(specs: list[Path], options: BatchOptions,
              on_result=lambda result, done, total: None) -> list[SpecResult]:
    """Analyse every spec; ``on_result`` is called as each one ends (from a worker
    thread, under a lock).  Results come back in the order of ``specs``."""
    jobs = max(1, min(options.jobs, len(specs) or 1))
    cores, memory = share_of(jobs, options.memory_limit)
    identity = singular_identity(options.singular_path) if options.cache_dir else ""
    results: list[SpecResult | None] = [None] * len(specs)
    todo = list(enumerate(specs))
    lock = threading.Lock()
    failure: list[BaseException] = []
    stop = threading.Event()

    def one(spec: Path) -> SpecResult:
        return analyse_one(spec, options, cores=cores, memory=memory, identity=identity)

    def worker():
        while not stop.is_set():
            with lock:
                if not todo:
                    return
                index, spec = todo.pop(0)
            try:
                result = one(spec)
            except BaseException as e:  # noqa: BLE001 - handed to the caller
                with lock:
                    failure.append(e)
                stop.set()
                return
            with lock:
                results[index] = result
                on_result(result, sum(r is not None for r in results), len(specs))

    threads = [threading.Thread(target=worker, daemon=True) for _ in range(jobs)]
    try:
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:  # Ctrl-C, SIGTERM: the children die with the batch, after their cleanup
        stop.set()
        processes.kill_all(grace=2.0)
        for t in threads:
            t.join()
    if failure:
        raise failure[0]
    return [r for r in results if r is not None]


def share_of(jobs: int, memory_limit: str | None) -> tuple[int, str | None]:
    """The cores and the memory limit of each of ``jobs`` analyses run at once here."""
    from mmode.singular import cpu_count
    cores = max(1, cpu_count() // jobs)
    return cores, _memory_share(memory_limit, jobs, cores)


def _entry_path(cache_dir: Path, key: str) -> Path:
    return cache_dir / key[:2] / f"{key}.json"


def _cache_secret(key: str | None) -> tuple[bytes | None, list[str]]:
    """The secret entries are authenticated with (mmode.batch.cache), and the warnings
    of a cache that cannot be used without one."""
    if key is None:
        return None, []
    try:
        return user_secret(), []
    except CacheUnusable as e:
        return None, [f"cache not used: {e}"]


def _cached(cache_dir: Path | None, key: str | None, secret: bytes | None,
            warnings: list[str]) -> dict | None:
    """The cached report, or None: absent, or an entry that is not taken (then a warning:
    recomputed, and overwritten)."""
    if not cache_dir or not key or secret is None:
        return None
    path = _entry_path(cache_dir, key)
    try:
        return read_entry(path, key, secret)
    except EntryIgnored as e:
        warnings.append(f"cache entry ignored: {path}: {e} (recomputed)")
        return None


def _memory_share(text: str | None, jobs: int, cores: int) -> str | None:
    """Each job's Singular processes share the machine's memory with the other jobs'."""
    if text is not None:
        return text
    limit = processes.default_memory_limit(jobs * max(2, cores))
    return None if limit is None else f"{limit >> 20}M"
