import time
from fractions import Fraction

import pytest

from mmode.algebra.expressions import parse_ideal, parse_polynomial
from mmode.algebra.polynomials import (MAX_OUTPUT_CHARS, Budget, ExprError, format_poly, fraction_text, to_singular)

V = ["x", "y"]


def p(text, constants=None):
    return parse_polynomial(text, V, constants)


def test_expansion_and_rationals():
    got = p("(x - 1/2)^2 + y**2 - 1/4")
    assert format_poly(got, V) == "x^2 + y^2 - x"


def test_equation_with_equals_sign_and_constants():
    assert p("x^2 = r", {"r": Fraction(3, 4)}) == p("x^2 - 3/4")


def test_decimal_is_exact():
    assert p("0.1*x").terms == {(1, 0): Fraction(1, 10)}


def test_unary_minus_binds_looser_than_power():
    assert p("-x^2") == -(p("x") ** 2)


@pytest.mark.parametrize("text, message", [
    ("sin(x)", "'sin(...)' is not a polynomial term (only + - * / ^ and parentheses)"),
    ("x/y", "division by a non-constant is not polynomial"),
    ("x/0", "division by zero"),
    ("z + 1", "undefined symbol 'z'"),
    ("x^y", "an exponent must be a non-negative integer"),
    ("x^-1", "an exponent must be a non-negative integer"),
    ("x^65", "exponent 65 is larger than 64"),
    ("x; quit", "character ';' is not allowed"),
    ('x + "a"', "character '\"' is not allowed"),
    ("x = y = 1", "at most one '=' is allowed"),
    ("(x + 1", "expected ')', found 'end of text'"),
    ("x y", "unexpected 'y'"),
    ("", "empty polynomial"),
    ("__import__", "undefined symbol '__import__'"),
])
def test_rejected(text, message):
    with pytest.raises(ExprError) as e:
        p(text)
    assert str(e.value) == message


def test_round_trip_through_singular_text():
    poly = p("3*x^2*y - 1/2*y + 7")
    text = to_singular(poly, ["v1", "v2"])
    assert text == "(3)*v1^2*v2+(-1/2)*v2+(7)"
    assert parse_polynomial(text, ["v1", "v2"]) .terms == poly.terms


def test_singular_output_with_parameter():
    (g,) = parse_ideal("2*v1-v2+(a)*v2+(-1/3*a)", ["v1", "v2", "a"])
    assert format_poly(g, ["x", "y", "a"], params=1) == "2*x + (a - 1)*y - 1/3*a"


TOO_LARGE = ("polynomial too large to expand (more than 50000 term operations for all the "
             "equations of the spec)")


@pytest.mark.parametrize("text, message", [
    ("x\u00a0+ y", "character '\\xa0' is not allowed"),  # was blamed on the '+'
    ("x\u00a0", "character '\\xa0' is not allowed"),
    ("a" * 100 + " + x", "undefined symbol '" + "a" * 40 + "...'"),
    ("x^" + "9" * 30, "exponent 99999999999999999999... is larger than 64"),
])
def test_rejected_with_a_short_message(text, message):
    with pytest.raises(ExprError) as e:
        p(text)
    assert str(e.value) == message


def test_deep_nesting_says_where():
    with pytest.raises(ExprError) as e:
        p("(" * 70 + "x" + ")" * 70)
    assert str(e.value) == "expression nested too deeply (more than 60 parentheses)"
    assert e.value.column == 62  # inside the 61st


def test_expansion_over_the_budget_is_refused_at_once():
    # 30 characters under every other cap; expanding it took about 164 s
    start = time.perf_counter()
    with pytest.raises(ExprError) as e:
        p("(x+y+1)^61*(x+y+1)^61 - x")
    assert str(e.value) == TOO_LARGE and e.value.column == 9  # (x+y+1)^61 alone is too large
    assert time.perf_counter() - start < 10  # against a hang, not a speed claim


def test_one_budget_bounds_all_the_equations_of_a_spec():
    # (x+y+1)^30 by squaring: 3^2 + 6^2 + 15^2 + 45^2 term products for the squares,
    # 6*15 + 28*45 + 120*153 for the partial powers: 22,005, plus one unit for each of
    # the 7 products, 2 additions and 1 number: 22,017 units.  Two fit in 50,000.
    budget = Budget()
    for _ in range(2):
        parse_polynomial("(x+y+1)^30", V, budget=budget)
    assert budget.left == 50000 - 2 * 22017
    with pytest.raises(ExprError) as e:
        parse_polynomial("(x+y+1)^30", V, budget=budget)
    assert str(e.value) == TOO_LARGE and e.value.column == 9  # at the exponent
    assert len(parse_polynomial("(x+y+1)^30", V).terms) == 31 * 32 // 2  # alone it is fine


def test_long_sums_take_linear_time():
    names = [f"v{i}" for i in range(200)]
    text = "+".join(f"v{i % 200}^{i // 200 + 1}" for i in range(2000))  # 2,000 distinct terms
    start = time.perf_counter()
    assert len(parse_polynomial(text, names).terms) == 2000
    assert time.perf_counter() - start < 10  # against a hang, not a speed claim


def test_singular_output_is_read_with_limits_of_its_own():
    # (10^64)^64 * x - 1 is a valid spec; Singular prints its 4,097-digit coefficient
    big = "1" + "0" * 4096
    for kwargs in ({"source": "singular"}, {}):  # what the analysis reads is Singular's
        (g,) = parse_ideal(f"{big}*v1-1", ["v1"], **kwargs)
        assert g.terms == {(1,): Fraction(10) ** 4096, (0,): Fraction(-1)}
    (g,) = parse_ideal("v1^65-v2", ["v1", "v2"])  # above the input's exponent cap
    assert g.degree() == 65
    with pytest.raises(ExprError) as e:  # the input keeps its cap
        parse_polynomial("1" + "0" * 1000 + "*x", V)
    assert str(e.value) == "a number with more than 1000 digits"
    with pytest.raises(ExprError) as e:
        parse_ideal(f"{big}*v1-1", ["v1"], source="spec")
    assert str(e.value) == "a number with more than 1000 digits"


def test_singular_output_is_still_bounded():
    with pytest.raises(ExprError) as e:
        parse_ideal("v1+" * (MAX_OUTPUT_CHARS // 3) + "v1", ["v1"])
    assert str(e.value) == f"polynomial text longer than {MAX_OUTPUT_CHARS} characters"
    with pytest.raises(ExprError) as e:  # 16 times the input's 20,000 bits, in decimal digits
        parse_ideal("9" * 96331 + "*v1", ["v1"])
    assert str(e.value) == "a number with more than 96330 digits"
    with pytest.raises(ExprError) as e:
        parse_ideal("9" * 96330 + "*v1", ["v1"])  # 320,004 bits
    assert str(e.value) == "a coefficient is too large"


def test_coefficients_beyond_pythons_digit_limit_are_written_out():
    # 10^4736 is within the 20,000-bit cap, but past the 4,300 digits str() allows
    poly = p("(10^64)^64*(10^64)^10*x - 1")
    text = to_singular(poly, ["v1", "v2"])
    assert text == "(1" + "0" * 4736 + ")*v1+(-1)"
    assert format_poly(poly, V) == "1" + "0" * 4736 + "*x - 1"
    assert parse_ideal(text, ["v1", "v2"]) == [poly]
    assert fraction_text(Fraction(-10 ** 5000, 3)) == "-1" + "0" * 5000 + "/3"
