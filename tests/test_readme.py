"""CI must run exactly the README's test command, and the Dockerfile its run command."""

import re

from conftest import ROOT

LINK = "ln -sf /opt/mmode/bin/mmode /usr/local/bin/mmode"


def _command(marker):
    text = (ROOT / "README.md").read_text()
    block = text.split(f"<!-- {marker} -->", 1)[1]
    return block.split("```sh\n", 1)[1].split("\n```", 1)[0].strip()


def _set_up_and_use(marker):
    *set_up, use = _command(marker).split(" && ")
    return set_up, use


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert _command("test-command") in ci


def test_dockerfile_runs_the_readme_run_command():
    """The whole command, analysis included, on a fresh debian:bookworm-slim: a build
    proves the set-up works on a bare machine and leaves `mmode` on PATH."""
    runs = re.findall(r"^RUN (.*?) \\$", (ROOT / "Dockerfile").read_text(), re.MULTILINE)
    assert _command("run-command") in runs


def test_both_commands_have_the_same_set_up_but_the_test_extra():
    run_set_up, _ = _set_up_and_use("run-command")
    test_set_up, _ = _set_up_and_use("test-command")
    assert "/opt/mmode/bin/pip install ." in run_set_up
    with_extra = ["/opt/mmode/bin/pip install '.[test]'" if step == "/opt/mmode/bin/pip install ."
                  else step for step in run_set_up]
    assert test_set_up == with_extra


def test_the_set_up_puts_mmode_on_path_and_the_run_command_uses_it():
    set_up, use = _set_up_and_use("run-command")
    assert set_up[-1] == LINK  # after the venv exists, so the link never dangles
    # the whole output, pictures included (--plots writes them as SVG files)
    assert use == "mmode analyze mechanisms/slider-crank-two-circles.yaml --plots slider-crank-pictures"
    assert (ROOT / use.split()[2]).is_file()


def _block(after: str, fence: str) -> str:
    text = (ROOT / "README.md").read_text()
    return text.split(after, 1)[1].split(f"```{fence}\n", 1)[1].split("\n```", 1)[0]


def test_the_readme_is_a_front_door_with_the_two_commands_first():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) < 250
    blocks = re.findall(r"^```(\w*)\n(.*?)^```", text, re.MULTILINE | re.DOTALL)
    assert [b.strip() for _, b in blocks[:2]] == [_command("run-command"),
                                                   _command("test-command")]


def test_the_readmes_spec_is_the_librarys_slider_crank():
    """The ten-line spec shown is the library's spec but its citation, results and
    drawing, so the report shown is that spec's."""
    import yaml
    shown = yaml.safe_load(_block("## A spec and its report", "yaml"))
    library = yaml.safe_load((ROOT / "mechanisms/slider-crank-two-circles.yaml").read_text())
    assert shown == {key: library[key] for key in shown}
    assert set(shown) == {"name", "variables", "angles", "parameters", "equations"}


def test_the_readmes_trimmed_report_is_the_recorded_one_in_order():
    """Each line of the trimmed report (but the `...` that stand for the rest) is a line
    of the slider-crank's recorded report as `mmode report` prints it, in its order."""
    import io
    from mmode.cli import run_report
    out = io.StringIO()
    assert run_report(ROOT / "tests/fixtures/reports/slider-crank-two-circles.json",
                      output_format="terminal", out=out) == 0
    report = out.getvalue().splitlines()
    shown = _block("`mmode analyze` on it prints", "text").splitlines()
    at = 0
    for line in shown:
        if line == "...":
            continue
        assert line in report[at:], line
        at = report.index(line, at) + 1
    assert len([line for line in shown if line != "..."]) >= 10
