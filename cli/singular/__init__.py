"""The engine that drives Singular, in three parts (Sage's interface is the model):
:mod:`.discovery` finds the binary, :mod:`.process` runs it (raw output, with the
limits, deadline and warm starts of a :class:`Launch`), :mod:`.dialect` speaks its
output; :mod:`.runner` is the seam stages run it through (live, reading the raw
output in the dialect, or a replay of recorded output).  Stages import from here."""

from mmode.singular.dialect import PRELUDE, MissingResult, RunResult, Values, values_of
from mmode.singular.discovery import Singular, cpu_count, find_singular, version_text
from mmode.singular.process import Cancelled, Completed, Launch, WarmStarts, command, run_singular
from mmode.singular.runner import LIVE, Replay, Runner

__all__ = ["LIVE", "PRELUDE", "Cancelled", "Completed", "Launch", "Replay", "Runner",
           "MissingResult", "RunResult", "Singular", "Values", "WarmStarts", "command",
           "cpu_count", "find_singular", "run_singular", "values_of", "version_text"]
