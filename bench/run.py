"""Benchmark mmode against baselines measured in the same run.

For every mechanism in mechanisms/ (or those given):
  * mmode: each stage's time (measured inside Singular), the Singular time of
    the whole analysis, and the whole `mmode analyze` as a process;
  * literal: the paper's method: minAssGTZ, then the Hilbert-Samuel function
    H(k) = dim O/(J + delta^k) of the diagonal ideal over the exact number
    field for k = 1 .. d + 2, each run bounded by --bound seconds;
  * floor: a hand-written single Singular script doing the same steps
    (bench/floor/<mechanism>.sing), if there is one;
  * points: each singular point's local analysis as a run of its own (medians of
    --runs), and the slowest point's run over the median point's run (issue 11:
    at most 10x; exchanged points of a symmetric mechanism should cost the same).
Medians over --runs runs; ratios are baseline / mmode (speed-up) and
mmode / floor (overhead).  Writes the results as JSON too (--json); --readme
rewrites the tables of bench/README.md from bench/results.json, bench/spatial.json and
bench/design.json.

    python bench/run.py [--runs 5] [--bound 120] [--json bench/results.json] [SPEC ...]
    python bench/run.py --points-only [--runs 3] [--json FILE] [SPEC ...]  # that column
    python bench/run.py --readme
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

from mmode.stages import local
from mmode.pipeline.analysis import Options, analyze
from mmode.stages.context import Context, Stopped
from mmode.stages.decompose import decompose
from mmode.errors import SingularTimeout
from mmode.stages.points import find_points, poly_in_a
from mmode.algebra.polynomials import to_singular
from mmode.singular import LIVE, find_singular
from mmode.spec.reader import load_spec

sys.path.insert(0, str(Path(__file__).resolve().parent))
import spatial  # noqa: E402  (bench/spatial.py: its table's rendering)
import design  # noqa: E402  (bench/design.py: the mmode design row)

ROOT = Path(__file__).resolve().parent.parent
STAGES = ("decomposition", "singular_locus", "intersections", "points", "tangent_cones",
          "multiplicities")


def median(values):
    return statistics.median(values) if values else None


def time_mmode(spec, runs, timeout):
    stages: dict[str, list[float]] = {s: [] for s in STAGES}
    singular_total, process = [], []
    status = "ok"
    for _ in range(runs):
        report = analyze(load_spec(spec), Options(find_singular(), timeout=timeout))
        status = report.status
        for name in STAGES:
            stages[name].append(report.timings["stages"].get(name, 0.0))
        singular_total.append(sum(report.timings["runs"].values()))
        start = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "mmode", "analyze", str(spec), "--format",
                            "json", "--timeout", str(timeout)], capture_output=True,
                           env=INSTALLED_ENV)
        if r.returncode not in (0, 4):
            raise SystemExit(f"mmode failed on {spec}: {r.stderr.decode()}")
        process.append(time.perf_counter() - start)
    return {"stages": {k: median(v) for k, v in stages.items()}, "status": status,
            "singular": median(singular_total), "process": median(process)}


# The process as installed: pip writes bytecode at install time, so the timed runs
# may too (a sandbox that sets PYTHONDONTWRITEBYTECODE would otherwise recompile
# every module on every run, ~0.1 s); the in-process run before each warms it.
INSTALLED_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _up_to_points(spec, options):
    """The decompose and find_points stages alone: (context, decomposition, points)."""
    ctx = Context(load_spec(spec), options)
    dec = decompose(ctx)
    return ctx, dec, find_points(ctx, dec)


def _literal_hs_script(ctx: Context, dec, orbit, i, j, kmax) -> str:
    """The paper's route: std(J + delta^k) for k = 1..kmax in the doubled ring."""
    n = len(ctx.names)
    minpoly = to_singular(poly_in_a(orbit.minpoly), ["a"]) if len(orbit.minpoly) > 2 else None
    coords = [to_singular(poly_in_a(g), ["a"]) for g in orbit.coordinates]
    ring = (f"ring D = (0,a),(u(1..{n}),w(1..{n})),ds; minpoly = {minpoly};" if minpoly
            else f"ring D = 0,(u(1..{n}),w(1..{n})),ds;")
    first = ", ".join(f"u({k + 1})+w({k + 1})+({c})" for k, c in enumerate(coords))
    second = ", ".join(f"w({k + 1})+({c})" for k, c in enumerate(coords))
    mode = lambda m: ", ".join(ctx.text(dec.modes[m - 1].ideal)) or "0"
    return "\n".join([
        'print("@@MMODE_BEGIN@@");',
        f"ring R = 0,({','.join(ctx.names)}),dp;",
        f"ideal M1 = {mode(i)}; ideal M2 = {mode(j)};",
        ring, "short = 0;",
        f"map f = R, {first}; map s = R, {second};",
        "ideal J = f(M1), s(M2);",
        "ideal delta = " + ", ".join(f"u({k + 1})" for k in range(n)) + ";",
        "int k; int t;",
        f"for (k = 1; k <= {kmax}; k++) {{ t = rtimer; int h = vdim(std(J + delta^k));",
        '  print("@@R H." + string(k) + " " + string(h)); '
        'print("@@R time." + string(k) + " " + string(rtimer - t)); }',
        'print("@@MMODE_OK@@");', "quit;", ""])


def time_literal(spec, bound):
    mech = load_spec(spec)
    out = {"decomposition": None, "singular_locus": None, "intersections": None,
           "multiplicities": None, "unfinished": []}
    try:
        ctx, dec, pts = _up_to_points(spec, Options(find_singular(), algorithm="minAssGTZ",
                                                    timeout=bound))
    except (SingularTimeout, Stopped):
        out["unfinished"].append(f"minAssGTZ did not finish within {bound:g} s")
        return out
    for name in ("decomposition", "singular_locus", "intersections", "points"):
        out[name] = ctx.log.stage_seconds.get(name)
    total = 0.0
    # Which modes pass through each orbit is read from mmode's own analysis.
    report = analyze(mech, Options(find_singular(), timeout=bound))
    for orbit_index, orbit in enumerate(pts.orbits, start=1):
        point = next(p for p in report.singular_points if p.orbit == orbit_index)
        for im in point.intersection_multiplicities:
            i, j = im.modes
            d = dec.modes[i - 1].dimension + dec.modes[j - 1].dimension
            script = _literal_hs_script(ctx, dec, orbit, i, j, d + 2)
            try:
                r = LIVE.run(ctx.options.singular, script, step="literal", timeout=bound)
                total += sum(int(v) for k, v in r.values.items() if k.startswith("time.")) / 1000
            except SingularTimeout:
                out["unfinished"].append(
                    f"H(k) at orbit {orbit_index}, modes {i},{j}: not done within {bound:g} s")
                total += bound
    out["multiplicities"] = total
    # The literal route's whole analysis: its own decomposition and points runs,
    # mmode's tangent-cone work (the paper does the same there), its H(k) runs.
    local = sum(t for step, t in report.timings["runs"].items() if "point" in step and
                step != "02-points") - report.timings["stages"].get("multiplicities", 0)
    out["whole"] = sum(ctx.log.timings.values()) + local + total
    return out


def time_points(spec, runs, timeout):
    """Each singular point's local run alone (wall seconds of the Singular run, and the
    seconds Singular measured inside it), medians over runs; the ratio of the slowest
    point's run to the median point's."""
    try:
        ctx, dec, pts = _up_to_points(spec, Options(find_singular(), timeout=timeout))
    except (SingularTimeout, Stopped):
        return {"points": {}, "ratio": None, "note": "the decomposition hit the time limit"}
    pairs = local.mode_pairs(dec)
    contexts = [local.point_context(ctx, o, ctx.options.multiplicity, number=k + 1)
                for k, o in enumerate(pts.orbits)]
    forms = local.formulations(ctx, dec) if contexts else []

    def script(step, points):
        return local.local_script(ctx, dec, step, pairs, points)
    wall: dict[str, list[float]] = {}
    inside: dict[str, list[float]] = {}
    for _ in range(runs):
        for k, orbit in enumerate(pts.orbits):
            name = orbit.points[0].id.split(".")[0] if orbit.points else f"q{k + 1}"
            # The whole race for the point, as mmode runs a point alone (formulations
            # on the cores there are, then one more each slice).
            start = time.perf_counter()
            for batch, values, error, form in local.run_point_batches(
                    ctx, script, contexts, [[k]], forms):
                pass
            wall.setdefault(name, []).append(timeout if error else time.perf_counter() - start)
            inside.setdefault(name, []).append(sum(
                int(v) for key, v in values.items()
                if key in ("p1.time.tangent_cones", "p1.time.multiplicities")) / 1000)
    points = {name: {"run": median(w), "singular": median(inside[name])}
              for name, w in wall.items()}
    runs_ = [p["run"] for p in points.values()]
    ratio = max(runs_) / median(runs_) if runs_ else None
    return {"points": points, "ratio": ratio, "note": None if runs_ else "no singular points"}


def points_line(pts) -> str:
    if pts["ratio"] is None:
        return f"  points: {pts['note']}"
    slowest = max(pts["points"], key=lambda k: pts["points"][k]["run"])
    return (f"  points {len(pts['points'])}: median run "
            f"{fmt(median([p['run'] for p in pts['points'].values()]))}, slowest "
            f"{slowest} {fmt(pts['points'][slowest]['run'])}, ratio {pts['ratio']:.2f}"
            + ("" if pts["ratio"] <= 10 else "  (over 10)"))


def time_floor(spec, runs, singular):
    floor = ROOT / "bench" / "floor" / (Path(spec).stem + ".sing")
    if not floor.exists():
        return None
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([singular.path, "--no-shell", "--no-rc", "-t", floor.name],
                       cwd=floor.parent, check=True, capture_output=True, stdin=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return median(times)


def ratio(num, den):
    return None if not num or not den else num / den


def fmt(x, unit="s"):
    return "-" if x is None else (f"{x:.3f} {unit}" if unit == "s" else f"{x:.1f}x")


def overhead_target(floor: float | None) -> float | None:
    """The issue's bound on mmode's whole process: 1.5 x the one-script floor plus 0.4 s
    of fixed start-up (Python, imports)."""
    return None if floor is None else 1.5 * floor + 0.4


def header_line(results) -> str:
    return (f"Singular {results['singular']['version']} ({results['singular']['path']}); "
            f"{results['machine']['cpus']} CPUs")


def mechanism_lines(name: str, entry: dict, results: dict) -> list[str]:
    """One mechanism's table, from its entry of the results (the JSON)."""
    mm, lit, floor = entry["mmode"], entry["literal"], entry["floor"]
    lit_total = entry["literal_total"]
    limit = (f"{results['timeout']:g} s limit" if "timeout" in results else "time limit")
    lines = [f"{name}  (median of {results['runs']})"
             + ("" if mm["status"] == "ok" else f"  [mmode hit its {limit}]"),
             f"  {'stage':<16}{'mmode':>12}{'literal':>12}{'speed-up':>10}"]
    for stage in STAGES:
        m, literal = mm["stages"][stage], lit.get(stage)
        lines.append(f"  {stage:<16}{fmt(m):>12}{fmt(literal):>12}"
                     f"{fmt(ratio(literal, m), 'x'):>10}")
    lines.append(f"  {'whole (Singular)':<16}{fmt(mm['singular']):>12}{fmt(lit_total):>12}"
                 f"{fmt(ratio(lit_total, mm['singular']), 'x'):>10}")
    lines.append(f"  {'mmode process':<16}{fmt(mm['process']):>12}   floor {fmt(floor)}"
                 f"   overhead {fmt(ratio(mm['process'], floor), 'x')}")
    if floor is not None:
        target = overhead_target(floor)
        lines.append(f"  {'target':<16}{fmt(target):>12}   (1.5 x floor + 0.4 s): "
                     + ("met" if mm["process"] <= target else "NOT met"))
    lines.append(points_line(entry["points"]))
    lines += [f"  literal: {note} (counted as the bound)" for note in lit["unfinished"]]
    return lines


def render(results: dict) -> str:
    """The whole table, as the run printed it, from the results alone."""
    blocks = [header_line(results)]
    blocks += ["\n".join(mechanism_lines(name, entry, results))
               for name, entry in results["mechanisms"].items()]
    return "\n\n".join(blocks) + "\n"


README = ROOT / "bench" / "README.md"
BLOCKS = {"results": ("bench/results.json", render),
          "spatial": ("bench/spatial.json", spatial.render),
          "design": ("bench/design.json", design.render)}


def with_tables(text: str) -> str:
    """bench/README.md's text with its tables made from bench/results.json and
    bench/spatial.json: each between <!-- bench:NAME --> and <!-- /bench:NAME -->."""
    for name, (path, make) in BLOCKS.items():
        begin, end = f"<!-- bench:{name} -->\n", f"<!-- /bench:{name} -->"
        table = make(json.loads((ROOT / path).read_text()))
        start, stop = text.index(begin) + len(begin), text.index(end)
        text = text[:start] + "```text\n" + table + "```\n" + text[stop:]
    return text


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("specs", nargs="*", type=Path)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--bound", type=float, default=120.0,
                        help="time bound for each literal-method run (seconds)")
    parser.add_argument("--json", type=Path, help="write the results here as JSON")
    parser.add_argument("--timeout", type=float, default=60.0,
                        help="mmode's --timeout (a run that hits it is marked)")
    parser.add_argument("--points-only", action="store_true",
                        help="only the per-point local runs and their ratio")
    parser.add_argument("--readme", action="store_true",
                        help="run nothing: rewrite bench/README.md's tables from "
                             "bench/results.json and bench/spatial.json")
    args = parser.parse_args(argv)
    if args.readme:
        README.write_text(with_tables(README.read_text()))
        return 0
    specs = args.specs or sorted((ROOT / "mechanisms").glob("*.yaml"))
    if args.points_only:
        out = {}
        print(f"per-point local runs, median of {args.runs}")
        for spec in specs:
            print(Path(spec).stem)
            out[Path(spec).stem] = time_points(spec, args.runs, args.timeout)
            print(points_line(out[Path(spec).stem]))
        if args.json:
            args.json.write_text(json.dumps(out, indent=2) + "\n")
        return 0
    singular = find_singular()
    results = {"machine": {"cpus": os.cpu_count(), "platform": platform.platform(),
                           "python": platform.python_version()},
               "runs": args.runs, "bound": args.bound, "timeout": args.timeout,
               "mechanisms": {}}
    results["singular"] = {"path": singular.path, "version": subprocess.run(
        [singular.path, "--dump-versiontuple"], capture_output=True, text=True).stdout.strip()}
    print(header_line(results))
    for spec in specs:
        mm = time_mmode(spec, args.runs, args.timeout)
        lit = time_literal(spec, args.bound)
        floor = time_floor(spec, args.runs, singular)
        pts = time_points(spec, args.runs, args.timeout)
        lit_total = lit.get("whole")
        entry = results["mechanisms"][Path(spec).stem] = {
            "mmode": mm, "literal": lit, "floor": floor, "literal_total": lit_total,
            "points": pts,
            "speedup_vs_literal": ratio(lit_total, mm["singular"]),
            "overhead_vs_floor": ratio(mm["process"], floor),
            "overhead_target": overhead_target(floor),
            "overhead_target_met": (None if floor is None
                                    else mm["process"] <= overhead_target(floor))}
        print("\n" + "\n".join(mechanism_lines(Path(spec).stem, entry, results)))
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
