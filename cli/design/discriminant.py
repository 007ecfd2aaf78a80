"""The Singular step of ``mmode design``: the generic modes over Q(p) and the
polynomials in p whose roots are the special values (templates/singular/design.sing.j2),
run through the engine (--keep-scripts keeps it, the timeout bounds it, a Replay
answers it in tests)."""

from __future__ import annotations

from dataclasses import dataclass, field

from mmode.design.reading import DesignSpec
from mmode.design.values import univariate
from mmode.errors import SingularFailed
from mmode.spec.reader import Mechanism
from mmode.stages.context import Context, Options


@dataclass
class Discriminant:
    """What the step found: the generic modes (their dimension over Q(p) and prime,
    in the user's names), the factors per reason (reason key -> integer coefficient
    lists), and the reasons it could not resolve (a mode or meeting singular for every
    value: its special values would need its singular locus decomposed once more)."""

    generic_dimension: int
    modes: list[dict]
    factors: dict[str, list[list[int]]]
    open: list[str] = field(default_factory=list)
    seconds: float = 0.0


def parametric_mechanism(spec: DesignSpec) -> Mechanism:
    m = spec.mechanism
    return Mechanism(name=m.name, variables=spec.variables, equations=spec.equations,
                     equation_texts=list(m.equation_texts), path=m.path)


def compute(spec: DesignSpec, options: Options) -> Discriminant:
    ctx = Context(parametric_mechanism(spec), options)
    values = ctx.run("design.sing.j2", "design", equations=ctx.text(spec.equations))
    last = len(spec.variables) - 1
    factors: dict[str, list[list[int]]] = {}
    opened = []
    for key in sorted(values):
        if key.startswith("reason."):
            polys = ctx.parse(values[key], step="design")
            for p in polys:
                if p.variables_used() - {last}:
                    raise SingularFailed("design", f"{key}: a factor in the configuration "
                                         "variables (the elimination did not finish)")
            factors[key[len("reason."):]] = [univariate(p, last) for p in polys
                                             if p.constant_value() is None]
        elif key.startswith("open."):
            opened.append(key[len("open."):])
    modes = []
    for k in range(1, int(values["modes"]) + 1):
        prime = ctx.parse(values[f"mode.{k}.prime"], step="design")
        modes.append({"dimension": int(values[f"mode.{k}.dim"]),
                      "prime": ctx.show(prime)})
    seconds = int(values.get("time.design", "0") or 0) / 1000
    return Discriminant(int(values["generic.dim"]), modes, factors, opened, seconds)
