"""The report model: what an analysis found, as plain data.

``Report.stored()`` is the JSON of the stored fields and ``Report.from_stored`` reads
it back; the views derived from them (transition graph, operation modes, joint
angles, ...) are computed in the report layer (``mmode.report.document``), which also
validates a report read from a file.  Nothing here imports a stage or a formatter."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields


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
    # Per rotation group: the mode its prime goes to under q -> -q there,
    # {"negated": [q0, ...], "mode": id}; empty without rotations.
    images: list = field(default_factory=list)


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
    generator: str = "a"  # the name minpoly is written in (alpha where a variable is a)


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
    # at a generic point of a part: the section it was analysed in (its route), and
    # whether a second section gave the same invariants (None: no second section)
    section: str | None = None
    section_planes: list = field(default_factory=list)  # [[variable, value]] of that section
    second_section_agrees: bool | None = None
    # with rotations, an isolated point's orbit's image under each sign change as
    # Singular found it (its prime mapped): [{"negated": [...], "orbit": j}]
    orbit_images: list = field(default_factory=list)
    # where the local facts were carried from another isolated orbit by a sign change
    # q -> -q, not computed at this point: {"orbit": the source orbit, "points": its
    # point ids, "negated": [...]}
    carried_from: dict | None = None
    # The dimension of the kernel of the Jacobian of the spec's equations at the point
    # (computed exactly over its field), and of the radical's generators where the
    # equations do not generate the radical (None: not computed, or radical equations).
    instantaneous_dof: int | None = None
    instantaneous_dof_radical: int | None = None


@dataclass
class SingularSetPart:
    """A positive-dimensional part of the singular set."""

    generators: list[str]
    dimension: int
    sources: list[str]
    ideal: list = field(default_factory=list, repr=False, compare=False)  # internal Polys
    # Per rotation group, the part it goes to under q -> -q: {"negated", "part": k}.
    images: list = field(default_factory=list)
    # The pairs of modes [i, j] (i < j) whose meeting this part is (sources says it in words).
    meetings: list = field(default_factory=list)


@dataclass
class Report:
    # "ok", "incomplete" (not_computed says what), "timeout", "out-of-memory", "failed" (a
    # Singular step failed) or "bad-input" (a spec error only the results showed)
    status: str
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
    # [cos, sin] variable pairs: the spec's declared angles (and planar_linkage bodies)
    angles: list = field(default_factory=list)
    mmode_version: str | None = None  # of the run that made a report read back from JSON
    # The signed permutations of the variables found to map the constraint ideal onto
    # itself: {"generators": [text, ...], "order": N, "candidates_tested": k,
    # "search_cut": bool}; None: not computed (or a report written before it was).
    symmetries: dict | None = None

    def stored(self) -> dict:
        """The stored fields as JSON data (no derived view)."""
        fields_ = asdict(self)
        data = {"schema_version": SCHEMA_VERSION,
                "mmode_version": fields_.pop("mmode_version") or _version()}
        data.update(fields_)
        data["angles"] = [list(pair) for pair in self.angles]
        if data["symmetries"] is None:
            del data["symmetries"]  # not computed: old reports read back the same
        for part in data["singular_set"]:
            part.pop("ideal", None)  # internal polynomials, shown as generators
        for point in data["singular_points"]:
            # written where they say something (a generic point on a section): reports
            # without them read back to the same text
            for key in ("section", "section_planes", "second_section_agrees", "orbit_images",
                        "carried_from", "instantaneous_dof", "instantaneous_dof_radical"):
                if point[key] in (None, []):
                    del point[key]
        return data

    @classmethod
    def from_stored(cls, data: dict) -> "Report":
        """The Report whose ``stored()`` is ``data`` (keys of derived views ignored).
        Unchecked: ``mmode.report.document.from_json`` validates untrusted data first."""
        return _report_from(data)


def _known(cls, data: dict) -> dict:
    names = {f.name for f in fields(cls)}
    return {k: v for k, v in data.items() if k in names}


def _component(c: dict) -> Component:
    return Component(**_known(Component, c))


def _point_from(p: dict) -> SingularPoint:
    p = _known(SingularPoint, p)
    p["field"] = Field(**_known(Field, p["field"]))
    p["mode_multiplicities"] = {int(k): v for k, v in p["mode_multiplicities"].items()}
    if p.get("tangent_cone") is not None:
        tc = p["tangent_cone"]
        p["tangent_cone"] = TangentCone(tc["generators"], tc["dimension"],
                                        [_component(c) for c in tc["components"]])
    p["intersection_multiplicities"] = [
        IntersectionMultiplicity(**_known(IntersectionMultiplicity, im))
        for im in p["intersection_multiplicities"]]
    return SingularPoint(**p)


def _report_from(data: dict) -> Report:
    modes = []
    for m in data["modes"]:
        m = _known(Mode, m)
        m["singular_locus"] = [_component(c) for c in m.get("singular_locus", [])]
        modes.append(Mode(**m))
    report = _known(Report, data)
    report.update(
        modes=modes,
        singular_set=[SingularSetPart(**_known(SingularSetPart, s))
                      for s in data["singular_set"]],
        singular_points=[_point_from(p) for p in data["singular_points"]],
        mmode_version=data.get("mmode_version"),
        angles=[tuple(a) for a in data["angles"]])
    return Report(**report)


def _version() -> str:
    from mmode.version import __version__
    return __version__
