"""Running mmode the way the CLI does and reading its JSON report."""

import copy
import io
import json
from functools import lru_cache

from mmode.cli import run_analyze


def analyze_json(spec, partial_ok=False, **options):
    """The JSON report; the same analysis asked for twice runs once (it is exact)."""
    if "keep_scripts" in options:
        return _analyze(str(spec), partial_ok, tuple(sorted(options.items())))
    return copy.deepcopy(_cached(str(spec), partial_ok, tuple(sorted(options.items()))))


def _analyze(spec, partial_ok, options):
    out = io.StringIO()
    status = run_analyze(spec, output_format="json", out=out, **dict(options))
    assert status == 0 or (partial_ok and status == 4), f"mmode exited {status}"
    return json.loads(out.getvalue())


_cached = lru_cache(maxsize=None)(_analyze)


def run_folder(keep):
    """The one folder a run made under --keep-scripts DIR (each run has its own)."""
    (folder,) = [p for p in keep.iterdir() if p.is_dir()]
    return folder


# -- Children with the signal dispositions a test needs --------------------------------
#
# An ignored signal stays ignored across fork and exec: under `nohup` SIGHUP is ignored,
# in a shell's background job SIGINT is, and service managers and CI runners may start
# processes with other dispositions still.  mmode keeps an ignored SIGHUP or SIGTERM
# ignored (that is what nohup asks for), so a test that sends one of these signals and
# expects mmode to stop must give the child the default dispositions itself, whatever
# its own runner inherited.

STOP_SIGNALS = ("SIGINT", "SIGTERM", "SIGHUP")


def default_dispositions(*ignored: str):
    """A ``preexec_fn``: SIGINT, SIGTERM and SIGHUP to their default actions in the child
    (then those named in ``ignored`` to SIG_IGN, to start a child as nohup would)."""
    import signal

    def preexec():
        for name in STOP_SIGNALS:
            signal.signal(getattr(signal, name), signal.SIG_DFL)
        for name in ignored:
            signal.signal(getattr(signal, name), signal.SIG_IGN)
    return preexec


def start_mmode(*args, ignored=(), **popen):
    """``python -m mmode ARGS`` with text pipes and the default dispositions of
    :func:`default_dispositions` (but ``ignored``)."""
    import subprocess
    import sys
    return subprocess.Popen([sys.executable, "-m", "mmode", *map(str, args)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_dispositions(*ignored), **popen)


def ignored_signals(pid) -> set[str]:
    """The names of the stop signals process ``pid`` ignores (its SigIgn mask)."""
    import signal
    with open(f"/proc/{pid}/status") as f:
        mask = int(next(line for line in f if line.startswith("SigIgn:")).split()[1], 16)
    return {name for name in STOP_SIGNALS if mask >> (getattr(signal, name) - 1) & 1}
