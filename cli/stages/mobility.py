"""The instantaneous_dof stage: Decomposition, Points -> Mobility.

At every orbit of singular points (isolated points, and the generic points of the
singular set's parts), the instantaneous DOF: the dimension of the kernel of the
Jacobian of the spec's equations there, n - rank J(q), the dimension of the Zariski
tangent space of the scheme the equations define.  Where they do not generate the
radical (Decomposition.radical is False), the same for the radical's generators
(the tangent space of the reduced c-space; any generators give the same rank at a
point of V, since the differentials of h*f vanish there with f).  A designer reads it
beside the DOF of the modes through the point: where it exceeds them, the mechanism
gains a degree of freedom there, to first order.

One Singular run for all orbits (mobility.sing.j2), each over its field: Q, or Q(a)
with a's minimal polynomial as the ring's minpoly, so the rank is exact and the same
at every conjugate point of the orbit.
"""

from __future__ import annotations

from mmode.errors import SingularFailed
from mmode.stages.context import Context
from mmode.stages.points import poly_in_a
from mmode.stages.records import Decomposition, Mobility, PointMobility, Points, frozen_map
from mmode.algebra.polynomials import to_singular

STAGE_NAME = "instantaneous DOF at the singular points"


def wanted(points: Points | None) -> bool:
    return bool(points and points.orbits)


def instantaneous_dof(ctx: Context, dec: Decomposition, points: Points) -> Mobility:
    """The instantaneous DOF at each orbit of ``points`` (and of the radical where the
    equations are not radical)."""
    orbits = points.orbits
    with_radical = dec.radical is False and bool(dec.radical_ideal)
    values = ctx.run(
        "mobility.sing.j2", "mobility", equations=ctx.text(ctx.mechanism.equations),
        radical=ctx.text(dec.radical_ideal) if with_radical else [],
        points=[{"minpoly": to_singular(poly_in_a(o.minpoly), ["a"]) if o.degree > 1
                 else None,
                 "coordinates": [to_singular(poly_in_a(g), ["a"]) for g in o.coordinates]}
                for o in orbits])
    n = len(ctx.names)
    at = {}
    for k, orbit in enumerate(orbits):
        key = f"p{k + 1}"
        if not values.flag(f"{key}.on"):  # the points stage's point is not on V: a bug
            raise SingularFailed(values.step, "the equations do not vanish at "
                                 + ", ".join(p.id for p in orbit.points))
        at[k] = PointMobility(
            n - values.int(f"{key}.rank"),
            n - values.int(f"{key}.rank_radical") if with_radical else None)
    return Mobility(frozen_map(at))
