"""The ``mmode`` command's entry point, kept free of imports: Ctrl-C while click and
the rest load, or after a report was written, exits 130 with one line instead of a
traceback, click's 'Aborted!' (exit 1) or a bare death by SIGINT."""

import sys


def main() -> None:
    try:
        from .cli import main as run
        run()
    except KeyboardInterrupt:
        sys.stderr.write("mmode: interrupted\n")
        sys.exit(130)
