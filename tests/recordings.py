"""Golden cases' recordings: what Singular printed for each step a case's analysis
used, its JSON report and its terminal report, under tests/golden/<case>/recorded/.

Refresh them (after a change that alters what mmode asks Singular, or what it
reports) with

    python tests/recordings.py [--fresh] [CASE ...]

and read the diff of tests/golden/*/recorded/report.* before committing it: that
diff is the change's effect on every golden case.  Each race (decompositions,
formulations) is won by the runner that won it in the previous recording, so the
diff is not blurred by which runner was faster this time; --fresh races them all.  tests/test_recorded.py replays
the recordings without Singular."""

from __future__ import annotations

from mmode.report.document import to_json
import io
import json
import re
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"


def normalised(report: dict) -> dict:
    """The report without what differs between two runs of the same analysis: the
    times (the run names stay: they say which runner won each race) and the binary."""
    report = json.loads(json.dumps(report))
    runs = report.get("timings", {}).get("runs", {})
    report["timings"] = {"runs": {step: 0 for step in runs}, "stages": {}}
    report["singular"]["path"] = "Singular"
    report["mechanism"]["file"] = Path(report["mechanism"]["file"]).name
    return report


_TIMES = re.compile(r"\d+ runs?, [\d.]+ s in Singular")
_BINARY = re.compile(r"\((/[^)]*|replay)\)")


def normalised_text(text: str) -> str:
    return _BINARY.sub("(Singular)", _TIMES.sub("N runs, T s in Singular", text))


def terminal_text(report) -> str:
    from mmode.report.formats import OutputFormat
    out = io.StringIO()
    out.write(OutputFormat("terminal").formatter(out, wide=True).format(report))
    return out.getvalue()


def _sticky_runner(previous: set[str]):
    """A live runner whose races are won by the runner that won them in the previous
    recording (the others of that step are not run), so that a refresh's diff shows
    what the change did, not which runner happened to be faster this time.  Steps the
    previous recording did not have run as usual."""
    from mmode.errors import SingularFailed
    from mmode.singular import LIVE, Runner
    numbers = {w.split("-", 1)[0] for w in previous}

    def recorded_loser(step: str) -> bool:
        return step not in previous and step.split("-", 1)[0] in numbers

    def run(singular, script, *, step, **kw):
        if recorded_loser(step):
            raise SingularFailed(step, "not the runner the previous recording used")
        return LIVE.run(singular, script, step=step, **kw)

    def first(singular, scripts, **kw):
        kept = {k: v for k, v in scripts.items() if not recorded_loser(k)} or scripts
        return LIVE.first(singular, kept, **kw)

    return Runner(run=run, first=first)


def record(case: Path, fresh: bool = False) -> None:
    from mmode.pipeline import analysis
    from mmode.singular import LIVE, find_singular
    from mmode.singular.runner import script_digest
    from mmode.spec.reader import load_spec
    spec = case / "spec.yaml"
    folder = case / "recorded"
    previous = folder / "report.json"
    runner = LIVE if fresh or not previous.is_file() else _sticky_runner(
        set(json.loads(previous.read_text())["timings"]["runs"]))
    with tempfile.TemporaryDirectory() as kept:
        options = analysis.Options(find_singular(), timeout=300, keep_dir=Path(kept),
                                   runner=runner)
        report = analysis.analyze(load_spec(spec), options)
        if report.status != "ok":
            raise SystemExit(f"{case.name}: status {report.status}: not recorded")
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        digests = {}
        for step in to_json(report)["timings"]["runs"]:
            shutil.copy(Path(kept) / f"{step}.out", folder / f"{step}.out")
            digests[step] = script_digest((Path(kept) / f"{step}.sing").read_text())
        (folder / "scripts.json").write_text(json.dumps(digests, indent=1, sort_keys=True)
                                             + "\n")
    data = normalised(to_json(report))
    (folder / "report.json").write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    (folder / "report.txt").write_text(normalised_text(terminal_text(report)))


def main(names: list[str]) -> None:
    fresh = "--fresh" in names
    names = [n for n in names if n != "--fresh"]
    cases = [GOLDEN / n for n in names] if names else sorted(p.parent for p in
                                                              GOLDEN.glob("*/spec.yaml"))
    for case in cases:
        record(case, fresh)
        print(f"recorded {case.name}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
