"""Reading a design spec: an ordinary spec whose one design parameter is given as an
open range ``{from: A, to: B}`` (no ``step``: a step makes a grid for ``mmode sweep``).

The spec is checked as every spec is (the parameter set to a value inside the range,
so every message keeps its FILE:LINE:COL), then its equations are read once more with
the parameter as an unknown: they must be polynomial in it, and depend on it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import yaml

from mmode.errors import SpecError
from mmode.algebra.expressions import parse_polynomial
from mmode.algebra.polynomials import ExprError, Poly, exact_rational, fraction_text

_RATIONAL = re.compile(r"^-?[0-9]{1,30}(/[0-9]{1,30}|\.[0-9]{1,30})?$")


@dataclass
class DesignSpec:
    """The spec as plain data, the design parameter and its open range, the mechanism
    at a value inside it, and the equations with the parameter as the last unknown."""

    path: Path
    document: dict
    parameter: str
    low: Fraction
    high: Fraction
    mechanism: object  # mmode.spec.reader.Mechanism at `inside`
    inside: Fraction
    equations: list[Poly]  # in mechanism.variables + [parameter]

    @property
    def variables(self) -> list[str]:
        return list(self.mechanism.variables) + [self.parameter]


def _rational(node, filename: str, key: str) -> Fraction:
    from mmode.spec.reader import place
    text = str(node.value).strip() if isinstance(node, yaml.ScalarNode) else ""
    if not _RATIONAL.match(text):
        raise SpecError([f"{place(filename, node)}: {key}: {text!r} is not an exact rational "
                         "(write 1/2, -3, 5/4 or 0.25)"])
    try:
        return exact_rational(text)
    except (ValueError, ZeroDivisionError):
        raise SpecError([f"{place(filename, node)}: {key}: {text!r} is not an exact "
                         "rational"]) from None


def _range(node, filename: str, key: str) -> tuple[Fraction, Fraction]:
    from mmode.spec.reader import place
    fields = {k.value: v for k, v in node.value}
    if "step" in fields:
        raise SpecError([f"{place(filename, node)}: {key}: a range with a step is a grid "
                         "for 'mmode sweep'; 'mmode design' takes the open interval "
                         "{from: A, to: B}"])
    if set(fields) != {"from", "to"}:
        raise SpecError([f"{place(filename, node)}: {key}: a design range has exactly the "
                         "keys from and to ({from: A, to: B})"])
    low = _rational(fields["from"], filename, f"{key}.from")
    high = _rational(fields["to"], filename, f"{key}.to")
    if not low < high:
        raise SpecError([f"{place(filename, node)}: {key}: the range is empty: from "
                         f"({fraction_text(low)}) must be less than to "
                         f"({fraction_text(high)})"])
    return low, high


def load_design(path) -> DesignSpec:
    """The design spec at ``path``, checked; SpecError (exit 2) for bad input."""
    from mmode.spec.reader import (compose_spec, key_problems, parse_spec_tree, place,
                                   plain_data, read_spec_text)
    path = Path(path)
    filename = str(path)
    root = compose_spec(read_spec_text(path), filename)
    if not isinstance(root, yaml.MappingNode):
        raise SpecError([f"{filename}:1:1: (top level): a spec is a mapping"])
    problems = key_problems(root, filename)  # duplicate and complex keys, as analyze says
    if problems:
        raise SpecError(problems)
    document = plain_data(root)
    params = next((v for k, v in root.value if k.value == "parameters"), None)
    ranges = []
    if isinstance(params, yaml.MappingNode):
        for knode, vnode in params.value:
            key = f"parameters.{knode.value}"
            if isinstance(vnode, yaml.SequenceNode):
                raise SpecError([f"{place(filename, vnode)}: {key}: a list of values is a "
                                 "grid for 'mmode sweep'; 'mmode design' takes the open "
                                 "interval {from: A, to: B}"])
            if isinstance(vnode, yaml.MappingNode):
                ranges.append((knode, vnode, _range(vnode, filename, key)))
    if not ranges:
        raise SpecError([f"{place(filename, params) if params is not None else filename + ':1:1'}"
                         ": parameters: nothing to design: give one parameter an open range, "
                         "e.g. l2: {from: 0, to: 10}"])
    if len(ranges) > 1:
        raise SpecError([f"{place(filename, ranges[1][0])}: parameters: "
                         f"{len(ranges)} parameters with ranges: 'mmode design' takes one "
                         "parameter for now (two or more are not supported yet)"])
    knode, vnode, (low, high) = ranges[0]
    name = str(knode.value)
    inside = simplest_between(low, high)
    # the spec checked as every spec is, the range replaced by a value inside it
    index = next(i for i, (k, _) in enumerate(params.value) if k is knode)
    params.value[index] = (knode, yaml.ScalarNode("tag:yaml.org,2002:str",
                                                  fraction_text(inside), vnode.start_mark,
                                                  vnode.end_mark))
    mechanism = parse_spec_tree(root, filename)  # every check of a spec, marks kept
    equations = _parametric(root, filename, mechanism, name, knode)
    return DesignSpec(path, document, name, low, high, mechanism, inside, equations)


def _parametric(root, filename, mechanism, name, knode) -> list[Poly]:
    """The equations again, the parameter an unknown after the variables."""
    from mmode.spec.reader import place
    nodes = next((v for k, v in root.value if k.value == "equations"), None)
    nodes = list(nodes.value) if isinstance(nodes, yaml.SequenceNode) else []
    constants = {k: v for k, v in mechanism.parameters.items() if k != name}
    names = list(mechanism.variables) + [name]
    out, problems = [], []
    for i, text in enumerate(mechanism.equation_texts):
        try:
            out.append(parse_polynomial(text, names, constants))
        except ExprError as e:
            where = place(filename, nodes[i]) if i < len(nodes) else place(filename, knode)
            column = f" (column {e.column} of the equation)" if e.column else ""
            problems.append(f"{where}: equations[{i}]: not polynomial in the design parameter "
                            f"'{name}': {e}{column}")
    if problems:
        raise SpecError(problems)
    last = len(names) - 1
    if not any(exps[last] for p in out for exps in p.terms):
        raise SpecError([f"{place(filename, knode)}: parameters.{name}: the design parameter "
                         "is in no equation (nothing depends on it)"])
    return out


def simplest_between(low: Fraction, high: Fraction) -> Fraction:
    """The rational of least denominator (then least size) strictly between low < high:
    the Stern-Brocot walk."""
    if low < 0 < high:
        return Fraction(0)
    if high <= 0:
        return -simplest_between(-high, -low)
    # 0 <= low < high: continued fractions
    floor = low.numerator // low.denominator
    if floor + 1 < high:
        return Fraction(floor + 1)
    if low == floor:  # low an integer: floor + 1 >= high, so the answer is below floor + 1
        # strictly between floor and high < floor + 1
        return floor + 1 / simplest_between_inv(1 / (high - floor))
    rest_low, rest_high = low - floor, high - floor  # in (0, 1]
    return floor + 1 / simplest_between(1 / rest_high, 1 / rest_low)


def simplest_between_inv(bound: Fraction) -> Fraction:
    """The simplest rational strictly above bound (> 1): its floor + 1."""
    return Fraction(bound.numerator // bound.denominator + 1)
