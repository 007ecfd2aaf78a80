"""The Hilbert-Samuel polynomials mmode derives, checked on cases done by hand."""

from fractions import Fraction

from mmode.stages.intersections import _hilbert_samuel, _hilbert_samuel_from_series


def test_huneke_ooishi_form():
    # e0 = 2, length(R/delta) = 2 (so e1 = 0), d = 2: H(n) = 2*C(n+1, 2) = n^2 + n
    assert _hilbert_samuel(2, 0, 2) == "n^2 + n"
    # a regular local ring of dimension 2 and its maximal ideal: C(n+1, 2)
    assert _hilbert_samuel(1, 0, 2) == "1/2*n^2 + 1/2*n"


def test_from_series_of_a_polynomial_ring():
    # K[u1, u2] with no relations: monomials of degree < n, i.e. C(n+1, 2)
    assert _hilbert_samuel_from_series([[1]], 2) == [0, Fraction(1, 2), Fraction(1, 2)]


def test_from_series_with_a_relation():
    # K[u1, u2]/(u1^2): 1 + 2 + 2 + ... = 2n - 1 standard monomials of degree < n
    assert _hilbert_samuel_from_series([[1, 0, -1]], 2) == [-1, 2]
