"""The context each Singular script template expects, declared as TypedDicts and
checked when a script is rendered (render.render_script): a misspelt, missing or
extra key, or a value of the wrong kind, is a bug in mmode and fails at once, before
Singular runs, instead of a Jinja error deep in a template or a key a template
silently ignores.  What each key means is in render.py's docstring.

Checked: every key is declared, every required key is present (and the optional
ones a template needs once another key is non-empty, NEEDED_WITH), and each value's
outer type (str, int, bool, list, dict, or None where allowed); a ``list[str]``'s
items are strings too (what reaches a script is text mmode generated).
"""

from __future__ import annotations

import types
import typing
from typing import TypedDict


class _Every(TypedDict):
    step: str
    mmode_version: str
    rerun: str
    names: list[str]


class _DecomposeRequired(_Every):
    equations: list[str]
    algorithm: str
    sub_algorithm: str
    split: dict | None


class DecomposeContext(_DecomposeRequired, total=False):
    slocus: str  # the singular-locus route forced ("auto" where not given; tests)


class _PointsRequired(_Every):
    primes: list
    sections: list
    mode_sections: list
    candidates: list[str]


class PointsContext(_PointsRequired, total=False):
    modes: list
    others: list
    other_parts: list
    small_forms: list[str] | None


class RealPointsContext(_Every):
    modes: list
    candidates: list[str]


class _LocalRequired(_Every):
    radical: list[str]
    modes: list
    mode_dims: list
    pairs: list
    points: list
    equations: list[str]
    input_radical: bool
    form: dict


class LocalContext(_LocalRequired, total=False):
    emit_gens: bool


class OrbitsContext(_Every):
    modes: list
    parts: list
    orbits: list
    signs: list


class MobilityContext(_Every):
    equations: list[str]
    radical: list[str]
    points: list


class SymmetriesContext(_Every):
    equations: list[str]
    candidates: list


class SampleContext(_Every):
    modes: list
    sections: list
    candidates: list[str]


class DesignContext(_Every):
    equations: list[str]  # in names; the last name is the design parameter


CONTEXTS: dict[str, type] = {
    "decompose.sing.j2": DecomposeContext,
    "points.sing.j2": PointsContext,
    "realpoints.sing.j2": RealPointsContext,
    "local.sing.j2": LocalContext,
    "orbits.sing.j2": OrbitsContext,
    "sample.sing.j2": SampleContext,
    "design.sing.j2": DesignContext,
    "mobility.sing.j2": MobilityContext,
    "symmetries.sing.j2": SymmetriesContext,
}


# Optional keys a template needs once another key is non-empty: points.sing.j2 takes
# the sections' modes and other primes only where there are sections (real.py's mode
# sections alone pass none).
NEEDED_WITH: dict[str, dict[str, tuple[str, ...]]] = {
    "points.sing.j2": {"sections": ("modes", "others", "other_parts")},
}


def check_context(template: str, context: dict) -> None:
    """Raise TypeError where ``context`` is not what ``template`` declares."""
    declared = CONTEXTS.get(template)
    if declared is None:
        raise TypeError(f"{template}: no declared context (template_contexts.CONTEXTS)")
    hints = typing.get_type_hints(declared)
    problems = [f"unknown key {k!r}" for k in context if k not in hints]
    problems += [f"missing key {k!r}" for k in sorted(declared.__required_keys__)
                 if k not in context]
    problems += [f"missing key {k!r} (needed with {given!r})"
                 for given, keys in NEEDED_WITH.get(template, {}).items()
                 if context.get(given) for k in keys if k not in context]
    problems += [f"{k!r} is {type(v).__name__}, not {_name(hints[k])}"
                 for k, v in context.items() if k in hints and not _fits(v, hints[k])]
    if problems:
        raise TypeError(f"{template}: " + "; ".join(problems))


def _options(hint) -> tuple:
    if isinstance(hint, types.UnionType) or typing.get_origin(hint) is typing.Union:
        return typing.get_args(hint)
    return (hint,)


def _fits(value, hint) -> bool:
    for option in _options(hint):
        if option is type(None):
            if value is None:
                return True
            continue
        outer = typing.get_origin(option) or option
        if outer is int and isinstance(value, bool):
            continue  # a flag where a number is meant
        if not isinstance(value, outer):
            continue
        if outer is list and typing.get_args(option) == (str,):
            if not all(isinstance(item, str) for item in value):
                continue
        return True
    return False


def _name(hint) -> str:
    return " or ".join("None" if o is type(None) else getattr(o, "__name__", str(o))
                       if typing.get_origin(o) is None else str(o) for o in _options(hint))
