"""mmode batch and check on Dask: --cluster local (two worker processes started by
mmode) and --scheduler (a cluster started here with Dask's own commands), with the
real Singular; the local route is what the results are compared with."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

from conftest import FIXTURES, ROOT

distributed = pytest.importorskip("distributed")

from mmode.batch import dask as dask_backend  # noqa: E402
from mmode.cli import run_batch_command  # noqa: E402  # noqa: E402

MECHANISMS = ROOT / "mechanisms"
PAPER = ("four-bar-equal-links.yaml", "slider-crank-two-circles.yaml")
OTHERS = ("bennett-4r.yaml", "bricard-orthogonal-6r.yaml", "sarrus.yaml",
          "watt-six-bar-double-parallelogram.yaml")
SLOW = FIXTURES / "slow-dense-system.yaml"


def mmode(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "mmode", *map(str, args)],
                          capture_output=True, text=True, timeout=300, **kwargs)


def start_mmode(*args, **kwargs):
    # SIGINT must reach mmode as KeyboardInterrupt even when pytest runs in the
    # background (a background job inherits SIGINT ignored).
    return subprocess.Popen([sys.executable, "-m", "mmode", *map(str, args)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
                            **kwargs)


def processes():
    """pid: (parent pid, argv, environment) of every live process."""
    found = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/stat", "rb") as f:
                fields = f.read().rsplit(b")", 1)[1].split()
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
            with open(f"/proc/{pid}/environ", "rb") as f:
                environ = f.read().split(b"\0")
        except OSError:
            continue
        if fields[0] != b"Z":
            found[int(pid)] = (int(fields[1]), argv, environ)
    return found


def descendants(root):
    table, found, todo = processes(), set(), [root]
    while todo:
        parent = todo.pop()
        children = {pid for pid, (ppid, _, _) in table.items() if ppid == parent} - found
        found |= children
        todo += children
    return found


def own_copy(spec, folder):
    """The spec at a path of this test's own: computing() finds processes by the spec's
    path, and another test (on another pytest-xdist worker) may analyse the original."""
    copy = folder / spec.name
    shutil.copy(spec, copy)
    return copy


def computing(spec):
    """The `mmode analyze SPEC` process and its Singular processes (they carry
    MMODE_PARENT=<its pid>), once Singular computes; else None."""
    table = processes()
    for pid, (_, argv, _) in table.items():
        if b"analyze" in argv and str(spec).encode() in argv:
            tag = f"MMODE_PARENT={pid}".encode()
            singulars = [p for p, (_, _, env) in table.items() if tag in env]
            return (pid, singulars) if singulars else None
    return None


def wait_for(condition, seconds=60.0):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    return None


def comparable(summary_json):
    """The summary without what may differ between two runs of the same batch."""
    results = json.loads(summary_json)["results"]
    for result in results:
        del result["seconds"], result["cached"]
    return results


def reports(folder):
    found = {}
    for path in sorted(folder.iterdir()):
        report = json.loads(path.read_text())
        # the times, and which runner of the decomposition race (auto) won
        # answered first: they differ from run to run on either route
        del report["timings"], report["methods"]["decomposition"]
        found[path.name] = report
    return found


@pytest.fixture
def specs(tmp_path):
    """The paper's two mechanisms, four others of mechanisms/, and a bad spec."""
    folder = tmp_path / "specs"
    folder.mkdir()
    for name in PAPER + OTHERS:
        shutil.copy(MECHANISMS / name, folder / name)
    shutil.copy(FIXTURES / "undefined-symbol.yaml", folder / "undefined-symbol.yaml")
    return folder


@pytest.mark.singular
@pytest.mark.slow
def test_a_local_cluster_gives_the_local_results_and_the_same_cache(specs, tmp_path):
    local = mmode("check", specs, "--jobs", "2", "--no-cache", "--format", "json",
                  "--quiet", "--out", tmp_path / "local")
    cache = tmp_path / "cache"
    on_dask = mmode("check", specs, "--cluster", "local", "--jobs", "2", "--cache-dir", cache,
                    "--format", "json", "--quiet", "--out", tmp_path / "dask")
    assert on_dask.returncode == local.returncode == 2, on_dask.stderr  # the bad spec
    assert on_dask.stderr == ""
    assert comparable(on_dask.stdout) == comparable(local.stdout)
    assert reports(tmp_path / "dask") == reports(tmp_path / "local")

    results = {r["spec"].rsplit("/", 1)[1]: r for r in comparable(on_dask.stdout)}
    assert len(results) == 7  # every spec, the bad one too
    assert results["undefined-symbol.yaml"]["status"] == "bad-input"
    assert "undefined symbol 'z'" in results["undefined-symbol.yaml"]["message"]
    assert all(results[name]["status"] == "ok" for name in PAPER + OTHERS)
    # the paper: three modes of the 4-bar; two of the slider-crank, meeting tangentially
    # at two points
    assert results["four-bar-equal-links.yaml"]["summary"]["modes"] == 3
    assert results["slider-crank-two-circles.yaml"]["summary"] == {
        "modes": 2, "dof": [1, 1], "singular_points": 2, "tangential_meetings": 2}

    # the workers wrote the cache the local route reads
    again = mmode("check", specs, "--cache-dir", cache, "--format", "json", "--quiet")
    assert comparable(again.stdout) == comparable(local.stdout)
    cached = {r["spec"].rsplit("/", 1)[1]: r["cached"] for r in json.loads(again.stdout)["results"]}
    assert cached == {**{name: True for name in PAPER + OTHERS}, "undefined-symbol.yaml": False}


@pytest.mark.singular
@pytest.mark.slow
@pytest.mark.parametrize("retries, status, message", [
    (None, "timeout", "Singular step '01-decompose-minAss"),  # run again, to its limit
    ("0", "failed", "the Dask worker running it died, 1 time (see --retries)"),
], ids=["retried", "reported"])
def test_a_spec_whose_worker_is_killed_is_run_again_or_reported(tmp_path, retries, status,
                                                                message):
    shutil.copy(SLOW, tmp_path / "slow.yaml")
    shutil.copy(MECHANISMS / "sarrus.yaml", tmp_path / "sarrus.yaml")
    slow = tmp_path / "slow.yaml"
    proc = start_mmode("batch", tmp_path, "--cluster", "local", "--jobs", "2", "--no-cache",
                       "--timeout", "2", "--format", "json", "--quiet",
                       *(["--retries", retries] if retries else []))
    try:
        found = wait_for(lambda: computing(slow))
        assert found, "the slow spec's Singular did not start"
        analysis, singulars = found
        worker = processes()[analysis][0]
        os.kill(worker, signal.SIGKILL)
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    results = {r["spec"].rsplit("/", 1)[1]: r for r in json.loads(out)["results"]}
    assert results["sarrus.yaml"]["status"] == "ok"
    assert results["slow.yaml"]["status"] == status
    assert message in results["slow.yaml"]["message"]
    assert proc.returncode == {"timeout": 4, "failed": 3}[status]
    # the killed worker's analysis and its Singular died with it
    assert wait_for(lambda: not set(processes()) & {analysis, *singulars}, 10)


@pytest.mark.singular
@pytest.mark.slow
@pytest.mark.parametrize("sig, group, status, said", [
    (signal.SIGINT, True, 130, "mmode: interrupted\n"),  # Ctrl-C: to the whole group
    (signal.SIGTERM, False, 143, "mmode: terminated by SIGTERM\n"),
    (signal.SIGKILL, False, -9, None),  # no cleanup of mmode's: the workers die with it
], ids=["ctrl-c", "sigterm", "sigkill"])
def test_a_stopped_batch_leaves_no_worker_and_no_singular(sig, group, status, said, tmp_path):
    slow = own_copy(SLOW, tmp_path)
    proc = start_mmode("batch", slow, MECHANISMS / "sarrus.yaml", "--cluster", "local",
                       "--jobs", "2", "--no-cache", "--timeout", "60", "--quiet",
                       start_new_session=True)
    try:
        assert wait_for(lambda: computing(slow)), "the slow spec's Singular did not start"
        left = descendants(proc.pid)  # the workers, the analysis, its Singular processes
        (os.killpg if group else os.kill)(proc.pid, sig)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == status
    if said is not None:
        assert err == said
    assert wait_for(lambda: not set(processes()) & left, 10), "processes left behind"


@pytest.fixture
def scheduler(tmp_path):
    """A Dask cluster of Dask's own commands: a scheduler and two single-threaded
    workers, in another working folder, with a cache folder of their own."""
    started = []
    try:
        address_file = tmp_path / "scheduler.json"
        started.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
             "--port", "0", "--no-dashboard", "--scheduler-file", str(address_file)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True))
        assert wait_for(lambda: address_file.exists() and address_file.stat().st_size, 60)
        address = json.loads(address_file.read_text())["address"]
        elsewhere = tmp_path / "workers"
        elsewhere.mkdir()
        started.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nworkers", "2",
             "--nthreads", "1", "--no-dashboard", "--memory-limit", "0"],
            cwd=elsewhere, env=dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "worker-cache"),
                                    MMODE_CORES="1"),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True))
        with distributed.Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        yield address
    finally:
        for proc in reversed(started):
            proc.terminate()
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()


@pytest.mark.singular
@pytest.mark.slow
def test_a_running_cluster_gives_the_local_results_and_reports_what_fails(
        scheduler, tmp_path, monkeypatch, capsys):
    folder = tmp_path / "specs"
    folder.mkdir()
    for name in PAPER:
        shutil.copy(MECHANISMS / name, folder / name)
    monkeypatch.chdir(tmp_path)  # relative paths: the workers work in another folder
    first = mmode("check", "specs", "--scheduler", scheduler, "--format", "json", "--quiet")
    assert first.returncode == 0, first.stdout + first.stderr
    local = mmode("check", "specs", "--no-cache", "--format", "json", "--quiet")
    assert comparable(first.stdout) == comparable(local.stdout)
    assert len(list((tmp_path / "worker-cache" / "mmode").glob("*/*.json"))) == 2
    again = mmode("check", "specs", "--scheduler", scheduler, "--format", "json", "--quiet")
    assert [r["cached"] for r in json.loads(again.stdout)["results"]] == [True, True]

    gone = tmp_path / "gone.yaml"  # seen by mmode, not by the workers
    assert run_batch_command([gone], scheduler=scheduler, quiet=True, no_cache=True,
                             output_format="json") == 2
    (result,) = json.loads(capsys.readouterr().out)["results"]
    assert result["message"].startswith(f"{gone}: the Dask worker tcp://127.0.0.1:")
    assert result["message"].endswith(" cannot read it: the workers must see the specs at "
                                      "the paths mmode is given (a shared folder)")

    not_a_folder = tmp_path / "a-file"  # a task that keeps failing: its report cannot
    not_a_folder.write_text("")         # be written there
    r = mmode("batch", folder / PAPER[0], "--scheduler", scheduler, "--retries", "1",
              "--no-cache", "--out", not_a_folder / "reports", "--format", "json", "--quiet")
    assert r.returncode == 2, r.stderr  # as on the local route: that spec failed its write
    (result,) = json.loads(r.stdout)["results"]
    assert result["status"] == "write-failed"
    assert result["message"].startswith("cannot write ")
    assert result["message"].endswith(": Not a directory on the Dask worker")

    # mmode stopped: the workers live on, this batch's analyses do not
    slow = own_copy(SLOW, tmp_path)
    proc = start_mmode("batch", slow, "--scheduler", scheduler, "--no-cache", "--timeout", "60",
                       "--quiet")
    try:
        found = wait_for(lambda: computing(slow))
        assert found, "the slow spec's Singular did not start"
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 143 and err == "mmode: terminated by SIGTERM\n"
    analysis, singulars = found
    assert wait_for(lambda: not set(processes()) & {analysis, *singulars}, 10)

    monkeypatch.setattr(dask_backend, "__version__", "0.0.1")
    assert run_batch_command([folder], scheduler=scheduler, quiet=True) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"mmode: --scheduler {scheduler}: the Dask worker tcp://127.0.0.1:")
    assert err.endswith(" has mmode 0.1.0, this is mmode 0.0.1: give the workers the same "
                        "version\n")


@pytest.mark.parametrize("options, message", [
    ({"scheduler": "tcp://127.0.0.1:8786", "cluster": "local"},
     "--scheduler and --cluster: give one of them"),
    ({"scheduler": "tcp://127.0.0.1:8786", "jobs": 2},
     "--jobs: not with --scheduler (its workers decide how many specs run at once)"),
    ({"retries": 1}, "--retries: only with --scheduler or --cluster"),
])
def test_dask_options_that_cannot_work_are_bad_input(options, message, capsys):
    assert run_batch_command([MECHANISMS / "sarrus.yaml"], **options) == 2
    assert capsys.readouterr().err == f"mmode: {message}\n"


def test_a_scheduler_out_of_reach_is_said_in_one_line(capsys, monkeypatch):
    monkeypatch.setattr(dask_backend, "CONNECT_TIMEOUT", 1)
    assert run_batch_command([MECHANISMS / "sarrus.yaml"], scheduler="tcp://127.0.0.1:9") == 2
    err = capsys.readouterr().err
    # what is in the brackets is Dask's own words
    assert err.startswith("mmode: --scheduler tcp://127.0.0.1:9: cannot reach a Dask "
                          "scheduler there (")
    assert err.endswith(")\n") and err.count("\n") == 1


@pytest.mark.singular
@pytest.mark.slow  # a Dask cluster's start, about 2.5 s: with the other cluster tests
def test_a_second_local_cluster_on_the_machine_says_nothing_of_dask_ports(tmp_path):
    # Another Dask (or anything) holding 8787, Dask's default HTTP port, made every
    # `--cluster local` batch print Dask's "Port 8787 is already in use" warning on stderr.
    import socket
    with socket.socket() as holder:
        try:
            holder.bind(("", 8787))
        except OSError:
            pass  # held already: the case itself
        holder.listen()
        run = mmode("batch", MECHANISMS / "four-bar-equal-links.yaml", "--cluster", "local",
                    "--jobs", "1", "--no-cache", "--quiet", "--out", tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""
