"""Benchmark `mmode design` on the 4-bar with the coupler l2 over (0, 10) (issue 25:
under 5 s on a 2-core machine) against a baseline run alongside: `mmode sweep` of the
same spec over a grid of the same range that holds no nice value (from 1/4 to 39/4 in
steps of 1/2, 20 values), the only way to look for special values before design.

For each: the whole process as a user runs it (wall seconds, median of --runs, no
cache), its exit status and what it finds: design its special values (exact), the
sweep the grid values it stars.  sweep/design is the ratio of the two medians.

    python bench/design.py [--runs 3] [--json bench/design.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "mechanisms" / "designs" / "four-bar-coupler-range.yaml"
GRID = "{from: 1/4, to: 39/4, step: 1/2}"
TARGET = 5.0  # seconds, the bound for this case
INSTALLED_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _timed(argv: list[str], runs: int) -> tuple[list[float], int, dict]:
    seconds, status, data = [], None, {}
    for _ in range(runs):
        start = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "mmode", *argv, "--no-cache", "--quiet",
                            "--format", "json"], capture_output=True, text=True,
                           env=INSTALLED_ENV)
        seconds.append(time.perf_counter() - start)
        status = r.returncode
        data = json.loads(r.stdout) if r.stdout.strip() else {}
    return seconds, status, data


def measure(runs: int) -> dict:
    seconds, status, data = _timed(["design", str(SPEC)], runs)
    design = {"seconds": statistics.median(seconds), "runs": seconds, "exit": status,
              "found": [s["values"]["l2"] for s in data.get("special_values", [])]}
    with tempfile.TemporaryDirectory() as folder:
        grid = Path(folder) / "four-bar-coupler-grid.yaml"
        grid.write_text(SPEC.read_text().replace("{from: 0, to: 10}", GRID))
        seconds, status, data = _timed(["sweep", str(grid)], runs)
    points = data.get("points", [])
    sweep = {"seconds": statistics.median(seconds), "runs": seconds, "exit": status,
             "grid": GRID, "values": len(points),
             "found": [p["values"]["l2"] for p in points if p.get("special")]}
    return {"spec": str(SPEC.relative_to(ROOT)), "cpus": os.cpu_count(), "runs": runs,
            "design": design, "sweep": sweep}


def render(results: dict) -> str:
    d, s = results["design"], results["sweep"]
    ratio = s["seconds"] / d["seconds"] if d["seconds"] else float("nan")
    rows = [f"{results['cpus']} CPUs; medians of {results['runs']}; no cache",
            f"{'run':<34} {'time':>8}  exit  {'5 s':>4}  found",
            "-" * 78,
            f"{'mmode design (0, 10)':<34} {d['seconds']:>6.2f} s  {d['exit']:>4}  "
            f"{'yes' if d['seconds'] < TARGET else 'no':>4}  "
            f"special values {', '.join(d['found']) or 'none'} (exact)",
            f"{'mmode sweep ' + str(s['values']) + ' values 1/4..39/4':<34} "
            f"{s['seconds']:>6.2f} s  {s['exit']:>4}  {'':>4}  "
            f"starred {', '.join(s['found']) or 'none'}",
            f"sweep/design: {ratio:.1f}x"]
    return "\n".join(rows) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--json", type=Path, help="write the results here as JSON")
    args = parser.parse_args(argv)
    results = measure(args.runs)
    print(render(results), end="")
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
