"""The tree shows the design: every module in a layer package, imports pointing one
way (import-linter's contracts in pyproject.toml), no import cycle, and the package
list of pyproject.toml covering every folder."""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_the_layer_contracts_hold():
    lint = Path(sys.executable).parent / "lint-imports"
    assert lint.exists(), "import-linter is a test dependency (pyproject's test extra)"
    r = subprocess.run([str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True,
                       timeout=120, env={**os.environ, "PYTHONPATH": ""})
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-2000:]
    assert "3 kept, 0 broken" in r.stdout


def _cycles(graph) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    edges = {m: sorted(graph.find_modules_directly_imported_by(m)) for m in graph.modules}
    index, low, on, stack, out = {}, {}, set(), [], []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for m in sorted(edges):
        if m not in index:
            visit(m)
    return out


def test_no_import_cycle_between_modules():
    grimp = pytest.importorskip("grimp")  # import-linter's graph builder
    # imports under TYPE_CHECKING count too: a cycle only type checkers see is still one
    graph = grimp.build_graph("mmode", exclude_type_checking_imports=False)
    assert _cycles(graph) == []


def test_the_cycle_finder_finds_a_cycle():
    class Graph:  # a -> b -> c -> a, d alone
        modules = {"a", "b", "c", "d"}

        def find_modules_directly_imported_by(self, m):
            return {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}[m]
    assert _cycles(Graph()) == [["a", "b", "c"]]


def test_the_package_list_covers_every_folder():
    listed = set(PYPROJECT["tool"]["setuptools"]["packages"])
    found = {"mmode"} | {"mmode." + ".".join(p.parent.relative_to(ROOT / "cli").parts)
                         for p in (ROOT / "cli").rglob("__init__.py") if p.parent != ROOT / "cli"}
    assert found | {"mmode.templates"} == listed


def test_every_module_belongs_to_a_layer():
    top = sorted(p.stem for p in (ROOT / "cli").glob("*.py"))
    # the entry points, the API and the modules every layer shares
    assert top == ["__init__", "__main__", "api", "cli", "entry", "errors", "resources", "version"]
    layers = PYPROJECT["tool"]["importlinter"]["contracts"][0]["layers"]
    packages = {"mmode." + p.name for p in (ROOT / "cli").iterdir() if (p / "__init__.py").exists()}
    assert packages <= set(layers)


def test_the_templates_are_in_their_two_folders():
    folders = sorted(p.name for p in (ROOT / "templates").iterdir() if p.is_dir()
                     and p.name != "__pycache__")
    assert folders == ["report", "singular"]
    assert not list((ROOT / "templates").glob("*.j2"))
