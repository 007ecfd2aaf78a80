"""What ``mmode batch`` and ``mmode check`` print: the summary table, the differences
from the expectations, JUnit XML, and progress on stderr."""

from __future__ import annotations

import json
import re
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from mmode.batch.run import SpecResult, summary_of, write_atomically
from mmode.report.escaping import printable

COLUMNS = ("mechanism", "modes", "DOF", "singular points", "tangential", "time", "status")


def _row(result: SpecResult) -> list[str]:
    facts = summary_of(result.report) if result.report else None
    status = result.status + (" (cached)" if result.cached else "")
    if result.mismatches:
        status += f": {len(result.mismatches)} differ"
    name = printable(result.name)
    if len(name) > 44:
        name = name[:43] + "…"
    if facts is None:
        return [name, "-", "-", "-", "-", f"{result.seconds:.2f} s", status]
    return [name, str(facts["modes"]), ",".join(map(str, facts["dof"])) or "-",
            str(facts["singular_points"]), str(facts["tangential_meetings"]),
            f"{result.seconds:.2f} s", status]


def table(results: list[SpecResult]) -> str:
    """The summary table, then each spec's problem or differences, one line each."""
    rows = [list(COLUMNS)] + [_row(r) for r in results]
    widths = [max(len(row[k]) for row in rows) for k in range(len(COLUMNS))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip()
             for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    notes = problems(results)
    ok = sum(r.status == "ok" for r in results)
    cached = sum(r.cached for r in results)
    total = f"{ok} of {len(results)} ok" + (f", {cached} from the cache" if cached else "")
    return "\n".join(lines + [""] + notes + ([""] if notes else []) + [total]) + "\n"


def problems(results: list[SpecResult]) -> list[str]:
    """One line per difference from the expectations and per spec that did not run."""
    notes = []
    for r in results:
        for m in r.mismatches:
            notes.append(printable(f"{r.spec}: {m}"))
        if r.status not in ("ok", "mismatch") and r.message:
            notes.append(printable(f"{r.spec}: {r.message}"))
    return notes


_XML_INVALID = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff\ud800-\udfff]")


def _xml(text) -> str:
    """Text XML 1.0 allows (control characters escaped, as printable() writes them)."""
    return _XML_INVALID.sub(lambda m: f"\\x{ord(m.group()):02x}", str(text))


def as_json(results: list[SpecResult]) -> str:
    return json.dumps({"schema_version": 1, "results": [r.to_json() for r in results]},
                      indent=2, ensure_ascii=True) + "\n"


def write_junit(path: Path, results: list[SpecResult], suite: str = "mmode check") -> None:
    """One test case per spec: a difference from the expectations is a failure (the
    differences its message), a run that did not finish or failed is an error."""
    cases = ET.Element("testsuite", name=suite, tests=str(len(results)),
                       failures=str(sum(r.status == "mismatch" for r in results)),
                       errors=str(sum(r.status not in ("ok", "mismatch") for r in results)),
                       time=f"{sum(r.seconds for r in results):.3f}")
    for r in results:
        case = ET.SubElement(cases, "testcase",
                             classname=_xml(f"mmode.{r.spec.parent.name or 'spec'}"),
                             name=_xml(r.spec.stem), file=_xml(r.spec), time=f"{r.seconds:.3f}")
        if r.status == "mismatch":
            text = "\n".join(map(str, r.mismatches))
            ET.SubElement(case, "failure", message=f"{len(r.mismatches)} expectations differ",
                          type="mismatch").text = _xml(text)
        elif r.status != "ok":
            ET.SubElement(case, "error", message=_xml(r.message or r.status),
                          type=r.status).text = _xml(r.message)
        if r.cached:
            ET.SubElement(case, "system-out").text = "from the cache"
    root = ET.Element("testsuites")
    root.append(cases)
    text = ET.tostring(root, encoding="unicode")
    write_atomically(path, "<?xml version='1.0' encoding='utf-8'?>\n" + text + "\n")


class Progress:
    """Done / failed / cached, elapsed and ETA on stderr: a bar redrawn in place on a
    terminal, a plain line per finished spec elsewhere (CI logs); nothing if quiet."""

    def __init__(self, total: int, *, quiet: bool = False, stream=None):
        self.stream = stream or sys.stderr
        self.total, self.quiet = total, quiet
        self.tty = self.stream.isatty()
        self.start = time.monotonic()
        self.failed = self.cached = 0
        self.warned: set[str] = set()

    def __call__(self, result: SpecResult, done: int, total: int) -> None:
        for warning in result.warnings:  # not progress: said even when quiet
            kind = warning.split(":", 1)[0]
            if kind in self.warned:
                continue  # once a kind: a full cache fails every spec the same way
            self.warned.add(kind)
            self.stream.write(("\n" if self.tty and not self.quiet and done > 1 else "")
                              + f"mmode: warning: {printable(warning)}\n")
        if self.quiet:
            return
        self.failed += result.status != "ok"
        self.cached += result.cached
        elapsed = time.monotonic() - self.start
        eta = elapsed / done * (total - done) if done else 0.0
        if self.tty:
            width = 24
            filled = int(width * done / max(total, 1))
            bar = "#" * filled + "." * (width - filled)
            self.stream.write(f"\rmmode: [{bar}] {done}/{total} done, {self.failed} failed, "
                              f"{self.cached} cached, {elapsed:.0f} s, ETA {eta:.0f} s ")
            if done == total:
                self.stream.write("\n")
        else:
            self.stream.write(f"mmode: [{done}/{total}] {printable(str(result.spec))}: "
                              f"{result.status}{' (cached)' if result.cached else ''} "
                              f"{result.seconds:.2f} s, elapsed {elapsed:.0f} s, "
                              f"ETA {eta:.0f} s\n")
        self.stream.flush()
