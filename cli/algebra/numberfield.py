"""Points with coordinates in a number field Q(a), m(a) = 0.

A Galois orbit of singular points is stored once: the minimal polynomial m
(monic, integral) and the coordinates as polynomials g_i(a).  Each root of m
gives one geometric point.  Realness is decided exactly (Sturm sequences over
Q); numeric values come from simultaneous Newton iteration (Aberth).
"""

from __future__ import annotations

import cmath
import math
import time
from fractions import Fraction

from mmode.algebra.polynomials import fraction_text

# Univariate polynomials are coefficient lists, lowest degree first.


def _trim(p):
    p = list(p)
    while len(p) > 1 and p[-1] == 0:
        p.pop()
    return p


def _prime_factors(n: int) -> dict[int, int]:
    """n's factorisation: trial division to 10^4, then Miller-Rabin (deterministic
    below 3.3*10^24 with the first 13 primes as bases; beyond, 13 bases leave a
    composite called prime with probability under 4^-13) and Pollard-Brent rho within
    a budget.  A cofactor left unsplit stays as one factor: the scalings and square
    roots built from it stay exact, only perhaps not the least."""
    out: dict[int, int] = {}
    d = 2
    while d * d <= n and d < 10**4:
        while n % d == 0:
            out[d] = out.get(d, 0) + 1
            n //= d
        d += 1 if d == 2 else 2
    todo = [n] if n > 1 else []
    while todo:
        m = todo.pop()
        if m < 10**8 or _probably_prime(m):
            if m >= 10**8 or all(m % k for k in range(3, math.isqrt(m) + 1, 2)):
                out[m] = out.get(m, 0) + 1
                continue
        factor = _rho(m)
        if factor is None:  # not split within the budget: kept whole (see above)
            out[m] = out.get(m, 0) + 1
        else:
            todo += [factor, m // factor]
    return out


_WITNESSES = (2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41)


def _probably_prime(n: int) -> bool:
    """Miller-Rabin with the bases _WITNESSES (a proof below 3.3*10^24)."""
    if n < 2:
        return False
    for p in _WITNESSES:
        if n % p == 0:
            return n == p
    d, r = n - 1, 0
    while d % 2 == 0:
        d, r = d // 2, r + 1
    for a in _WITNESSES:
        x = pow(a, d, n)
        if x in (1, n - 1):
            continue
        for _ in range(r - 1):
            x = x * x % n
            if x == n - 1:
                break
        else:
            return False
    return True


def _rho(n: int, budget: int = 200_000):
    """A nontrivial factor of the composite n by Pollard-Brent, or None past budget steps."""
    if n % 2 == 0:
        return 2
    for c in range(1, 8):
        y, m, g, r, q, steps = 2, 128, 1, 1, 1, 0
        while g == 1 and steps < budget:
            x = y
            for _ in range(r):
                y = (y * y + c) % n
            k = 0
            while k < r and g == 1:
                ys = y
                for _ in range(min(m, r - k)):
                    y = (y * y + c) % n
                    q = q * abs(x - y) % n
                g = math.gcd(q, n)
                k += m
            r *= 2
            steps += r
        if g == n:
            g = 1
            while g == 1:
                ys = (ys * ys + c) % n
                g = math.gcd(abs(x - ys), n)
        if 1 < g < n:
            return g
    return None


def integral_scaling(minpoly) -> int:
    """The least D > 0 such that a = D*T has an integral monic minimal polynomial
    (a valid, perhaps not least, D where a denominator's factor could not be split)."""
    p = _trim([Fraction(c) for c in minpoly])
    d = len(p) - 1
    p = [c / p[-1] for c in p]
    need: dict[int, int] = {}
    for i, c in enumerate(p[:-1]):
        for prime, e in _prime_factors(c.denominator).items():
            need[prime] = max(need.get(prime, 0), -(-e // (d - i)))
    scale = 1
    for prime, e in need.items():
        scale *= prime ** e
    return scale


def rescale(minpoly, scale: int):
    """Monic minimal polynomial of a = scale*T, given that of T."""
    p = _trim([Fraction(c) for c in minpoly])
    d = len(p) - 1
    p = [c / p[-1] for c in p]
    return [p[i] * scale ** (d - i) for i in range(d + 1)]


def evaluate(p, x):
    total = 0
    for c in reversed(p):
        total = total * x + c
    return total


def _derivative(p):
    return [i * c for i, c in enumerate(p)][1:] or [Fraction(0)]


def _integral(p) -> list[int]:
    """A positive multiple of p with coprime integer coefficients."""
    p = _trim([Fraction(c) for c in p])
    lcm = 1
    for c in p:
        lcm = lcm * c.denominator // math.gcd(lcm, c.denominator)
    ints = [int(c * lcm) for c in p]
    return _primitive(ints)


def _primitive(p: list[int]) -> list[int]:
    g = 0
    for c in p:
        g = math.gcd(g, c)
    return [c // g for c in p] if g > 1 else p


def _negated_remainder(a: list[int], b: list[int]) -> list[int]:
    """A positive multiple of -(a mod b), primitive: the next term of a Sturm sequence.
    Pseudo-division multiplies a by lc(b) at each step; where lc(b) < 0 an odd number
    of steps flips the sign, which is undone."""
    a = list(a)
    lead, steps = b[-1], 0
    while len(a) >= len(b) and any(a):
        if a[-1] == 0:
            a.pop()
            continue
        q, shift = a[-1], len(a) - len(b)
        a = [c * lead for c in a]
        for i, c in enumerate(b):
            a[shift + i] -= q * c
        a.pop()
        steps += 1
    a = _trim(a or [0])
    sign = -1 if (lead < 0 and steps % 2) else 1
    return _primitive([-sign * c for c in a])


def _sturm_sequence(p: list[int], deadline: float | None) -> list[list[int]]:
    seq = [p, _primitive(_derivative(p))]
    while len(seq[-1]) > 1:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError("the real-root count ran past its time limit")
        r = _negated_remainder(seq[-2], seq[-1])
        if len(r) == 1 and r[0] == 0:
            break
        seq.append(r)
    return seq


def _changes(signs) -> int:
    signs = [s for s in signs if s != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def real_root_count(p, deadline: float | None = None) -> int:
    """Number of distinct real roots (Sturm's theorem), exact: a primitive remainder
    sequence over the integers (over Q the coefficients' fractions took 40 s on a
    degree-30 polynomial; primitive parts keep them small).  Past ``deadline``
    (time.monotonic()) it raises TimeoutError."""
    p = _integral(p)
    if len(p) <= 1:
        return 0
    seq = _sturm_sequence(p, deadline)
    at_minus = [(-1) ** (len(q) - 1) * (1 if q[-1] > 0 else -1) for q in seq]
    at_plus = [(1 if q[-1] > 0 else -1) for q in seq]
    return _changes(at_minus) - _changes(at_plus)


def _root_bound(p: list[int]) -> Fraction:
    """Cauchy's bound: every root z has |z| < 1 + max |c_i / c_d|."""
    return 1 + max((Fraction(abs(c), abs(p[-1])) for c in p[:-1]), default=Fraction(0))


def isolate_real_roots(p, deadline: float | None = None) -> list[tuple[Fraction, Fraction]]:
    """The real roots of a squarefree polynomial, exactly: disjoint rational intervals
    (a, b], one root in each, in increasing order (a == b: the rational root a itself).
    Sturm sequences decide how many roots an interval holds; halving at rationals
    separates them.  TimeoutError past ``deadline``."""
    p = _integral(p)
    if len(p) <= 1:
        return []
    seq = _sturm_sequence(p, deadline)

    def variations(x: Fraction) -> int:
        return _changes([_sign(evaluate(q, x)) for q in seq])

    bound = _root_bound(p)
    out: list[tuple[Fraction, Fraction]] = []
    todo = [(-bound, bound, variations(-bound), variations(bound))]
    while todo:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError("the real-root isolation ran past its time limit")
        a, b, va, vb = todo.pop()
        count = va - vb  # roots in (a, b] (neither end is a root but for exact hits)
        if count == 0:
            continue
        if count == 1:
            out.append((a, b))
            continue
        mid = (a + b) / 2
        if evaluate(p, mid) == 0:
            out.append((mid, mid))
            # the root at mid is set aside: its neighbours are isolated around it
            eps = (b - a) / 4
            while evaluate(p, mid - eps) == 0 or evaluate(p, mid + eps) == 0 or \
                    variations(mid - eps) - variations(mid + eps) != 1:
                eps /= 2
            todo.append((a, mid - eps, va, variations(mid - eps)))
            todo.append((mid + eps, b, variations(mid + eps), vb))
            continue
        vm = variations(mid)
        todo.append((a, mid, va, vm))
        todo.append((mid, b, vm, vb))
    return sorted(out)


def refine_root(p, a: Fraction, b: Fraction, deadline: float | None = None) -> float:
    """The float nearest the one root of squarefree p in (a, b] (as isolate_real_roots
    gives it), by halving inside that certified interval in exact arithmetic until its
    width is below the float's resolution: never a root of another interval."""
    if a == b:
        return float(a)
    p = _integral(p)
    if evaluate(p, b) == 0:
        return float(b)
    sa = _sign(evaluate(p, a))
    while True:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError("the real-root refinement ran past its time limit")
        scale = max(abs(a), abs(b), Fraction(1, 10**300))
        if b - a <= scale * Fraction(1, 2 ** 60):
            return _to_float((a + b) / 2)
        mid = (a + b) / 2
        s = _sign(evaluate(p, mid))
        if s == 0:
            return _to_float(mid)
        if s == sa:
            a = mid
        else:
            b = mid


def _to_float(x: Fraction) -> float:
    try:
        return float(x)
    except OverflowError:
        return math.inf if x > 0 else -math.inf


def complex_roots(p, iterations: int = 500, deadline: float | None = None):
    """All roots of a squarefree polynomial, numerically (Aberth's method)."""
    p = _trim([Fraction(c) for c in p])
    # Scaled by the largest coefficient first: a coefficient past 1e308 is no float.
    biggest = max(abs(c) for c in p) or Fraction(1)
    coeffs = [complex(float(c / biggest)) for c in p]
    d = len(coeffs) - 1
    if d == 1:
        return [-coeffs[0] / coeffs[1]]
    lead = coeffs[-1]
    coeffs = [c / lead for c in coeffs]
    radius = 1 + max(abs(c) for c in coeffs[:-1])
    z = [radius * cmath.exp(2j * math.pi * (k + 0.25) / d) for k in range(d)]
    dp = [i * c for i, c in enumerate(coeffs)][1:]
    for _ in range(iterations):
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError("the numeric roots ran past their time limit")
        biggest = 0.0
        for k in range(d):
            pk, dpk = evaluate(coeffs, z[k]), evaluate(dp, z[k])
            if pk == 0:
                continue
            ratio = pk / dpk if dpk else pk
            repulsion = sum(1 / (z[k] - z[j]) for j in range(d) if j != k)
            step = ratio / (1 - ratio * repulsion)
            z[k] -= step
            biggest = max(biggest, abs(step) / max(1.0, abs(z[k])))
        if biggest < 1e-15:
            break
    return z


def roots_with_realness(p, deadline: float | None = None):
    """Roots as complex numbers, the real ones first, in increasing order, then the
    others; TimeoutError past ``deadline``.  Which roots are real is decided exactly
    (isolate_real_roots), and each real value is refined inside its certified
    interval.  The non-real values are Aberth's (with the roots nearest the real ones
    set aside): numbers for display, not labels."""
    intervals = isolate_real_roots(p, deadline)
    real = [complex(refine_root(p, a, b, deadline)) for a, b in intervals]
    nonreal: list[complex] = []
    if len(intervals) < len(_trim(p)) - 1:
        roots = complex_roots(p, deadline=deadline)
        for r in real:
            roots.remove(min(roots, key=lambda z: abs(z - r)))
        # a conjugate pair's real parts may differ in the last bits: the order is read
        # at 12 significant digits (the ids' order only, for display)
        nonreal = sorted(roots, key=lambda z: (float(f"{z.real:.12g}"), z.imag))
    return [(z, True) for z in real] + [(z, False) for z in nonreal]


def quadratic_roots(minpoly) -> list[tuple[int, complex, bool]]:
    """The two roots of a monic a^2 + p a + q as (root_index of quadratic_root_text,
    value, real), in the order roots_with_realness lists them: the root with -sqrt of
    the discriminant first (the smaller where real, the one below the real axis where
    not).  Realness is the exact sign of the discriminant; no float pairs a radical
    with a numeric root."""
    q, p = Fraction(minpoly[0]), Fraction(minpoly[1])
    real = p * p - 4 * q > 0
    return [(k, quadratic_root_text_value(minpoly, k), real) for k in (1, 0)]


def squarefree_part(n: int) -> tuple[int, int]:
    """n = k^2 * s with s squarefree: returns (k, s); n may be negative."""
    sign = -1 if n < 0 else 1
    k, s = 1, 1
    for prime, e in _prime_factors(abs(n)).items():
        k *= prime ** (e // 2)
        s *= prime ** (e % 2)
    return k, sign * s


def quadratic_root_text(minpoly, root_index: int) -> str:
    """a for a monic integral a^2 + p a + q as radicals: root 0 takes +sqrt, 1 takes -sqrt."""
    q, p = Fraction(minpoly[0]), Fraction(minpoly[1])
    disc = p * p - 4 * q
    k, s = squarefree_part(int(disc * disc.denominator ** 2))
    coef = Fraction(k, disc.denominator * 2)
    rational = -p / 2
    return _radical_text(rational, coef if root_index == 0 else -coef, s)


def _radical_text(rational: Fraction, coef: Fraction, s: int) -> str:
    radical = f"sqrt({s})" if s != -1 else "i"
    if s < 0 and s != -1:
        radical = f"i*sqrt({-s})"
    if s == 1:
        return _fraction(rational + coef)
    if coef.denominator != 1:
        body = f"{radical}/{coef.denominator}"
    else:
        body = radical
    mag = abs(coef.numerator)
    body = (f"{mag}*" if mag != 1 else "") + body
    if rational == 0:
        return ("-" if coef < 0 else "") + body
    return f"{_fraction(rational)} {'-' if coef < 0 else '+'} {body}"


def _fraction(c: Fraction) -> str:
    return fraction_text(c)  # also past Python's 4,300-digit str() limit


def quadratic_value_text(g, minpoly, root_index: int) -> str:
    """c0 + c1*a (g reduced mod m, as coefficient list) written with radicals."""
    q, p = Fraction(minpoly[0]), Fraction(minpoly[1])
    g = list(g) + [Fraction(0)] * (2 - len(g))
    c0, c1 = Fraction(g[0]), Fraction(g[1])
    disc = p * p - 4 * q
    k, s = squarefree_part(int(disc * disc.denominator ** 2))
    half = Fraction(k, disc.denominator * 2)
    rational = c0 - c1 * p / 2
    coef = c1 * half * (1 if root_index == 0 else -1)
    if coef == 0:
        return _fraction(rational)
    return _radical_text(rational, coef, s)


def quadratic_root_text_value(minpoly, root_index: int) -> complex:
    """Numeric value of the root that quadratic_root_text names with ``root_index``."""
    q, p = float(minpoly[0]), float(minpoly[1])
    sq = cmath.sqrt(p * p - 4 * q)
    return (-p + (sq if root_index == 0 else -sq)) / 2


def _is_prime(n: int) -> bool:
    if n < 2:
        return False
    k = 2
    while k * k <= n:
        if n % k == 0:
            return False
        k += 1
    return True


def _mod(c: Fraction, p: int) -> int:
    return c.numerator * pow(c.denominator, -1, p) % p


def _simple_roots_mod(poly: list[int], p: int) -> list[int]:
    """Roots r of poly mod p with poly'(r) != 0 (they lift to p-adic roots)."""
    deriv = [k * c % p for k, c in enumerate(poly)][1:]

    def value(q, x):
        out = 0
        for c in reversed(q):
            out = (out * x + c) % p
        return out

    return [r for r in range(p) if value(poly, r) == 0 and value(deriv, r) != 0]


def modular_primes(minpoly, denominators: set[int], count: int = 2,
                   start: int = 32003) -> list[tuple[int, int]]:
    """The first primes p <= start (going down) that divide no denominator, where
    the monic integral minimal polynomial has a simple root r mod p: [(p, r)].
    For Q (degree 1) r is 0 and unused."""
    out = []
    p = start
    while len(out) < count and p > 100:
        if _is_prime(p) and not any(d % p == 0 for d in denominators):
            coeffs = [_mod(Fraction(c), p) for c in minpoly]
            if len(coeffs) <= 2:  # a = -c0: the root itself, whatever g's degree
                out.append((p, (-coeffs[0]) % p))
            else:
                roots = _simple_roots_mod(coeffs, p)
                if roots:
                    out.append((p, roots[0]))
        p -= 1
    return out


def value_mod(g, root: int, p: int) -> int:
    """g(a) mod p for a polynomial g in a (coefficients lowest first) at a = root."""
    out = 0
    for c in reversed(list(g)):
        out = (out * root + _mod(Fraction(c), p)) % p
    return out
