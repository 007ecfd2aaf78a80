"""Reliability, round three (issue 23): every formatter bounded, options validated as
data, children given their paths after '--', a batch that loses nothing, a cache that
cannot decide a verdict, Singular's output and processes under control."""

import json
import os
import subprocess
import sys

import pytest

from conftest import FIXTURES, ROOT
from mmode.report.terminal import _wrap_items

REPORTS = FIXTURES / "reports"
HUGE = "1" + "0" * 120  # 10^120: 121 digits, longer than any terminal line


def mmode(*args, timeout=60, **kwargs):
    """mmode in a process of its own, so that a hang is a failed test, not a stuck run."""
    return subprocess.run([sys.executable, "-m", "mmode", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, **kwargs)


def report_with_generators(tmp_path, generators):
    data = json.loads((REPORTS / "four-bar-equal-links.json").read_text())
    data["modes"][0]["generators"] = generators
    path = tmp_path / "report.json"
    path.write_text(json.dumps(data))
    return path


# -- 1. wrapping always makes progress -------------------------------------------------

@pytest.mark.parametrize("text, width, lines", [
    # the term after the sign is longer than the line: it stands alone, once
    (f"x - {HUGE}*y", 100, ["x", f"  - {HUGE}*y"]),
    # ... and what follows it goes on
    (f"x - {HUGE}*y + z", 100, ["x", f"  - {HUGE}*y", "  + z"]),
    (f"{HUGE}*y + x", 30, [f"{HUGE}*y", "  + x"]),
    # a generator without a sign is never cut
    (HUGE, 30, [HUGE]),
    # short items still share a line
    ("a + b, c - d, e", 10, ["a + b,", "c - d, e"]),
])
def test_a_term_longer_than_the_line_stands_alone(text, width, lines):
    assert _wrap_items(text, width) == lines


def test_the_terminal_report_of_a_121_digit_coefficient_ends(tmp_path):
    report = report_with_generators(tmp_path, [f"x - {HUGE}*y", "c2 - 1"])
    done = mmode("report", report, timeout=20)
    assert done.returncode == 0, done.stderr
    assert [line.strip() for line in done.stdout.splitlines()].count(f"- {HUGE}*y,") == 1


# -- 2. time limits are data: a finite positive number, or inf/none --------------------

FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"


@pytest.mark.parametrize("option", ["--timeout", "--max-time"])
@pytest.mark.parametrize("value, message", [
    ("nan", "'nan' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("-1", "'-1' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("0", "'0' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("1e400", "'1e400' is not a finite number of seconds >= 0.1 (nor inf or none)."),
    ("ten", "'ten' is not a number of seconds (nor inf or none)."),
])
def test_a_time_limit_that_is_no_number_of_seconds_is_bad_input(option, value, message):
    done = mmode("analyze", FOUR_BAR, option, value)
    assert done.returncode == 2
    assert done.stderr.splitlines()[-1] == f"Error: Invalid value for '{option}': {message}"


def test_the_help_says_inf_or_none_means_no_limit():
    text = " ".join(mmode("analyze", "--help").stdout.split())
    assert "Time limit in seconds for each Singular run; inf or none: no limit." in text
    assert "of a spec, or inf or none: no limit" in text


@pytest.mark.singular
@pytest.mark.parametrize("value", ["inf", "Infinity", "none", "1e308"])
def test_no_time_limit_or_a_huge_one_analyses(value):
    done = mmode("analyze", FOUR_BAR, "--format", "json", "--timeout", value,
                 "--max-time", value)
    assert done.returncode == 0, done.stderr
    assert len(json.loads(done.stdout)["modes"]) == 3  # the paper's 4-bar: three modes


# -- 3. children get their paths after '--' --------------------------------------------

@pytest.mark.singular
def test_specs_named_like_options_or_stdin_are_analysed_as_files(tmp_path):
    names = ["--help.yaml", "--wide", "-"]
    for name in names:
        (tmp_path / name).write_text(FOUR_BAR.read_text())
    done = mmode("batch", "--no-cache", "--format", "json", "-q", "--", *names, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    rows = {r["spec"]: (r["status"], r["summary"]["modes"]) for r in json.loads(done.stdout)["results"]}
    assert rows == {name: ("ok", 3) for name in names}


# -- 4. a batch loses nothing -------------------------------------------------------------

SLIDER_CRANK = ROOT / "mechanisms" / "slider-crank.yaml"


@pytest.fixture
def unwritable_folder(tmp_path):
    """(folder, the error a write there gets): a full tmpfs where the tests may mount one
    (root), else a read-only folder (as root a mode does not stop writes)."""
    folder = tmp_path / "full"
    folder.mkdir()
    mounted = os.geteuid() == 0 and subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(folder)],
        capture_output=True).returncode == 0
    if mounted:
        try:
            fd = os.open(folder / "filler", os.O_WRONLY | os.O_CREAT)
            try:  # every block taken
                while os.write(fd, b"\0" * 4096):
                    pass
            except OSError:
                pass
            os.close(fd)
            yield folder, "No space left on device"
        finally:
            subprocess.run(["umount", "-l", str(folder)], check=True)
    elif os.geteuid() == 0:
        pytest.skip("root cannot mount a tmpfs here: no folder it cannot write")
    else:
        folder.chmod(0o555)
        yield folder, "Permission denied"
        folder.chmod(0o755)


def leftovers(folder):
    return sorted(p.name for p in folder.rglob("*") if p.is_file() and p.name != "filler")


@pytest.mark.singular
def test_reports_that_cannot_be_written_fail_their_spec_only(tmp_path, unwritable_folder):
    out, why = unwritable_folder
    junit = tmp_path / "junit.xml"
    done = mmode("batch", "--no-cache", "-q", "--out", out, "--junit", junit,
                 FOUR_BAR, SLIDER_CRANK)
    assert done.returncode == 2, done.stderr
    lines = done.stdout.splitlines()
    # both specs analysed and shown, each with the file it could not write
    assert lines[2].split()[-2:] == ["s", "write-failed"] and lines[2].split()[-7] == "3"
    for spec in (FOUR_BAR, SLIDER_CRANK):
        assert f"{spec}: cannot write {out / (spec.stem + '.json')}: {why}" in lines
    assert lines[-1] == "0 of 2 ok"
    xml = junit.read_text()
    assert 'errors="2"' in xml and xml.count('type="write-failed"') == 2
    assert leftovers(out) == []  # no temporary file left behind


@pytest.mark.singular
def test_a_cache_that_cannot_be_written_warns_once_and_the_check_decides(unwritable_folder):
    cache, why = unwritable_folder
    done = mmode("check", "-q", "--cache-dir", cache, FOUR_BAR, SLIDER_CRANK)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.splitlines()[-1] == "2 of 2 ok"
    warning, = done.stderr.splitlines()
    assert warning.startswith(f"mmode: warning: cache entry not written: {cache}/")
    assert warning.endswith(f".json: {why} (results are not cached)")
    assert leftovers(cache) == []


@pytest.mark.singular
def test_a_spec_of_a_240_character_name_is_written_to_out(tmp_path):
    spec = tmp_path / ("a" * 240 + ".yaml")  # legal: NAME_MAX is 255
    spec.write_text(FOUR_BAR.read_text())
    out = tmp_path / "out"
    done = mmode("batch", "--no-cache", "-q", "--out", out, spec)
    assert done.returncode == 0, done.stderr
    assert len(json.loads((out / ("a" * 240 + ".json")).read_text())["modes"]) == 3
    assert [p.name for p in out.iterdir()] == ["a" * 240 + ".json"]


@pytest.mark.singular
@pytest.mark.parametrize("option, what", [
    ("--keep-scripts", "--keep-scripts: cannot write {folder}/"),
    ("--plots", "--plots: cannot write {folder}"),  # matplotlib names no file
])
def test_analyze_keeps_its_report_where_kept_files_cannot_be_written(
        unwritable_folder, option, what):
    folder, why = unwritable_folder
    done = mmode("analyze", FOUR_BAR, "--format", "json", option, folder)
    assert done.returncode == 0, done.stderr
    assert len(json.loads(done.stdout)["modes"]) == 3
    warnings = [line for line in done.stderr.splitlines() if "warning" in line]
    assert len(warnings) == 1 and warnings[0].startswith("mmode: warning: " + what.format(
        folder=folder)), done.stderr
    assert why in warnings[0]


# -- 5. a cache that cannot decide a verdict ----------------------------------------------

def four_bar_expecting_two_modes(tmp_path):
    """The paper's 4-bar (3 modes, 3 points) with an expected: block that is false."""
    text = FOUR_BAR.read_text()
    head = text[:text.index("expected:")]
    spec = tmp_path / "four-bar.yaml"
    spec.write_text(head + "expected:\n  modes: 2\n  singular_points: 1\n")
    return spec


def check(spec, cache, config):
    return mmode("check", "-q", "--format", "json", "--cache-dir", cache, spec,
                 env=dict(os.environ, XDG_CONFIG_HOME=str(config)))


def entries(cache):
    return [p for p in cache.rglob("*.json")]


def forged(entry):
    """What someone who can write the cache folder puts there: the report with the
    modes and points the false expected: block wants (plain JSON, or the entry's own
    first line kept above the forged report)."""
    text = entry.read_text()
    header, _, body = text.partition("\n")
    report = json.loads(body if header.startswith("mmode-cache-entry") else text)
    report["modes"] = report["modes"][:2]
    report["singular_points"] = report["singular_points"][:1]
    return report, header


@pytest.mark.singular
@pytest.mark.parametrize("keep_header", [False, True])
def test_a_forged_cache_entry_does_not_pass_the_check(tmp_path, keep_header):
    spec, cache, config = four_bar_expecting_two_modes(tmp_path), tmp_path / "c", tmp_path / "k"
    first = check(spec, cache, config)
    assert first.returncode == 5, first.stderr  # the truth: 3 modes, 3 points
    entry, = entries(cache)
    report, header = forged(entry)
    entry.write_text((header + "\n" if keep_header else "") + json.dumps(report))
    again = check(spec, cache, config)
    assert again.returncode == 5, again.stdout  # recomputed, not taken from the entry
    result, = json.loads(again.stdout)["results"]
    assert (result["cached"], result["summary"]["modes"]) == (False, 3)
    assert again.stderr.splitlines() == [
        f"mmode: warning: cache entry ignored: {entry}: not written by this user's mmode "
        "(its authentication fails) (recomputed)"]


@pytest.mark.singular
@pytest.mark.parametrize("plant, why", [
    (lambda path: path.write_text("{}"), "not written by this user's mmode (its "
                                         "authentication fails)"),
    (lambda path: path.write_text("[" * 100000 + "]" * 100000),
     "not written by this user's mmode (its authentication fails)"),
    (lambda path: os.mkfifo(path), "not a regular file"),
    (lambda path: path.symlink_to("/dev/zero"), "cannot read it: Too many levels of "
                                                "symbolic links"),
])
def test_a_malformed_or_foreign_cache_entry_is_a_miss(tmp_path, plant, why):
    spec, cache, config = four_bar_expecting_two_modes(tmp_path), tmp_path / "c", tmp_path / "k"
    check(spec, cache, config)
    entry, = entries(cache)
    entry.unlink()
    plant(entry)
    again = check(spec, cache, config)
    assert again.returncode == 5, again.stderr
    assert json.loads(again.stdout)["results"][0]["summary"]["modes"] == 3
    assert again.stderr.splitlines() == [
        f"mmode: warning: cache entry ignored: {entry}: {why} (recomputed)"]


def test_the_cache_key_is_made_once_readable_by_its_user_only(tmp_path, monkeypatch):
    from mmode.batch import cache
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    secret = cache.user_secret()
    path = tmp_path / "mmode" / "cache-key"
    assert len(secret) == 32 and path.stat().st_mode & 0o777 == 0o600
    assert cache._secret.__wrapped__(str(path)) == secret  # read back, not made again
    path.chmod(0o644)
    with pytest.raises(cache.CacheUnusable) as refused:
        cache._secret.__wrapped__(str(path))
    assert str(refused.value) == (f"the cache key {path} is not a file of this user's that "
                                  "only they can read (mode 0600): not used")


@pytest.mark.parametrize("report, why", [
    ([], "the entry: not an mmode analysis report (no schema_version)"),
    ("x", "the entry: not an mmode analysis report (no schema_version)"),
    ({}, "the entry: not an mmode analysis report (no schema_version)"),
    ({"status": "ok"}, "the entry: not an mmode analysis report (no schema_version)"),
])
def test_an_authenticated_entry_of_another_shape_is_ignored(tmp_path, report, why):
    # e.g. written by a buggy mmode with this user's key: still never a result
    from mmode.batch import cache
    secret, path = b"k" * 32, tmp_path / "entry.json"
    path.write_text(cache.entry_text(secret, "key", report))
    with pytest.raises(cache.EntryIgnored) as ignored:
        cache.read_entry(path, "key", secret)
    assert str(ignored.value) == why


def test_an_authenticated_entry_is_read_back_and_bound_to_its_key(tmp_path):
    from mmode.batch import cache
    report = json.loads((REPORTS / "four-bar-equal-links.json").read_text())
    secret, path = b"k" * 32, tmp_path / "entry.json"
    path.write_text(cache.entry_text(secret, "key", report))
    assert cache.read_entry(path, "key", secret) == report
    with pytest.raises(cache.EntryIgnored):  # moved to another spec's name
        cache.read_entry(path, "other", secret)
    with pytest.raises(cache.EntryIgnored):  # another user's secret
        cache.read_entry(path, "key", b"j" * 32)


@pytest.mark.parametrize("key", ["modes", "singular_points"])
def test_a_report_whose_lists_are_numbers_is_bad_input(tmp_path, key):
    data = json.loads((REPORTS / "four-bar-equal-links.json").read_text())
    data[key] = 3
    path = tmp_path / "report.json"
    path.write_text(json.dumps(data))
    for output_format in ("terminal", "json", "markdown", "html"):
        done = mmode("report", path, "--format", output_format)
        assert done.returncode == 2, done.stderr
        assert done.stderr.startswith(f"mmode: {path}: not a complete mmode analysis report (")
        assert len(done.stderr.splitlines()) == 1
