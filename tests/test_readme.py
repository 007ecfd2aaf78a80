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
    assert use == "mmode analyze mechanisms/slider-crank-two-circles.yaml"
    assert (ROOT / use.split()[-1]).is_file()
