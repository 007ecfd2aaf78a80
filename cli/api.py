"""The Python API: what notebooks and scripts call (the CLI is a layer over it).

    >>> import mmode
    >>> result = mmode.analyze("mechanisms/four-bar-equal-links.yaml")
    >>> result.status, [m.dimension for m in result.report.modes]
    ('ok', [1, 1, 1])
    >>> result.to_json()["transition_graph"]      # the JSON report, as a dict
    >>> result                                    # in Jupyter: the HTML report

Stability: the names in ``__all__``, their keyword arguments and the JSON report's
schema (``schema_version``) change only with a new major version; everything else
in the package is internal.  Errors are raised, never printed: every one derives from
:class:`mmode.errors.MmodeError` and carries the ``exit_code`` the CLI would give.
"""

from __future__ import annotations

import os
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from mmode.errors import (EXIT_BAD_INPUT, EXIT_INCOMPLETE, EXIT_LIMIT, EXIT_OK, EXIT_SINGULAR,
                          BadOption)
from mmode.model.report import Report

__all__ = ["Analysis", "analyze", "load", "EXIT_STATUS_OF"]

# A report's status -> the exit status the CLI gives for it.
EXIT_STATUS_OF = {"ok": EXIT_OK, "failed": EXIT_SINGULAR, "timeout": EXIT_LIMIT,
                  "out-of-memory": EXIT_LIMIT, "incomplete": EXIT_INCOMPLETE,
                  "bad-input": EXIT_BAD_INPUT}


@dataclass(frozen=True)
class Analysis:
    """The result of :func:`analyze`: the report (``report``, plain data) and its
    renderings.  ``complete`` is True only for status ``ok``: nothing under
    ``not_computed`` and every printed value proven."""

    report: Report

    @property
    def status(self) -> str:
        return self.report.status

    @property
    def complete(self) -> bool:
        return self.report.status == "ok"

    @property
    def exit_status(self) -> int:
        return EXIT_STATUS_OF.get(self.report.status, EXIT_SINGULAR)

    def to_json(self) -> dict:
        """The JSON report (the schema of docs/report.md) as Python data."""
        from mmode.report.document import to_json
        return to_json(self.report)

    def text(self, width: int | None = None) -> str:
        """The terminal report as plain text, wrapped to ``width`` (None: not wrapped)."""
        from mmode.report.terminal import TerminalFormatter
        return TerminalFormatter(width=width).format(self.report)

    def markdown(self) -> str:
        from mmode.report.markdown import MarkdownFormatter
        return MarkdownFormatter().format(self.report)

    def html(self) -> str:
        """The whole HTML page (pictures included where matplotlib is installed)."""
        from mmode.report.html import HtmlFormatter
        return HtmlFormatter().format(self.report)

    def _repr_html_(self) -> str:
        # Jupyter shows the page's body, with the page's own styles before it.
        import re
        page = self.html()
        body = re.search(r"<body[^>]*>(.*)</body>", page, re.S)
        if body is None:
            return page
        styles = "".join(re.findall(r"<style[^>]*>.*?</style>", page, re.S))
        return styles + body.group(1)

    def __repr__(self) -> str:
        r = self.report
        return (f"<mmode.Analysis {r.mechanism.get('name')!r}: {r.status}, "
                f"{len(r.modes)} modes, {len(r.singular_points)} singular points>")


def analyze(spec, *, timeout: float | None = 300.0, max_time: float | None = None,
            memory_limit: int | None = None, decomposition: str = "auto",
            multiplicity: str = "auto", singular: str | None = None,
            cores: int | None = None, keep_scripts: str | os.PathLike | None = None,
            pictures: bool = False) -> Analysis:
    """Analyse a mechanism: ``spec`` is a spec file's path, a spec's YAML text, or
    the spec as a mapping (what ``yaml.safe_load`` gives).  The keywords are the
    options of ``mmode analyze`` (docs/cli.md): ``timeout`` seconds per Singular run,
    ``max_time`` seconds in all (each at least 0.1; None or inf: no limit), ``memory_limit`` bytes per Singular process,
    ``singular`` the binary, ``cores`` the Singular processes at once (it changes
    the speed, never the report), ``keep_scripts`` a folder for every generated
    script and its output, ``pictures`` sample the real modes for the figures.

    A bad spec raises :class:`mmode.errors.SpecError` (all its problems); no Singular
    raises :class:`mmode.errors.SingularNotFound`; a failed or limited run is not an
    exception: the report says what finished (``status``)."""
    from mmode.pipeline.analysis import Options, analyze as run_stages
    from mmode.singular import Launch, Runner, WarmStarts, cpu_count, find_singular
    from mmode.singular.limits import NO_LIMIT_SECONDS

    started = time.monotonic()
    timeout = _limit("timeout", timeout, NO_LIMIT_SECONDS)
    max_time = _limit("max_time", max_time, None)
    mechanism = load(spec)
    binary = find_singular(singular)
    cores = cpu_count(cores)
    keep_dir = Path(keep_scripts) if keep_scripts is not None else None
    if keep_dir is not None:
        keep_dir.mkdir(parents=True, exist_ok=True)
    warm = WarmStarts(binary, cores, memory_limit=memory_limit)
    try:
        runner = Runner.live(Launch(memory_limit=memory_limit, warm=warm,
                                    deadline=None if max_time is None else started + max_time))
        options = Options(singular=binary, algorithm=decomposition, timeout=timeout,
                          keep_dir=keep_dir, multiplicity=multiplicity, pictures=pictures,
                          cores=cores, runner=runner)
        return Analysis(run_stages(mechanism, options))
    finally:
        # Each run ends its own processes however it ends (children.end_run); the warm
        # ones end here. Not kill_all: another analysis in this process (a thread of a
        # notebook) keeps its Singulars.
        warm.close()


def load(spec):
    """The parsed, validated spec (a Mechanism) of a path, YAML text or mapping."""
    from mmode.spec.reader import load_spec, parse_spec_text
    if isinstance(spec, Mapping):
        import yaml
        return parse_spec_text(yaml.safe_dump(dict(spec), sort_keys=False), "<mapping>")
    if isinstance(spec, os.PathLike) or (isinstance(spec, str) and "\n" not in spec):
        return load_spec(spec)
    if isinstance(spec, str):
        return parse_spec_text(spec, "<text>")
    raise BadOption(f"spec: a path, YAML text or a mapping, not {type(spec).__name__}")


def _limit(name: str, value, unlimited):
    """The CLI's reading of a time limit (mmode.singular.limits), a BadOption if bad."""
    from mmode.singular.limits import time_limit
    try:
        return time_limit(value, unlimited)
    except ValueError as e:
        raise BadOption(f"{name}: {e}") from None
