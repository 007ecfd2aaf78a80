"""Signed permutations of the variables: x_i -> +-x_j, one image per variable.

The symmetries of a constraint ideal that mmode looks for (stages/group.py) are of this
kind: a permutation of the variables with a sign on each image.  Here are the pure
parts: applying one to a polynomial, the notation the report prints and the spec's
``symmetries:`` block is written in, and the order of the group some generate
(Schreier-Sims on the 2n signed points, exact).

Notation (one text per signed permutation; the variables it does not name are fixed):

- a cycle ``(c1 c2 c3)``: c1 -> c2 -> c3 -> c1;
- signs on a cycle's entries are those of the signed points it runs through:
  ``(s1 -s2)`` is s1 -> -s2 and -s2 -> s1 (so s2 -> -s1); ``(a b -a -b)`` is
  a -> b, b -> -a;
- ``x -> -x`` a sign change of one variable (also ``(x -x)``);
- arrows ``a -> b, b -> -a`` may give any images, one variable each;
- parts are written side by side (cycles) or separated by commas.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from mmode.algebra.polynomials import Poly


@dataclass(frozen=True)
class SignedPermutation:
    """``images[i] = +-(j + 1)``: variable i goes to +-variable j (0-based i, j)."""

    images: tuple[int, ...]

    @classmethod
    def identity(cls, n: int) -> "SignedPermutation":
        return cls(tuple(range(1, n + 1)))

    @property
    def is_identity(self) -> bool:
        return all(v == i + 1 for i, v in enumerate(self.images))

    def target(self, i: int) -> tuple[int, int]:
        """(j, sign) with variable i -> sign * variable j."""
        v = self.images[i]
        return abs(v) - 1, (1 if v > 0 else -1)

    def apply(self, p: Poly) -> Poly:
        """p with every variable x_i replaced by its image."""
        n = len(self.images)
        out: dict = {}
        targets = [self.target(i) for i in range(n)]
        for e, c in p.terms.items():
            f = [0] * n
            sign = 1
            for i, k in enumerate(e):
                if k:
                    j, s = targets[i]
                    f[j] = k
                    if s < 0 and k % 2:
                        sign = -sign
            out[tuple(f)] = c if sign > 0 else -c
        return Poly(n, out)

    def points(self) -> tuple[int, ...]:
        """As a permutation of the 2n signed points (+x_i is i, -x_i is n + i)."""
        n = len(self.images)
        out = [0] * (2 * n)
        for i in range(n):
            j, s = self.target(i)
            out[i] = j if s > 0 else j + n
            out[i + n] = j + n if s > 0 else j
        return tuple(out)

    def text(self, names) -> str:
        return format_signed(self, names)


# --- notation --------------------------------------------------------------------

def format_signed(g: SignedPermutation, names) -> str:
    """The notation of the module docstring: cycles of the moved variables in the
    order of the variables, then the sign changes of fixed variables (``x -> -x``)."""
    n = len(g.images)
    seen = [False] * n
    cycles, flips = [], []
    for start in range(n):
        if seen[start]:
            continue
        j, s = g.target(start)
        if j == start:
            seen[start] = True
            if s < 0:
                flips.append(f"{names[start]} -> -{names[start]}")
            continue
        # follow the signed point +x_start until it returns to +-x_start
        entries, point, sign = [], start, 1
        while True:
            entries.append(("-" if sign < 0 else "") + names[point])
            seen[point] = True
            j, s = g.target(point)
            point, sign = j, sign * s
            if point == start:
                break
        if sign < 0:  # came back to -x_start: the cycle runs on through the negatives
            entries += [e[1:] if e.startswith("-") else "-" + e for e in entries]
        cycles.append("(" + " ".join(entries) + ")")
    parts = "".join(cycles)
    if flips:
        parts = ", ".join(([parts] if parts else []) + flips)
    return parts or "identity"


_TOKEN = re.compile(r"\s*(?:(\()|(\))|(,)|(->)|(-?)([A-Za-z][A-Za-z0-9_]*))")


def parse_signed(text: str, names) -> SignedPermutation:
    """The signed permutation ``text`` writes in the notation above; ValueError with a
    one-line reason otherwise (an unknown name, a variable given two images, two
    variables one image, a cycle that is no signed permutation)."""
    index = {name: k for k, name in enumerate(names)}
    n = len(names)
    image: dict[int, int] = {}  # variable -> signed 1-based image

    def signed(sign: str, name: str) -> tuple[int, int]:
        if name not in index:
            raise ValueError(f"'{name}' is not a variable")
        return index[name], (-1 if sign else 1)

    def give(i: int, j: int, s: int) -> None:
        v = (j + 1) * s
        if i in image and image[i] != v:
            raise ValueError(f"'{names[i]}' is given two images")
        image[i] = v

    tokens, pos = [], 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read {text[pos:pos + 20]!r} (write cycles like "
                             "'(c1 c2)(s1 s2)' or arrows like 's1 -> -s1')")
        pos = m.end()
        if m.group(1):
            tokens.append("(")
        elif m.group(2):
            tokens.append(")")
        elif m.group(3):
            tokens.append(",")
        elif m.group(4):
            tokens.append("->")
        else:
            tokens.append(signed(m.group(5), m.group(6)))
    if not tokens:
        raise ValueError("the symmetry is empty")
    k = 0
    while k < len(tokens):
        t = tokens[k]
        if t == ",":
            k += 1
        elif t == "(":
            end = k + 1
            while end < len(tokens) and isinstance(tokens[end], tuple):
                end += 1
            if end >= len(tokens) or tokens[end] != ")":
                raise ValueError("a cycle '(' without its ')'")
            cycle = tokens[k + 1:end]
            if not cycle:
                raise ValueError("an empty cycle '()'")
            for a, b in zip(cycle, cycle[1:] + cycle[:1]):
                # the signed point s_a x_a goes to s_b x_b: x_a -> s_a s_b x_b
                give(a[0], b[0], a[1] * b[1])
            k = end + 1
        elif isinstance(t, tuple) and k + 2 < len(tokens) and tokens[k + 1] == "->" \
                and isinstance(tokens[k + 2], tuple):
            if t[1] < 0:
                raise ValueError(f"write '{names[t[0]]} -> ...', not '-{names[t[0]]} -> ...'")
            give(t[0], tokens[k + 2][0], tokens[k + 2][1])
            k += 3
        else:
            raise ValueError("expected a cycle '( ... )' or an arrow 'x -> y'")
    images = [image.get(i, i + 1) for i in range(n)]
    targets = [abs(v) for v in images]
    if len(set(targets)) != n:
        twice = next(names[t - 1] for t in targets if targets.count(t) > 1)
        raise ValueError(f"two variables go to '{twice}' (not a permutation)")
    return SignedPermutation(tuple(images))


# --- the group they generate -------------------------------------------------------

def _mul(a: tuple, b: tuple) -> tuple:
    """a, then b."""
    return tuple(b[x] for x in a)


def _inv(a: tuple) -> tuple:
    out = [0] * len(a)
    for x, y in enumerate(a):
        out[y] = x
    return tuple(out)


class _Chain:
    """A base and strong generating set (Schreier-Sims, deterministic): levels of
    (base point, generators fixing the earlier base points, transversal)."""

    def __init__(self, degree: int):
        self.degree = degree
        self.identity = tuple(range(degree))
        self.levels: list[list] = []  # [point, gens, {orbit point: perm taking point to it}]

    def sift(self, g: tuple, start: int = 0) -> tuple:
        for level in self.levels[start:]:
            x = g[level[0]]
            u = level[2].get(x)
            if u is None:
                return g
            g = _mul(g, _inv(u))
        return g

    def add(self, g: tuple, i: int = 0) -> None:
        if g == self.identity:
            return
        if i == len(self.levels):
            b = next(x for x in range(self.degree) if g[x] != x)
            self.levels.append([b, [], {b: self.identity}])
        level = self.levels[i]
        level[1].append(g)
        b, gens, trans = level
        queue = list(trans)
        while queue:  # the orbit of b under this level's generators
            p = queue.pop()
            for s in gens:
                q = s[p]
                if q not in trans:
                    trans[q] = _mul(trans[p], s)
                    queue.append(q)
        for p in list(trans):
            for s in list(gens):
                schreier = _mul(_mul(trans[p], s), _inv(trans[s[p]]))
                rest = self.sift(schreier, i + 1)
                if rest != self.identity:
                    self.add(rest, i + 1)

    def order(self) -> int:
        out = 1
        for level in self.levels:
            out *= len(level[2])
        return out

    def contains(self, g: tuple) -> bool:
        return self.sift(g) == self.identity


def group_order(generators, n: int) -> int:
    """The order of the group the signed permutations of n variables generate."""
    chain = _Chain(2 * n)
    for g in generators:
        chain.add(g.points())
    return chain.order()


def fewer_generators(generators, n: int) -> list:
    """The generators in their order, each kept only if the ones kept before it do not
    generate it already (same group, fewer generators)."""
    chain, kept = _Chain(2 * n), []
    for g in generators:
        if g.is_identity or chain.contains(g.points()):
            continue
        chain.add(g.points())
        kept.append(g)
    return kept


def coefficient_scale(p: Poly) -> Fraction:
    """The largest absolute coefficient of p (1 for the zero polynomial)."""
    return max((abs(c) for c in p.terms.values()), default=Fraction(1)) or Fraction(1)
