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


# Exact realness (issue 22): which roots are real is decided by Sturm sequences with
# rational bisection, never by the smallest |imag| of a numeric root.

def test_real_roots_are_isolated_in_disjoint_rational_intervals():
    from fractions import Fraction as F
    from mmode.algebra.numberfield import isolate_real_roots
    # x^3 - 3x + 1: three real roots 2cos(2pi k/9 ...) near -1.879, 0.347, 1.532
    intervals = isolate_real_roots([1, -3, 0, 1])
    assert len(intervals) == 3
    for (a, b), root in zip(intervals, (-1.8793852415718, 0.3472963553339, 1.5320888862380)):
        assert isinstance(a, F) and isinstance(b, F) and a < root <= b
    assert all(b1 <= a2 for (_, b1), (a2, _) in zip(intervals, intervals[1:]))
    # x^2 + 1 has none; x - 1/2 has the rational one
    assert isolate_real_roots([1, 0, 1]) == []
    (a, b), = isolate_real_roots([F(-1, 2), 1])
    assert a < F(1, 2) <= b


def test_a_nearly_real_pair_is_not_called_real_and_close_real_roots_are_kept():
    """(x^2 + 10^-24)(x - 1)(x - 1 - 10^-20): two real roots 10^-20 apart and a pair
    10^-12 off the axis.  Chosen by the smallest |imag| of Aberth's roots, the pair
    (|imag| 1e-12) would pass for real and the close real roots (numerically one
    double root) for non-real."""
    from fractions import Fraction as F
    from mmode.algebra.numberfield import isolate_real_roots, roots_with_realness
    e, d = F(1, 10**24), F(1, 10**20)
    # expand (x^2 + e)(x^2 - (2 + d) x + (1 + d))
    b, c = -(2 + d), 1 + d
    p = [e * c, e * b, c + e, b, 1]
    assert len(isolate_real_roots(p)) == 2
    roots = roots_with_realness(p)
    assert [real for _, real in roots] == [True, True, False, False]
    assert [z.real for z, _ in roots[:2]] == [1.0, 1.0]


def test_each_real_value_is_refined_inside_its_certified_interval():
    from mmode.algebra.numberfield import roots_with_realness
    # x^3 - 2: one real root 2^(1/3), two non-real
    roots = roots_with_realness([-2, 0, 0, 1])
    assert [real for _, real in roots] == [True, False, False]
    assert roots[0][0] == complex(2 ** (1 / 3))


def test_the_degree_2_pairing_is_by_the_exact_sign_of_the_radical():
    """Each root comes with the sign of its radical (no 1e-9 comparison with a numeric
    root): -sqrt first, real exactly where the discriminant is positive."""
    from mmode.algebra.numberfield import quadratic_root_text, quadratic_roots
    # a^2 - 2: -sqrt(2) then sqrt(2), both real
    (k1, z1, r1), (k2, z2, r2) = quadratic_roots([-2, 0, 1])
    assert (k1, k2, r1, r2) == (1, 0, True, True)
    assert quadratic_root_text([-2, 0, 1], k1) == "-sqrt(2)" and z1.real < 0 < z2.real
    # a^2 + 2: -i*sqrt(2) first, neither real
    (k1, z1, r1), (k2, z2, r2) = quadratic_roots([2, 0, 1])
    assert (r1, r2) == (False, False)
    assert quadratic_root_text([2, 0, 1], k1) == "-i*sqrt(2)" and z1.imag < 0 < z2.imag
    # a^2 + 10^-30 a - 10^-60... a near-zero discriminant of either sign still decides
    from fractions import Fraction as F
    assert all(r for _, _, r in quadratic_roots([F(-1, 10**60), 0, 1]))
    assert not any(r for _, _, r in quadratic_roots([F(1, 10**60), 0, 1]))


@pytest.mark.parametrize("n", [2, 10**6 + 3, (10**6 + 3) ** 2 * 7, 1000003 * 1000033,
                               (2**61 - 1) * (2**31 - 1), (10**9 + 7) * (10**9 + 9) * 12,
                               2**89 - 1])
def test_factors_past_the_trial_division_bound_are_split(n):
    # sympy's factorint as the independent check; before, a cofactor above 10^6 was
    # taken for a prime
    import sympy
    from mmode.algebra.numberfield import _prime_factors
    assert _prime_factors(n) == sympy.factorint(n)


def test_a_square_factor_past_the_bound_leaves_the_radical():
    from mmode.algebra.numberfield import squarefree_part
    p = 1000003
    assert squarefree_part(p * p * 5) == (p, 5)  # sqrt(5 p^2) = p*sqrt(5)
