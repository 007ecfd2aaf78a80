"""Benchmark the whole `mmode analyze` on the five spatial mechanisms of issue 10
against a baseline measured in the same run.

For each spec (default: the 3-RPS, Kong's 15-mode 3-RER, the variable-DOF 3-RER and
the Tsai 3-UPU in both forms):
  * mmode: the whole `mmode analyze SPEC --format json` as a process (wall seconds,
    median of --runs), its exit status, the modes and operation modes it reports and
    whether anything is listed under "not computed";
  * literal: the textbook route as one hand-written Singular script, timed inside
    Singular: minAssGTZ, then each prime's singular locus (the prime plus its
    Jacobian's minors of the codimension's size) and each pair of primes' sum, every
    run bounded by --bound seconds (an unfinished run counts as the bound);
  * start: a Singular process that loads the same libraries and quits (the floor of
    any run).
The issue's target: exit 0, nothing "not computed", within 60 s each (the `60 s`
column).  Medians over --runs; lit/mm is literal / mmode (below 1 where mmode's whole
analysis, with its points, local analysis and real checks, costs more than the textbook
route's three steps; an unfinished literal step makes it a lower bound, marked '+').

    python bench/spatial.py [--runs 3] [--bound 120] [--timeout 300] [--json FILE] [SPEC ...]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from mmode.errors import SingularTimeout, SpecError
from mmode.algebra.polynomials import to_singular
from mmode.singular import LIVE, PRELUDE, find_singular
from mmode.spec.reader import load_spec

ROOT = Path(__file__).resolve().parent.parent
SPATIAL = ("three-rps", "kong-3rer-15-modes", "kong-3rer", "tsai-3upu",
           "tsai-3upu-unit-quaternion")
# The process as installed (see bench/run.py): bytecode may be written.
INSTALLED_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def median(values):
    return statistics.median(values) if values else None


def time_mmode(spec: Path, runs: int, timeout: float) -> dict:
    """The whole process, as a user runs it; the facts of its last run."""
    seconds, report, status = [], None, None
    for _ in range(runs):
        start = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "mmode", "analyze", str(spec), "--format",
                            "json", "--timeout", str(timeout)], capture_output=True,
                           env=INSTALLED_ENV, text=True)
        seconds.append(time.perf_counter() - start)
        status = r.returncode
        if status not in (0, 4):
            return {"seconds": median(seconds), "exit": status, "message":
                    (r.stderr.strip().splitlines() or [""])[-1]}
        report = json.loads(r.stdout)
    operation_modes = report.get("operation_modes")
    return {"seconds": median(seconds), "exit": status, "modes": len(report["modes"]),
            "operation_modes": None if operation_modes is None else len(operation_modes),
            "not_computed": report.get("not_computed", [])}


def literal_script(spec: Path) -> str:
    """minAssGTZ, singular loci and pairwise sums, each stage's milliseconds printed as
    it ends (so a run stopped by the bound keeps what it finished)."""
    mech = load_spec(spec)
    names = [f"v{k + 1}" for k in range(len(mech.variables))]
    equations = ", ".join(to_singular(p, names) for p in mech.equations)
    return "\n".join([
        PRELUDE.rstrip("\n"),
        'print("@@MMODE_BEGIN@@");',
        f"ring R = 0,({','.join(names)}),dp;",
        f"ideal I = {equations};",
        "int t = rtimer; list L = minAssGTZ(I);",
        'print("@@R decomposition " + string(rtimer - t));',
        'print("@@R primes " + string(size(L)));',
        "int i; int j; int c; ideal P; t = rtimer;",
        "for (i = 1; i <= size(L); i++) { P = std(L[i]); c = nvars(R) - dim(P);",
        "  ideal S = radical(P + minor(jacob(L[i]), c)); kill S; }",
        'print("@@R singular_loci " + string(rtimer - t));',
        "t = rtimer;",
        "for (i = 1; i <= size(L); i++) { for (j = i + 1; j <= size(L); j++) {",
        "  ideal S = radical(L[i] + L[j]); kill S; } }",
        'print("@@R intersections " + string(rtimer - t));',
        'print("@@MMODE_OK@@");', "quit;", ""])


LITERAL_STAGES = ("decomposition", "singular_loci", "intersections")


def time_literal(spec: Path, runs: int, bound: float) -> dict:
    singular = find_singular()
    try:
        script = literal_script(spec)
    except SpecError as e:  # mmode's own run says the same (exit 2)
        return {"seconds": None, "primes": None, "unfinished": [], "message": str(e)}
    totals, unfinished, primes = [], set(), None
    for _ in range(runs):
        try:
            values = LIVE.run(singular, script, step="literal", timeout=bound).values
        except SingularTimeout as e:
            values = e.values or {}
        done = [s for s in LITERAL_STAGES if s in values]
        unfinished.update(s for s in LITERAL_STAGES if s not in values)
        primes = values.get("primes", primes)
        seconds = sum(int(values[s]) for s in done) / 1000
        totals.append(bound if len(done) < len(LITERAL_STAGES) else seconds)
    return {"seconds": median(totals), "primes": None if primes is None else int(primes),
            "unfinished": [s for s in LITERAL_STAGES if s in unfinished]}


def time_start(runs: int) -> float:
    singular = find_singular()
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([singular.path, "--no-shell", "--no-rc"], input=PRELUDE + "quit;\n",
                       text=True, capture_output=True, check=True)
        times.append(time.perf_counter() - start)
    return median(times)


def fmt(x) -> str:
    return "-" if x is None else f"{x:.2f} s"


HEADER = (f"{'mechanism':<28}{'mmode':>10}{'exit':>6}{'modes':>7}{'op.':>5}"
          f"{'not comp.':>11}{'60 s':>6}{'literal':>11}{'lit/mm':>8}")


def header_lines(results: dict) -> list[str]:
    return [f"Singular start (libraries loaded, quit): {fmt(results['start'])}; "
            f"{results['cpus']} CPUs; medians of {results['runs']}", HEADER, "-" * len(HEADER)]


def mechanism_lines(name: str, entry: dict, results: dict) -> list[str]:
    """One mechanism's row (and its notes), from its entry of the results (the JSON)."""
    mm, lit = entry["mmode"], entry["literal"]
    ok = mm["exit"] == 0 and not mm.get("not_computed") and mm["seconds"] <= 60
    ratio = (lit["seconds"] / mm["seconds"] if lit["seconds"] and mm["seconds"] else None)
    literal = fmt(lit["seconds"]) + ("+" if lit["unfinished"] else "")
    lines = [f"{name:<28}{fmt(mm['seconds']):>10}{mm['exit']:>6}"
             f"{mm.get('modes', '-')!s:>7}{mm.get('operation_modes') or '-'!s:>5}"
             f"{len(mm.get('not_computed') or []):>11}{'yes' if ok else 'no':>6}"
             f"{literal:>11}{'-' if ratio is None else f'{ratio:.1f}x':>8}"]
    if "message" in mm:
        lines.append(f"  mmode: {mm['message']}")
    if "message" in lit:
        lines.append(f"  literal: {lit['message']}")
    if lit["unfinished"]:
        lines.append(f"  literal: {', '.join(lit['unfinished'])} not done within "
                     f"{results['bound']:g} s (counted as the bound: '+')")
    return lines


def render(results: dict) -> str:
    """The whole table, as the run printed it, from the results alone."""
    lines = header_lines(results)
    for name, entry in results["mechanisms"].items():
        lines += mechanism_lines(name, entry, results)
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("specs", nargs="*", type=Path)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--bound", type=float, default=120.0,
                        help="time bound of each literal run (seconds)")
    parser.add_argument("--timeout", type=float, default=300.0, help="mmode's --timeout")
    parser.add_argument("--json", type=Path, help="write the results here as JSON")
    args = parser.parse_args(argv)
    specs = args.specs or [ROOT / "mechanisms" / f"{name}.yaml" for name in SPATIAL]
    results = {"start": time_start(args.runs), "cpus": os.cpu_count(), "runs": args.runs,
               "bound": args.bound, "mechanisms": {}}
    print("\n".join(header_lines(results)))
    for spec in specs:
        entry = results["mechanisms"][spec.stem] = {
            "mmode": time_mmode(spec, args.runs, args.timeout),
            "literal": time_literal(spec, args.runs, args.bound)}
        print("\n".join(mechanism_lines(spec.stem, entry, results)))
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
