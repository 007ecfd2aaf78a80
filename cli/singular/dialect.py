"""Singular's output dialect: the lines every script begins with (one source for
the templates and the warm starts), the markers results are printed between, the
parsing of those results, and the mapping of Singular's error lines to the kept
script's lines.  Facts relied on (../shared/notes/singular-driving.md): the exit
status says nothing of script errors, so a missing end marker is a failure."""

from __future__ import annotations

import re
import signal
from dataclasses import dataclass

from mmode.errors import SingularFailed
from mmode.singular.discovery import version_text

BEGIN = "@@MMODE_BEGIN@@"
OK = "@@MMODE_OK@@"
RESULT = "@@R "

# The first lines of every generated script (templates/_base.sing.j2): a pre-started
# Singular is fed these at once and loads the libraries while mmode still prepares the
# script; the rest of the script follows on stdin.
PRELUDE = ('option(noredefine); option(noloadLib); option(redSB); option(redTail);\n'
           'LIB "primdec.lib"; LIB "sing.lib";\n')

_ERROR_LINE = re.compile(r"^\s*\? (.*)$", re.M)
_FAILED_AT = re.compile(r"error occurred in or before (\S+) line (\d+): `(.*)`")


class Values(dict):
    """A run's results, key -> flat string.  A key the script should have printed and
    did not is :class:`MissingResult`: a failed step, not an internal error."""

    step = ""

    def __missing__(self, key):
        raise MissingResult(self.step, key)

    def int(self, key: str, default: int | None = None) -> int:
        """The integer printed under ``key`` (``default`` if given and it is missing)."""
        if default is not None and key not in self:
            return default
        text = self[key]
        try:
            return int(text)
        except ValueError:
            raise SingularFailed(self.step, f"result '{key}' is not an integer: "
                                 f"{text[:40]!r}") from None

    def flag(self, key: str) -> bool:
        """A truth value printed as 1 or 0."""
        value = self.int(key)
        if value not in (0, 1):
            raise SingularFailed(self.step, f"result '{key}' is not 0 or 1: {value}")
        return value == 1

    def ideal(self, key: str) -> list[str]:
        """An ideal's generators as Singular printed them (comma-separated, flat)."""
        text = self[key]
        return [g.strip() for g in text.split(",")] if text.strip() else []


class MissingResult(SingularFailed, KeyError):
    """A result key that the run did not print (a KeyError too, for callers that
    treat a missing optional result as absent)."""

    def __init__(self, step: str, key: str):
        SingularFailed.__init__(self, step, f"missing result '{key}'")
        self.key = key

    def __str__(self):
        return SingularFailed.__str__(self)


def values_of(step: str, pairs: dict[str, str]) -> Values:
    values = Values(pairs)
    values.step = step
    return values


@dataclass
class RunResult:
    """The parsed output of one Singular run: ``values`` maps keys to flat strings;
    ``version``: Singular's, as the script printed it (every script does, once)."""

    step: str
    values: Values
    seconds: float
    version: str = ""


def _line_of(script: str, where: str, line: int, text: str) -> int:
    """The line of the kept script that Singular's "in or before WHERE line N: TEXT"
    means: WHERE is the file, STDIN, or ::proc (N then counts from the proc's header,
    give or take a line); of the lines holding TEXT, the one nearest to that."""
    lines = script.splitlines()
    if where.startswith("::"):
        header = next((k for k, l in enumerate(lines, start=1)
                       if l.startswith(f"proc {where[2:]}(")), None)
        if header is not None:
            line = header + line - 1
    # Singular quotes the statement, which inside a block is only part of the line.
    matches = [k for k, l in enumerate(lines, start=1) if text.strip() and text.strip() in l]
    return min(matches, key=lambda k: abs(k - line)) if matches else line


def partial_values(stdout: str) -> dict[str, str]:
    """The complete result lines of a run that was killed (the last may be cut)."""
    if BEGIN not in stdout:
        return {}
    body = stdout.split(BEGIN, 1)[1]
    lines = body.split("\n")[:-1]  # whatever follows the last newline is incomplete
    values = {}
    for line in lines:
        if line.startswith(RESULT):
            key, _, value = line[len(RESULT):].partition(" ")
            values[key] = value.strip()
    return values


def parse_output(step, argv, returncode, stdout, stderr, seconds,
                  script: str = "", binary: str = "") -> RunResult:
    errors = _ERROR_LINE.findall(stderr) + _ERROR_LINE.findall(stdout)
    failed_at = _FAILED_AT.search(stderr + stdout)
    script_line = None
    if failed_at:
        where, line, text = failed_at.group(1), int(failed_at.group(2)), failed_at.group(3)
        script_line = f"line {_line_of(script, where, line, text)}: {text}"

    def fail(reason):
        return SingularFailed(step, reason, argv=argv, returncode=returncode, stdout=stdout,
                              stderr=stderr, script_line=script_line, binary=binary)

    if errors:
        raise fail(errors[0].strip())
    if returncode == -signal.SIGKILL:
        raise fail("killed by SIGKILL (by the kernel's out-of-memory killer, if the "
                   "machine or its container ran out of memory; see --memory-limit)")
    if returncode != 0:
        raise fail(f"exit status {returncode}")
    if BEGIN not in stdout or OK not in stdout:
        raise fail("the output lacks the end marker (Singular stopped early)")
    body = stdout.split(BEGIN, 1)[1].split(OK, 1)[0]
    values = values_of(step, {})
    for line in body.splitlines():
        if line.startswith(RESULT):
            key, _, value = line[len(RESULT):].partition(" ")
            values[key] = value.strip()
        elif line.strip() and not line.startswith("//"):
            raise fail(f"unexpected output line {line[:80]!r}")
    version = values.get("singular.version", "")
    return RunResult(step, values, seconds,
                     version_text(int(version)) if version.isdigit() else "")
