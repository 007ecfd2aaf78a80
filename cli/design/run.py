"""``mmode design SPEC`` for one parameter: the special values (values.py, by the
Singular step of discriminant.py), an analysis at each rational special value and at
one rational inside each open interval between them (the batch machinery: jobs, the
cache, the limits, Dask), the table of what changes, the tangential summary and the
JSON of docs/design.md."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from mmode.algebra.polynomials import fraction_text
from mmode.batch.run import BatchOptions, SpecResult, run_batch, summary_of
from mmode.batch.sweep import Axis, write_specs
from mmode.design.discriminant import Discriminant, compute
from mmode.design.reading import DesignSpec, load_design
from mmode.design.values import SpecialValue, reason_text, samples, special_values
from mmode.report.escaping import printable

SCHEMA_VERSION = 1
NOT_COMPUTED = ("not computed: the value is irrational (the analysis over Q(a) at an "
                "irrational parameter value is not implemented yet)")


@dataclass
class Row:
    """A special value (``special`` set) or an open interval with its sample."""

    special: SpecialValue | None = None
    left: object = None  # for an interval: its ends (SpecialValue or Fraction)
    right: object = None
    sample: Fraction | None = None
    result: SpecResult | None = None
    what_changes: str = ""

    @property
    def value(self) -> Fraction | None:
        """The rational analysed here, if any."""
        if self.special is not None:
            return self.special.value
        return self.sample


@dataclass
class Design:
    spec: DesignSpec
    discriminant: Discriminant
    rows: list[Row]
    ends: list[Fraction] = field(default_factory=list)

    @property
    def results(self) -> list[SpecResult]:
        return [r.result for r in self.rows if r.result is not None]

    @property
    def not_computed(self) -> list[str]:
        """What the design did not reach: special values not analysed (irrational),
        modes or meetings singular for every value, whose own values are not computed.
        Anything here makes the design incomplete (exit status 6), never ok."""
        name = self.spec.parameter
        out = [f"the analysis at {name} = {row.special.text()} (irrational)"
               for row in self.rows if row.special is not None and not row.special.rational]
        out += [f"the special values of {_open_words(label)}, singular for every value of "
                f"{name}" for label in self.discriminant.open]
        # an analysis that did not end ok (a limit, a failed step, incomplete) is part of
        # the design not done either
        out += [f"the analysis at {row_label(self, row)} (status {row.result.status})"
                for row in self.rows
                if row.result is not None and row.result.status != "ok"]
        return out


def _open_words(label: str) -> str:
    """'mode.1' -> 'generic mode 1', 'pair.1.2' -> 'the meeting of generic modes 1 and 2'."""
    parts = label.split(".")
    if parts[0] == "mode" and len(parts) == 2:
        return f"generic mode {parts[1]}"
    if parts[0] == "pair" and len(parts) == 3:
        return f"the meeting of generic modes {parts[1]} and {parts[2]}"
    return label


def facts(result: SpecResult | None) -> dict | None:
    """What a row shows of an analysis: modes, DOF, singular points, the meetings
    (modes, i, tangential, how many points), the real motions."""
    if result is None or result.report is None:
        return None
    report = result.report
    out = dict(summary_of(report))
    meetings = []
    for p in report.get("singular_points", []):
        if p.get("generic_point_of") is not None:
            continue
        for i in p.get("intersection_multiplicities") or []:  # an entry is one point
            meetings.append({"point": p.get("id"), "modes": list(i.get("modes") or []),
                             "value": i.get("value"), "tangential": bool(i.get("tangential")),
                             "points": 1})
    out["meetings"] = meetings
    out["real_motions"] = sum(bool(m.get("real_motion")) for m in report.get("modes", []))
    out["real_singular_points"] = sum(bool(p.get("real")) for p in report.get("singular_points", [])
                                      if p.get("generic_point_of") is None)
    out["status"] = result.status
    return out


def _meetings_text(f: dict) -> str:
    if not f["meetings"]:
        return "-"
    groups: dict = {}
    for m in f["meetings"]:
        key = (m["value"], m["tangential"])
        groups[key] = groups.get(key, 0) + m["points"]
    return ", ".join(f"{n} x i={v}{' tangential' if t else ''}"
                     for (v, t), n in sorted(groups.items(), key=lambda kv: str(kv[0])))


def _signature(f: dict | None):
    if f is None:
        return None
    return (f["modes"], tuple(f["dof"]), f["singular_points"], f["real_motions"],
            f["real_singular_points"], _meetings_text(f))


def _compare(here: dict, sides: list[dict]) -> list[str]:
    """In words, how here differs from the intervals either side."""
    said = []
    checks = (("modes", "mode", lambda f: f["modes"]),
              ("singular points", "singular point", lambda f: f["singular_points"]),
              ("real motions", "real motion", lambda f: f["real_motions"]),
              ("real singular points", "real singular point", lambda f: f["real_singular_points"]))
    for plural, single, get in checks:
        mine = get(here)
        theirs = sorted({get(s) for s in sides})
        if theirs and theirs != [mine]:
            said.append(f"{mine} {single if mine == 1 else plural} "
                        f"({' and '.join(map(str, theirs))} either side)")
    dof = ",".join(map(str, here["dof"])) or "-"
    if any(s["dof"] != here["dof"] for s in sides):
        said.append(f"mode DOF {dof}")
    tangential = sum(m["tangential"] for m in here["meetings"])
    if tangential and any(not any(m["tangential"] for m in s["meetings"]) for s in sides):
        said.append(f"{tangential} tangential meeting{'s' if tangential > 1 else ''} (i >= 2)")
    return said


def describe(rows: list[Row]) -> None:
    """Each special value's what_changes: the algebra's reasons and, where the
    analyses were made, how the c-space differs from the intervals either side."""
    for k, row in enumerate(rows):
        if row.special is None:
            continue
        reasons = "; ".join(reason_text(r) for r in row.special.reasons)
        sides = [facts(rows[j].result) for j in (k - 1, k + 1) if 0 <= j < len(rows)]
        sides = [s for s in sides if s is not None]
        here = facts(row.result)
        if here is None:
            seen = ("not analysed here" if row.special.rational else
                    "the analysis at this irrational value is not computed")
        else:
            said = _compare(here, sides)
            seen = (", ".join(said) if said else
                    "the analyses show no change in modes, DOF, singular points or meetings "
                    "(a finer change, or a candidate the algebra could not rule out)")
        row.what_changes = f"{reasons}. {seen[0].upper()}{seen[1:]}"


def run_design(path: Path, batch: BatchOptions, engine, work: Path,
               on_result=lambda result, done, total: None, run=run_batch,
               spec: DesignSpec | None = None) -> Design:
    """The whole design run; ``engine``: the stages' Options of the Singular step."""
    spec = spec or load_design(path)
    discriminant = compute(spec, engine)
    values, ends = special_values(discriminant.factors, spec.low, spec.high)
    rows: list[Row] = []
    for left, right, sample in samples(values, spec.low, spec.high):
        if isinstance(left, SpecialValue):
            rows.append(Row(special=left))
        rows.append(Row(left=left, right=right, sample=sample))
    wanted = [r.value for r in rows if r.value is not None]
    specs = write_specs(spec.document, [Axis(spec.parameter, tuple(wanted))], work,
                        Path(path).stem)
    results = run([p for _, p in specs], batch, on_result)
    by_value = {values_[spec.parameter]: result
                for (values_, _), result in zip(specs, results)}
    for row in rows:
        if row.value is not None:
            row.result = by_value.get(row.value)
    describe(rows)
    return Design(spec, discriminant, rows, ends)


def _end_text(end) -> str:
    return fraction_text(end) if isinstance(end, Fraction) else end.text()


def row_label(design: Design, row: Row) -> str:
    name = design.spec.parameter
    if row.special is not None:
        return f"{name} = {row.special.text()}"
    return f"{_end_text(row.left)} < {name} < {_end_text(row.right)}"


def tangential_line(design: Design, label=lambda text: text) -> str:
    """The one line of part 3: where two modes meet tangentially (i >= 2); ``label``
    writes a value or an interval (a code span in Markdown)."""
    where = []
    for row in design.rows:
        f = facts(row.result)
        if f and any(m["tangential"] for m in f["meetings"]):
            where.append(label(row_label(design, row)) if row.special is not None
                         else f"all of {label(row_label(design, row))}")
    unknown = [label(row_label(design, r)) for r in design.rows
               if r.result is None or r.result.status != "ok"]
    if where:
        line = "Smooth transitions: two modes meet tangentially (i >= 2) at " + \
               "; ".join(where)
    else:
        line = "Smooth transitions: no tangential meeting (i >= 2) at any value analysed"
    if unknown:
        line += f" (not known at {'; '.join(unknown)})"
    return line


def row_columns(row: Row) -> list[str]:
    """A row's columns after its label: modes, DOF, singular points, real motions,
    meetings (i), status."""
    f = facts(row.result)
    if f is None:
        status = ("irrational: not computed" if row.special is not None and
                  not row.special.rational else (row.result.status if row.result else "-"))
        return ["-", "-", "-", "-", "-", status]
    return [str(f["modes"]), ",".join(map(str, f["dof"])) or "-", str(f["singular_points"]),
            str(f["real_motions"]), _meetings_text(f), f["status"]]


def table(design: Design) -> str:
    """The terminal report."""
    spec, disc = design.spec, design.discriminant
    name = spec.parameter
    lines = [printable(f"{spec.mechanism.name}: design of {name} over "
                       f"({fraction_text(spec.low)}, {fraction_text(spec.high)})"), ""]
    lines.append(f"Generic modes (over Q({name})): {len(disc.modes)}, of dimension "
                 f"{', '.join(str(m['dimension']) for m in disc.modes) or '-'}")
    values = [r.special for r in design.rows if r.special is not None]
    if values:
        lines.append(f"Special values of {name} in the range: "
                     + ", ".join(v.text() for v in values))
    else:
        lines.append(f"No special value of {name} in the range: the c-space is alike "
                     "throughout")
    for v in values:
        if not v.rational:
            lines.append(f"  {v.text()}: the root of {v.polynomial_text(name)} in "
                         f"({fraction_text(v.low)}, {fraction_text(v.high)}), "
                         f"~{v.numeric:.6g}")
    if design.ends:
        lines.append(f"Special at the range's ends (not inside): "
                     + ", ".join(fraction_text(e) for e in design.ends))
    lines.append("")
    head = [name, "modes", "DOF", "singular points", "real motions", "meetings (i)",
            "status"]
    rows = [head]
    for row in design.rows:
        label = row_label(design, row)
        if row.sample is not None:
            label += f" (at {fraction_text(row.sample)})"
        rows.append([label] + row_columns(row))
    widths = [max(len(r[k]) for r in rows) for k in range(len(head))]
    out = ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]
    out.insert(1, "  ".join("-" * w for w in widths))
    lines += [printable(line) for line in out]
    lines.append("")
    for row in design.rows:
        if row.special is not None:
            lines.append(printable(f"At {row_label(design, row)}: {row.what_changes}"))
    if disc.open:
        lines.append("Not resolved: " + ", ".join(disc.open) + " is singular for every "
                     f"value of {name}; its own special values are not computed")
    lines.append("")
    lines.append(tangential_line(design))
    return "\n".join(lines) + "\n"


def _numeric(design: Design, value) -> dict:
    return {design.spec.parameter: float(value) if isinstance(value, Fraction)
            else value.numeric}


def as_json(design: Design) -> str:
    return json.dumps(design_json(design), indent=2, ensure_ascii=True) + "\n"


def design_json(design: Design) -> dict:
    """The JSON of docs/design.md, as a dict (the picture is drawn from it)."""
    spec, disc = design.spec, design.discriminant
    name = spec.parameter
    special, cells = [], []
    for row in design.rows:
        report = row.result.report if row.result is not None else None
        base = {"status": row.result.status if row.result is not None else "not-computed",
                "report": report,
                "facts": facts(row.result)}
        if row.special is not None:
            v = row.special
            special.append({"values": {name: v.text()}, "numeric": _numeric(design, v),
                            "exact": v.exact_json(name), "reasons": list(v.reasons),
                            "what_changes": row.what_changes, **base,
                            **({} if v.rational else {"message": NOT_COMPUTED})})
        else:
            cells.append({"interval": {name: [_end_text(row.left), _end_text(row.right)]},
                          "sample": {name: fraction_text(row.sample)},
                          "numeric": _numeric(design, row.sample), **base})
    data = {"schema_version": SCHEMA_VERSION,
            "mechanism": {"name": spec.mechanism.name, "file": str(spec.path)},
            "parameters": {name: {"from": fraction_text(spec.low),
                                  "to": fraction_text(spec.high)}},
            "generic_modes": disc.modes,
            "factors": {k: [_poly(f, name) for f in v] for k, v in disc.factors.items()},
            "not_resolved": disc.open,
            "special_values": special,
            "special_at_ends": [fraction_text(e) for e in design.ends],
            "cells": cells,
            "tangential": tangential_line(design),
            # ok only when every special value was analysed and nothing is open
            "status": "incomplete" if design.not_computed else "ok",
            "not_computed": design.not_computed}
    return data


def _poly(coefficients: list[int], name: str) -> str:
    return SpecialValue(coefficients, Fraction(0), Fraction(0)).polynomial_text(name)
