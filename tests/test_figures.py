"""Pictures from a report's JSON: the modes' real points, the transition graph, the
linkage; and the drawing: block of specs."""

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

from mmode.report.document import to_json
from mmode.pipeline import analysis
from mmode.report import figures  # noqa: E402
from mmode.spec.drawing import angle_names, mechanism_json  # noqa: E402  # noqa: E402
from mmode.errors import BadOption, SpecError  # noqa: E402  # noqa: E402
from mmode.algebra.polynomials import ExprError  # noqa: E402  # noqa: E402
from mmode.singular import find_singular  # noqa: E402  # noqa: E402
from mmode.spec.reader import load_spec, parse_spec_text  # noqa: E402  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
FOUR_BAR_SPEC = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
MECHANISMS = ROOT / "mechanisms"
SQRT3_2 = math.sqrt(3) / 2


def report_of(stem: str) -> dict:
    """The JSON report of a library spec with its samples (and, until build_report
    adds them, the mechanism's angles and drawing)."""
    mechanism = load_spec(MECHANISMS / f"{stem}.yaml")
    options = analysis.Options(find_singular(), timeout=60, pictures=True)
    report = json.loads(json.dumps(to_json(analysis.analyze(mechanism, options))))  # as read back
    for key, value in mechanism_json(mechanism).items():
        report["mechanism"].setdefault(key, value)
    return report


@pytest.fixture(scope="module")
def four_bar():
    return report_of("four-bar-equal-links")


@pytest.fixture(scope="module")
def slider_crank():
    return report_of("slider-crank-two-circles")


def scattered(fig) -> dict[str, list[tuple[float, float]]]:
    """The points of each labelled scatter of a figure's axes."""
    ax = fig.axes[0]
    return {c.get_label(): [tuple(p) for p in c.get_offsets()] for c in ax.collections}


def labels(fig) -> list[str]:
    return [t.get_text() for t in fig.axes[0].texts]


def valid_svg(text: str) -> ET.Element:
    root = ET.fromstring(text)
    assert root.tag.endswith("svg")
    return root


@pytest.mark.singular
def test_the_four_bar_modes_cross_at_its_three_singular_points(four_bar):
    """In (theta1, theta2) each singular point (foldings: (0, 0), (180, 0), (0, 180)
    degrees, by hand) is where exactly two modes' samples meet."""
    fig = figures._mode_fig(four_bar)
    points = scattered(fig)
    modes = {k: v for k, v in points.items() if k.startswith("V")}
    assert sorted(modes) == ["V1 (1 DOF)", "V2 (1 DOF)", "V3 (1 DOF)"]

    def near(p, q):  # on the torus: -180 and 180 are one angle
        return all(abs((a - b + 180) % 360 - 180) < 3 for a, b in zip(p, q))

    for q in [(0, 0), (180, 0), (0, 180)]:
        meeting = [k for k, v in modes.items() if any(near(p, q) for p in v)]
        assert len(meeting) == 2, (q, meeting)
    assert {"q1", "q2", "q3"} <= set(labels(fig))
    assert "θ1 = atan2(s1, c1) (degrees)" == fig.axes[0].get_xlabel()
    valid_svg(figures.mode_figure(four_bar))


@pytest.mark.singular
def test_the_slider_crank_in_x_y_shows_two_circles_touching_at_q_plus_minus(slider_crank):
    """The drawing's axes (x, y): each mode's samples lie on one of the slot's circles
    (centres (1, +-1/2), radius 1/2, the paper's Sec. 3.1), both reach (1, 0), and the
    two conjugate singular points are marked there, one label for both."""
    fig = figures._mode_fig(slider_crank)
    assert fig.axes[0].get_xlabel() == "x" and fig.axes[0].get_ylabel() == "y"
    points = scattered(fig)
    centres = []
    for name in ("V1 (1 DOF)", "V2 (1 DOF)"):
        samples = points[name]
        centre = next(c for c in ((1, 0.5), (1, -0.5))
                      if abs(math.dist(samples[0], c) - 0.5) < 1e-9)
        assert all(abs(math.dist(p, centre) - 0.5) < 1e-8 for p in samples)
        assert min(math.dist(p, (1, 0)) for p in samples) < 0.02
        centres.append(centre)
    assert sorted(centres) == [(1, -0.5), (1, 0.5)]
    assert "q1.1, q1.2" in labels(fig)


@pytest.mark.singular
def test_the_transition_graphs_of_the_paper(four_bar, slider_crank):
    """4-bar: three transversal meetings, i = 1; slider-crank: V1 and V2 meet twice,
    tangentially, i = 2 (the paper's values)."""
    from matplotlib.patches import FancyArrowPatch
    for report, tangential, texts in ((four_bar, 0, {"q1: i = 1", "q2: i = 1", "q3: i = 1"}),
                                      (slider_crank, 2, {"q1.1: i = 2", "q1.2: i = 2"})):
        fig = figures._transition_fig(report)
        edges = [p for p in fig.axes[0].patches if isinstance(p, FancyArrowPatch)]
        assert len(edges) == len(texts)
        thick = [e for e in edges if e.get_linewidth() > 2]
        assert len(thick) == tangential
        assert texts <= set(labels(fig))
        valid_svg(figures.transition_graph_figure(report))


@pytest.mark.singular
def test_the_slider_crank_drawn_at_q_plus(slider_crank):
    """At q1.1 = (1/2, -sqrt(3)/2, 1/2, sqrt(3)/2, 1, 0) (the paper's q-): the crank
    ends at A = (1/2, -sqrt(3)/2) and the slider B at (1, 0)."""
    figs = figures._linkage_figs(slider_crank)
    titles = [label for label, _ in figs]
    assert titles == ["q1.1 (modes V1, V2)", "q1.2 (modes V1, V2)", "V1: a configuration",
                      "V2: a configuration"]
    ax = figs[0][1].axes[0]
    bars = [line.get_xydata().tolist() for line in ax.lines if line.get_linewidth() > 2]
    assert any(b[0] == pytest.approx([0, 0]) and b[1] == pytest.approx([0.5, -SQRT3_2])
               for b in bars)
    assert any(b[1] == pytest.approx([1, 0]) for b in bars)
    for _, svg in figures.linkage_figures(slider_crank):
        valid_svg(svg)


@pytest.mark.singular
def test_write_plots_writes_svg_and_png(four_bar, tmp_path):
    written = figures.write_plots(four_bar, tmp_path / "plots")
    names = sorted(p.name for p in written)
    assert names[:4] == ["linkage-1.png", "linkage-1.svg", "linkage-2.png", "linkage-2.svg"]
    assert {"modes.svg", "modes.png", "transitions.svg", "transitions.png"} <= set(names)
    assert len([n for n in names if n.startswith("linkage-")]) == 12  # 3 points, 3 modes
    for path in written:
        data = path.read_bytes()
        assert data.startswith(b"\x89PNG") if path.suffix == ".png" else b"<svg" in data


# -- no Singular: hand-made reports ---------------------------------------------------

def circle_report(**mechanism) -> dict:
    """One mode, the unit circle c^2 + s^2 = 1 with x = 2c, sampled by hand."""
    samples = [[math.cos(t), math.sin(t), 2 * math.cos(t)]
               for t in (k * math.pi / 8 for k in range(16))]
    return {"mechanism": {"name": "circle", **mechanism}, "variables": ["c", "s", "x"],
            "modes": [{"id": 1, "dimension": 1, "real_motion": True, "generators": [],
                       "real_samples": samples}],
            "singular_points": []}


def test_the_default_axes_are_the_first_two_variables_without_angles():
    (x, fx), (y, fy) = figures.plot_axes(circle_report())
    assert (x, y) == ("c", "s") and fx([0.5, 0.25, 1]) == 0.5


def test_an_angle_axis_is_in_degrees():
    report = circle_report(angles=[["c", "s"]])
    (x, fx), (y, fy) = figures.plot_axes(report)
    assert x == "θ1 = atan2(s, c) (degrees)"
    assert fx([0.0, 1.0, 0.0]) == pytest.approx(90)
    assert y == "x"  # one angle: then the first variable in no angle


def test_a_projection_by_name_and_an_unknown_one():
    report = circle_report(angles=[["c", "s"]])
    assert [label for label, _ in figures.plot_axes(report, "x,s")] == ["x", "s"]
    with pytest.raises(BadOption) as e:
        figures.plot_axes(report, ["x", "w"])
    assert e.value.message() == ("'w' is not a coordinate of the plot: give a variable "
                                 "(c, s, x) or an angle (theta1)")


def test_a_figure_without_singular_points_or_drawing():
    report = circle_report()
    valid_svg(figures.mode_figure(report))
    valid_svg(figures.transition_graph_figure(report))
    assert figures.linkage_figures(report) == []


def test_the_same_report_gives_the_same_svg():
    report = circle_report(angles=[["c", "s"]])
    assert figures.mode_figure(report) == figures.mode_figure(report)


def test_a_reports_drawing_is_parsed_never_evaluated():
    report = circle_report(drawing={"points": {"P": ["__import__('os').getcwd()", "0"]},
                                    "links": [], "ground": []})
    with pytest.raises(ExprError):
        figures.linkage_figures(report)


def test_mode_colours_start_with_v1_and_repeat():
    assert figures.mode_colour(1) == figures.COLOURS[0]
    assert figures.mode_colour(len(figures.COLOURS) + 2) == figures.COLOURS[1]


def test_angle_names():
    assert angle_names([["c1", "s1"], ["c_crank", "s_crank"], ["d1", "e1"]]) == \
        ["theta1", "theta_crank", "theta3"]
    assert angle_names([["c1", "s1"], ["x", "y"], ["c3", "s3"], ["u", "v"]]) == \
        ["theta1", "theta2", "theta3", "theta4"]


# -- the drawing: block ---------------------------------------------------------------

SPEC = """\
name: t
variables: [c1, s1, x]
angles: [[c1, s1]]
parameters: {r: 1/2}
equations: [x - 2*c1]
drawing:
  points: {O: [0, 0], A: [c1, s1], B: [x, r]}
  links: [[O, A], [A, B]]
  ground: [O]
  circles: [[1, r, r]]
  axes: [theta1, x]
"""


def test_a_drawing_block_is_parsed_and_re_emitted():
    drawing = mechanism_json(parse_spec_text(SPEC, "t.yaml"))["drawing"]
    assert drawing == {"points": {"O": ["0", "0"], "A": ["c1", "s1"], "B": ["x", "1/2"]},
                       "links": [["O", "A"], ["A", "B"]], "ground": ["O"],
                       "circles": [["1", "1/2", "1/2"]], "lines": [],
                       "axes": ["theta1", "x"]}


@pytest.mark.parametrize("old, new, message", [
    ("B: [x, r]", "B: [x, z]", "t.yaml:7:43: drawing.points.B[1]: undefined symbol 'z' "
                               "(column 1 of the expression)"),
    ("[A, B]]", "[A, Q]]", "t.yaml:8:23: drawing.links[1][1]: 'Q' is not a point of the drawing"),
    ("ground: [O]", "ground: [Z]", "t.yaml:9:12: drawing.ground[0]: 'Z' is not a point of "
                                   "the drawing"),
    ("[[1, r, r]]", "[[x, r, r]]", "t.yaml:10:13: drawing.circles[0]: a circle is fixed: its "
                                   "centre and radius are numbers or parameters, not variables"),
    ("[theta1, x]", "[theta2, x]", "t.yaml:11:10: drawing.axes[0]: 'theta2' is neither a "
                                   "variable nor an angle (theta1)"),
    ("  ground: [O]\n", "  ground: [O]\n  colour: red\n",
     "t.yaml:10:3: drawing.colour: unknown key (known keys: points, links, ground, circles, axes)"),
])
def test_drawing_problems_say_where(old, new, message):
    with pytest.raises(SpecError) as e:
        parse_spec_text(SPEC.replace(old, new), "t.yaml")
    assert e.value.problems == [message]


def test_planar_linkages_are_drawn_from_their_bodies():
    """The slider-crank of the library: crank O-A, rod A-B, B sliding on the ground's
    x-axis; positions as the loop equations place them (A = (c, s), B = A + 2 (c, s))."""
    drawing = mechanism_json(load_spec(MECHANISMS / "slider-crank.yaml"))["drawing"]
    assert drawing["points"] == {"O": ["0", "0"], "A": ["c_crank", "s_crank"],
                                 "B": ["c_crank + 2*c_rod", "s_crank + 2*s_rod"]}
    assert drawing["links"] == [["O", "A"], ["A", "B"]] and drawing["ground"] == ["O"]
    assert drawing["lines"] == [{"through": ["0", "0"], "direction": ["1", "0"]}]


def test_the_paper_mechanisms_have_drawings():
    for stem in ("four-bar-equal-links", "slider-crank-two-circles"):
        assert mechanism_json(load_spec(MECHANISMS / f"{stem}.yaml"))["drawing"]["links"]


@pytest.mark.singular
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_a_name_that_looks_like_tex_is_drawn_as_text(tmp_path):
    import subprocess
    import sys
    spec = tmp_path / "spec.yaml"
    spec.write_text(FOUR_BAR_SPEC.read_text().replace(
        "name: 4-bar linkage with equal links", "name: 'costs $\\\\sqrt{$ x'"))
    r = subprocess.run([sys.executable, "-m", "mmode", "analyze", str(spec), "--plots",
                        str(tmp_path / "plots"), "--format", "json"], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "costs $" in (tmp_path / "plots" / "modes.svg").read_text()  # as text


def test_the_plot_axes_are_chosen_on_the_command_line(tmp_path):
    import subprocess
    import sys
    report = ROOT / "tests" / "fixtures" / "reports" / "four-bar-equal-links.json"
    r = subprocess.run([sys.executable, "-m", "mmode", "report", str(report), "--plots",
                        str(tmp_path / "p"), "--plot-axes", "theta1,theta3"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "θ3 = atan2(s3, c3) (degrees)" in (tmp_path / "p" / "modes.svg").read_text()
    r = subprocess.run([sys.executable, "-m", "mmode", "report", str(report),
                        "--plot-axes", "theta1,nope"], capture_output=True, text=True,
                       timeout=300)
    assert (r.returncode, r.stderr) == (2, "mmode: --plot-axes: 'nope' is not a coordinate "
                                           "of the plot: give a variable (c1, s1, c2, s2, "
                                           "c3, s3) or an angle (theta1, theta2, theta3)\n")
