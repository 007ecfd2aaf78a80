"""The Markdown and HTML reports of ``mmode design`` and its picture (``--plot``): the
same facts as the terminal table of run.py, the formulas (values, intervals, minimal
polynomials) as code in Markdown (``x*y`` outside code is emphasis), every word of the
spec escaped (Markdown: markdown_text; HTML: the report's autoescaped Jinja
environment, mmode.report.html.design_page)."""

from __future__ import annotations

from pathlib import Path

from mmode.algebra.polynomials import fraction_text
from mmode.design.run import (Design, design_json, row_columns, row_label, tangential_line)
from mmode.report.escaping import markdown_text

HEAD = ["modes", "DOF", "singular points", "real motions", "meetings (i)", "status"]


def code(text: str) -> str:
    """``text`` as a Markdown code span (a longer fence if it holds a backtick)."""
    text = str(text)
    fence = "``" if "`" in text else "`"
    pad = " " if fence == "``" or text.startswith("`") or text.endswith("`") else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def words(text: str) -> str:
    """The spec's text in Markdown: markdown_text, and its * and _ escaped too (a name
    like a*b*c is no emphasis)."""
    return markdown_text(text).replace("*", "\\*").replace("_", "\\_")


def _range(design: Design) -> str:
    return f"({fraction_text(design.spec.low)}, {fraction_text(design.spec.high)})"


def _generic(design: Design) -> str:
    modes = design.discriminant.modes
    return (f"{len(modes)}, of dimension "
            f"{', '.join(str(m['dimension']) for m in modes) or '-'}")


def _values(design: Design) -> list:
    return [r.special for r in design.rows if r.special is not None]


def _not_resolved(design: Design, label) -> str | None:
    disc = design.discriminant
    if not disc.open:
        return None
    return ("Not resolved: " + ", ".join(label(o) for o in disc.open) + " is singular for "
            f"every value of {label(design.spec.parameter)}; its own special values are "
            "not computed")


def markdown(design: Design) -> str:
    """The Markdown report (--format markdown)."""
    name = design.spec.parameter
    lines = [f"# mmode design: {words(design.spec.mechanism.name)}", "",
             f"Design of {code(name)} over {code(_range(design))}.", "",
             f"Generic modes (over Q({code(name)})): {_generic(design)}.", ""]
    values = _values(design)
    if values:
        lines.append(f"Special values of {code(name)} in the range: "
                     + ", ".join(code(v.text()) for v in values) + ".")
        irrational = [v for v in values if not v.rational]
        if irrational:
            lines.append("")
            lines += [f"- {code(v.text())}: the root of {code(v.polynomial_text(name))} in "
                      f"{code(f'({fraction_text(v.low)}, {fraction_text(v.high)})')}, "
                      f"~{v.numeric:.6g}" for v in irrational]
    else:
        lines.append(f"No special value of {code(name)} in the range: the c-space is alike "
                     "throughout.")
    if design.ends:
        lines += ["", "Special at the range's ends (not inside): "
                  + ", ".join(code(fraction_text(e)) for e in design.ends) + "."]
    lines += ["", "| " + " | ".join([code(name)] + HEAD) + " |", "|" + "---|" * (len(HEAD) + 1)]
    for row in design.rows:
        label = code(row_label(design, row))
        if row.sample is not None:
            label += f" (at {code(fraction_text(row.sample))})"
        cells = [label] + [markdown_text(c) for c in row_columns(row)]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    lines += ["", "## What changes", ""]
    changes = [f"- At {code(row_label(design, row))}: {markdown_text(row.what_changes)}"
               for row in design.rows if row.special is not None]
    lines += changes or ["Nothing: there is no special value in the range."]
    unresolved = _not_resolved(design, code)
    if unresolved:
        lines += ["", unresolved + "."]
    lines += ["", tangential_line(design, code), ""]
    return "\n".join(lines)


def html_context(design: Design) -> dict:
    """The context of templates/report/design.html.j2 besides the JSON (html.py)."""
    name = design.spec.parameter
    values = [{"text": v.text(),
               "polynomial": None if v.rational else v.polynomial_text(name),
               "interval": None if v.rational else
               f"({fraction_text(v.low)}, {fraction_text(v.high)})",
               "numeric": f"{v.numeric:.6g}" if not v.rational else fraction_text(v.value)}
              for v in _values(design)]
    rows = []
    for row in design.rows:
        columns = dict(zip(("modes", "dof", "singular_points", "real_motions", "meetings",
                            "status"), row_columns(row)))
        rows.append({"kind": "value" if row.special is not None else "interval",
                     "label": row_label(design, row),
                     "sample": None if row.sample is None else fraction_text(row.sample),
                     "what_changes": row.what_changes, **columns})
    notes = []
    if design.ends:
        notes.append("Special at the range's ends (not inside): "
                     + ", ".join(fraction_text(e) for e in design.ends) + ".")
    unresolved = _not_resolved(design, str)
    if unresolved:
        notes.append(unresolved + ".")
    return {"parameter": name, "range": _range(design), "generic": _generic(design),
            "values": values, "rows": rows, "tangential": tangential_line(design),
            "notes": notes}


def html(design: Design) -> str:
    """The HTML report (--format html): one self-contained page with the picture."""
    from mmode.report.html import design_page
    return design_page(design_json(design), html_context(design))


def write_plot(design: Design, target: Path) -> None:
    """--plot FILE: the picture of the parameter line as SVG (MissingDependency without
    matplotlib; OSError for a file that cannot be written)."""
    from mmode.report.figures import design_figure
    Path(target).write_text(design_figure(design_json(design)), encoding="utf-8")
