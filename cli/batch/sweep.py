"""Parameter sweeps: ``mmode sweep SPEC``, the design loop of tuning a mechanism until
its c-space changes (two modes appear, meet, or meet tangentially).

A sweep spec is a spec whose ``parameters`` give lists (``l2: [1/2, 1, 2]``) or exact
ranges (``l2: {from: 1/2, to: 2, step: 1/4}``) besides single values; the grid is
every combination.  Each combination is written out as an ordinary spec (single
values) and the batch machinery analyses them (jobs, limits, the cache).  Values
are exact rationals throughout: no float ever decides where the c-space changes.
"""

from __future__ import annotations

import itertools
import textwrap
import json
import re
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import yaml

from mmode.batch.run import BatchOptions, SpecResult, run_batch, summary_of
from mmode.errors import BadOption, SpecError
from mmode.algebra.polynomials import fraction_text
from mmode.report.escaping import printable

MAX_COMBINATIONS = 400
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,31}$")
_RATIONAL = re.compile(r"^-?[0-9]{1,30}(/[0-9]{1,30}|\.[0-9]{1,30})?$")


@dataclass(frozen=True)
class Axis:
    """One swept parameter and its values, in order."""

    name: str
    values: tuple[Fraction, ...]


@dataclass
class SweepPoint:
    """One combination of the grid and its analysis."""

    values: dict[str, Fraction]
    result: SpecResult
    special: bool = False

    def signature(self):
        """What makes two c-spaces alike here: modes and their DOF, singular points,
        intersection multiplicities and which meetings are tangential."""
        report = self.result.report
        if report is None or self.result.status != "ok":
            return None
        ims = sorted((i.get("value"), bool(i.get("tangential")))
                     for p in report["singular_points"] if p.get("generic_point_of") is None
                     for i in p.get("intersection_multiplicities") or [])
        facts = summary_of(report)
        return (tuple(facts["dof"]), facts["singular_points"], tuple(ims))


_text = fraction_text  # parameter values as the spec writes them: 5/4, -3


def _rational(node, filename: str, key: str) -> Fraction:
    from mmode.spec.reader import place
    text = str(node.value).strip() if isinstance(node, yaml.ScalarNode) else ""
    if not _RATIONAL.match(text):
        raise SpecError([f"{place(filename, node)}: {key}: {text!r} is not an exact rational "
                         "(write 1/2, -3, 5/4 or 0.25)"])
    return Fraction(text)


def load_sweep(path: Path) -> tuple[dict, list[Axis]]:
    """The spec as plain data (its swept parameters left out) and the axes."""
    from mmode.spec.reader import compose_spec, key_problems, place, plain_data, read_spec_text
    filename = str(path)
    root = compose_spec(read_spec_text(path), filename)
    problems = key_problems(root, filename)  # as analyze's reader says them
    if problems:
        raise SpecError(problems)
    document = plain_data(root)
    if not isinstance(root, yaml.MappingNode) or not isinstance(document, dict):
        raise SpecError([f"{filename}:1:1: (top level): a spec is a mapping"])
    params = next((v for k, v in root.value if k.value == "parameters"), None)
    axes = []
    if isinstance(params, yaml.MappingNode):
        for knode, vnode in params.value:
            key = f"parameters.{knode.value}"
            if isinstance(vnode, yaml.SequenceNode):
                values = tuple(_rational(n, filename, f"{key}[{i}]")
                               for i, n in enumerate(vnode.value))
                if not values:
                    raise SpecError([f"{place(filename, vnode)}: {key}: an empty list"])
            elif isinstance(vnode, yaml.MappingNode):
                values = _range(vnode, filename, key)
            else:
                continue
            if not _NAME.match(str(knode.value)):
                raise SpecError([f"{place(filename, knode)}: {key}: not a valid name (a "
                                 "letter, then letters, digits or _)"])
            # one value once, however written (1/2 and 0.5 are one point of the grid)
            axes.append(Axis(str(knode.value), tuple(dict.fromkeys(values))))
    if not axes:
        raise SpecError([f"{filename}:1:1: parameters: nothing to sweep (give a parameter a "
                         "list, [1/2, 1], or a range, {from: 1/2, to: 2, step: 1/4})"])
    count = 1
    for axis in axes:
        count *= len(axis.values)
    if count > MAX_COMBINATIONS:
        raise SpecError([f"{place(filename, params)}: parameters: {count} combinations, more "
                         f"than {MAX_COMBINATIONS}"])
    return document, axes


def _range(node, filename: str, key: str) -> tuple[Fraction, ...]:
    from mmode.spec.reader import place
    fields = {k.value: v for k, v in node.value}
    unknown = set(fields) - {"from", "to", "step"}
    missing = {"from", "to", "step"} - set(fields)
    if not unknown and missing == {"step"}:  # issue 25: the open interval of mmode design
        raise SpecError([f"{place(filename, node)}: {key}: {{from, to}} without a step is "
                         "a design range, not a grid: run 'mmode design' on this spec"])
    if unknown or missing:
        raise SpecError([f"{place(filename, node)}: {key}: a range has exactly the keys from, "
                         "to and step"])
    start, stop, step = (_rational(fields[k], filename, f"{key}.{k}")
                         for k in ("from", "to", "step"))
    if step <= 0 or stop < start:
        raise SpecError([f"{place(filename, node)}: {key}: a range needs step > 0 and "
                         "from <= to"])
    if (stop - start) / step >= MAX_COMBINATIONS:
        raise SpecError([f"{place(filename, node)}: {key}: more than {MAX_COMBINATIONS} values"])
    values, value = [], start
    while value <= stop:
        values.append(value)
        value += step
    return tuple(values)


def grid(axes: list[Axis]) -> list[dict[str, Fraction]]:
    return [dict(zip((a.name for a in axes), combo))
            for combo in itertools.product(*(a.values for a in axes))]


def write_specs(document: dict, axes: list[Axis], folder: Path, stem: str) -> list[tuple]:
    """One ordinary spec per combination, in folder: [(values, path)]."""
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for values in grid(axes):
        spec = dict(document)
        spec["parameters"] = dict(document.get("parameters") or {})
        spec["parameters"].update({k: _text(v) for k, v in values.items()})
        label = ", ".join(f"{k} = {_text(v)}" for k, v in values.items())
        spec["name"] = f"{document.get('name', stem)} ({label})"
        spec.pop("expected", None)  # the published facts hold at one value, not all
        suffix = "_".join(f"{k}={_text(v).replace('/', '|')}" for k, v in values.items())
        path = folder / f"{stem}--{re.sub(r'[^A-Za-z0-9_=.|-]', '_', suffix).replace('|', 'over')}.yaml"
        path.write_text(yaml.safe_dump(spec, sort_keys=False, allow_unicode=True))
        out.append((values, path))
    return out


def mark_special(points: list[SweepPoint], axes: list[Axis]) -> None:
    """A value is special where the c-space differs from the one seen at most values
    of the sweep (the generic one): modes, DOF, singular points or multiplicities."""
    signatures = [p.signature() for p in points]
    known = [s for s in signatures if s is not None]
    if not known:
        return
    generic = max(set(known), key=known.count)
    for point, signature in zip(points, signatures):
        point.special = signature is not None and signature != generic


def run_sweep(path: Path, options: BatchOptions, work: Path,
              on_result=lambda result, done, total: None,
              run=run_batch) -> tuple[list[Axis], list[SweepPoint]]:
    """Analyse every combination (``run``: run_batch or its Dask twin); return the
    axes and the points in grid order."""
    document, axes = load_sweep(path)
    specs = write_specs(document, axes, work, Path(path).stem)
    results = run([p for _, p in specs], options, on_result)
    points = [SweepPoint(values, result) for (values, _), result in zip(specs, results)]
    mark_special(points, axes)
    return axes, points


def sweep_table(axes: list[Axis], points: list[SweepPoint]) -> str:
    """One row per combination; special values marked with '*'."""
    head = [printable(a.name) for a in axes] + ["modes", "DOF", "singular points", "i_q (tangential)",
                                     "status", ""]
    rows = [head]
    for p in points:
        facts = summary_of(p.result.report) if p.result.report else None
        signature = p.signature()
        ims = ", ".join(f"{v}{' t' if t else ''}" for v, t in signature[2]) if signature else "-"
        rows.append([_text(p.values[a.name]) for a in axes] + (
            [str(facts["modes"]), ",".join(map(str, facts["dof"])) or "-",
             str(facts["singular_points"]), ims or "-"] if facts else ["-"] * 4) +
            [p.result.status, "* special" if p.special else ""])
    widths = [max(len(r[k]) for r in rows) for k in range(len(head))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths).rstrip())
    special = [p for p in points if p.special]
    from mmode.batch.output import problems
    notes = problems([p.result for p in points])
    lines += [""] + notes if notes else []
    lines.append("")
    lines.append(f"{len(special)} special of {len(points)}: the c-space differs there from "
                 "the one at most values" if special else
                 f"no special value among {len(points)}: the c-space looks alike at all")
    return "\n".join(lines) + "\n"


def sweep_json(axes: list[Axis], points: list[SweepPoint]) -> str:
    return json.dumps({"schema_version": 1,
                       "axes": [{"name": a.name, "values": [_text(v) for v in a.values]}
                                for a in axes],
                       "points": [{"values": {k: _text(v) for k, v in p.values.items()},
                                   "special": p.special, **p.result.to_json()}
                                  for p in points]}, indent=2, ensure_ascii=True) + "\n"


def plot(axes: list[Axis], points: list[SweepPoint], target: Path) -> None:
    """Number of modes, singular points and tangential meetings against the first
    swept parameter (one line per value of a second one, if any); special values
    marked.  PNG or SVG by target's suffix."""
    try:
        import matplotlib
    except ImportError:
        raise BadOption("--plot needs matplotlib: pip install 'mmode[plot]'") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    first = axes[0]
    others = grid(axes[1:]) if len(axes) > 1 else [{}]
    fig, panels = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    series = (("modes", lambda f: f["modes"]), ("isolated singular points",
                                                 lambda f: f["singular_points"]),
              ("tangential meetings", lambda f: f["tangential_meetings"]))
    for fixed in others:
        chosen = [p for p in points if all(p.values[k] == v for k, v in fixed.items())]
        xs = [float(p.values[first.name]) for p in chosen]
        label = ", ".join(f"{k} = {_text(v)}" for k, v in fixed.items()) or None
        for panel, (title, get) in zip(panels, series):
            ys = [get(summary_of(p.result.report)) if p.result.report else float("nan")
                  for p in chosen]
            # markers at the computed values only: between them nothing is known
            panel.plot(xs, ys, marker="o", linestyle=":", linewidth=0.8, label=label)
            for p, x, y in zip(chosen, xs, ys):
                if p.special:
                    panel.plot([x], [y], marker="*", markersize=14, color="crimson",
                               zorder=5)
            panel.set_ylabel(title)
            panel.yaxis.set_major_locator(MaxNLocator(integer=True))
            panel.set_ylim(-0.4, max([1] + [y for y in ys if y == y]) + 0.4)
            panel.grid(True, alpha=0.3)
    for p in points:
        if p.special:
            for panel in panels:
                panel.axvline(float(p.values[first.name]), color="crimson", alpha=0.25)
    panels[-1].set_xlabel(first.name)
    if len(others) > 1:
        panels[0].legend(fontsize="small")
    name = points[0].result.name.rsplit(" (", 1)[0] if points else ""
    fig.suptitle(textwrap.fill(f"{name}: sweep of {first.name} (special values starred)",
                               70), fontsize="medium")
    fig.tight_layout()
    target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target)
    plt.close(fig)
