"""Time limits as data: one reading of a limit for the CLI and the Python API."""

from __future__ import annotations

import math

# "No limit" inside: a finite number every OS wait and rlimit takes (inf, and even
# 2^31 s, overflowed the rlimit and poll arithmetic).
NO_LIMIT_SECONDS = 1e6
NO_LIMIT_WORDS = ("inf", "infinity", "none")
SHORTEST = 0.1


def time_limit(value, unlimited):
    """A limit in seconds: a finite number >= SHORTEST (one of NO_LIMIT_SECONDS or more
    is no limit), or inf/infinity/none/None for no limit, which is ``unlimited``.
    Anything else (nan, negative, 1e400, text, a bool) raises ValueError saying why."""
    if value is None:
        return unlimited
    if isinstance(value, bool):
        raise ValueError(f"{value!r} is not a number of seconds (nor inf or none)")
    if isinstance(value, (int, float)):
        try:
            seconds = float(value)  # an int past the floats (10**400) is no number of seconds
        except OverflowError:
            raise ValueError(f"{value!r} is not a finite number of seconds >= {SHORTEST} "
                             "(nor inf or none)") from None
        if seconds == math.inf:
            return unlimited
    else:
        text = str(value).strip()
        if text.lower() in NO_LIMIT_WORDS:
            return unlimited
        try:
            if "_" in text:  # Python's 1_000, not a number a person writes
                raise ValueError
            seconds = float(text)
        except ValueError:
            raise ValueError(f"{value!r} is not a number of seconds (nor inf or none)") from None
    if not math.isfinite(seconds) or seconds < SHORTEST:
        raise ValueError(f"{value!r} is not a finite number of seconds >= {SHORTEST} "
                         "(nor inf or none)")
    return unlimited if seconds >= NO_LIMIT_SECONDS else float(seconds)
