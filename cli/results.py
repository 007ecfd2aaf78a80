"""Result objects of an analysis; each knows its JSON form (schema in the README)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

SCHEMA_VERSION = 1


@dataclass
class Component:
    """A prime ideal given by generators (user's variable names), with its dimension."""

    generators: list[str]
    dimension: int
    multiplicity: int | None = None
    embedded: bool = False
    degree: int | None = None  # of the prime; a cone of dimension 1 is that many lines over C


@dataclass
class Mode:
    id: int
    dimension: int
    smooth: bool | None  # None: not computed (time limit)
    generators: list[str]
    singular_locus: list[Component] = field(default_factory=list)
    # True: a real smooth point was found, so the mode is a real motion; False: the
    # mode has no real point at all (certified); None: not decided.
    real_motion: bool | None = None
    # True: the mode has real points; False: it has none (complex only); None: not decided.
    real_points: bool | None = None
    # Real points of a curve or surface mode, for its pictures (lists of floats in
    # the variables' order); None: not sampled.
    real_samples: list | None = None


@dataclass
class IntersectionMultiplicity:
    modes: list[int]
    value: int | None
    tangential: bool | None
    method: str
    rees_bound: int
    cones_meet_only_at_origin: bool
    intersection_length: int
    hilbert_samuel_polynomial: str | None = None
    hilbert_samuel_note: str | None = None
    minimal_reduction: list[str] | None = None
    # The value was found modulo these primes; confirmed: the exact route agrees.
    modular_primes: list[int] = field(default_factory=list)
    confirmed: bool | None = None


@dataclass
class TangentCone:
    generators: list[str]
    dimension: int
    components: list[Component]


@dataclass
class Field:
    """Q (degree 1) or Q(a) with a root of ``minpoly``; ``root`` says which one."""

    degree: int
    minpoly: str | None
    root: str | None
    root_numeric: str | None


@dataclass
class SingularPoint:
    id: str
    orbit: int
    coordinates: list[str]
    numeric: list[str]
    real: bool
    field: Field
    sources: list[str]
    modes: list[int] = field(default_factory=list)
    multiplicity: int | None = None
    mode_multiplicities: dict = field(default_factory=dict)
    tangent_cone: TangentCone | None = None
    intersection_multiplicities: list[IntersectionMultiplicity] = field(default_factory=list)
    generic_point_of: int | None = None  # of singular_set[k - 1]: not an isolated point
    coordinate_note: str = "tangent cones are written in coordinates centred at the point"


@dataclass
class SingularSetPart:
    """A positive-dimensional part of the singular set."""

    generators: list[str]
    dimension: int
    sources: list[str]
    ideal: list = field(default_factory=list, repr=False, compare=False)  # internal Polys


@dataclass
class Report:
    status: str  # "ok", "timeout" or "out-of-memory"
    mechanism: dict
    variables: list[str]
    equations: list[str]
    ideal: dict
    modes: list[Mode]
    singular_set: list[SingularSetPart]
    singular_points: list[SingularPoint]
    singular: dict
    timings: dict
    methods: dict
    message: str | None = None
    # Steps a time limit cut off: their absence from the report means "not computed".
    not_computed: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        data = {"schema_version": SCHEMA_VERSION, "mmode_version": _version()}
        data.update(asdict(self))
        for part in data["singular_set"]:
            part.pop("ideal", None)  # internal polynomials, shown as generators
        return data


def _version() -> str:
    from . import __version__
    return __version__
