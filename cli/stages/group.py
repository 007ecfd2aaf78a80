"""The symmetry group of the constraint ideal: the signed permutations of the
variables that map I onto itself, found from the equations' structure and each one
checked exactly.

The search (Python, bounded):

- *blocks*: an angle pair (c, s) moves as one (c to a c, s to an s); every other
  variable is a block of its own;
- *roles*: a variable's role is the multiset of (its exponent, the monomial's shape,
  the coefficient's size relative to its equation's largest) over the terms it is in;
  a signed permutation may only send a block to a block of the same roles;
- *moves*: each swap of two blocks of the same roles, each reflection s -> -s of an
  angle pair and sign change of a lone variable, the reflection of every angle pair
  at once, and each ``rotations:`` group's q -> -q;
- each move is *completed* to a whole signed permutation (blocks to blocks of their
  roles) under which the image of every equation is a rational linear combination of
  the equations (a backtracking search, exact; such a map sends I into I, so onto I:
  it has finite order).  A move that no completion is found for is kept as it is.

Every candidate (the completed or bare moves, at most MAX_CANDIDATES, and the
spec's ``symmetries:``) is then tested in one Singular run (symmetries.sing.j2): the
image of each generator of I reduces to 0 modulo a Groebner basis of I.  Those that
pass generate the group; fewer generators are kept (signed.fewer_generators) and the
order is computed exactly (Schreier-Sims).  A declared symmetry that fails is a spec
error found after Singular ran: the stage stops with a SpecError (status bad-input,
exit 2, what finished reported), as the rotations stage does.
"""

from __future__ import annotations

from collections import Counter
from fractions import Fraction

from mmode.algebra.signed import (SignedPermutation, coefficient_scale, fewer_generators,
                                  group_order)
from mmode.errors import ResourceLimit, SingularFailed, SpecError
from mmode.stages.context import Stopped
from mmode.stages.records import Symmetries

STAGE_NAME = "symmetries of the equations"
NOT_COMPUTED = "the symmetry group of the equations"
MAX_CANDIDATES = 48   # candidates of the search sent to Singular
MAX_NODES = 4000      # assignments tried by one completion
MAX_ALL_NODES = 40000  # by all of them together


# --- the structure of the equations ---------------------------------------------

def roles(equations, n: int) -> list[tuple]:
    """Each variable's role: the sorted (exponent, monomial shape, relative size of
    the coefficient) of the terms it is in; equal for variables a signed
    permutation of the generators could exchange."""
    found: list[list] = [[] for _ in range(n)]
    for p in equations:
        scale = coefficient_scale(p)
        for e, c in p.terms.items():
            shape = tuple(sorted((k for k in e if k), reverse=True))
            size = abs(Fraction(c)) / scale
            for i, k in enumerate(e):
                if k:
                    found[i].append((k, shape, size))
    return [tuple(sorted(r)) for r in found]


def blocks(mechanism) -> list[tuple[int, ...]]:
    """The angle pairs (c, s) as (index of c, index of s), the other variables alone."""
    index = {name: k for k, name in enumerate(mechanism.variables)}
    out, taken = [], set()
    for c, s in mechanism.angles:
        if c in index and s in index and index[c] not in taken and index[s] not in taken:
            out.append((index[c], index[s]))
            taken |= {index[c], index[s]}
    out += [(k,) for k in range(len(mechanism.variables)) if k not in taken]
    return sorted(out)


class _Span:
    """The rational span of polynomials (as term dicts), for exact membership; a
    reduction modulo a prime first, which can only say no where the exact one says no
    (the echelon rows stay echelon modulo a prime not in their denominators)."""

    PRIME = 2147483647

    def __init__(self, polys):
        self.rows: dict = {}  # pivot monomial (the row's largest) -> row, pivot 1
        for p in polys:
            rest = self._reduce(dict(p.terms))
            if rest:
                pivot = max(rest)
                self.rows[pivot] = {m: c / rest[pivot] for m, c in rest.items()}
        self.order = sorted(self.rows, reverse=True)
        self.modular = None
        if all(Fraction(c).denominator % self.PRIME for row in self.rows.values()
               for c in row.values()):
            self.modular = [(m, {k: self._mod(c) for k, c in self.rows[m].items()})
                            for m in self.order]

    def _mod(self, c) -> int | None:
        c = Fraction(c)
        if c.denominator % self.PRIME == 0:
            return None
        return c.numerator * pow(c.denominator, -1, self.PRIME) % self.PRIME

    def _reduce(self, v: dict) -> dict:
        while v:
            top = max(v)
            row = self.rows.get(top)
            if row is None:
                return v
            factor = v[top]
            for m, c in row.items():
                w = v.get(m, 0) - factor * c
                if w:
                    v[m] = w
                else:
                    v.pop(m, None)
        return v

    def contains(self, terms: dict) -> bool:
        """The polynomial with these terms (monomial -> Fraction) is in the span."""
        if self.modular is not None:
            v = {}
            for m, c in terms.items():
                r = self._mod(c)
                if r is None:  # a denominator the prime divides: the exact way only
                    v = None
                    break
                v[m] = r
            if v is not None:
                for pivot, row in self.modular:  # descending: a row adds lower monomials
                    factor = v.get(pivot)
                    if factor:
                        for m, c in row.items():
                            w = (v.get(m, 0) - factor * c) % self.PRIME
                            if w:
                                v[m] = w
                            else:
                                v.pop(m, None)
                if v:
                    return False
        return not self._reduce(dict(terms))


class _Search:
    """Completions of moves, sharing one node budget."""

    def __init__(self, mechanism):
        n = len(mechanism.variables)
        self.n = n
        self.equations = list(mechanism.equations)
        self.span = _Span(self.equations)
        role = roles(self.equations, n)
        self.blocks = blocks(mechanism)
        self.kind = {b: tuple(role[i] for i in b) for b in self.blocks}
        self.block_of = {i: b for b in self.blocks for i in b}
        # the equations to check once all their variables' blocks are assigned
        self.used = [frozenset(self.block_of[i] for i in p.variables_used())
                     for p in self.equations]
        self.nodes_left = MAX_ALL_NODES
        self.cut = False
        self.options = {}  # block -> its possible images, itself first
        for b in self.blocks:
            same = sorted((t for t in self.blocks if self.kind[t] == self.kind[b]),
                          key=lambda t: t != b)
            self.options[b] = [(t, s) for t in same for s in _signs(len(b))]
        self.memo: dict = {}  # (equation, its blocks' images) -> image in the span
        self.support = {m for p in self.equations for m in p.terms}

    def _maps_into_span(self, p, targets) -> bool:
        """The image of p (each variable i to sign * variable j, ``targets``) is in the
        span; a monomial no equation has is in no combination of them: a cheap no first."""
        moved = []
        for e, c in p.terms.items():
            f = [0] * self.n
            odd = False
            for i, k in enumerate(e):
                if k:
                    j, sign = targets[i]
                    f[j] = k
                    odd ^= sign < 0 and k % 2 == 1
            f = tuple(f)
            if f not in self.support:
                return False
            moved.append((f, -c if odd else c))
        return self.span.contains(dict(moved))

    def _targets(self, image: dict) -> list[tuple[int, int]]:
        g = self._permutation(image)
        return [g.target(i) for i in range(self.n)]

    def classes(self) -> list[list[tuple[int, ...]]]:
        by: dict = {}
        for b in self.blocks:
            by.setdefault(self.kind[b], []).append(b)
        return [bs for bs in by.values() if len(bs) > 1]

    def complete(self, fixed: dict) -> SignedPermutation | None:
        """A signed permutation with the block images ``fixed`` (block -> (block,
        signs)), blocks to blocks of the same roles, under which every equation's
        image is in the span of the equations; None if none within the budget."""
        order = [b for b in self.blocks if b in fixed] + \
                [b for b in self.blocks if b not in fixed]
        image: dict = {}
        budget = [min(MAX_NODES, self.nodes_left)]

        def options(b):
            return [fixed[b]] if b in fixed else self.options[b]

        def consistent(b, assigned: frozenset) -> bool:
            """The equations ``b`` completes map into the span."""
            g = None
            for k, (p, used) in enumerate(zip(self.equations, self.used)):
                if b in used and used <= assigned:
                    key = (k, tuple(sorted((u, image[u]) for u in used)))
                    ok = self.memo.get(key)
                    if ok is None:
                        g = g or self._targets(image)
                        ok = self.memo[key] = self._maps_into_span(p, g)
                    if not ok:
                        return False
            return True

        def go(k: int) -> bool:
            if k == len(order):
                return True
            b = order[k]
            taken = {t for t, _ in image.values()}
            for t, s in options(b):
                if t in taken:
                    continue
                budget[0] -= 1
                if budget[0] < 0:
                    return False
                image[b] = (t, s)
                if consistent(b, frozenset(image)) and go(k + 1):
                    return True
                del image[b]
            return False

        found = go(0)
        spent = min(MAX_NODES, self.nodes_left) - max(budget[0], 0)
        self.nodes_left -= spent
        if budget[0] < 0:
            self.cut = True
        return self._permutation(image) if found else None

    def _permutation(self, image: dict) -> SignedPermutation:
        images = list(range(1, self.n + 1))
        for b, (t, signs) in image.items():
            for i, j, s in zip(b, t, signs):
                images[i] = (j + 1) * s
        return SignedPermutation(tuple(images))

    def bare(self, fixed: dict) -> SignedPermutation:
        image = dict(fixed)
        for b, (t, signs) in fixed.items():  # a swap: the other way too
            if t != b and t not in image:
                image[t] = (b, signs)
        return self._permutation(image)


def _signs(k: int) -> list[tuple[int, ...]]:
    if k == 1:
        return [(1,), (-1,)]
    return [(1, 1), (1, -1), (-1, 1), (-1, -1)]


def moves(search: _Search, mechanism) -> list[dict]:
    """The moves to complete, in order (block -> (block, signs))."""
    out = []
    for group in search.classes():
        for a in range(len(group)):
            for b in range(a + 1, len(group)):
                out.append({group[a]: (group[b], (1,) * len(group[a]))})
    pairs = [b for b in search.blocks if len(b) == 2]
    for b in search.blocks:
        out.append({b: (b, (1, -1) if len(b) == 2 else (-1,))})
    if len(pairs) > 1:
        out.append({b: (b, (1, -1)) for b in pairs})
    index = {name: k for k, name in enumerate(mechanism.variables)}
    for group in mechanism.rotations:
        out.append({(index[name],): ((index[name],), (-1,)) for name in group})
    return out


def candidates(mechanism) -> tuple[list[SignedPermutation], bool]:
    """The search's candidates (completed or bare moves, no identity, no repeats, at
    most MAX_CANDIDATES) and whether the search was cut (a budget or the cap)."""
    search = _Search(mechanism)
    out, seen = [], set()
    cut = False
    for fixed in moves(search, mechanism):
        g = search.complete(fixed)
        if g is None:
            g = search.bare(fixed)
        if g.is_identity or g in seen:
            continue
        if len(out) == MAX_CANDIDATES:
            cut = True
            break
        seen.add(g)
        out.append(g)
    return out, cut or search.cut


# --- the stage ---------------------------------------------------------------------

def find_symmetries(ctx) -> Symmetries:
    """The group of signed permutations of the variables found to map I onto itself
    (one Singular run for every candidate; none when there is no candidate)."""
    m = ctx.mechanism
    found, cut = candidates(m)
    declared = list(getattr(m, "symmetries", ()) or ())
    tested = found + [g for g in declared if g not in found]
    if not tested:
        return Symmetries(generators=(), order=1, tested=0, cut=cut)
    try:
        v = ctx.run("symmetries.sing.j2", "symmetries",
                    equations=ctx.text(m.equations),
                    candidates=[[_image(g, k, ctx.names) for k in range(len(m.variables))]
                                for g in tested])
    except ResourceLimit as e:
        ctx.log.stopped(e)
        return Symmetries(not_computed=(NOT_COMPUTED,), tested=len(tested), cut=cut)
    failed = {}
    for k in range(1, len(tested) + 1):
        key = f"symmetry.{k}"
        try:
            failed[k - 1] = int(v[key])
        except (KeyError, ValueError):
            raise SingularFailed("symmetries", f"missing or bad result '{key}'") from None
    for i, g in enumerate(declared):
        j = tested.index(g)
        if failed[j]:
            place = m.symmetry_places[i] if i < len(m.symmetry_places) else m.path
            equation = m.equation_texts[failed[j] - 1] if failed[j] <= len(m.equation_texts) \
                else f"generator {failed[j]}"
            error = SpecError([f"{place}: symmetries[{i}]: the equations are not invariant "
                               f"under {g.text(m.variables)} (the image of {equation} is "
                               "not in the ideal they generate)"])
            raise Stopped(error, None, (NOT_COMPUTED,))
    passed = [g for i, g in enumerate(tested) if not failed[i]]
    kept = fewer_generators(passed, len(m.variables))
    return Symmetries(generators=tuple(kept), order=group_order(kept, len(m.variables)),
                      tested=len(tested), cut=cut)


def _image(g: SignedPermutation, i: int, names) -> str:
    j, s = g.target(i)
    return ("-" if s < 0 else "") + names[j]


def symmetries_report(mechanism, record: Symmetries | None) -> dict | None:
    """The report's ``symmetries``: the generators in the notation of algebra.signed
    (the user's names), the group's order, how many candidates were tested and
    whether the search was cut; None where the stage did not finish."""
    if record is None or record.not_computed:
        return None
    return {"generators": [g.text(mechanism.variables) for g in record.generators],
            "order": record.order, "candidates_tested": record.tested,
            "search_cut": record.cut}
