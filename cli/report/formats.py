"""The formatters' registry: one class per ``--format`` behind the interface in
:mod:`mmode.report.interface` (the terminal and Markdown reports in terminal.py and
markdown.py, their shared layout in text.py, HTML in html.py, JSON here).  The
formatters are imported when chosen: a JSON run does not load Jinja."""

from __future__ import annotations

import json
from enum import Enum

from mmode.model.report import Report
from mmode.report.document import to_json
from mmode.report.interface import Formatter


class JsonFormatter(Formatter):
    def format(self, report: Report) -> str:
        # ensure_ascii escapes every character outside printable ASCII (C0, DEL, C1,
        # bidi, zero-width, lone surrogates) as \uXXXX: the output cannot drive a
        # terminal, and the values stay the user's exact text once parsed.
        return json.dumps(to_json(report), indent=2, ensure_ascii=True) + "\n"


class OutputFormat(str, Enum):
    terminal = "terminal"
    json = "json"
    markdown = "markdown"
    html = "html"

    def formatter(self, stream=None, wide: bool = False, scripts_dir=None) -> Formatter:
        """The formatter for output to ``stream`` (a terminal: wrapped to it, coloured
        unless NO_COLOR); ``scripts_dir``: a --keep-scripts run folder (HTML)."""
        if self is OutputFormat.terminal:
            from mmode.report.terminal import TerminalFormatter
            return TerminalFormatter.for_stream(stream, wide)
        if self is OutputFormat.html:
            from mmode.report.html import HtmlFormatter
            return HtmlFormatter(scripts_dir)
        if self is OutputFormat.markdown:
            from mmode.report.markdown import MarkdownFormatter
            return MarkdownFormatter()
        return JsonFormatter()
