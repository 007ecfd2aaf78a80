"""The ``mmode`` command's entry point, kept free of imports: Ctrl-C while click and
the rest load, or after a report was written, exits 130 with one line instead of a
traceback, click's 'Aborted!' (exit 1) or a bare death by SIGINT."""

import signal
import sys


def main() -> None:
    from mmode.singular import children
    children.REAP_ORPHANS = True  # the command owns its process: orphans are its to end
    try:
        from mmode.cli import main as run
        run()
    except KeyboardInterrupt:
        _interrupted()
    except RuntimeError as e:
        # Python 3.11 wraps a Ctrl-C that lands while a class is being created
        if not isinstance(e.__cause__, KeyboardInterrupt):
            raise
        _interrupted()
    except SystemExit:
        _ignore_interrupts()
        raise
    _ignore_interrupts()


def _interrupted() -> None:
    _ignore_interrupts()
    sys.stderr.write("mmode: interrupted\n")
    sys.exit(130)


def _ignore_interrupts() -> None:
    # The exit status is decided: a Ctrl-C while Python shuts down (joining threads,
    # cleaning temporary folders) must not turn it into a death by SIGINT.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
