"""The generated documentation is in step with what it is generated from, and the
links between the Markdown files lead somewhere."""

import importlib.util
import re
import sys

import pytest

from conftest import ROOT

PAGES = [ROOT / "README.md", ROOT / "CONTRIBUTING.md", ROOT / "mechanisms" / "README.md",
         ROOT / "bench" / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _load(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_cli_reference_is_the_commands_own_help():
    make = _load(ROOT / "docs" / "make_cli_reference.py", "make_cli_reference")
    assert (ROOT / "docs" / "cli.md").read_text() == make.reference(), (
        "docs/cli.md is out of step with the code: run python docs/make_cli_reference.py")


def test_the_cli_reference_has_every_command_and_option():
    """Not only in step with the generator: the generator misses nothing."""
    from mmode.cli import cli
    text = (ROOT / "docs" / "cli.md").read_text()
    for name, command in cli.commands.items():
        section = text.split(f"## mmode {name}\n", 1)[1].split("\n## ", 1)[0]
        for param in command.params:
            for opt in param.opts if param.param_type_name == "option" else ():
                assert opt in section, (name, opt)


def test_the_benchmark_tables_are_the_json_they_were_made_from():
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        run = _load(ROOT / "bench" / "run.py", "bench_run")
    finally:
        sys.path.remove(str(ROOT / "bench"))
    readme = (ROOT / "bench" / "README.md").read_text()
    assert run.with_tables(readme) == readme, (
        "bench/README.md is out of step with bench/*.json: run python bench/run.py --readme")


def _outside_code(text):
    return re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)


def _anchor(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def _anchors(path):
    return {_anchor(h) for h in re.findall(r"^#+ (.*)$", _outside_code(path.read_text()), re.M)}


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_link_leads_to_a_file_and_heading(page):
    broken = []
    for target in re.findall(r"\]\(([^)\s]+)\)", _outside_code(page.read_text())):
        if re.match(r"[a-z]+:", target):
            continue  # a web address
        path, _, anchor = target.partition("#")
        file = (page.parent / path).resolve() if path else page
        if not file.exists():
            broken.append(target)
        elif anchor and file.suffix == ".md" and anchor not in _anchors(file):
            broken.append(target)
    assert broken == []


def test_the_anchor_rule_is_githubs():
    assert _anchor("JSON (`schema_version` 1)") == "json-schema_version-1"
    assert _anchor("`mmode report`: a finished analysis again") == (
        "mmode-report-a-finished-analysis-again")
