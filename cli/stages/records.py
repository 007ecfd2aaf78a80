"""What the stages hand each other: frozen records, one per stage output.

A stage receives the outputs of the stages before it and returns a new record of
its own; it changes nothing it received (the records are frozen, their lists are
tuples).  Only :mod:`.assemble` turns them into the report's objects
(:mod:`.results`), and only there is method prose about several stages written.
Polynomials are in the internal variables v1..vn (``polynomials.Poly``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from types import MappingProxyType
from typing import Mapping

from mmode.algebra.polynomials import Poly
from mmode.model.report import Field, IntersectionMultiplicity, TangentCone

Ideal = tuple[Poly, ...]
EMPTY: Mapping = MappingProxyType({})


def frozen_map(d: dict) -> Mapping:
    """A read-only view of a dict built by the stage that owns it."""
    return MappingProxyType(dict(d))


@dataclass(frozen=True)
class ModeFacts:
    """One motion mode: a minimal prime of the constraint ideal."""

    id: int  # canonical number (see decompose: dimension, then the reduced basis)
    dimension: int
    smooth: bool | None  # None: not computed
    ideal: Ideal
    singular_locus: tuple[tuple[Ideal, int], ...] = ()  # (prime, dimension)
    singular_locus_route: str | None = None  # "input" | "elimpart"


@dataclass(frozen=True)
class Part:
    """A prime of the singular set: a mode's singular locus or where two modes meet."""

    ideal: Ideal
    dimension: int
    sources: tuple[str, ...]  # prose for the report ("singular locus of mode 1", ...)
    meetings: tuple[tuple[int, int], ...] = ()  # the pairs of modes (ids) meeting here


@dataclass(frozen=True)
class Decomposition:
    """decompose: the modes, radicality, singular loci, where modes meet."""

    algorithm: str = ""
    dimension: int | None = None  # of V(I); None: not read
    radical: bool | None = None
    radical_ideal: Ideal = ()
    modes: tuple[ModeFacts, ...] = ()
    parts: tuple[Part, ...] = ()  # positive-dimensional, in canonical order
    zero_dimensional: tuple[Part, ...] = ()  # their points are found by the next stage
    not_computed: tuple[str, ...] = ()

    @property
    def mode_count(self) -> int:
        return len(self.modes)


@dataclass(frozen=True)
class OperationImages:
    """count_operation_modes: for each sign change q -> -q, which mode (and part) each
    mode (part) goes to; keys are mode ids and 1-based part numbers."""

    modes: Mapping = field(default_factory=lambda: EMPTY)  # mode id -> ({"negated": [...], "mode": j}, ...)
    parts: Mapping = field(default_factory=lambda: EMPTY)  # part number -> ({"negated": [...], "part": j}, ...)
    # isolated orbit number (the zero-dimensional primes' order) -> ({"negated", "orbit"}, ...)
    orbits: Mapping = field(default_factory=lambda: EMPTY)
    not_computed: tuple[str, ...] = ()


@dataclass(frozen=True)
class Symmetries:
    """find_symmetries: generators of the group of signed permutations of the variables
    found to map the constraint ideal onto itself (algebra.signed.SignedPermutation),
    its order, the candidates tested, whether the search was cut at its caps."""

    generators: tuple = ()
    order: int = 1
    tested: int = 0
    cut: bool = False
    not_computed: tuple[str, ...] = ()


@dataclass(frozen=True)
class Located:
    """One point of an orbit, with its coordinates (exact and numeric)."""

    id: str
    coordinates: tuple[str, ...]
    numeric: tuple[str, ...]
    real: bool
    field: Field


@dataclass(frozen=True)
class Orbit:
    """A zero-dimensional prime over Q (its points are conjugate: v_i = g_i(a),
    minpoly(a) = 0), or a generic point of a positive-dimensional part."""

    prime: Ideal
    sources: tuple[str, ...]
    minpoly: tuple[Fraction, ...] = ()  # monic, integral, in a
    coordinates: tuple[tuple[Fraction, ...], ...] = ()
    points: tuple[Located, ...] = ()
    generic_of: int | None = None  # the singular-set part (1-based) it is a generic point of
    # The coordinate planes v_k = c through a generic point, ((k, c), ...): its local
    # analysis is within that section (empty: an isolated point, or random planes).
    section: tuple[tuple[int, int], ...] = ()
    route: str = ""  # how the generic point was chosen, for the report
    check: bool = False  # a part's second section: compared with the first, then dropped

    @property
    def degree(self) -> int:
        return len(self.minpoly) - 1


@dataclass(frozen=True)
class Points:
    """find_points: the orbits, numbered from 1 in this order (isolated points, then
    the parts' first sections, then their second sections)."""

    orbits: tuple[Orbit, ...] = ()


@dataclass(frozen=True)
class Generators:
    """few_generators: few generators of the radical and of each mode (substituted, as
    Singular reads them in the internal names), made once for every point script."""

    radical: tuple[str, ...]
    modes: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class PointLocal:
    """The local analysis at one orbit (the same at each of its conjugate points)."""

    modes: tuple[int, ...]
    multiplicity: int
    mode_multiplicities: Mapping  # str(mode id) -> e
    tangent_cone: TangentCone
    intersections: tuple[IntersectionMultiplicity, ...]
    deferred: tuple[tuple[int, int], ...] = ()  # pairs left to the confirm stage
    formulation: Mapping | None = None  # the formulation that finished (see local)
    # symmetry.SignChange: carried from another orbit by q -> -q, not computed here
    carried_from: object | None = None


@dataclass(frozen=True)
class LocalResults:
    """analyse_points: the local analysis at each orbit that finished (keys: indices
    into Points.orbits)."""

    at: Mapping = field(default_factory=lambda: EMPTY)  # orbit index -> PointLocal
    # first section's orbit index -> its second section's, not run: the first one's
    # values are the least possible (see local.least_values)
    least: Mapping = field(default_factory=lambda: EMPTY)
    real_motions: frozenset = frozenset()  # modes smooth at a real point: real motions
    not_computed: tuple[str, ...] = ()


@dataclass(frozen=True)
class Shown:
    """How a part's generic point is reported once its two sections are compared
    (sections.compare_sections, at assembly)."""

    orbit: int  # index into Points.orbits of the orbit whose values are shown
    section: str  # the section note
    second_section_agrees: bool | None = None


@dataclass(frozen=True)
class Confirmations:
    """confirm_multiplicities: the deferred pairs' values (modulo primes, then exact)."""

    at: Mapping = field(default_factory=lambda: EMPTY)  # orbit index -> {(i, j): IntersectionMultiplicity}


@dataclass(frozen=True)
class RealFacts:
    """certify_real_motions / certify_real_points: which modes move in the reals and
    which have real points (True, False, or None: not shown)."""

    real_motion: Mapping = field(default_factory=lambda: EMPTY)  # mode id -> bool | None
    real_points: Mapping = field(default_factory=lambda: EMPTY)
    not_computed: tuple[str, ...] = ()
    message: str | None = None  # an extra that failed (the report stands)


@dataclass(frozen=True)
class Samples:
    """sample_for_pictures: real sample points of the curve and surface modes."""

    by_mode: Mapping = field(default_factory=lambda: EMPTY)  # mode id -> list of points (user's variable order)


@dataclass(frozen=True)
class PointMobility:
    """The instantaneous DOF at one orbit (the same at each conjugate point): the
    dimension of the kernel of the Jacobian of the spec's equations there, and of the
    radical's generators (None: the equations generate the radical, or it is unknown)."""

    dof: int
    dof_radical: int | None = None


@dataclass(frozen=True)
class Mobility:
    """instantaneous_dof: the instantaneous DOF at each orbit (keys: indices into
    Points.orbits)."""

    at: Mapping = field(default_factory=lambda: EMPTY)  # orbit index -> PointMobility


@dataclass(frozen=True)
class Outputs:
    """Every stage's output so far (None: the stage did not run or did not finish)."""

    decomposition: Decomposition | None = None
    symmetries: Symmetries | None = None
    images: OperationImages | None = None
    points: Points | None = None
    generators: Generators | None = None
    local: LocalResults | None = None
    confirmations: Confirmations | None = None
    real: RealFacts | None = None
    samples: Samples | None = None
    mobility: Mobility | None = None
    # what each stage that stopped did not reach (Outputs field -> notes)
    stopped: Mapping = field(default_factory=lambda: EMPTY)
