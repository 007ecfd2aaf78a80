"""mmode sweep: grids of exact parameter values, the special values marked."""

import json
from fractions import Fraction as F

import pytest

from conftest import ROOT
from mmode.cli import run_sweep_command
from mmode.errors import SpecError
from mmode.batch.sweep import grid, load_sweep

EXAMPLE = ROOT / "mechanisms" / "sweeps" / "four-bar-coupler-length.yaml"


def test_a_range_is_exact_and_inclusive():
    _, (axis,) = load_sweep(EXAMPLE)
    assert axis.name == "l2"
    assert axis.values == (F(1, 2), F(3, 4), F(1), F(5, 4), F(3, 2), F(7, 4), F(2))


def test_lists_and_ranges_make_a_grid(tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_text("name: t\nvariables: [x, y]\nparameters:\n  a: [1, 1/2]\n  b: 3\n"
                    "  c: {from: 0, to: 0.5, step: 1/4}\nequations: [a*x + c*y - b]\n")
    document, axes = load_sweep(spec)
    assert [a.name for a in axes] == ["a", "c"]
    assert grid(axes) == [{"a": F(1), "c": F(0)}, {"a": F(1), "c": F(1, 4)},
                          {"a": F(1), "c": F(1, 2)}, {"a": F(1, 2), "c": F(0)},
                          {"a": F(1, 2), "c": F(1, 4)}, {"a": F(1, 2), "c": F(1, 2)}]
    assert document["parameters"]["b"] == 3


@pytest.mark.parametrize("parameters, message", [
    ("  l: {from: 1, to: 2, step: 0}", "4:6: parameters.l: a range needs step > 0 and from <= to"),
    ("  l: {from: 1, to: 2}", "4:6: parameters.l: {from, to} without a step is a design "
                              "range, not a grid: run 'mmode design' on this spec"),
    ("  l: {from: 1, step: 1}", "4:6: parameters.l: a range has exactly the keys from, to and "
                                "step"),
    ("  l: {from: 1, to: 2, by: 1}", "4:6: parameters.l: a range has exactly the keys from, to "
                                     "and step"),
    ("  l: [1, x]", "4:10: parameters.l[1]: 'x' is not an exact rational (write 1/2, -3, 5/4 "
                    "or 0.25)"),
    ("  l: 2", "1:1: parameters: nothing to sweep (give a parameter a list, [1/2, 1], or a "
               "range, {from: 1/2, to: 2, step: 1/4})"),
    ("  l: {from: 0, to: 1000, step: 1}", "4:6: parameters.l: more than 400 values"),
])
def test_a_bad_sweep_is_one_clear_line(tmp_path, parameters, message):
    spec = tmp_path / "s.yaml"
    spec.write_text(f"name: t\nvariables: [x]\nparameters:\n{parameters}\nequations: [l*x]\n")
    with pytest.raises(SpecError) as e:
        load_sweep(spec)
    assert e.value.problems == [f"{spec}:{message}"]


def test_a_design_range_given_to_sweep_is_one_line_and_exit_2(tmp_path, capsys):
    """The open interval {from, to} of mmode design (issue 25) names the command to run."""
    spec = tmp_path / "s.yaml"
    spec.write_text("name: t\nvariables: [x]\nparameters:\n  l: {from: 0, to: 10}\n"
                    "equations: [l*x]\n")
    assert run_sweep_command(spec, no_cache=True, quiet=True) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.strip().splitlines() == [
        f"mmode: {spec}:4:6: parameters.l: {{from, to}} without a step is a design range, "
        "not a grid: run 'mmode design' on this spec"]


@pytest.mark.singular
def test_the_four_bar_changes_only_at_equal_links(tmp_path, capsys):
    spec = tmp_path / "sweep.yaml"
    spec.write_text(EXAMPLE.read_text().replace("{from: 1/2, to: 2, step: 1/4}",
                                                "[1/2, 1, 3/2]"))
    plot = tmp_path / "sweep.png"
    status = run_sweep_command(spec, plot_file=plot, no_cache=True, quiet=True,
                               output_format="json", specs_dir=tmp_path / "specs")
    assert status == 0
    points = json.loads(capsys.readouterr().out)["points"]
    assert [p["values"]["l2"] for p in points] == ["1/2", "1", "3/2"]
    # Kapovich-Millson: singular exactly where a signed sum of 1, l2, 1, 1 vanishes (l2 = 1);
    # the paper: there three modes meeting at three points
    assert [p["summary"]["singular_points"] for p in points] == [0, 3, 0]
    assert points[1]["summary"]["modes"] == 3
    assert [p["special"] for p in points] == [False, True, False]
    assert plot.read_bytes().startswith(b"\x89PNG") and plot.stat().st_size > 10_000
    assert len(list((tmp_path / "specs").glob("*.yaml"))) == 3


def test_analyze_says_a_sweep_spec_is_for_mmode_sweep(capsys):
    from mmode.cli import run_analyze
    assert run_analyze(EXAMPLE) == 2
    assert capsys.readouterr().err == (
        f"mmode: {EXAMPLE}:15:7: parameters.l2: a list or a range of values makes a "
        "parameter sweep: run 'mmode sweep' on this spec\n")


@pytest.mark.singular
@pytest.mark.slow
def test_a_sweep_on_a_local_dask_cluster_gives_the_local_results(tmp_path, capsys):
    spec = tmp_path / "sweep.yaml"
    spec.write_text(EXAMPLE.read_text().replace("{from: 1/2, to: 2, step: 1/4}",
                                                "[1/2, 1, 3/2]"))

    def summaries(**where):
        assert run_sweep_command(spec, no_cache=True, quiet=True, output_format="json",
                                 jobs=2, **where) == 0
        return [(p["values"], p["summary"], p["special"])
                for p in json.loads(capsys.readouterr().out)["points"]]

    assert summaries(cluster="local") == summaries()


def test_a_sweep_reads_keys_as_analyze_does_and_counts_a_value_once(tmp_path):
    from mmode.batch.sweep import load_sweep
    from mmode.errors import SpecError
    twice = tmp_path / "twice.yaml"
    twice.write_text("name: t\nvariables: [x, y]\nparameters:\n  r: [1/2, 0.5, 1, 2/2]\n"
                     "equations: ['x^2 + y^2 - r^2', 'x - y']\n")
    _, (axis,) = load_sweep(twice)
    assert [str(v) for v in axis.values] == ["1/2", "1"]
    duplicate = tmp_path / "duplicate.yaml"
    duplicate.write_text("name: t\nvariables: [x, y]\nparameters:\n"
                         "  r: {from: 1/2, to: 1, step: 1/2, to: 2}\n"
                         "equations: ['x^2 + y^2 - r^2', 'x - y']\n")
    with pytest.raises(SpecError) as e:
        load_sweep(duplicate)
    assert e.value.problems == [f"{duplicate}:4:36: parameters.r.to: duplicate key"]
    complex_key = tmp_path / "complex.yaml"
    complex_key.write_text("name: t\nvariables: [x, y]\nparameters:\n  ? [a, b]\n  : [1, 2]\n"
                           "equations: ['x - y']\n")
    with pytest.raises(SpecError) as e:
        load_sweep(complex_key)
    assert e.value.problems == [f"{complex_key}:4:5: parameters: keys must be plain names"]
