"""Number-field helpers against values known by hand."""

from fractions import Fraction as F

import pytest

from mmode.algebra import numberfield as nf


@pytest.mark.parametrize("poly, count", [
    ([-2, 0, 1], 2),            # a^2 - 2
    ([5, 0, 1], 0),             # a^2 + 5
    ([-1, -1, 0, 1], 1),        # a^3 - a - 1 (discriminant -23)
    ([-2, 0, 0, 0, 0, 0, 0, 0, 1], 2),  # a^8 - 2
    ([0, -1, 0, 1], 3),         # a^3 - a
])
def test_real_root_count(poly, count):
    assert nf.real_root_count([F(c) for c in poly]) == count


def test_real_root_count_agrees_with_sympy_on_random_polynomials():
    import random
    import sympy
    rng = random.Random(5)
    x = sympy.Symbol("x")
    for _ in range(60):
        roots = [F(rng.randint(-30, 30), rng.randint(1, 7)) for _ in range(rng.randint(0, 6))]
        quadratics = [(rng.randint(-20, 20), rng.randint(-20, 20)) for _ in range(rng.randint(0, 3))]
        poly = sympy.Poly(sympy.Integer(rng.choice([-3, -1, 2, 5])), x)
        for r in roots:
            poly *= sympy.Poly(x - sympy.Rational(r.numerator, r.denominator), x)
        for b, c in quadratics:
            poly *= sympy.Poly(x**2 + b * x + c, x)
        coeffs = [F(int(c.p), int(c.q)) for c in reversed(poly.all_coeffs())]
        expected = len(set(sympy.real_roots(poly))) if poly.degree() > 0 else 0
        assert nf.real_root_count(coeffs) == expected, poly


def test_real_root_count_of_a_big_minimal_polynomial_is_fast_and_bounded():
    import time
    import sympy
    x = sympy.Symbol("x")
    # 30-digit coefficients: the Fraction-based Sturm sequence took tens of seconds on
    # such input (degree 30); the primitive one is exact and quick
    for degree in (20, 40):
        p = [F(3 ** (k % 7) * (10 ** 30 + k) * (-1) ** k) for k in range(degree)] + [F(1)]
        start = time.monotonic()
        count = nf.real_root_count(p)
        assert time.monotonic() - start < 20  # generous: only against a hang
        if degree == 20:  # sympy takes 20 s at degree 40
            poly = sympy.Poly([int(c) for c in reversed(p)], x)
            assert count == sympy.sqf_part(poly).count_roots()
    with pytest.raises(TimeoutError):
        nf.real_root_count(p, deadline=time.monotonic() - 1)


def test_integral_scaling():
    # T^2 - 3/4 (T = s1 at the slider-crank's points): a = 2T has a^2 - 3
    assert nf.integral_scaling([F(-3, 4), 0, 1]) == 2
    assert nf.rescale([F(-3, 4), 0, 1], 2) == [-3, 0, 1]
    # T^3 - 1/8: a = 2T, a^3 - 1
    assert nf.integral_scaling([F(-1, 8), 0, 0, 1]) == 2


def test_quadratic_values_as_radicals():
    m = [F(-3), F(0), F(1)]  # a^2 - 3, root 0 is +sqrt(3)
    assert nf.quadratic_value_text([F(1, 2), F(-1, 2)], m, 0) == "1/2 - sqrt(3)/2"
    assert nf.quadratic_value_text([F(0), F(1, 2)], m, 1) == "-sqrt(3)/2"
    assert nf.quadratic_value_text([F(0), F(1, 2)], [F(5), F(0), F(1)], 0) == "i*sqrt(5)/2"


def test_roots_are_found():
    roots = nf.roots_with_realness([F(-2), F(0), F(0), F(0), F(0), F(0), F(0), F(0), F(1)])
    assert [real for _, real in roots].count(True) == 2
    for z, _ in roots:
        assert abs(z ** 8 - 2) < 1e-9
