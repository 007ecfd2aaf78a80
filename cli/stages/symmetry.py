"""Local facts carried from one isolated orbit of points to its image under q -> -q.

A sign change sigma (q -> -q on a declared rotation group) is a linear automorphism
of the ambient space; the rotations stage found, exactly (orbits.sing.j2), that it
permutes the modes' primes, so it fixes their intersection, the radical, which is
all the local analysis works from (local.sing.j2: the radical, or generators of it,
and the modes).  So at sigma(q) every local fact is that at q, carried by sigma:
the modes through it and their multiplicities renamed by sigma's permutation, the
tangent cone (written in coordinates centred at the point, so linear in sigma too)
with the negated variables' signs changed, each pair's intersection multiplicity
(sigma x sigma maps the doubled space's diagonal ideal to itself, and a minimal
reduction to one) under the renamed pair.  Only isolated orbits are carried (a part's
generic point lies on a section of its own choosing), and only where the image
orbit's points are shown to be exactly sigma of the source's (exact_image): rational
points compared, or over a field the same minimal polynomial with q'(phi(a)) =
sigma(q(a)) for phi(a) = a or a quadratic's conjugate (both involutions, so the
coefficients in a of the cone's generators are carried by a -> phi(a)).  Anything
else is analysed as before.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from mmode.algebra import numberfield as nf

from mmode.stages.records import Decomposition, OperationImages, Points
from mmode.stages.points import poly_in_a
from mmode.algebra.polynomials import Poly


@dataclass(frozen=True)
class SignChange:
    """One orbit's facts carried to another: ``source`` and ``target`` are indices into
    Points.orbits, ``negated`` the 0-based indices of the variables whose signs change,
    ``modes`` the permutation of the mode ids."""

    source: int
    target: int
    negated: tuple[int, ...]
    group: tuple[str, ...]  # the variables negated, in the user's names
    modes: tuple[tuple[int, int], ...]  # (mode id, its image)
    # the source's generator a as c0 + c1 * the target's (exact_image)
    field_map: tuple = (Fraction(0), Fraction(1))


def carried_orbits(dec: Decomposition, points: Points, images: OperationImages | None,
                   variables: list[str]) -> dict[int, SignChange]:
    """The isolated orbits whose local facts are carried from another's by a sign
    change (target index -> SignChange): of each pair of orbits one sign change swaps,
    the second; only where every mode has its image under that sign change and the
    second orbit's coordinates are exactly the first's with those signs changed."""
    if images is None or not images.orbits or not dec.modes:
        return {}
    isolated = len(dec.zero_dimensional)
    taken: set[int] = set()
    out: dict[int, SignChange] = {}
    for number in sorted(images.orbits):
        for image in images.orbits[number]:
            target = image["orbit"]
            s, t = number - 1, target - 1
            if target <= number or {s, t} & taken or t >= isolated or \
                    t >= len(points.orbits):
                continue
            group = list(image["negated"])
            modes = _mode_permutation(dec, images, group)
            if modes is None or not _same_numbering(dec, points, (s, t)):
                continue
            negated = tuple(sorted(variables.index(name) for name in group))
            phi = exact_image(points.orbits[s], points.orbits[t], negated)
            if phi is None:
                continue
            out[t] = SignChange(s, t, negated, tuple(group), tuple(sorted(modes.items())),
                                phi)
            taken |= {s, t}
    return out


def _mode_permutation(dec: Decomposition, images: OperationImages, group) -> dict | None:
    found = {}
    for mode in dec.modes:
        image = next((x["mode"] for x in images.modes.get(mode.id, ())
                      if list(x["negated"]) == list(group)), None)
        if image is None:
            return None
        found[mode.id] = image
    ids = sorted(m.id for m in dec.modes)
    return found if sorted(found.values()) == ids else None


def _same_numbering(dec: Decomposition, points: Points, indices) -> bool:
    """The rotations stage numbers the zero-dimensional primes, the points stage its
    orbits: the same primes, in the same order (checked, not assumed)."""
    for k in indices:
        orbit = points.orbits[k]
        if orbit.generic_of is not None or orbit.check or orbit.section or \
                tuple(orbit.prime) != tuple(dec.zero_dimensional[k].ideal):
            return False
    return True


def exact_image(source, target, negated):
    """How the primitive elements correspond where target's points are exactly
    sigma(source's): (c0, c1), source's a = c0 + c1 * target's a (as polynomials
    printed over Q(a) are carried: a replaced so); None where they are not shown to.
    Rational points: their coordinates compared (no a is printed over Q).  Over a
    field: the same minimal polynomial and g'_k(phi(a)) = -g_k(a) for negated k
    (else g_k(a)), with phi(a) = a or, for a quadratic a^2 + m1 a + m0, the
    conjugate -m1 - a (an involution of Q(a))."""
    if len(source.coordinates) != len(target.coordinates) or \
            source.degree != target.degree or source.degree < 1:
        return None
    if source.degree == 1:
        at = [nf.evaluate(g, -source.minpoly[0]) for g in source.coordinates]
        to = [nf.evaluate(g, -target.minpoly[0]) for g in target.coordinates]
        want = [-x if k in negated else x for k, x in enumerate(at)]
        return (Fraction(0), Fraction(1)) if want == to else None
    if tuple(source.minpoly) != tuple(target.minpoly):
        return None
    maps = [(Fraction(0), Fraction(1))]
    if source.degree == 2:
        maps.append((-Fraction(source.minpoly[1]), Fraction(-1)))
    for phi in maps:
        if all(substitute_a(poly_in_a(h), 0, phi) ==
               (-poly_in_a(g) if k in negated else poly_in_a(g))
               for k, (g, h) in enumerate(zip(source.coordinates, target.coordinates))):
            return phi
    return None


def substitute_a(p: Poly, index: int, phi) -> Poly:
    """p with its variable ``index`` (the field's generator a) replaced by c0 + c1*a."""
    c0, c1 = phi
    if (c0, c1) == (0, 1):
        return p
    n = p.nvars
    image = Poly.const(n, c0) + Poly.var(n, index).scale(c1)
    out = Poly(n)
    for e, c in p.terms.items():
        rest = Poly(n, {tuple(0 if k == index else x for k, x in enumerate(e)): c})
        out = out + rest * image ** e[index]
    return out


def sign_changed(p: Poly, negated) -> Poly:
    """p(sigma(v)): the terms of odd degree in the negated variables change sign."""
    return Poly(p.nvars, {e: (-c if sum(e[k] for k in negated) % 2 else c)
                          for e, c in p.terms.items()})


def _leading_sign_positive(p: Poly, n: int) -> Poly:
    """p or -p, whichever has a positive rational leading coefficient in the degree
    reverse lexicographic order of the first n variables (as Singular prints a
    standard basis over Q); p itself where that coefficient involves the field's
    generator.  Either generates the same ideal."""
    if p.is_zero():
        return p
    monomials = {e[:n] for e in p.terms}
    lead = max(monomials, key=lambda e: (sum(e), tuple(-x for x in reversed(e))))
    coefficient = {e[n:]: c for e, c in p.terms.items() if e[:n] == lead}
    constant = tuple(0 for _ in range(p.nvars - n))
    if set(coefficient) == {constant} and coefficient[constant] < 0:
        return -p
    return p


_U_TERM = re.compile(r"([+-]?)(\d*)\*?u\((\d+)\)")


def _carry_linear_form(text: str, negated) -> str:
    """A minimal reduction's linear form as Singular printed it, sum of c*u(k) (the
    k-th variable's difference in the doubled ring), with sigma applied: the sign of
    c changes for each negated variable k.  Read term by term, all of the text (a
    form in another shape is an error, not guessed at)."""
    terms, at = [], 0
    text = text.strip()
    while at < len(text):
        m = _U_TERM.match(text, at)
        if not m or (at > 0 and not m.group(1)):
            raise ValueError(f"not a linear form in u(k): {text!r}")
        sign, digits, k = m.group(1), m.group(2), int(m.group(3))
        c = int(digits or "1") * (-1 if sign == "-" else 1)
        if k - 1 in negated:
            c = -c
        terms.append((k, c))
        at = m.end()
    out = ""
    for k, c in terms:
        body = f"u({k})" if abs(c) == 1 else f"{abs(c)}*u({k})"
        out += ("-" if c < 0 else ("+" if out else "")) + body
    return out


_MODE_KEY = re.compile(r"mode\.(\d+)\.(.*)")
_PAIR_KEY = re.compile(r"pair\.(\d+)\.(\d+)\.(.*)")
_CONE_GENS = re.compile(r"cone\.(\d+\.)?gens")


def carry_values(values, change: SignChange, parse, emit) -> dict:
    """One point's results as local.sing.j2 printed them (key -> text), carried by
    sigma to the image point: the keys of modes and pairs renamed by sigma's
    permutation of the modes, the tangent cone's generators (polynomials in the
    variables centred at the point and the field's generator) with the negated
    variables' signs changed, each minimal reduction's linear forms likewise; the
    rest (multiplicities, dimensions, lengths, Hilbert series) is sigma-invariant.
    ``parse(text)`` reads an ideal into Polys (the variables, then a), ``emit(polys)``
    writes one as Singular would read it.  Read by the same reader as a computed
    point's (local.read_local), so every text names the image's modes."""
    modes = dict(change.modes)
    negated = change.negated
    out = {}
    for key, text in values.items():
        m, pair = _MODE_KEY.fullmatch(key), _PAIR_KEY.fullmatch(key)
        if m:
            key = f"mode.{modes[int(m.group(1))]}.{m.group(2)}"
        elif pair:
            i, j = sorted((modes[int(pair.group(1))], modes[int(pair.group(2))]))
            key = f"pair.{i}.{j}.{pair.group(3)}"
            if pair.group(3) == "minimal_reduction":
                text = ",".join(_carry_linear_form(t, negated) for t in text.split(","))
        elif _CONE_GENS.fullmatch(key):
            polys = [_leading_sign_positive(
                         substitute_a(sign_changed(p, negated), p.nvars - 1, change.field_map),
                         p.nvars - 1) for p in parse(text)]
            text = emit(polys) if polys else "0"
        out[key] = text
    return out


def carried_note(source_ids: list[str], change: SignChange) -> str:
    """The method text of a carried orbit's facts (``source_ids``: its source's points)."""
    source_id = ", ".join(source_ids)
    shown = ", ".join(change.group)
    swapped = "; ".join(f"swapping V{i} and V{j}" for i, j in change.modes if i < j)
    where = "this point" if len(source_ids) == 1 else "this orbit's points"
    return (f"carried from {source_id} by the sign change ({shown}) -> -({shown}), a "
            f"linear automorphism of the c-space that maps {source_id} to {where} and "
            f"the modes to the modes ({swapped or 'each to itself'})")
