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
orbit's points are exactly sigma of the source's, written in the same primitive
element: q'(a) = sigma(q(a)), with the same minimal polynomial, so that the
coefficients in a of the cone's generators mean the same.  Anything else is
analysed as before.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .facts import Decomposition, OperationImages, Points
from .points import poly_in_a
from .polynomials import Poly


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
            if not exact_image(points.orbits[s], points.orbits[t], negated):
                continue
            out[t] = SignChange(s, t, negated, tuple(group), tuple(sorted(modes.items())))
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


def exact_image(source, target, negated) -> bool:
    """Whether target's points are sigma(source's) in one primitive element:
    the same minimal polynomial and g'_k(a) = -g_k(a) for negated k, else g_k(a)."""
    if tuple(source.minpoly) != tuple(target.minpoly) or \
            len(source.coordinates) != len(target.coordinates):
        return False
    for k, (g, h) in enumerate(zip(source.coordinates, target.coordinates)):
        want = poly_in_a(g)
        if k in negated:
            want = -want
        if want != poly_in_a(h):
            return False
    return True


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
            polys = [_leading_sign_positive(sign_changed(p, negated), p.nvars - 1)
                     for p in parse(text)]
            text = emit(polys) if polys else "0"
        out[key] = text
    return out


def carried_note(source_id: str, change: SignChange) -> str:
    """The method text of a carried orbit's facts."""
    shown = ", ".join(change.group)
    swapped = ", ".join(f"V{i} <-> V{j}" for i, j in change.modes if i < j)
    return (f"carried from {source_id} by the sign change ({shown}) -> -({shown}), a "
            f"linear automorphism of the c-space that maps {source_id} to this point and "
            f"the modes to the modes ({swapped or 'each to itself'})")
