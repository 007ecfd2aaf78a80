"""A report as the JSON document mmode writes (schema in docs/report.md), and the one
reader of such a document: the stored fields (``Report.stored``) with the views
derived from them (transition graph, joint angles, numeric values, real lines,
operation modes, point images), and ``from_json``, which validates untrusted data
before it becomes a Report (re-rendering needs no Singular)."""

from __future__ import annotations

import re

from mmode.errors import BadOption
from mmode.model.report import SCHEMA_VERSION, Report
from mmode.report.derived import joint_angles, numeric_value, real_lines, transition_graph
from mmode.report.operation_modes import (operation_modes, point_images, rotation_groups,
                                          singular_configurations)


def to_json(report: Report) -> dict:
    """The JSON report: the stored fields and the views derived from them."""
    data = report.stored()
    for point, p in zip(data["singular_points"], report.singular_points):
        point["numeric_values"] = [numeric_value(z) for z in p.numeric]
        point["joint_angles"] = joint_angles(report, p)
        for c in (point["tangent_cone"] or {}).get("components", []):
            c["real_lines"] = real_lines(c, report.variables, p.field.degree, p.real)
    data["transition_graph"] = transition_graph(report)
    groups = rotation_groups(report)
    if groups or "rotations" in data["mechanism"]:
        data["mechanism"]["rotations"] = groups
    data["operation_modes"] = operation_modes(report)
    for point, images in zip(data["singular_points"], point_images(report)):
        point["images"] = images
    data["singular_configurations"] = singular_configurations(report)
    return data


def from_json(data, name: str = "the report") -> Report:
    """The Report a JSON report (``to_json``) was made from; the derived keys
    (transition_graph, numeric_values, ...) are recomputed, not read.  Anything that is
    not such a report is a BadOption naming ``name``."""
    if not isinstance(data, dict) or "schema_version" not in data or "modes" not in data:
        raise BadOption(f"{name}: not an mmode analysis report (no schema_version)")
    if data["schema_version"] != SCHEMA_VERSION:
        raise BadOption(f"{name}: schema_version {data['schema_version']!r}, this "
                        f"mmode reads version {SCHEMA_VERSION}")
    bad = _foreign_text(data)
    if bad:
        raise BadOption(f"{name}: not an mmode analysis report: {bad} holds characters "
                        "mmode never writes there")
    bad = _foreign_shape(data)
    if bad:
        raise BadOption(f"{name}: not a complete mmode analysis report ({bad}: not a "
                        "value of the shape mmode writes there)")
    try:
        report = Report.from_stored(_with_meetings(data))
        to_json(report)  # the derived keys (transition graph, angles) must compute
        return report
    except (KeyError, TypeError, ValueError, AttributeError, IndexError,
            RecursionError) as e:
        raise BadOption(f"{name}: not a complete mmode analysis report "
                        f"({type(e).__name__}: {e})") from None


_MEET = re.compile(r"modes (\d+) and (\d+) meet")


def _with_meetings(data: dict) -> dict:
    """A report written before singular-set parts carried their meetings as data: the
    pairs read off the words mmode wrote there, the only place they were."""
    parts = data.get("singular_set")
    if not isinstance(parts, list) or all(isinstance(p, dict) and "meetings" in p
                                          for p in parts):
        return data
    data = dict(data)
    data["singular_set"] = [
        {**p, "meetings": [list(pair) for pair in sorted(
            {tuple(sorted((int(a), int(b)))) for s in p.get("sources", [])
             if isinstance(s, str) for a, b in _MEET.findall(s)})]}
        if isinstance(p, dict) and "meetings" not in p else p for p in parts]
    return data


# Text a person typed into the spec: escaped by every formatter where it is printed.
_FREE_TEXT = {("mechanism", "name"), ("mechanism", "source"), ("mechanism", "description"),
              ("mechanism", "file"), ("message",), ("not_computed",), ("singular", "path")}
# What no value mmode computes contains: markup (<, &, `, |), and what would drive a
# terminal (controls, bidi and other invisible characters: str.isprintable).
_MARKUP = set("<&`|")


def _foreign_text(data, path=()) -> str | None:
    """The key path of the first string a report made by mmode could not hold (a
    crafted RESULT.json is data from anywhere), or None."""
    if isinstance(data, dict):
        for k, v in data.items():
            if not isinstance(k, str) or not k.isprintable() or _MARKUP & set(k):
                return ".".join(map(str, path + (k,)))
            found = _foreign_text(v, path + (k,))
            if found:
                return found
    elif isinstance(data, list):
        for i, v in enumerate(data):
            found = _foreign_text(v, path + (i,))
            if found:
                return found
    elif isinstance(data, str):
        keys = tuple(k for k in path if isinstance(k, str))
        if keys[:2] in _FREE_TEXT or keys[:1] in _FREE_TEXT:
            return None  # the formatters escape it
        if not data.isprintable() or _MARKUP & set(data):
            return ".".join(map(str, path))
    return None


def _foreign_shape(data: dict) -> str | None:
    """The key path of the first value that is not of the shape mmode writes: the lists
    of text every report has (a crafted one is formatted character by character
    otherwise), the points' ids, and the mode ids a point and its pairs name."""
    def texts(value, length=None):
        return isinstance(value, list) and all(isinstance(v, str) for v in value) and \
            (length is None or len(value) == length)
    variables = data.get("variables")
    if not texts(variables):
        return "variables"
    modes = data.get("modes") or []
    mode_ids = {m.get("id") for m in modes if isinstance(m, dict)}
    for k, mode in enumerate(modes):
        if not isinstance(mode, dict) or not _count(mode.get("id"), 1) \
                or not _count(mode.get("dimension"), 0):
            return f"modes.{k}"
    if len(mode_ids) != len(modes):
        return "modes (two with one id)"
    for k, mode in enumerate(data.get("modes") or []):
        if not isinstance(mode, dict) or not texts(mode.get("generators")):
            return f"modes.{k}.generators"
    sym = data.get("symmetries")
    if sym is not None and not (isinstance(sym, dict) and texts(sym.get("generators"))
                                and type(sym.get("order")) is int and sym["order"] >= 1):
        return "symmetries"
    for k, point in enumerate(data.get("singular_points") or []):
        if not isinstance(point, dict):
            return f"singular_points.{k}"
        for key in ("coordinates", "numeric"):
            if not texts(point.get(key), len(variables)):
                return f"singular_points.{k}.{key}"
        # what mmode writes: q3, q1.2 (a 300,000-character id took the HTML 25 s)
        if not isinstance(point.get("id"), str) or not _POINT_ID.fullmatch(point["id"]):
            return f"singular_points.{k}.id"
        if not _ids(point.get("modes", []), mode_ids):
            return f"singular_points.{k}.modes"
        if not _count(point.get("orbit"), 1) or not texts(point.get("sources")):
            return f"singular_points.{k}"
        if point.get("multiplicity") is not None and not _count(point["multiplicity"], 0):
            return f"singular_points.{k}.multiplicity"
        multiplicities = point.get("mode_multiplicities", {})
        if not isinstance(multiplicities, dict) or not all(
                str(key).isdigit() and int(key) in mode_ids and
                (value is None or _count(value, 0)) for key, value in multiplicities.items()):
            return f"singular_points.{k}.mode_multiplicities"
        for j, im in enumerate(point.get("intersection_multiplicities") or []):
            if not isinstance(im, dict) or not _ids(im.get("modes"), mode_ids) \
                    or len(im["modes"]) != 2:
                return f"singular_points.{k}.intersection_multiplicities.{j}.modes"
    return None


_POINT_ID = re.compile(r"q[0-9]{1,6}(\.[0-9]{1,6})?")


def _count(value, least: int) -> bool:
    """An int (not a bool) of at least ``least``."""
    return type(value) is int and value >= least


def _ids(value, known: set) -> bool:
    """A list of mode ids of this report (ints, not bools)."""
    return isinstance(value, list) and all(type(v) is int and v in known for v in value)


