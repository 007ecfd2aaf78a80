"""The declared spec schema and the walk that checks a YAML node tree against it,
collecting every problem as ``FILE:LINE:COL: KEY: what is wrong``.

The schema here is the single source of truth; ``mechanisms/spec.schema.json``
is written from it (``python -m mmode schema``) and a test keeps the two equal.
"""

from __future__ import annotations

import json
import re

import yaml

from mmode.spec.expected_schema import EXPECTED_SCHEMA
from mmode.algebra.polynomials import IDENTIFIER, shown
from mmode.spec.yamlmarks import key_text, place

MAX_VARIABLES = 200
MAX_EQUATIONS = 500

_NAME = IDENTIFIER.pattern.rstrip("\\Z")
_RATIONAL = r"-?[0-9]{1,1000}(/[0-9]{1,1000}|\.[0-9]{1,1000})?"
_BODY = r"[A-Za-z][A-Za-z0-9_]{0,29}"
_POINT = {"type": "array", "minItems": 2, "maxItems": 2,
          "items": {"type": ["integer", "number", "string"], "pattern": f"^{_RATIONAL}$"}}

_RATIONAL_VALUE = {"type": ["integer", "number", "string"], "pattern": f"^{_RATIONAL}$"}
# an angle of spatial_linkage: a rational point [cos, sin] of the unit circle, or the
# rational tangent of its half
_ANGLE = {"type": ["array", "object"], "minItems": 2, "maxItems": 2, "items": _RATIONAL_VALUE,
          "additionalProperties": False, "properties": {"tan_half": _RATIONAL_VALUE},
          "description": "[cos, sin] (a rational point of the unit circle) or {tan_half: t}"}
_EXPRESSION = {"type": ["string", "integer", "number"]}
_POINT3 = {"type": "array", "minItems": 3, "maxItems": 3, "items": _RATIONAL_VALUE}
_POINTS3 = {"type": "object", "propertyNames": {"pattern": f"^{_BODY}$"},
            "additionalProperties": _POINT3}
_PARALLEL = {
    "type": "object", "additionalProperties": False, "required": ["base", "platform", "legs"],
    "description": ("A platform joined to the base by legs; its pose is a unit quaternion "
                    "and a translation (rotations: declared by the form)."),
    "properties": {
        "base": dict(_POINTS3, description="NAME: [x, y, z], the legs' base points"),
        "platform": dict(_POINTS3, description=("NAME: [x, y, z], the legs' platform points "
                                                "in the platform's frame")),
        "pose": {"type": "object", "additionalProperties": False, "properties": {
            "quaternion": {"type": "array", "minItems": 4, "maxItems": 4,
                           "items": {"type": "string", "pattern": f"^{_NAME}$"}},
            "translation": {"type": "array", "minItems": 3, "maxItems": 3,
                            "items": {"type": "string", "pattern": f"^{_NAME}$"}}},
                 "description": "the pose's variable names (default q0..q3, t1..t3)"},
        "legs": {"type": "array", "minItems": 1, "maxItems": 24, "items": {
            "type": "object", "additionalProperties": False,
            "required": ["base", "platform", "joints"],
            "properties": {
                "base": {"type": "string", "pattern": f"^{_BODY}$"},
                "platform": {"type": "string", "pattern": f"^{_BODY}$"},
                "joints": {"type": "string", "description": (
                    "from base to platform: S, P-S, R-P-S, E-S, S-P-S, U-P-S, S-S, U-S")},
                "axis": dict(_POINT3, description=("the R joint's axis (R-P-S), the P "
                                                   "joint's direction (P-S), the E joint's "
                                                   "normal (E-S)")),
                "length": {"type": ["string", "integer", "number"], "description": (
                    "|P - A|: a rational or a name in parameters (free if absent)")}}}},
    },
}
DRAWING_SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "description": ("How to draw the mechanism (optional; planar_linkage specs are drawn "
                    "from their bodies): planar points as polynomial expressions of the "
                    "variables and parameters, the links between them, fixed pivots and "
                    "circles, and the coordinates of the mode plot."),
    "properties": {
        "points": {"type": "object", "propertyNames": {"pattern": f"^{_NAME}$"},
                   "additionalProperties": {"type": "array", "minItems": 2, "maxItems": 2,
                                            "items": _EXPRESSION},
                   "description": "NAME: [x, y], each a polynomial expression"},
        "links": {"type": "array", "items": {"type": "array", "minItems": 2, "maxItems": 2,
                                             "items": {"type": "string",
                                                       "pattern": f"^{_NAME}$"}},
                  "description": "pairs of points joined by a bar"},
        "ground": {"type": "array", "items": {"type": "string", "pattern": f"^{_NAME}$"},
                   "description": "points fixed to the ground (drawn as pivots)"},
        "circles": {"type": "array", "items": {"type": "array", "minItems": 3, "maxItems": 3,
                                               "items": _EXPRESSION},
                    "description": "fixed circles [centre x, centre y, radius] (a slot, say)"},
        "axes": {"type": "array", "minItems": 2, "maxItems": 2,
                 "items": {"type": "string", "pattern": f"^{_NAME}$"},
                 "description": ("the two coordinates of the mode plot: variables or angles "
                                 "(theta1 for the pair [c1, s1], theta_crank for "
                                 "[c_crank, s_crank], else theta<k> for the k-th pair)")},
    },
}

SPEC_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    # A name, not a download address: editors are pointed at the file itself (docs/spec.md).
    "$id": "urn:mmode:spec-schema:1",
    "title": "mmode mechanism spec",
    "type": "object",
    "additionalProperties": False,
    "required": ["name"],
    "properties": {
        "name": {"type": "string", "description": "Short name of the mechanism."},
        "description": {"type": "string", "description": "Free text; never enters a script."},
        "source": {"type": "string", "description": "Citation of where the mechanism comes from."},
        "variables": {
            "type": "array", "minItems": 1, "maxItems": MAX_VARIABLES,
            "items": {"type": "string", "pattern": f"^{_NAME}$"},
            "description": "Names of the unknowns (cos/sin of joint angles, positions, ...).",
        },
        "angles": {
            "type": "array", "maxItems": MAX_VARIABLES,
            "items": {"type": "array", "minItems": 2, "maxItems": 2,
                      "items": {"type": "string", "pattern": f"^{_NAME}$"}},
            "description": "[c, s] pairs; each adds the equation c^2 + s^2 - 1.",
        },
        "rotations": {
            "type": "array", "maxItems": MAX_VARIABLES,
            "items": {"type": "array", "minItems": 2, "maxItems": 4,
                      "items": {"type": "string", "pattern": f"^{_NAME}$"}},
            "description": ("Rotation parameters, where q and -q are the same pose: groups of "
                            "4 (Euler parameters) or 2 (half-angle planar rotation) variables; "
                            "each adds the unit constraint sum q_i^2 - 1 where no equation is "
                            "that polynomial up to a constant factor. Operation modes are then "
                            "counted once for q and -q."),
        },
        "symmetries": {
            "type": "array", "maxItems": 16,
            "items": {"type": "string", "maxLength": 2000},
            "description": ("Signed permutations of the variables that map the equations' ideal "
                            "onto itself, where mmode's search may not find them: cycles "
                            "'(c1 c2)(s1 s2)', sign changes 's1 -> -s1', arrows 'a -> b, b -> -a' "
                            "(variables not named are fixed). Each is checked exactly; one that "
                            "is not a symmetry is an error."),
        },
        "parameters": {
            "type": "object",
            "additionalProperties": {"type": ["integer", "number", "string"], "pattern": f"^{_RATIONAL}$"},
            "propertyNames": {"pattern": f"^{_NAME}$"},
            "description": "Exact rational constants usable in the equations (1/2, -3, 5/4).",
        },
        "equations": {
            "type": "array", "minItems": 1, "maxItems": MAX_EQUATIONS,
            "items": {"type": "string"},
            "description": "Polynomials (+ - * ^ **, parentheses, rationals, names) set to zero.",
        },
        "planar_linkage": {
            "type": "object",
            "additionalProperties": False,
            "required": ["bodies"],
            "description": ("Instead of variables/equations: rigid bodies with named points "
                            "(revolute joints where names are shared), fixed ground points and "
                            "prismatic joints; mmode writes the loop-closure equations."),
            "properties": {
                "ground": {"type": "object", "propertyNames": {"pattern": f"^{_NAME}$"},
                           "additionalProperties": _POINT},
                "bodies": {"type": "object", "propertyNames": {"pattern": f"^{_BODY}$"},
                           "additionalProperties": {
                               "type": "object", "propertyNames": {"pattern": f"^{_NAME}$"},
                               "additionalProperties": _POINT}},
                "prismatic": {"type": "array", "items": {
                    "type": "object", "additionalProperties": False,
                    "required": ["point", "guide", "through", "direction", "variable"],
                    "properties": {
                        "point": {"type": "string", "pattern": f"^{_NAME}$"},
                        "guide": {"type": "string", "pattern": f"^{_NAME}$",
                                  "description": "'ground' or a body name"},
                        "through": _POINT, "direction": _POINT,
                        "variable": {"type": "string", "pattern": f"^{_NAME}$"}}}},
            },
        },
        "spatial_linkage": {
            "type": "object",
            "additionalProperties": False,
            "description": ("Instead of variables/equations: a closed loop of joints by its "
                            "Denavit-Hartenberg parameters, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) "
                            "Rx(alpha_i), T_1 ... T_n = I (loop), or a parallel manipulator "
                            "by its base and platform points and legs (parallel) "
                            "(docs/spatial.md); mmode writes the closure equations."),
            "properties": {
                "loop": {"type": "array", "minItems": 1, "maxItems": 24, "items": {
                    "type": "object", "additionalProperties": False,
                    "properties": {
                        "joint": {"type": "string", "description": "R (revolute, the default: "
                                  "variables c<k>, s<k>) or P (prismatic: variable d<k>)"},
                        "name": {"type": "string", "pattern": f"^{_BODY}$",
                                 "description": "names the variables c_NAME, s_NAME (or "
                                                "d_NAME) instead of c<k>, s<k> (d<k>)"},
                        "a": _RATIONAL_VALUE, "d": _RATIONAL_VALUE,
                        "twist": _ANGLE, "angle": _ANGLE}}},
                "parallel": _PARALLEL,
            },
        },
        "drawing": DRAWING_SCHEMA,
        "expected": EXPECTED_SCHEMA,
    },
}


def schema_json() -> str:
    """The spec schema as the JSON text stored in mechanisms/spec.schema.json."""
    return json.dumps(SPEC_SCHEMA, indent=2) + "\n"


_TYPE_NAMES = {"object": "a mapping", "array": "a list", "string": "a string",
               "integer": "an integer", "number": "a number", "boolean": "true or false"}


_CONSTRUCTOR = yaml.SafeLoader("")
_PATTERN_HINTS = {
    f"^{_NAME}$": ("{} is not a valid name (a letter, then letters, digits or _, "
                   "at most 32 characters)"),
    f"^{_RATIONAL}$": "{} is not an exact rational (write 1/2, -3, 5/4 or 0.25)",
    f"^{_BODY}$": ("{} is not a valid body name (a letter, then letters, digits or _, "
                   "at most 30 characters)"),
}


def _scalar_type(node) -> str:
    tag = node.tag.rsplit(":", 1)[-1]
    return {"str": "string", "int": "integer", "bool": "boolean", "float": "number",
            "null": "null"}.get(tag, tag)


class Validator:
    """Walks YAML nodes against the declared schema, collecting every problem."""

    def __init__(self, filename: str):
        self.filename = filename
        self.problems: list[str] = []

    def error(self, node, keys, message):
        """Record a problem at ``node``, named by its key path."""
        if len(keys) == 2 and keys[0] == "parameters" and \
                isinstance(node, (yaml.SequenceNode, yaml.MappingNode)):
            message = ("a list or a range of values makes a parameter sweep: run "
                       "'mmode sweep' on this spec")
        self.problems.append(f"{place(self.filename, node)}: {key_text(keys)}: {message}")

    def validate(self, node, schema, keys=()):
        """Return the plain Python value of ``node`` (None where invalid)."""
        types = schema.get("type")
        types = [types] if isinstance(types, str) else (types or [])
        if isinstance(node, yaml.MappingNode):
            kind = "object"
        elif isinstance(node, yaml.SequenceNode):
            kind = "array"
        else:
            kind = _scalar_type(node)
        if types and kind not in types:
            want = " or ".join(_TYPE_NAMES.get(t, t) for t in types)
            self.error(node, keys, f"must be {want}")
            return None
        if kind == "object":
            return self._object(node, schema, keys)
        if kind == "array":
            return self._array(node, schema, keys)
        # Scalars keep their source text: a decimal parameter stays exact.
        if kind in ("string", "number") or (kind == "integer" and "pattern" in schema):
            value = node.value
        else:
            value = None
            if len(node.value) <= 100:  # a long 1:2:3... integer takes quadratic time
                try:
                    value = _CONSTRUCTOR.yaml_constructors[node.tag](_CONSTRUCTOR, node)
                except (ValueError, KeyError, IndexError, yaml.YAMLError):  # !!int "" is an IndexError
                    pass
            if value is None:
                self.error(node, keys, f"{shown(node.value)} is not {_TYPE_NAMES.get(kind, kind)}")
                return None
        pattern = schema.get("pattern")
        if pattern and not re.fullmatch(pattern, str(value)):
            self.error(node, keys, _PATTERN_HINTS.get(pattern, "{} is not valid here")
                       .format(shown(str(value))))
            return None
        return value

    def _object(self, node, schema, keys):
        out, seen = {}, {}
        props = schema.get("properties", {})
        extra = schema.get("additionalProperties", True)
        for knode, vnode in node.value:
            if not isinstance(knode, yaml.ScalarNode):
                self.error(knode, keys, "keys must be plain names")
                continue
            k = knode.value
            if k in seen:
                self.error(knode, keys + (k,), "duplicate key")
                continue
            seen[k] = knode
            names = schema.get("propertyNames")
            if names and not re.fullmatch(names["pattern"], k):
                self.error(knode, keys + (k,), _PATTERN_HINTS[names["pattern"]].format(shown(k)))
                continue
            if k in props:
                out[k] = self.validate(vnode, props[k], keys + (k,))
            elif extra is False:
                known = ", ".join(props)
                self.error(knode, keys + (k,), f"unknown key (known keys: {known})")
            elif isinstance(extra, dict):
                out[k] = self.validate(vnode, extra, keys + (k,))
        for req in schema.get("required", []):
            if req not in seen:
                self.error(node, keys, f"missing required key '{req}'")
        return out

    def _array(self, node, schema, keys):
        items = node.value
        if "minItems" in schema and len(items) < schema["minItems"]:
            self.error(node, keys, f"needs at least {schema['minItems']} "
                                   f"item{'s' if schema['minItems'] > 1 else ''}")
        if "maxItems" in schema and len(items) > schema["maxItems"]:
            self.error(node, keys, f"has more than {schema['maxItems']} items")
        sub = schema.get("items", {})
        return [self.validate(item, sub, keys + (i,)) for i, item in enumerate(items)]
