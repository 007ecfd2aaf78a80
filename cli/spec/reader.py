"""Reading mechanism specs: the file or standard input, the schema's checks, then what
only the whole spec can say (names declared, parameters exact, equations parsed, angles
and rotation groups, planar_linkage), every problem at once; a ``Mechanism`` comes out.

The YAML loader with marks is ``yamlmarks.py``, the declared schema ``spec_schema.py``
(its ``expected:`` block ``expected_schema.py``).
Every error reads ``FILE:LINE:COL: KEY: what is wrong``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from mmode.errors import SpecError
from mmode.spec.expected_schema import EXPECTED_SCHEMA
from mmode.spec.drawing import Drawing, read_drawing
from mmode.spec.linkage import linkage_drawing, loop_equations
from mmode.spec.spatial import spatial_loop_equations
from mmode.algebra.polynomials import Budget, ExprError, Poly, exact_rational, format_poly, shown
from mmode.algebra.expressions import parse_polynomial
from mmode.algebra.signed import parse_signed
from mmode.spec.schema import (DRAWING_SCHEMA, MAX_EQUATIONS, MAX_VARIABLES, SPEC_SCHEMA, Validator,
                          schema_json)
from mmode.spec.yamlmarks import MAX_YAML_DEPTH, MAX_YAML_NODES, Locator, compose, place, plain_data

# What other modules read from here, some of it defined in the modules spec.py is split into.
__all__ = ["DRAWING_SCHEMA", "EXPECTED_SCHEMA", "MAX_EQUATIONS", "MAX_EQUATION_TEXT",
           "MAX_SPEC_BYTES", "MAX_VARIABLES", "MAX_YAML_DEPTH", "MAX_YAML_NODES", "SPEC_SCHEMA",
           "STDIN_NAME", "Mechanism", "compose_spec", "load_spec", "parse_spec_text", "place",
           "plain_data", "read_spec_stdin", "read_spec_text", "schema_json"]

MAX_SPEC_BYTES = 256 << 10  # PyYAML reads about 1 MB/s at worst (blank lines, comments)
MAX_EQUATION_TEXT = 100_000  # characters of all the equations together


@dataclass
class Mechanism:
    """A parsed, validated spec: equations are exact polynomials in ``variables``."""

    name: str
    variables: list[str]
    equations: list[Poly]
    equation_texts: list[str]
    description: str = ""
    source: str = ""
    angles: list[tuple[str, str]] = field(default_factory=list)
    # Groups of rotation parameters (q and -q the same pose), and for each whether
    # mmode added its unit constraint (the spec had no equation equal to it).
    rotations: list[tuple[str, ...]] = field(default_factory=list)
    rotations_added: list[bool] = field(default_factory=list)
    rotation_places: list[str] = field(default_factory=list)  # FILE:LINE:COL of each group
    # The spec's symmetries: (algebra.signed.SignedPermutation), checked after Singular ran
    symmetries: list = field(default_factory=list)
    symmetry_places: list[str] = field(default_factory=list)  # FILE:LINE:COL of each
    parameters: dict[str, Fraction] = field(default_factory=dict)
    expected: dict = field(default_factory=dict)
    path: str = ""
    drawing: Drawing | None = None  # planar joint positions, for pictures


def load_spec(path) -> Mechanism:
    """Read, validate and parse a spec file; raise SpecError listing every problem."""
    return parse_spec_text(read_spec_text(path), str(path))


STDIN_NAME = "<stdin>"


def read_spec_stdin(stream=None) -> str:
    """The spec given on standard input (SPEC ``-``), read as a file is; messages name
    it ``<stdin>``."""
    stream = stream if stream is not None else sys.stdin.buffer
    try:
        data = stream.read(MAX_SPEC_BYTES + 1)
    except OSError as e:
        raise SpecError([f"{STDIN_NAME}: cannot read the spec: {e.strerror}"]) from None
    return _spec_text(data, STDIN_NAME)


def read_spec_text(path) -> str:
    """A spec file's text, within the size cap and UTF-8, or SpecError."""
    path = Path(path)
    name = str(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise SpecError([f"{name}: cannot read the spec: {e.strerror}"]) from None
    return _spec_text(data, name)


def _spec_text(data: bytes, name: str) -> str:
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError([f"{name}: the spec is larger than {MAX_SPEC_BYTES} bytes"])
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        line_start = data.rfind(b"\n", 0, e.start) + 1
        column = len(data[line_start:e.start].decode("utf-8", "replace")) + 1
        raise SpecError([f"{name}:{line}:{column}: the spec is not UTF-8 text "
                         f"(byte 0x{data[e.start]:02X})"]) from None
    return text


def compose_spec(text: str, filename: str):
    """The YAML node tree of spec text (marks for messages), read as every spec is
    read (no aliases, no tags, bounded), or SpecError."""
    if len(text) > MAX_SPEC_BYTES:
        raise SpecError([f"{filename}: the spec is larger than {MAX_SPEC_BYTES} bytes"])
    root, tag_problems = compose(text, filename)
    if tag_problems:
        raise SpecError(tag_problems)
    return root


def parse_spec_text(text: str, filename: str = "<spec>") -> Mechanism:
    """Validate and parse spec text; raise SpecError listing every problem."""
    if len(text) > MAX_SPEC_BYTES:
        raise SpecError([f"{filename}: the spec is larger than {MAX_SPEC_BYTES} bytes"])
    root, tag_problems = compose(text, filename)
    try:
        mechanism = parse_spec_tree(root, filename)
    except SpecError as e:
        raise SpecError(e.problems + tag_problems) from None
    if tag_problems:
        raise SpecError(tag_problems)
    return mechanism


def parse_spec_tree(root, filename: str) -> Mechanism:
    """Validate and parse a composed YAML tree (``compose``'s root; its marks give the
    problems' file:line:col); raise SpecError listing every problem.  For a reader of
    its own spec dialect (mmode design's ranges) that checks a spec as every spec is."""
    if root is None:
        raise SpecError([f"{filename}: the spec is empty"])
    v = Validator(filename)
    raw = v.validate(root, SPEC_SCHEMA)
    if raw is None:
        raise SpecError(v.problems)

    locate = Locator(root).find

    def err(keys, message):
        v.error(locate(keys), keys, message)

    form = "spatial_linkage" if "spatial_linkage" in raw else "planar_linkage"
    linkage = raw.get(form)
    if form in raw:
        for key in ("variables", "equations", "angles") + (
                ("rotations",) if form == "spatial_linkage" else ()):
            if key in raw:
                err((key,), f"give either {form} or variables/angles/equations, not both")
        if form == "spatial_linkage" and "planar_linkage" in raw:
            err(("planar_linkage",), "give either planar_linkage or spatial_linkage, not both")
        if v.problems or linkage is None:
            raise SpecError(v.problems)
        try:
            if form == "spatial_linkage":  # a parallel one also declares its rotations
                derived = spatial_loop_equations(linkage, MAX_VARIABLES, raw.get("parameters"))
                if len(derived) > 3:
                    raw["rotations"] = derived[3]
            else:
                derived = loop_equations(linkage, MAX_VARIABLES)
            raw["variables"], raw["angles"], generated = derived[:3]
        except ValueError as e:
            for problem in e.args[0]:
                err(problem.keys, problem.message)
            raise SpecError(v.problems) from None
    else:
        for key in ("variables", "equations"):
            if key not in raw:
                v.error(root, (), f"missing required key '{key}' (or give planar_linkage)")
        generated = None
    # Keep checking what did validate, so that every problem is reported at once;
    # equations are only checked against a valid list of variables.
    variables = raw.get("variables")
    variables_ok = isinstance(variables, list) and None not in variables
    variables = variables if variables_ok else []
    seen: set[str] = set()
    for i, n in enumerate(variables):
        if n in seen:
            err(("variables", i), f"duplicate variable '{n}'")
        seen.add(n)

    parameters: dict[str, Fraction] = {}
    refused: set[str] = set()  # parameters already reported: not "undefined" in equations too
    for pname, pvalue in (raw.get("parameters") or {}).items():
        if pvalue is None:
            refused.add(pname)
            continue
        if pname in seen:
            err(("parameters", pname), f"'{pname}' is already a variable")
            continue
        try:
            parameters[pname] = exact_rational(str(pvalue))
        except ZeroDivisionError:
            err(("parameters", pname), f"{shown(str(pvalue))} divides by zero")
            refused.add(pname)
        except ValueError:
            err(("parameters", pname), f"{shown(str(pvalue))} is not an exact rational")
            refused.add(pname)

    angles = []
    for i, pair in enumerate(raw.get("angles") or []):
        if pair is None or None in pair or len(pair) != 2:
            continue
        for j, n in enumerate(pair):
            if variables_ok and n not in seen:
                err(("angles", i, j), f"undefined variable '{n}'")
        if pair[0] == pair[1]:
            err(("angles", i), "a pair needs two different variables")
        angles.append(tuple(pair))

    rotations = _rotation_groups(raw.get("rotations") or [], seen if variables_ok else None,
                                 {n for pair in angles for n in pair}, err)

    symmetries = []
    for i, text in enumerate(raw.get("symmetries") or [] if variables_ok else []):
        if text is None:
            continue
        try:
            symmetries.append(parse_signed(text, variables))
        except ValueError as e:
            err(("symmetries", i), str(e))

    equations, texts = [], []
    if generated:
        equations = list(generated)
        texts = [format_poly(p, variables) for p in generated]
    budget, length = Budget(), 0  # for all the equations together
    for i, eq in enumerate(raw.get("equations") or [] if variables_ok and not generated else []):
        if eq is None:
            continue
        length += len(eq)
        if length > MAX_EQUATION_TEXT:
            err(("equations", i), f"the equations are longer than {MAX_EQUATION_TEXT} "
                                  "characters in total")
            break
        try:
            p = parse_polynomial(eq, variables, parameters, budget=budget)
        except ExprError as e:
            if e.symbol in refused:
                continue
            col = f" (column {e.column} of the equation)" if e.column else ""
            v.problems.append(f"{place(filename, locate(('equations', i)))}: equations[{i}]: {e}{col}")
            if budget.left < 0:
                break  # every later equation would say the same
            continue
        if p.is_zero():
            err(("equations", i), "the equation is identically zero")
            continue
        equations.append(p)
        texts.append(eq.strip())
    for c, s in angles:
        if c in seen and s in seen:
            n = len(variables)
            pc, ps = Poly.var(n, variables.index(c)), Poly.var(n, variables.index(s))
            equations.append(pc * pc + ps * ps - Poly.const(n, 1))
            texts.append(f"{c}^2 + {s}^2 - 1")
    added = [_add_unit_constraint(group, variables, equations, texts) for group in rotations
             if not v.problems]
    drawing = read_drawing(raw.get("drawing") if variables_ok else None, variables,
                           parameters, angles, err,
                           linkage_drawing(linkage, variables)
                           if generated and form == "planar_linkage" else None)
    if v.problems:
        raise SpecError(v.problems)
    if all(p.constant_value() is not None for p in equations):
        err(("equations",), "the system has no equation in the variables")
        raise SpecError(v.problems)
    return Mechanism(name=raw["name"], variables=variables, equations=equations,
                     equation_texts=texts, description=raw.get("description", ""),
                     source=raw.get("source", ""), angles=angles, parameters=parameters,
                     expected=raw.get("expected") or {}, path=filename, drawing=drawing,
                     rotations=rotations, rotations_added=added,
                     rotation_places=[place(filename, locate(
                         ("rotations", i) if form not in raw
                         else ("spatial_linkage", "parallel", "pose")))
                                      for i in range(len(rotations))],
                     symmetries=symmetries,
                     symmetry_places=[place(filename, locate(("symmetries", i)))
                                      for i in range(len(symmetries))])


def _rotation_groups(raw_groups, declared, in_angles, err) -> list[tuple[str, ...]]:
    """The spec's rotation groups, each checked: 4 or 2 distinct declared variables,
    none in another group or in ``angles`` (declared None: the variables are bad,
    so names are not checked against them)."""
    groups, owner = [], {}
    for i, group in enumerate(raw_groups):
        if group is None or None in group or not 2 <= len(group) <= 4:
            continue  # the schema said what is wrong
        ok = True
        if len(group) not in (2, 4):
            err(("rotations", i), "a group is 4 variables (Euler parameters) or 2 (a "
                                  f"half-angle planar rotation), not {len(group)}")
            ok = False
        for j, n in enumerate(group):
            if declared is not None and n not in declared:
                err(("rotations", i, j), f"undefined variable '{n}'")
                ok = False
            elif n in group[:j]:
                err(("rotations", i, j), f"'{n}' is twice in the group")
                ok = False
            elif n in owner:
                err(("rotations", i, j), f"'{n}' is already in rotations[{owner[n]}]")
                ok = False
            elif n in in_angles:
                err(("rotations", i, j), f"'{n}' is also in angles (a variable is an angle's "
                                         "cosine or sine, or a rotation parameter, not both)")
                ok = False
        for n in group:
            owner.setdefault(n, i)
        if ok:
            groups.append(tuple(group))
    return groups


def _add_unit_constraint(group, variables, equations, texts) -> bool:
    """Append sum q_i^2 - 1 unless an equation is that polynomial times a nonzero
    constant; True if it was added."""
    n = len(variables)
    unit = Poly.const(n, -1)
    for name in group:
        q = Poly.var(n, variables.index(name))
        unit = unit + q * q
    for p in equations:
        if set(p.terms) == set(unit.terms):
            factor = p.terms[(0,) * n] / unit.terms[(0,) * n]
            if p == unit.scale(factor):
                return False
    equations.append(unit)
    texts.append(" + ".join(f"{name}^2" for name in group) + " - 1")
    return True


def key_problems(root, filename: str) -> list[str]:
    """Every mapping key in the tree that is not a plain name or repeats one before it,
    as the schema's own check says it (``FILE:LINE:COL: key: duplicate key``), in the
    file's order: for the commands that read a spec's tree before the schema sees it
    (sweep, design)."""
    import yaml
    from mmode.spec.yamlmarks import key_text
    found, todo = [], [(root, ())]
    while todo:
        node, keys = todo.pop()
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for knode, vnode in node.value:
                at = (knode.start_mark.line, knode.start_mark.column)
                if not isinstance(knode, yaml.ScalarNode):
                    found.append((at, f"{place(filename, knode)}: {key_text(keys)}: keys "
                                      "must be plain names"))
                    continue
                if knode.value in seen:
                    found.append((at, f"{place(filename, knode)}: "
                                      f"{key_text(keys + (knode.value,))}: duplicate key"))
                seen.add(knode.value)
                todo.append((vnode, keys + (knode.value,)))
        elif isinstance(node, yaml.SequenceNode):
            todo += [(v, keys + (i,)) for i, v in enumerate(node.value)]
    return [text for _, text in sorted(found)]
