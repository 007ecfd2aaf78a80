"""The formatter interface: every ``--format`` is a Formatter (the registry is
:mod:`mmode.report.formats`)."""

from __future__ import annotations

from mmode.model.report import Report


class Formatter:
    """Turns a Report into the text written to stdout."""

    def format(self, report: Report) -> str:  # pragma: no cover - interface
        raise NotImplementedError
