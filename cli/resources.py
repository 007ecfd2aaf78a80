"""Where the templates are: ``templates/`` is installed as ``mmode.templates`` beside
the code (pyproject's package-dir), so it is found as a package, not by a path
relative to this file.  Shared by every layer; imports none."""

from __future__ import annotations

import functools
import importlib.util
import os


@functools.lru_cache(maxsize=None)
def templates_folder() -> str:
    """The folder of the mmode.templates package (no import of its code: it has none)."""
    spec = importlib.util.find_spec("mmode.templates")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the package mmode.templates is not installed beside mmode")
    return list(spec.submodule_search_locations)[0]


def singular_templates() -> str:
    """The Singular scripts' templates (strict environment)."""
    return os.path.join(templates_folder(), "singular")


def report_templates() -> str:
    """The HTML report's template (autoescaped environment)."""
    return os.path.join(templates_folder(), "report")
