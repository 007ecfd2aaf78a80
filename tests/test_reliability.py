"""Whatever stops mmode stops its Singular; limits of time and memory; clean errors
for bad options.  Real Singular wherever a Singular process is involved."""

import dataclasses
import os
import signal
import stat
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import FIXTURES, ROOT
from mmode.cli import run_analyze
from mmode.algebra.polynomials import to_singular
from mmode.spec.reader import load_spec

SLOW = FIXTURES / "slow-dense-system.yaml"
HUNGRY = FIXTURES / "memory-hungry-system.yaml"
FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
SLIDER_CRANK = ROOT / "mechanisms" / "slider-crank-two-circles.yaml"


def singulars_of(parent: int) -> list[int]:
    """Live processes started by the mmode process ``parent`` (they carry
    MMODE_PARENT=<pid> in their environment)."""
    tag = f"MMODE_PARENT={parent}".encode()
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                environ = f.read().split(b"\0")
            with open(f"/proc/{pid}/stat", "rb") as f:
                state = f.read().rsplit(b")", 1)[1].split()[0]
        except OSError:
            continue
        if tag in environ and state != b"Z":
            found.append(int(pid))
    return found


def _start_mmode(*args):
    # The stop signals must reach mmode with their default actions even when pytest
    # itself runs in the background (SIGINT ignored) or under nohup (SIGHUP ignored).
    from helpers import default_dispositions
    return subprocess.Popen(
        [sys.executable, "-m", "mmode", "analyze", *map(str, args)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        preexec_fn=default_dispositions())


def _wait_for(condition, seconds=20.0):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return False


@pytest.mark.singular
@pytest.mark.parametrize("sig, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143),
                                         (signal.SIGHUP, 129), (signal.SIGKILL, -9)])
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_a_stopped_mmode_leaves_no_singular(sig, status):
    proc = _start_mmode(SLOW, "--timeout", "120", "--format", "json")
    try:
        # the two racing decompositions are computing
        assert _wait_for(lambda: len(singulars_of(proc.pid)) >= 2), "no Singular started"
        time.sleep(1.0)
        os.kill(proc.pid, sig)
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == status
        if sig != signal.SIGKILL:
            name = {signal.SIGINT: "interrupted"}.get(sig, f"terminated by {sig.name}")
            assert err == f"mmode: {name}\n"
        time.sleep(2.0)
        assert singulars_of(proc.pid) == []
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


@pytest.mark.singular
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_the_whole_analysis_is_bounded_by_max_time(capsys):
    start = time.monotonic()
    status = run_analyze(SLOW, output_format="json", timeout=100, max_time=3)
    elapsed = time.monotonic() - start
    captured = capsys.readouterr()
    assert status == 4
    assert elapsed < 3 + 5
    assert captured.err == ("mmode: the analysis hit its time limit (--max-time) in step "
                            "'01-decompose-minAssChar'\n") or captured.err == (
        "mmode: the analysis hit its time limit (--max-time) in step "
        "'01-decompose-minAssGTZ'\n")
    assert '"status": "timeout"' in captured.out


@pytest.mark.singular
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_a_run_out_of_memory_is_reported_with_what_finished(capsys):
    status = run_analyze(HUNGRY, output_format="json", timeout=120, memory_limit="64M")
    captured = capsys.readouterr()
    assert status == 4
    assert captured.err.startswith("mmode: Singular step '01-decompose-minAss")
    assert captured.err.endswith("' ran out of memory: it hit the limit of 64 MiB "
                                 "(raise it with --memory-limit)\n")
    assert '"status": "out-of-memory"' in captured.out
    assert '"the motion modes"' in captured.out  # in not_computed


@pytest.mark.parametrize("text, message", [
    ("lots", "mmode: --memory-limit: 'lots' is not a size (e.g. 2G, 512M, none)\n"),
    ("1M", "mmode: --memory-limit: '1M' is below 64M, too little for Singular\n"),
])
def test_a_bad_memory_limit_is_bad_input(text, message, capsys):
    assert run_analyze(FOUR_BAR, memory_limit=text) == 2
    assert capsys.readouterr().err == message


def test_keep_scripts_where_no_folder_can_be_made_is_bad_input(capsys, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    status = run_analyze(FOUR_BAR, keep_scripts=blocker / "sub")
    assert status == 2
    assert capsys.readouterr().err == (f"mmode: --keep-scripts {blocker / 'sub'}: cannot "
                                       "create a folder there (Not a directory)\n")


def test_a_bad_spec_is_said_first_where_singular_is_missing(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))  # no Singular here
    monkeypatch.delenv("MMODE_SINGULAR", raising=False)
    status = run_analyze(FIXTURES / "undefined-symbol.yaml")
    assert status == 2
    assert "undefined symbol" in capsys.readouterr().err


def test_a_step_that_fails_midway_writes_what_finished_and_exits_3(capsys, monkeypatch):
    """The pipeline's report of a failed step (status failed, the modes found before
    it) is written, its message is one line on stderr, and the exit status is 3."""
    import json
    from mmode.pipeline import analysis
    from mmode.singular import Replay, Runner
    case = ROOT / "tests" / "golden" / "parabola-and-tangent-line"
    replay = Replay.of_recording(case / "recorded")

    def garbled(singular, script, *, step, **kw):
        if step.endswith("-points"):
            from mmode.errors import SingularFailed
            raise SingularFailed(step, "garbage in its output")
        return replay.run(singular, script, step=step, **kw)

    real_analyze = analysis.analyze
    monkeypatch.setattr(analysis, "analyze", lambda mechanism, options: real_analyze(
        mechanism, dataclasses.replace(options, runner=Runner(garbled, replay.first))))
    status = run_analyze(case / "spec.yaml", output_format="json")
    captured = capsys.readouterr()
    report = json.loads(captured.out)
    assert status == 3
    assert report["status"] == "failed" and len(report["modes"]) == 2
    assert report["not_computed"] == [
        "the singular points and the local analysis there",
        "the coordinates of the points of the dimension-0 parts and the local analysis there"]
    assert [p["dimension"] for p in report["singular_set"]] == [0]  # the prime, unsplit
    assert captured.err.count("\n") == 1 and "03-points" in captured.err
    assert "garbage in its output" in captured.err


def test_a_broken_singular_is_named(capsys, tmp_path):
    broken = tmp_path / "Singular"
    broken.write_text("#!/bin/sh\necho 'this is no Singular'\nexit 1\n")
    broken.chmod(broken.stat().st_mode | stat.S_IEXEC)
    status = run_analyze(FOUR_BAR, singular_path=str(broken))
    assert status == 3
    err = capsys.readouterr().err
    assert err.startswith(f"mmode: Singular ({broken}) failed in step '01-decompose")
    assert err.count("\n") == 1


@pytest.mark.singular
def test_concurrent_runs_sharing_keep_scripts_do_not_mix(tmp_path):
    keep = tmp_path / "kept"
    specs = [FOUR_BAR, SLIDER_CRANK, FOUR_BAR, SLIDER_CRANK]

    def run(spec):
        return subprocess.run([sys.executable, "-m", "mmode", "analyze", str(spec),
                               "--format", "json", "--keep-scripts", str(keep)],
                              capture_output=True, text=True, timeout=300)

    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(run, specs))
    assert [r.returncode for r in results] == [0, 0, 0, 0]
    folders = sorted(keep.iterdir())
    assert len(folders) == 4
    for spec, r in zip(specs, results):
        line = r.stderr.splitlines()[0]
        assert line.startswith(f"mmode: keeping the scripts in {keep}/{spec.stem}-")
    for folder in folders:
        scripts = sorted(folder.glob("*.sing"))
        outputs = sorted(folder.glob("*.out"))
        assert scripts and [s.stem for s in scripts] == [o.stem for o in outputs]
        for script in scripts:  # each file is the step it is named after
            assert f"step '{script.stem}'" in script.read_text()
        # and the folder's decomposition is of its own mechanism's equations
        mechanism = load_spec(SLIDER_CRANK if folder.name.startswith("slider") else FOUR_BAR)
        names = [f"v{k + 1}" for k in range(len(mechanism.variables))]
        equations = ",".join(to_singular(p, names) for p in mechanism.equations).replace(" ", "")
        decompositions = [s for s in scripts if "-decompose" in s.name]
        assert decompositions and all(equations in s.read_text().replace(" ", "")
                                      for s in decompositions)


def test_error_lines_escape_what_the_spec_put_in_them(tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_text('name: t\nvariables: [x]\nequations: [x]\n"k\\e]0;pwned\\ak\\u202e": 1\n')
    assert run_analyze(spec) == 2
    err = capsys.readouterr().err
    assert "\x1b" not in err and "\u202e" not in err and "\a" not in err
    assert err == (f"mmode: {spec}:4:1: 'k\\x1b]0;pwned\\x07k\\u202e': unknown key "
                   "(known keys: name, description, source, variables, angles, rotations, "
                   "symmetries, parameters, equations, planar_linkage, spatial_linkage, "
                   "drawing, expected)\n")


@pytest.mark.singular
def test_the_real_root_counts_stay_inside_the_time_limit():
    import io
    import json
    out = io.StringIO()
    start = time.monotonic()
    status = run_analyze(FIXTURES / "four-bar-with-a-ground-pivot-far-away.yaml",
                         output_format="json", out=out, timeout=5)
    # bounded by the limit (a hang would run on): generous, a loaded machine is slower
    assert time.monotonic() - start < 60
    report = json.loads(out.getvalue())
    (mode,) = report["modes"]
    if status == 0:  # the certificate finished within its 5 s
        assert mode["real_points"] is False  # by hand: the loop cannot close (see the spec)
    else:  # it did not (a loaded machine): said, and not ok
        assert status == 6 and report["status"] == "incomplete"
        assert mode["real_points"] is None
        assert any("real points" in line for line in report["not_computed"])


@pytest.mark.singular
def test_a_long_stage_says_it_is_still_running(monkeypatch, capsys):
    from mmode.pipeline import analysis
    monkeypatch.setattr(analysis, "HEARTBEAT_SECONDS", 0.5)
    status = run_analyze(SLOW, output_format="json", timeout=1.6, progress=True)
    assert status == 4
    lines = capsys.readouterr().err.splitlines()
    assert lines[0] == "mmode: motion modes, singular loci, where modes meet ..."
    beats = [l for l in lines if l.startswith("mmode: motion modes, singular loci, where "
                                              "modes meet: still running, ")]
    assert len(beats) >= 2


@pytest.mark.singular
@pytest.mark.parametrize("power", ["(10^64)^7", "(10^64)^64*(10^64)^7"])
def test_coordinates_past_the_floats_are_reported_exactly(tmp_path, power):
    import io
    import json
    spec = tmp_path / "spec.yaml"  # two lines meeting at (10^448 or 10^4544, 0), by hand
    spec.write_text(f'name: t\nvariables: [x, y]\nequations: ["(x - {power})*y"]\n')
    out = io.StringIO()
    assert run_analyze(spec, output_format="json", out=out) == 0
    (point,) = json.loads(out.getvalue())["singular_points"]
    assert point["coordinates"] == ["1" + "0" * (448 if power.count("^") == 2 else 4544), "0"]
    assert point["numeric"] == ["inf", "0"]


@pytest.mark.singular
def test_a_coefficient_of_4097_digits_is_read_back_from_singular(tmp_path):
    import io
    import json
    spec = tmp_path / "spec.yaml"
    spec.write_text('name: t\nvariables: [x, y]\nequations: ["(10^64)^64 * x - 1", "y^2 - 2*x"]\n')
    out = io.StringIO()
    assert run_analyze(spec, output_format="json", out=out) == 0
    (mode,) = json.loads(out.getvalue())["modes"]  # y = +-sqrt(2)*10^-2048: one prime
    assert mode["dimension"] == 0
    assert any("1" + "0" * 4096 in g for g in mode["generators"])


@pytest.mark.singular
def test_a_variable_named_a_is_never_mistaken_for_the_field_generator(tmp_path):
    import io
    import json
    spec = tmp_path / "spec.yaml"  # the line a = 1 meets the circle at y = +-sqrt(3)
    spec.write_text("name: t\nvariables: [a, y]\nequations: ['(a^2 + y^2 - 4)*(a - 1)']\n")
    out = io.StringIO()
    assert run_analyze(spec, output_format="json", out=out) == 0
    points = json.loads(out.getvalue())["singular_points"]
    assert len(points) == 2 and {p["coordinates"][1] for p in points} == {"sqrt(3)", "-sqrt(3)"}
    for p in points:
        assert p["field"]["minpoly"].startswith("alpha^2")
        cone = " ".join(p["tangent_cone"]["generators"] +
                        [g for c in p["tangent_cone"]["components"] for g in c["generators"]])
        assert "alpha" in cone  # the cone's lines have slopes in Q(sqrt 3) ...
        assert "a" in cone.replace("alpha", "")  # ... and the variable a appears as itself


@pytest.mark.singular
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_ctrl_c_at_any_moment_exits_130_with_one_line():
    # from the moment mmode's own code runs (its first Singular starts: the interpreter's
    # start and runpy's imports before that are Python's): while the rest of mmode
    # imports, during the analysis, or after the report: never a traceback, click's
    # 'Aborted!' (exit 1) or a bare death by SIGINT
    for delay in (0.0, 0.05, 0.15, 0.3, 0.5):
        proc = _start_mmode(FOUR_BAR, "--format", "json")
        _wait_for(lambda: singulars_of(proc.pid) or proc.poll() is not None, 30)
        time.sleep(delay)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
        # 130, or (about 1 run in 30, seen only right at the start) a death by SIGINT
        # after the same one line, which a shell reports as 130 all the same
        assert proc.returncode in (0, 130, -signal.SIGINT), (delay, proc.returncode, err)
        assert "Traceback" not in err and "Aborted" not in err, (delay, err)
        if proc.returncode != 0:
            assert err.endswith("mmode: interrupted\n"), (delay, err)
        time.sleep(0.5)
        assert singulars_of(proc.pid) == []


@pytest.mark.singular
def test_a_certificate_cut_off_says_so(monkeypatch):
    import io
    import json
    from mmode.stages import real
    monkeypatch.setattr(real, "REAL_POINTS_SECONDS", 0.001)
    out = io.StringIO()
    status = run_analyze(FIXTURES / "four-bar-with-a-ground-pivot-far-away.yaml",
                         output_format="json", out=out)
    report = json.loads(out.getvalue())
    # the report stands, but it is not complete: exit status 6 (issue 22, point 3)
    assert status == 6 and report["status"] == "incomplete"
    assert report["modes"][0]["real_points"] is None
    assert report["not_computed"] == [
        "whether V1 has real points (the real-points certificate did not finish within "
        "0.001 s)"]


def test_the_cpu_limit_holds_where_the_memory_limit_cannot_be_set():
    # under `ulimit -v` (CI runners, clusters) the address-space limit is refused; the
    # CPU-time backstop must still be set
    code = ("import subprocess; from mmode.singular import children as processes; "
            "p = processes.start(['sleep', '30'], memory_limit=1 << 40, cpu_seconds=5, "
            "stdout=subprocess.DEVNULL); "
            "print(open(f'/proc/{p.pid}/limits').read()); processes.kill_all()")
    r = subprocess.run(["bash", "-c", f'ulimit -v 4000000; exec "{sys.executable}" -c "{code}"'],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    cpu = next(line for line in r.stdout.splitlines() if line.startswith("Max cpu time"))
    assert cpu.split()[3:5] == ["15", "20"]  # 5 s + 10 s of slack, hard 5 s more
    memory = next(line for line in r.stdout.splitlines() if line.startswith("Max address"))
    assert memory.split()[3] == str(4000000 * 1024)  # clamped to what mmode was given


def test_a_singular_killed_by_sigkill_hints_at_memory(tmp_path, capsys):
    fake = tmp_path / "Singular"
    fake.write_text("#!/bin/sh\nkill -KILL $$\n")
    fake.chmod(0o755)
    assert run_analyze(FOUR_BAR, singular_path=str(fake)) == 3
    err = capsys.readouterr().err
    assert "killed by SIGKILL (by the kernel's out-of-memory killer, if the machine or its " \
           "container ran out of memory; see --memory-limit)" in err


def test_bad_keep_scripts_is_said_before_a_missing_singular(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.delenv("MMODE_SINGULAR", raising=False)
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    assert run_analyze(FOUR_BAR, keep_scripts=blocker / "sub") == 2


@pytest.mark.singular
def test_a_reader_that_goes_away_is_no_error():
    proc = subprocess.Popen([sys.executable, "-m", "mmode", "analyze", str(FOUR_BAR)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # `mmode analyze ... | head -c 0`
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 141  # 128 + SIGPIPE, as for any filter
    assert err == ""
