"""The symmetry group of the constraint ideal (issue 24, item 1): signed permutations
of the variables found from the equations' structure, each tested exactly in one
Singular run, and the spec's declared `symmetries:`.

Expected values by hand:

- the paper's 4-bar with equal links, I = (c1 + c2 + c3 - 1, s1 + s2 + s3,
  c_i^2 + s_i^2 - 1): the polynomials of degree <= 1 in I are the span of the two
  loop equations (V(I) holds the three one-parameter modes, on which no other affine
  function vanishes), and a signed permutation keeps degrees, so it maps that span to
  itself.  The constant term of c1 + c2 + c3 - 1 forces its image to be itself, so the
  c's are permuted with sign +, and s1 + s2 + s3 goes to ±(s1 + s2 + s3): the s's are
  permuted with one common sign.  The circles force the same permutation on the s's as
  on the c's (c_j^2 + s_k^2 - 1 with j != k is not in I: it is s_k^2 - s_j^2 modulo I,
  not 0 on the mode c2 = 1, s2 = 0 where s1 = -s3 varies).  Every such map is a
  symmetry: the group is S3 x Z2, of order 12.
- a near-symmetry: I = (x + 2y, 2x + y + z^2 - 1).  x and y play the same role in
  the generators (each once with coefficient 1 and once with 2, relative to its
  equation's largest), but V(I) is the parabola x = -2(z^2 - 1)/3, y = (z^2 - 1)/3,
  whose only affine functions vanishing are the multiples of x + 2y: so x -> ±x and
  y -> ±y with one sign, and 2x + y + z^2 - 1 -> -(2x + y) + z^2 - 1 = 2(z^2 - 1) on
  V(I) rules out the sign -.  The group is {1, z -> -z}, order 2; (x y) fails the
  exact check.
- |B_n| = 2^n n! (the hyperoctahedral group), |S_n| = n!.
"""

import io
import json

import pytest

from conftest import ROOT
from helpers import analyze_json
from mmode.algebra.signed import (SignedPermutation, fewer_generators, format_signed,
                                  group_order, parse_signed)
from mmode.cli import run_analyze
from mmode.errors import EXIT_BAD_INPUT, SpecError
from mmode.report.document import from_json, to_json
from mmode.report.terminal import TerminalFormatter
from mmode.spec.reader import load_spec, parse_spec_text
from mmode.stages.group import candidates, roles

FOUR_BAR = ROOT / "mechanisms" / "four-bar-equal-links.yaml"
FOUR_BAR_NAMES = ["c1", "s1", "c2", "s2", "c3", "s3"]
NEAR = ("name: near\nvariables: [x, y, z]\nequations:\n  - x + 2*y\n"
        "  - 2*x + y + z^2 - 1\n")


def hand_group_of_the_four_bar() -> set:
    """S3 x Z2 written out: (c, s) pairs permuted alike, s's with one common sign."""
    import itertools
    out = set()
    for perm in itertools.permutations(range(3)):
        for sign in (1, -1):
            images = []
            for i in range(3):
                images += [2 * perm[i] + 1, sign * (2 * perm[i] + 2)]
            out.add(SignedPermutation(tuple(images)))
    return out


def test_the_notation_reads_back_what_it_writes():
    names = ["a", "b", "c", "d"]
    for text, images in [("(a b)", (2, 1, 3, 4)), ("a -> -a", (-1, 2, 3, 4)),
                         ("(a b -a -b)", (2, -1, 3, 4)), ("(a -b)", (-2, -1, 3, 4)),
                         ("(a b c)(d -d)", (2, 3, 1, -4)),
                         ("a -> b, b -> -a", (2, -1, 3, 4))]:
        g = parse_signed(text, names)
        assert g.images == images, text
        assert parse_signed(format_signed(g, names), names) == g
    assert format_signed(SignedPermutation((2, 3, 1, -4)), names) == "(a b c), d -> -d"


@pytest.mark.parametrize("text, reason", [
    ("(a e)", "'e' is not a variable"), ("a -> b", "two variables go to 'b'"),
    ("a -> b, a -> c", "'a' is given two images"), ("(a b", r"without its '\)'"),
    ("", "empty")])
def test_a_wrong_notation_says_why(text, reason):
    with pytest.raises(ValueError, match=reason):
        parse_signed(text, ["a", "b", "c", "d"])


def test_group_orders_are_exact():
    n = 5
    cycle = SignedPermutation((2, 3, 4, 5, 1))
    swap = SignedPermutation((2, 1, 3, 4, 5))
    flip = SignedPermutation((-1, 2, 3, 4, 5))
    assert group_order([cycle, swap], n) == 120
    assert group_order([cycle, swap, flip], n) == 2 ** 5 * 120
    assert group_order([cycle], n) == 5
    assert group_order([], n) == 1
    assert len(fewer_generators([swap, cycle, swap, cycle], n)) == 2


def test_the_four_bar_candidates_generate_the_hand_derived_group():
    m = load_spec(FOUR_BAR)
    found, cut = candidates(m)
    assert not cut
    hand = hand_group_of_the_four_bar()
    assert all(g in hand for g in found)  # the search proposes only true symmetries here
    assert group_order(found, 6) == 12


def test_roles_separate_what_the_equations_tell_apart():
    m = parse_spec_text("name: t\nvariables: [x, y, z]\nequations: [x^2 + y - 1, z + 3]\n",
                        "t.yaml")
    r = roles(m.equations, 3)
    assert r[0] != r[1] and r[1] != r[2]
    near = parse_spec_text(NEAR, "near.yaml")
    r = roles(near.equations, 3)
    assert r[0] == r[1] != r[2]


def test_a_declared_symmetry_is_read_and_checked_at_its_place():
    text = "name: t\nvariables: [x, y]\nequations: [x*y - 1]\nsymmetries: ['(x y)', 'x -> -x, y -> -y']\n"
    m = parse_spec_text(text, "t.yaml")
    assert [g.images for g in m.symmetries] == [(2, 1), (-1, -2)]
    assert m.symmetry_places == ["t.yaml:4:14", "t.yaml:4:23"]
    with pytest.raises(SpecError) as e:
        parse_spec_text(text.replace("(x y)", "(x w)"), "t.yaml")
    assert e.value.problems == ["t.yaml:4:14: symmetries[0]: 'w' is not a variable"]


@pytest.mark.singular
def test_the_four_bar_group_is_s3_times_z2_in_every_format():
    report = analyze_json(FOUR_BAR)
    sym = report["symmetries"]
    assert sym["order"] == 12 and sym["search_cut"] is False
    generators = [parse_signed(t, FOUR_BAR_NAMES) for t in sym["generators"]]
    hand = hand_group_of_the_four_bar()
    assert all(g in hand for g in generators)
    assert group_order(generators, 6) == 12
    back = from_json(report)
    assert to_json(back)["symmetries"] == sym
    text = TerminalFormatter(width=None).format(back)
    assert "a group of order 12, generated by " + "; ".join(sym["generators"]) in text
    from mmode.report.html import HtmlFormatter
    html = HtmlFormatter().format(back)
    assert "a group of order 12" in html and "<code>s1 -&gt; -s1" in html


@pytest.mark.singular
def test_a_near_symmetry_fails_the_exact_check(tmp_path):
    spec = tmp_path / "near.yaml"
    spec.write_text(NEAR)
    m = load_spec(spec)
    found, _ = candidates(m)
    swap = SignedPermutation((2, 1, 3))
    assert swap in found  # proposed by the roles, as the docstring says
    sym = analyze_json(spec)["symmetries"]
    assert sym["generators"] == ["z -> -z"] and sym["order"] == 2
    assert sym["candidates_tested"] == len(found)


@pytest.mark.singular
def test_a_declared_symmetry_that_is_none_is_a_spec_error_after_singular(tmp_path, capsys):
    spec = tmp_path / "near.yaml"
    spec.write_text(NEAR + "symmetries:\n  - (x y)\n")
    out = io.StringIO()
    status = run_analyze(str(spec), output_format="json", out=out)
    assert status == EXIT_BAD_INPUT
    line = (f"{spec}:7:5: symmetries[0]: the equations are not invariant under (x y) (the "
            "image of x + 2*y is not in the ideal they generate)")
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"mmode: {line}"]
    report = json.loads(out.getvalue())
    assert report["status"] == "bad-input" and report["message"] == line
    # the modes found before stand: one parabola, a 1-dimensional prime
    assert [m["dimension"] for m in report["modes"]] == [1]
    assert "the symmetry group of the equations" in report["not_computed"]
    assert "symmetries" not in report


@pytest.mark.singular
def test_a_declared_symmetry_the_search_misses_joins_the_group(tmp_path):
    # The pinwheel (2, 1), (-1, 2), (-2, -1), (1, -2): the circle x^2 + y^2 = 5 and
    # 3xy = 2(x^2 - y^2) (true at each point, by hand), the second written with y times
    # the first added.  The quarter turn (x, y) -> (y, -x) maps the point set to itself,
    # a reflection does not (the set is chiral): the group is C4, order 4.  The quarter
    # turn and the half turn map the second generator outside the span of the two
    # (its cubic part y(x^2 + y^2) changes sign), and x, y have different roles, so the
    # search proposes only the sign changes x -> -x, y -> -y, which fail.
    spec = tmp_path / "t.yaml"
    head = ("name: pinwheel\nvariables: [x, y]\nequations:\n  - x^2 + y^2 - 5\n"
            "  - 2*x^2 - 2*y^2 - 3*x*y + y*(x^2 + y^2 - 5)\n")
    spec.write_text(head)
    sym = analyze_json(spec)["symmetries"]
    assert sym["order"] == 1 and sym["generators"] == []
    spec = tmp_path / "declared.yaml"
    spec.write_text(head + "symmetries: ['(x y -x -y)']\n")
    sym = analyze_json(spec)["symmetries"]
    assert sym["generators"] == ["(x y -x -y)"] and sym["order"] == 4
