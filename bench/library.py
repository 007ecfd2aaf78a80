"""The library's table of mechanisms (mechanisms/README.md), generated from a run of
mmode on mechanisms/.

    python bench/library.py            # print the table
    python bench/library.py --write    # and replace it in mechanisms/README.md
"""

from __future__ import annotations

import argparse
import io
import json
import re
import sys
import time
from pathlib import Path

from mmode.cli import run_analyze
from mmode.spec.reader import load_spec

ROOT = Path(__file__).resolve().parent.parent
LIBRARY_README = ROOT / "mechanisms" / "README.md"
BEGIN, END = "<!-- library-table -->", "<!-- /library-table -->"


def _short_source(text: str) -> str:
    first = text.split(";")[0]
    m = re.match(r"(.*?)\s*,\s*\"", first)
    authors = m.group(1) if m else first[:40]
    year = re.search(r"(1[89]\d\d|20\d\d)", first)
    return f"{authors} {year.group(1)}" if year else authors


def row(spec: Path, timeout: float) -> list[str]:
    mech = load_spec(spec)
    # The spec file, linked from mechanisms/README.md beside it.
    name = f"[{mech.name}]({spec.name})"
    out = io.StringIO()
    start = time.perf_counter()
    status = run_analyze(spec, output_format="json", out=out, timeout=timeout)
    seconds = time.perf_counter() - start
    if status not in (0, 4):
        return [name, _short_source(mech.source), str(len(mech.variables)),
                f"exit {status}", "", "", "", "", f"{seconds:.1f} s"]
    r = json.loads(out.getvalue())
    # * a singular mode; ? its singular locus was not computed (time limit)
    dims = ", ".join(str(m["dimension"]) + {True: "", False: "*", None: "?"}[m["smooth"]]
                     for m in r["modes"])
    if status == 4:  # the time limit: what finished is in the report
        parts = r["singular_set"]
        found = (f"{len(parts)} of dimension " + ", ".join(str(s["dimension"]) for s in parts)
                 if parts else "none")
        return [name, _short_source(mech.source), str(len(mech.variables)),
                str(len(r["modes"])), dims, "?", f"{found} so far; not computed: "
                + "; ".join(r["not_computed"]), "", f"{seconds:.1f} s (limit)"]
    pts = [p for p in r["singular_points"] if p["generic_point_of"] is None]
    real = sum(p["real"] for p in pts)
    tangential = sum(1 for p in r["singular_points"] for i in p["intersection_multiplicities"]
                     if i["tangential"])
    parts = r["singular_set"]
    parts_text = (f" + {len(parts)} of dimension "
                  + ", ".join(str(s["dimension"]) for s in parts)) if parts else ""
    return [name, _short_source(mech.source), str(len(mech.variables)), str(len(r["modes"])),
            dims, _real_column(r["modes"]), f"{len(pts)} ({real} real){parts_text}",
            str(tangential), f"{seconds:.1f} s"]


def _real_column(modes) -> str:
    """Per mode: m (a real motion), r (a real rigid assembly), c (complex only), ?."""
    def word(m):
        if m["dimension"] == 0:
            return {True: "r", False: "c"}.get(m["real_points"], "?")
        return {True: "m", False: "c"}.get(m["real_motion"], "?")
    return " ".join(word(m) for m in modes)


def table(timeout: float) -> str:
    header = ["mechanism", "source", "variables", "modes",
              "DOF of the modes (* singular, ? not known: time limit)",
              "real (m motion, r rigid, c complex only)", "isolated singular points",
              "tangential meetings", "time"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for spec in sorted((ROOT / "mechanisms").glob("*.yaml")):
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in row(spec, timeout)) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true",
                        help="write the table into mechanisms/README.md")
    parser.add_argument("--timeout", type=float, default=300.0)
    args = parser.parse_args(argv)
    text = table(args.timeout)
    sys.stdout.write(text)
    if args.write:
        content = LIBRARY_README.read_text()
        start, end = content.index(BEGIN) + len(BEGIN), content.index(END)
        LIBRARY_README.write_text(content[:start] + "\n" + text + content[end:])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
