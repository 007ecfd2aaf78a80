"""The spatial_linkage form: the loop-closure equations of a Denavit-Hartenberg loop,
checked against an independent sympy derivation and against the library's
hand-derived specs (the same ideal; with Singular, the same analysis)."""

from fractions import Fraction

import pytest
import sympy as sp

from conftest import ROOT
from helpers import analyze_json
from mmode.cli import run_analyze
from mmode.errors import EXIT_BAD_INPUT, SpecError
from mmode.spec.reader import load_spec, parse_spec_text

MECHANISMS = ROOT / "mechanisms"
PAIRS = [("bennett-4r-dh", "bennett-4r"), ("bricard-orthogonal-6r-dh", "bricard-orthogonal-6r")]


def sympy_equations(m):
    """The mechanism's equations as sympy polynomials (from the Polys, not the text)."""
    xs = sp.symbols(m.variables)
    out = []
    for p in m.equations:
        out.append(sp.Add(*[sp.Rational(c.numerator, c.denominator)
                            * sp.Mul(*[x ** k for x, k in zip(xs, e)])
                            for e, c in p.terms.items()]))
    return xs, out


def up_to_scale(polys, xs):
    """Each polynomial made monic: equal sets of these are generators equal up to
    nonzero constant factors."""
    out = set()
    for f in polys:
        out.add(sp.Poly(f, *xs, domain="QQ").monic())
    return out


def dh(c, s, a, d, ca, sa):
    """T = Rz(theta) Tz(d) Tx(a) Rx(alpha), written out here, independently of mmode."""
    rz = sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    tz = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    tx = sp.Matrix([[1, 0, 0, a], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    rx = sp.Matrix([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1]])
    return rz * tz * tx * rx


def same_ideal(f, g, xs):
    gf = sp.groebner(f, *xs, order="grevlex", domain="QQ")
    gg = sp.groebner(g, *xs, order="grevlex", domain="QQ")
    return all(gf.reduce(p)[1] == 0 for p in g) and all(gg.reduce(p)[1] == 0 for p in f)


@pytest.mark.parametrize("new, hand", PAIRS)
def test_the_dh_specs_generators_are_the_hand_derived_ones(new, hand):
    # The same variables, and every generator of one a constant multiple of one of the
    # other: the same ideal (the Bricard's Groebner basis takes sympy minutes).
    m, h = load_spec(MECHANISMS / f"{new}.yaml"), load_spec(MECHANISMS / f"{hand}.yaml")
    assert m.variables == h.variables and m.angles == h.angles
    xs, ours = sympy_equations(m)
    _, theirs = sympy_equations(h)
    assert up_to_scale(ours, xs) == up_to_scale(theirs, xs)


def test_bennett_equations_against_the_whole_loop_product():
    # T1 T2 T3 T4 - I (all twelve entries, degree 4), with Bennett's published
    # parameters, generates with the circles the ideal mmode derives from half-loops.
    m = load_spec(MECHANISMS / "bennett-4r-dh.yaml")
    xs, ours = sympy_equations(m)
    ca, sa = sp.Rational(3, 5), sp.Rational(4, 5)
    links = [(4, ca, sa), (5, 0, 1), (4, ca, sa), (5, 0, 1)]
    product = sp.eye(4)
    for k, (a, c_alpha, s_alpha) in enumerate(links):
        product = product * dh(xs[2 * k], xs[2 * k + 1], a, 0, c_alpha, s_alpha)
    entries = [sp.expand(e) for e in (product - sp.eye(4))[:3, :]]
    circles = [xs[2 * k] ** 2 + xs[2 * k + 1] ** 2 - 1 for k in range(4)]
    assert same_ideal(ours, entries + circles, xs)


RPRP = """
name: an RPRP loop
spatial_linkage:
  loop:
    - {a: 2, d: 1/2, twist: [3/5, 4/5]}
    - {joint: P, a: 1, angle: [0, 1]}
    - {name: three, a: -2, twist: {tan_half: -1/2}}
    - {joint: P, name: last, angle: {tan_half: 1/3}}
"""


def test_prismatic_joints_named_joints_and_half_angle_tangents():
    m = parse_spec_text(RPRP)
    assert m.variables == ["c1", "s1", "d2", "c_three", "s_three", "d_last"]
    assert m.angles == [("c1", "s1"), ("c_three", "s_three")]
    xs, ours = sympy_equations(m)
    c1, s1, d2, c3, s3, d4 = xs
    r = sp.Rational
    # tan(t/2) = -1/2: (cos, sin) = (3/5, -4/5); tan(t/2) = 1/3: (4/5, 3/5)
    product = (dh(c1, s1, 2, r(1, 2), r(3, 5), r(4, 5)) * dh(0, 1, 1, d2, 1, 0)
               * dh(c3, s3, -2, 0, r(3, 5), r(-4, 5)) * dh(r(4, 5), r(3, 5), 0, d4, 1, 0))
    entries = [sp.expand(e) for e in (product - sp.eye(4))[:3, :]]
    circles = [c1 ** 2 + s1 ** 2 - 1, c3 ** 2 + s3 ** 2 - 1]
    assert same_ideal(ours, entries + circles, xs)
    assert sp.groebner(ours, *xs, order="grevlex", domain="QQ").exprs != [1]  # it closes


def test_the_derived_equations_are_shown_with_integer_coefficients():
    m = load_spec(MECHANISMS / "bennett-4r-dh.yaml")
    assert "5*c1*c2 - 3*s1*s2 + 4*c1 + 4*c4 + 5" in m.equation_texts  # (3,4) entry, times 5
    assert all(c.denominator == 1 for p in m.equations for c in p.terms.values())


def text_problems(text):
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    return e.value.problems


LOOP = "name: t\nspatial_linkage:\n  loop:\n"


@pytest.mark.parametrize("entries, expected", [
    (["{a: 1, twist: [3/5, 3/5]}", "{a: 1}"],
     "t.yaml:4:21: spatial_linkage.loop[0].twist: (3/5, 3/5) is not on the unit circle "
     "(cos^2 + sin^2 = 18/25, not 1; a rational angle is a rational point of the circle, "
     "e.g. [3/5, 4/5], or {tan_half: t})"),
    (["{a: 1}", "{joint: U}"],
     "t.yaml:5:15: spatial_linkage.loop[1].joint: unknown joint type 'U' here: a U "
     "(universal) joint is two R joints with intersecting perpendicular axes: write it as "
     "two loop entries (the first with a: 0, d: 0, twist: [0, 1])"),
    (["{a: 1}", "{joint: Q}"],
     "t.yaml:5:15: spatial_linkage.loop[1].joint: unknown joint type 'Q' here: a loop "
     "joint is R (revolute) or P (prismatic)"),
    (["{a: 1/0}", "{a: 1}"], "t.yaml:4:11: spatial_linkage.loop[0].a: '1/0' divides by zero"),
    (["{joint: P, twist: [0, 1]}", "{joint: P}"],
     "t.yaml:4:5: spatial_linkage.loop: the loop cannot close: entry (2, 2) of T_1 - "
     "(T_2)^-1 is -1 whatever the joints do (the twists and the prismatic joints' fixed "
     "angles never compose to the identity)"),
    (["{name: x, a: 1}", "{name: x, a: 1}"],
     "t.yaml:5:14: spatial_linkage.loop[1].name: the variable 'c_x' is also joint 1's "
     "(give the joints different names)"),
    (["{joint: P, d: 1}", "{a: 1}"],
     "t.yaml:4:21: spatial_linkage.loop[0].d: a prismatic joint's offset d is its variable "
     "(give its angle instead)"),
    (["{angle: [0, 1]}", "{a: 1}"],
     "t.yaml:4:15: spatial_linkage.loop[0].angle: a revolute joint's angle is its variable "
     "(a fixed angle is a P joint's or part of the twist)"),
    (["{twist: {}}"],
     "t.yaml:4:15: spatial_linkage.loop[0].twist: give the angle as [cos, sin] or "
     "{tan_half: t}"),
    (["{twist: {tanhalf: 1}}"],
     "t.yaml:4:16: spatial_linkage.loop[0].twist.tanhalf: unknown key (known keys: "
     "tan_half)"),
])
def test_problems_are_one_line_each_with_their_place(entries, expected):
    text = LOOP + "".join(f"    - {e}\n" for e in entries)
    assert text_problems(text) == [expected]


def test_a_spec_gives_one_form_only():
    assert text_problems(LOOP + "    - {a: 1}\nvariables: [x]\nequations: [x]\n")[0] == (
        "t.yaml:5:12: variables: give either spatial_linkage or variables/angles/equations, "
        "not both")
    assert text_problems(LOOP + "    - {a: 1}\nplanar_linkage: {bodies: {b: {O: [0, 0]}}}\n") \
        == ["t.yaml:5:17: planar_linkage: give either planar_linkage or spatial_linkage, "
            "not both"]


def test_a_derivation_too_large_is_refused_within_its_budget():
    # 24 joints with dense twists: the half-loop entries have thousands of terms
    text = LOOP + "".join(f"    - {{a: {k + 2}, d: 1/{k + 3}, twist: [3/5, 4/5]}}\n"
                          for k in range(24))
    (problem,) = text_problems(text)
    assert problem.startswith("t.yaml:4:5: spatial_linkage.loop: the loop-closure equations "
                              "are too large to derive (")


def test_cli_exit_2_one_line_no_traceback(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text(LOOP + "    - {a: 1}\n    - {joint: S}\n")
    assert run_analyze(spec) == EXIT_BAD_INPUT
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(f"mmode: {spec}:5:15: spatial_linkage.loop[1]")
    assert "Traceback" not in err[0]


# -- with Singular: the same analysis ----------------------------------------------------

def summary(report):
    """What the two specs of a pair must agree on: the modes (dimension, smoothness,
    realness), the ideal's dimension and radicality, the singular set and points."""
    return {
        "ideal": {k: report["ideal"][k] for k in ("dimension", "radical", "prime", "empty")},
        "modes": sorted((m["dimension"], m["smooth"], m["real_motion"]) for m in report["modes"]),
        "singular_set": sorted(s["dimension"] for s in report["singular_set"]),
        "points": sorted((tuple(p["coordinates"]), p["real"], len(p["modes"]))
                         for p in report["singular_points"]),
    }


@pytest.mark.singular
@pytest.mark.parametrize("new, hand", PAIRS)
def test_the_dh_spec_and_the_hand_derived_spec_give_the_same_analysis(new, hand):
    ours = analyze_json(MECHANISMS / f"{new}.yaml")
    theirs = analyze_json(MECHANISMS / f"{hand}.yaml")
    assert ours["variables"] == theirs["variables"]
    assert summary(ours) == summary(theirs)
    assert ours["modes"] and ours["modes"][0]["dimension"] == 1  # Bennett's, Bricard's mobility


FOUR_R = """
name: the paper's 4-bar as a loop of four R joints
spatial_linkage:
  loop: [{a: 1}, {a: 1}, {a: 1}, {a: 1}]
"""


def relative_angles(paper_point):
    """The paper's absolute link angles (crank, coupler, rocker; the ground link along
    +x from D to O reversed) as the loop's relative joint angles: link k of the loop
    points along A_k = theta_1 + ... + theta_k, the paper's link k reversed (the loop's
    links sum to zero, the paper's to the ground vector (1, 0)), and theta_4 = -A_3."""
    c = [Fraction(x) for x in paper_point]
    a = [(-c[0], -c[1]), (-c[2], -c[3]), (-c[4], -c[5]), (Fraction(1), Fraction(0))]

    def minus(u, v):  # the angle of u minus the angle of v
        return (u[0] * v[0] + u[1] * v[1], u[1] * v[0] - u[0] * v[1])
    thetas = [a[0], minus(a[1], a[0]), minus(a[2], a[1]), minus(a[3], a[2])]
    return tuple(str(x) for pair in thetas for x in pair)


@pytest.mark.singular
def test_a_planar_loop_has_the_papers_modes_and_singular_points(tmp_path):
    # The paper's 4-bar with equal links (four-bar-equal-links.yaml: 3 modes of 1 DOF,
    # meeting pairwise in 3 real points) in relative joint angles: the same c-space.
    spec = tmp_path / "four-r.yaml"
    spec.write_text(FOUR_R)
    ours = analyze_json(spec)
    paper = analyze_json(MECHANISMS / "four-bar-equal-links.yaml")
    assert sorted(m["dimension"] for m in ours["modes"]) == [1, 1, 1]
    assert {tuple(p["coordinates"]) for p in ours["singular_points"]} == \
        {relative_angles(p["coordinates"]) for p in paper["singular_points"]}
    assert len(ours["singular_points"]) == 3 and all(p["real"] for p in ours["singular_points"])


# -- parallel manipulators -----------------------------------------------------------------

def sandwich(q, b):
    """q (0, b) q* as sympy quaternions: Q(q) b, the rotation of b scaled by |q|^2,
    written here independently of mmode's matrix."""
    qq = sp.Quaternion(*q)
    r = qq * sp.Quaternion(0, *b) * sp.Quaternion(q[0], -q[1], -q[2], -q[3])
    return sp.Matrix([sp.expand(r.b), sp.expand(r.c), sp.expand(r.d)])


def test_the_parallel_3rps_is_the_hand_derived_one():
    m = load_spec(MECHANISMS / "three-rps-parallel.yaml")
    h = load_spec(MECHANISMS / "three-rps.yaml")
    assert m.variables == h.variables and m.rotations == h.rotations == [("q0", "q1", "q2", "q3")]
    xs, ours = sympy_equations(m)
    _, theirs = sympy_equations(h)
    assert up_to_scale(ours, xs) == up_to_scale(theirs, xs)
    assert m.rotations_added == [True]  # the form declares the group; mmode adds |q|^2 = 1


PARALLEL = """name: t
parameters: {L: 7/2}
spatial_linkage:
  parallel:
    base: {A: [1, 2, -1], C: [0, 0, 0]}
    platform: {B: [1/2, -1, 3], D: [2, 0, 1]}
    legs:
      - {LEG}
"""

LEGS = [
    ("{base: A, platform: B, joints: S}", "S", None, None),
    ("{base: A, platform: B, joints: P-S, axis: [1, -2, 2]}", "PS", (1, -2, 2), None),
    ("{base: A, platform: B, joints: P-S, axis: [1, -2, 2], length: 3}", "PS", (1, -2, 2), 3),
    ("{base: A, platform: B, joints: R-P-S, axis: [0, 1, -1]}", "RPS", (0, 1, -1), None),
    ("{base: A, platform: B, joints: RPS, axis: [0, 1, -1], length: 5/2}", "RPS", (0, 1, -1),
     sp.Rational(5, 2)),
    ("{base: A, platform: B, joints: E-S, axis: [3, 0, 4]}", "ES", (3, 0, 4), None),
    ("{base: A, platform: B, joints: S-P-S, length: L}", "SPS", None, sp.Rational(7, 2)),
    ("{base: A, platform: B, joints: U-P-S, length: 2}", "UPS", None, 2),
    ("{base: C, platform: D, joints: S-S, length: 3}", "SS", None, 3),
    ("{base: C, platform: D, joints: U-S, length: 1/3}", "US", None, sp.Rational(1, 3)),
]


@pytest.mark.parametrize("leg, kind, axis, length", LEGS)
def test_each_leg_type_against_an_independent_derivation(leg, kind, axis, length):
    # P = Q(q) b + t by the quaternion sandwich; each leg's constraint written from its
    # definition (|P - A|^2 = L^2 in full, degree 4): with |q|^2 = 1 the same ideal.
    m = parse_spec_text(PARALLEL.replace("{LEG}", leg))
    xs, ours = sympy_equations(m)
    q, t = xs[:4], sp.Matrix(xs[4:])
    a, b = ((1, 2, -1), (sp.Rational(1, 2), -1, 3)) if "base: A" in leg else ((0, 0, 0), (2, 0, 1))
    w = sandwich(q, b) + t - sp.Matrix(a)
    want = {"S": list(w), "PS": list(w.cross(sp.Matrix(axis or (0, 0, 0)))),
            "RPS": [w.dot(sp.Matrix(axis or (0, 0, 0)))], "ES": [w.dot(sp.Matrix(axis or (0, 0, 0)))]
            }.get(kind, [])
    if length is not None:
        want.append(sp.expand(w.dot(w) - length ** 2))
    unit = sum(x ** 2 for x in q) - 1
    assert unit in ours
    # {unit} is a Groebner basis: equal normal forms modulo it, up to constant factors,
    # are generators of the same ideal together with it

    def normal_forms(polys):
        reduced = (sp.reduced(sp.expand(f), [unit], *xs, order="grevlex")[1] for f in polys)
        return up_to_scale([f for f in reduced if f != 0], xs)
    assert normal_forms(ours) == normal_forms(want) and normal_forms(want)


@pytest.mark.parametrize("leg, expected", [
    ("{base: A, platform: X, joints: S}",
     "t.yaml:8:29: spatial_linkage.parallel.legs[0].platform: the leg does not reach the "
     "platform: 'X' is not a platform point (platform points: B, D)"),
    ("{base: Z, platform: B, joints: S}",
     "t.yaml:8:16: spatial_linkage.parallel.legs[0].base: the leg does not reach the base: "
     "'Z' is not a base point (base points: A, C)"),
    ("{base: A, platform: B, joints: R-P-S, axis: [0, 0, 0]}",
     "t.yaml:8:53: spatial_linkage.parallel.legs[0].axis: the axis has zero length (give a "
     "nonzero direction)"),
    ("{base: A, platform: B, joints: U-P-U, length: 2}",
     "t.yaml:8:40: spatial_linkage.parallel.legs[0].joints: the joint sequence 'U-P-U' cannot "
     "close the leg: it reaches the platform through U, which constrains the platform's "
     "orientation: a leg ends in an S joint at the platform point here (U-P-U, R-P-R and "
     "such legs are not yet derived)"),
    ("{base: A, platform: B, joints: R-R-S}",
     "t.yaml:8:40: spatial_linkage.parallel.legs[0].joints: the joint sequence 'R-R-S' cannot "
     "close the leg: a leg's joints before its platform S are none, P, R-P, S-P, U-P, S, U or "
     "E (the sequence R-R-S is not derived)"),
    ("{base: A, platform: B, joints: R-P-S}",
     "t.yaml:8:9: spatial_linkage.parallel.legs[0]: an R-P-S leg needs its axis (the R "
     "joint's direction, 'axis: [x, y, z]')"),
    ("{base: A, platform: B, joints: S-P-S}",
     "t.yaml:8:9: spatial_linkage.parallel.legs[0]: an S-P-S leg with a free length "
     "constrains nothing: give its 'length' (a rational or a name in parameters)"),
    ("{base: A, platform: B, joints: S-P-S, length: M}",
     "t.yaml:8:55: spatial_linkage.parallel.legs[0].length: 'M' is not an exact rational"),
    ("{base: A, platform: B, joints: S, length: 1}",
     "t.yaml:8:51: spatial_linkage.parallel.legs[0].length: an S leg has no length (its "
     "platform point is the base point)"),
])
def test_parallel_problems_are_one_line_each_with_their_place(leg, expected):
    assert text_problems(PARALLEL.replace("{LEG}", leg)) == [expected]


def test_a_parallel_spec_declares_its_own_rotations():
    text = PARALLEL.replace("{LEG}", "{base: A, platform: B, joints: S}")
    assert text_problems(text + "rotations: [[q0, q1, q2, q3]]\n") == [
        "t.yaml:9:12: rotations: give either spatial_linkage or variables/angles/equations, "
        "not both"]
    both = text.replace("  parallel:", "  loop: [{a: 1}]\n  parallel:")
    assert text_problems(both) == [
        "t.yaml:6:5: spatial_linkage.parallel: give either loop (a single loop) or parallel "
        "(a platform and legs), not both"]


def test_parallel_cli_exit_2_one_line(tmp_path, capsys):
    spec = tmp_path / "bad.yaml"
    spec.write_text(PARALLEL.replace("{LEG}", "{base: A, platform: B4, joints: S}"))
    assert run_analyze(spec) == EXIT_BAD_INPUT
    err = capsys.readouterr().err.splitlines()
    assert err == [f"mmode: {spec}:8:29: spatial_linkage.parallel.legs[0].platform: the leg "
                   "does not reach the platform: 'B4' is not a platform point (platform "
                   "points: B, D)"]


@pytest.mark.singular
def test_the_parallel_3rps_and_the_hand_derived_spec_give_the_same_analysis():
    ours = analyze_json(MECHANISMS / "three-rps-parallel.yaml")
    theirs = analyze_json(MECHANISMS / "three-rps.yaml")
    assert ours["variables"] == theirs["variables"]
    assert summary(ours) == summary(theirs)
    # Schadlbauer, Walter, Husty: two operation modes of 3 DOF
    assert sorted(m["dimension"] for m in ours["modes"]) == [3, 3]
    assert sorted(s["dimension"] for s in ours["singular_set"]) == [2]
    assert len(ours["operation_modes"]) == len(theirs["operation_modes"]) == 2
