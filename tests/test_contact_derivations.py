"""The hand derivations in the contact cases' descriptions, checked with sympy
(independently of mmode and Singular): orders of contact, where the curves meet,
and that the dyad's modes are smooth (no slot curve through 0 or tangent to the
circle x^2 + y^2 = 4 of the stretched dyad)."""

import pytest
import sympy as sp

x, y, z, t = sp.symbols("x y z t")


def _roots(curve_y, other):
    return sp.roots(sp.Poly(sp.expand(other.subs(y, curve_y)), x))


@pytest.mark.parametrize("parabola, circle, expected", [
    # contact-order-3-osculating-circle
    (x**2, (x + sp.Rational(1, 2))**2 + (y - sp.Rational(5, 4))**2 - 2,
     {sp.Rational(1, 2): 3, sp.Rational(-3, 2): 1}),
    # contact-order-4-osculating-circle-at-the-vertex
    (x**2, x**2 + (y - sp.Rational(1, 2))**2 - sp.Rational(1, 4), {0: 4}),
    # mechanisms/slider-crank-osculating-slot.yaml
    (1 + (x - 1)**2, (x - 1)**2 + (y - sp.Rational(3, 2))**2 - sp.Rational(1, 4), {1: 4}),
    # contact-order-3-dyad-in-a-slot
    (x**2 - x + 1, x**2 + (y - 2)**2 - 2, {1: 3, -1: 1}),
])
def test_where_a_parabola_meets_its_osculating_circle(parabola, circle, expected):
    assert _roots(parabola, circle) == expected


def _osculating_circle(f, x0):
    d1, d2 = sp.diff(f, x).subs(x, x0), sp.diff(f, x, 2).subs(x, x0)
    centre = (x0 - d1 * (1 + d1**2) / d2, f.subs(x, x0) + (1 + d1**2) / d2)
    return sp.expand((x - centre[0])**2 + (y - centre[1])**2 - (1 + d1**2)**3 / d2**2)


@pytest.mark.parametrize("parabola, x0, circle", [
    (x**2, sp.Rational(1, 2), (x + sp.Rational(1, 2))**2 + (y - sp.Rational(5, 4))**2 - 2),
    (x**2, 0, x**2 + (y - sp.Rational(1, 2))**2 - sp.Rational(1, 4)),
    (1 + (x - 1)**2, 1, (x - 1)**2 + (y - sp.Rational(3, 2))**2 - sp.Rational(1, 4)),
    (x**2 - x + 1, 1, x**2 + (y - 2)**2 - 2),
])
def test_the_circles_are_the_osculating_circles(parabola, x0, circle):
    assert _osculating_circle(parabola, x0) == sp.expand(circle)


@pytest.mark.parametrize("parabola, circle_centre, radius2", [
    (1 + (x - 1)**2, (1, sp.Rational(3, 2)), sp.Rational(1, 4)),
    (x**2 - x + 1, (0, 2), 2),
])
def test_the_slot_curves_give_smooth_irreducible_modes(parabola, circle_centre, radius2):
    # Not through the origin (the folded dyad)...
    assert parabola.subs(x, 0) != 0
    assert circle_centre[0]**2 + circle_centre[1]**2 != radius2
    # ... nor tangent to x^2 + y^2 = 4 (the stretched dyad), over C: a double root of the
    # quartic for the parabola; for the circle, the centre distance d with
    # d^2 = (2 +- r)^2, i.e. (d^2 - 4 - r^2)^2 = 16 r^2.
    quartic = sp.Poly(sp.expand(x**2 + parabola**2 - 4), x)
    assert sp.discriminant(quartic) != 0
    d2 = circle_centre[0]**2 + circle_centre[1]**2
    assert (d2 - 4 - radius2)**2 != 16 * radius2
    # Both cross that circle (real simple roots / centre distance between |2 - r| and
    # 2 + r): branched double covers, so irreducible.
    assert any(r.is_real for r in sp.Poly(quartic).all_roots())
    r = sp.sqrt(radius2)
    assert abs(2 - r) < sp.sqrt(d2) < 2 + r


def test_the_dyad_points_over_the_contact_points():
    c1, s1, c2, s2 = sp.symbols("c1 s1 c2 s2")
    equations = [c1 + c2 - 1, s1 + s2 - 1, c1**2 + s1**2 - 1, c2**2 + s2**2 - 1]
    points = {tuple(p) for p in sp.solve(equations, [c1, s1, c2, s2])}
    assert points == {(0, 1, 1, 0), (1, 0, 0, 1)}
    # F(z1, z2) = z1 + z2 is a local isomorphism there: dF = [-s1 -s2; c1 c2] invertible.
    for c1v, s1v, c2v, s2v in points:
        assert sp.Matrix([[-s1v, -s2v], [c1v, c2v]]).det() != 0
    # Over (-1, 3) the dyad's points are complex: |p|^2 = 10 > 4.
    assert (-1)**2 + 3**2 > 4


def test_node_and_parabola():
    node = y**2 - x**2 * (x + 1)
    assert sp.expand(node.subs(y, x + x**2 / 2)) == x**4 / 4
    # the node's cone times the parabola's tangent: (y - x)^2 (y + x)
    assert sp.factor((y**2 - x**2) * (y - x)) == (x - y)**2 * (x + y)


def test_cusp_and_circle():
    on_cusp = sp.expand((x**2 + y**2 - 2 * y).subs({x: t**2, y: t**3}))
    assert sp.factor(on_cusp) == t**3 * (t - 1) * (t**2 + t + 2)
    assert sp.roots(sp.Poly(on_cusp, t))[0] == 3


def test_cone_and_curve():
    cone = z**2 - x**2 - y**2
    assert sp.expand(cone.subs({x: t, y: t**2, z: t})) == -t**4
