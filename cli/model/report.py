"""Result objects of an analysis; each knows its JSON form (schema in the README) and
can be read back from it (``Report.from_json``: re-rendering needs no Singular)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields

from mmode.report.derived import angle_pairs, joint_angles, numeric_value, real_lines, transition_graph
from mmode.errors import BadOption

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


@dataclass
class SingularSetPart:
    """A positive-dimensional part of the singular set."""

    generators: list[str]
    dimension: int
    sources: list[str]
    ideal: list = field(default_factory=list, repr=False, compare=False)  # internal Polys
    # Per rotation group, the part it goes to under q -> -q: {"negated", "part": k}.
    images: list = field(default_factory=list)


@dataclass
class Report:
    status: str  # "ok", "timeout", "out-of-memory" or "failed" (a Singular step failed)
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
    # [cos, sin] variable pairs; None: read off the unit-circle equations c^2 + s^2 - 1
    # that the spec adds for each declared pair (and each planar_linkage body).
    angles: list | None = None
    mmode_version: str | None = None  # of the run that made a report read back from JSON

    def __post_init__(self):
        if self.angles is None:
            self.angles = angle_pairs(self.variables, self.equations)

    def to_json(self) -> dict:
        fields_ = asdict(self)
        data = {"schema_version": SCHEMA_VERSION,
                "mmode_version": fields_.pop("mmode_version") or _version()}
        data.update(fields_)
        data["angles"] = [list(pair) for pair in self.angles]
        for part in data["singular_set"]:
            part.pop("ideal", None)  # internal polynomials, shown as generators
        for point, p in zip(data["singular_points"], self.singular_points):
            # written where they say something (a generic point on a section): reports
            # without them read back to the same text
            for key in ("section", "section_planes", "second_section_agrees", "orbit_images",
                        "carried_from"):
                if point[key] in (None, []):
                    del point[key]
            point["numeric_values"] = [numeric_value(z) for z in p.numeric]
            point["joint_angles"] = joint_angles(self, p)
            for c in (point["tangent_cone"] or {}).get("components", []):
                c["real_lines"] = real_lines(c, self.variables, p.field.degree, p.real)
        data["transition_graph"] = transition_graph(self)
        from mmode.stages.rotations import (operation_modes, point_images, rotation_groups,
                                singular_configurations)
        groups = rotation_groups(self)
        if groups or "rotations" in data["mechanism"]:
            data["mechanism"]["rotations"] = groups
        data["operation_modes"] = operation_modes(self)
        for point, images in zip(data["singular_points"], point_images(self)):
            point["images"] = images
        data["singular_configurations"] = singular_configurations(self)
        return data

    @classmethod
    def from_json(cls, data: dict, name: str = "the report") -> "Report":
        """The Report a JSON report (``to_json``) was made from; keys derived from the
        others (transition_graph, numeric_values, ...) are recomputed, not read."""
        if not isinstance(data, dict) or "schema_version" not in data or "modes" not in data:
            raise BadOption(f"{name}: not an mmode analysis report (no schema_version)")
        if data["schema_version"] != SCHEMA_VERSION:
            raise BadOption(f"{name}: schema_version {data['schema_version']!r}, this "
                            f"mmode reads version {SCHEMA_VERSION}")
        bad = _foreign_text(data)
        if bad:
            raise BadOption(f"{name}: not an mmode analysis report: {bad} holds characters "
                            "mmode never writes there")
        bad = _foreign_shape(data)
        if bad:
            raise BadOption(f"{name}: not a complete mmode analysis report ({bad}: not a "
                            "list of text of the length mmode writes)")
        try:
            report = _report_from(data)
            report.to_json()  # the derived keys (transition graph, angles) must compute
            return report
        except (KeyError, TypeError, ValueError, AttributeError, IndexError,
                RecursionError) as e:
            raise BadOption(f"{name}: not a complete mmode analysis report "
                            f"({type(e).__name__}: {e})") from None


# Text a person typed into the spec: escaped by every formatter where it is printed.
_FREE_TEXT = {("mechanism", "name"), ("mechanism", "source"), ("mechanism", "description"),
              ("mechanism", "file"), ("message",), ("not_computed",), ("singular", "path")}
# What no value mmode computes contains: markup (<, &, `, |), and what would drive a
# terminal (controls, bidi and other invisible characters: str.isprintable).
_MARKUP = set("<&`|")


def _foreign_text(data, path=()) -> str | None:
    """The key path of the first string a report made by mmode could not hold (a
    crafted RESULT.json is data from anywhere), or None."""
    if isinstance(data, dict):
        for k, v in data.items():
            if not isinstance(k, str) or not k.isprintable() or _MARKUP & set(k):
                return ".".join(map(str, path + (k,)))
            found = _foreign_text(v, path + (k,))
            if found:
                return found
    elif isinstance(data, list):
        for i, v in enumerate(data):
            found = _foreign_text(v, path + (i,))
            if found:
                return found
    elif isinstance(data, str):
        keys = tuple(k for k in path if isinstance(k, str))
        if keys[:2] in _FREE_TEXT or keys[:1] in _FREE_TEXT:
            return None  # the formatters escape it
        if not data.isprintable() or _MARKUP & set(data):
            return ".".join(map(str, path))
    return None


def _foreign_shape(data: dict) -> str | None:
    """The first of the lists every report has that is not a list of text of the right
    length (a crafted report formatted character by character otherwise)."""
    def texts(value, length=None):
        return isinstance(value, list) and all(isinstance(v, str) for v in value) and \
            (length is None or len(value) == length)
    variables = data.get("variables")
    if not texts(variables):
        return "variables"
    for k, mode in enumerate(data.get("modes") or []):
        if not isinstance(mode, dict) or not texts(mode.get("generators")):
            return f"modes.{k}.generators"
    for k, point in enumerate(data.get("singular_points") or []):
        if not isinstance(point, dict):
            return f"singular_points.{k}"
        for key in ("coordinates", "numeric"):
            if not texts(point.get(key), len(variables)):
                return f"singular_points.{k}.{key}"
    return None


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
        angles=[tuple(a) for a in data["angles"]] if "angles" in data else None)
    return Report(**report)


def _version() -> str:
    from mmode.version import __version__
    return __version__
