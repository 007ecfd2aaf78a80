"""The planar_linkage form writes the loop-closure equations one would write by hand."""

import pytest

from conftest import FIXTURES
from mmode.cli import run_analyze
from mmode.errors import EXIT_BAD_INPUT, SpecError
from mmode.algebra.expressions import parse_polynomial
from mmode.spec.reader import load_spec, parse_spec_text

FOUR_BAR = """
name: 4-bar
planar_linkage:
  ground: {O: [0, 0], D: [1, 0]}
  bodies:
    crank: {O: [0, 0], A: [1, 0]}
    coupler: {A: [0, 0], B: [1, 0]}
    rocker: {B: [0, 0], D: [1, 0]}
"""


def polys(m, texts):
    return {_monic_sign(parse_polynomial(t, m.variables)) for t in texts}


def _monic_sign(p):
    return p if p.sorted_terms()[0][1] > 0 else -p


def equations(m):
    return {_monic_sign(p) for p in m.equations}


def test_four_bar_gives_the_papers_equations():
    m = parse_spec_text(FOUR_BAR)
    # the paper's p4, p5 (joint 4 as cut joint) and the three unit circles
    assert equations(m) == polys(m, [
        "c_crank + c_coupler + c_rocker - 1", "s_crank + s_coupler + s_rocker",
        "c_crank^2 + s_crank^2 - 1", "c_coupler^2 + s_coupler^2 - 1",
        "c_rocker^2 + s_rocker^2 - 1"])


def test_slider_crank_with_a_prismatic_joint_and_a_ternary_body():
    m = parse_spec_text("""
name: offset slider-crank
planar_linkage:
  ground: {O: [0, 0]}
  bodies:
    crank: {O: [0, 0], A: [2, 0]}
    rod: {A: [0, 0], B: [5, 0], C: [1, 1]}
  prismatic:
    - {point: B, guide: ground, through: [0, 1/2], direction: [1, 0], variable: x}
""")
    # B = A + 5 (c_rod, s_rod) = (x, 1/2), A = 2 (c_crank, s_crank)
    assert equations(m) == polys(m, [
        "2*c_crank + 5*c_rod - x", "2*s_crank + 5*s_rod - 1/2",
        "c_crank^2 + s_crank^2 - 1", "c_rod^2 + s_rod^2 - 1"])


@pytest.mark.parametrize("text, message", [
    ("name: t\nplanar_linkage:\n  ground: {O: [0, 0]}\n  bodies:\n    a: {O: [0, 0], A: [1, 0]}\n"
     "    b: {P: [0, 0], Q: [1, 0]}\n", "t.yaml:6:8: planar_linkage.bodies.b: this body is not "
     "connected to the ground"),
    ("name: t\nvariables: [x]\nequations: [x]\nplanar_linkage:\n  bodies: {a: {O: [0, 0]}}\n",
     "t.yaml:2:12: variables: give either planar_linkage or variables/angles/equations, not both"),
    ("name: t\n", "t.yaml:1:1: (top level): missing required key 'variables' (or give planar_linkage)"),
    ("name: t\nplanar_linkage:\n  ground: {O: [0, 0]}\n  bodies:\n    a: {O: [0, 0], A: [1, 0]}\n",
     "t.yaml:3:3: planar_linkage: the linkage has no closed loop"),
])
def test_linkage_problems(text, message):
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    assert e.value.problems[0] == message


def fixture_problems(name):
    with pytest.raises(SpecError) as e:
        load_spec(FIXTURES / name)
    return [line.replace(str(FIXTURES / name), "F") for line in e.value.problems]


def test_coordinates_that_divide_by_zero_are_spec_errors():
    # each was an internal ZeroDivisionError (exit 1)
    assert fixture_problems("linkage-division-by-zero.yaml") == [
        "F:3:19: planar_linkage.ground.O[1]: '1/0' divides by zero",
        "F:5:28: planar_linkage.bodies.crank.A[0]: '0/0' divides by zero",
        "F:8:43: planar_linkage.prismatic[0].through[0]: '3/0' divides by zero",
        "F:8:67: planar_linkage.prismatic[0].direction[1]: '0/0' divides by zero",
    ]


def test_cli_gives_exit_2_for_a_coordinate_that_divides_by_zero(capsys):
    status = run_analyze(FIXTURES / "linkage-division-by-zero.yaml")
    err = capsys.readouterr().err.splitlines()
    assert status == EXIT_BAD_INPUT and len(err) == 4
    assert all(line.startswith(f"mmode: {FIXTURES}") for line in err)


def test_prismatic_joints_that_would_add_a_free_variable_are_refused():
    assert fixture_problems("prismatic-on-no-body.yaml") == [
        "F:8:61: planar_linkage.prismatic[0].direction: the direction is zero",
        "F:9:15: planar_linkage.prismatic[1].point: 'C' is on no body (a prismatic joint moves "
        "a point of a body along a line)",
    ]


def test_no_closed_loop_names_the_loose_ends():
    assert fixture_problems("open-chain-linkage.yaml") == [
        "F:3:3: planar_linkage: the linkage has no closed loop",
        "F:3:26: planar_linkage.ground.D: ground point 'D' is on no body",
        "F:7:28: planar_linkage.bodies.rocker.E: 'E' is only on body 'rocker': no loop closes "
        "through it (put it on another body or on the ground, or leave it out)",
    ]


@pytest.mark.parametrize("bodies, expected", [
    # no loose point, but a body joined at one point only: it hangs, nothing closes
    ("    a: {O: [0, 0], A: [1, 0]}\n    b: {A: [0, 0]}\n",
     ["t.yaml:3:3: planar_linkage: the linkage has no closed loop",
      "t.yaml:6:8: planar_linkage.bodies.b: this body is joined to the rest at one point only"]),
    # a loop that closes whatever the angles: the coordinates coincide
    ("    a: {O: [0, 0], A: [0, 0]}\n    b: {A: [0, 0], O: [0, 0]}\n",
     ["t.yaml:3:3: planar_linkage: the loop-closure equations are identically zero (every "
      "loop closes whatever the angles): check the coordinates"]),
    ("    ground: {O: [0, 0], A: [1, 0]}\n    b: {A: [0, 0], O: [1, 0]}\n",
     ["t.yaml:5:13: planar_linkage.bodies.ground: 'ground' is the fixed frame (of prismatic "
      "guides): give the body another name"]),
    ("    a: {}\n", ["t.yaml:5:8: planar_linkage.bodies.a: a body needs at least one point"]),
    ("    {}\n", ["t.yaml:5:5: planar_linkage.bodies: needs at least one body"]),
])
def test_what_a_linkage_without_a_loop_gets_told(bodies, expected):
    text = "name: t\nplanar_linkage:\n  ground: {O: [0, 0]}\n  bodies:\n" + bodies
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    assert e.value.problems == expected


def test_prismatic_guide_must_be_a_body():
    text = FOUR_BAR + "  prismatic:\n    - {point: A, guide: slot, through: [0, 0], direction: [1, 0], variable: t}\n"
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    assert e.value.problems == ["t.yaml:10:25: planar_linkage.prismatic[0].guide: 'slot' is not "
                                "a body (give 'ground' or the name of a body)"]


def chain(n):
    """n bodies in a row from ground point P0 to ground point Pn: 2n variables."""
    bodies = "".join(f"    b{i}: {{P{i}: [0, 0], P{i + 1}: [1, 0]}}\n" for i in range(n))
    return f"name: t\nplanar_linkage:\n  ground: {{P0: [0, 0], P{n}: [5, 0]}}\n  bodies:\n" + bodies


def test_the_number_of_linkage_variables_is_capped():
    assert len(parse_spec_text(chain(100)).variables) == 200
    with pytest.raises(SpecError) as e:
        parse_spec_text(chain(101), "t.yaml")
    assert e.value.problems == ["t.yaml:3:3: planar_linkage: the linkage has 202 variables "
                                "(2 a body, 1 a prismatic joint), more than 200"]


def test_a_guide_off_the_ground_is_named():
    text = FOUR_BAR + ("    free: {P: [0, 0], Q: [1, 0]}\n  prismatic:\n"
                       "    - {point: A, guide: free, through: [0, 0], direction: [1, 0], variable: t}\n")
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    assert e.value.problems == [
        "t.yaml:9:11: planar_linkage.bodies.free: this body is not connected to the ground",
        "t.yaml:11:25: planar_linkage.prismatic[0].guide: the guide 'free' is not connected to the ground",
    ]
