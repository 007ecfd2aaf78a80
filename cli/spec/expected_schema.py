"""The schema of a spec's ``expected:`` block: the published results that
``mmode check`` and the golden tests compare an analysis with (``expectations.py``)."""


EXPECTED_SCHEMA = {
    "type": "object",
    "description": "Published results the tests compare with (optional).",
    "additionalProperties": False,
    "properties": {
        "radical": {"type": "boolean"},
        "prime": {"type": "boolean"},
        "time_limit": {"type": "integer", "description": (
            "test with this --timeout and --max-time; a partial report (exit 4) must "
            "still show the facts")},
        "modes": {"type": "integer"},
        "operation_modes": {"type": "integer", "description": (
            "orbits of the modes' primes under q -> -q on the rotation groups "
            "(the same as modes without rotations)")},
        "mode_dimensions": {"type": "array", "items": {"type": "integer"}},
        "modes_smooth": {"type": "array", "items": {"type": "boolean"}},
        "singular_points": {"type": "integer"},
        "real_motions": {"type": "integer", "description": "modes shown to move in the reals"},
        "complex_only_modes": {"type": "integer",
                               "description": "modes certified to have no real point"},
        "real_rigid_modes": {"type": "integer",
                             "description": "isolated (dimension 0) modes that are real"},
        "singular_set_dimensions": {"type": "array", "items": {"type": "integer"}},
        "real_singular_points": {"type": "integer"},
        "along": {
            "type": "array",
            "description": ("one entry per curve or surface of the singular set with a generic "
                            "point: its values transversal to it (within a coordinate section)"),
            "items": {
                "type": "object",
                "additionalProperties": False,
                "required": ["dimension", "modes"],
                "properties": {
                    "dimension": {"type": "integer"},
                    "modes": {"type": "integer"},
                    "multiplicity": {"type": "integer"},
                    "tangent_cone_components": {"type": "array", "items": {"type": "integer"}},
                    "intersection_multiplicities": {"type": "array",
                                                    "items": {"type": "integer"}},
                    "tangential_pairs": {"type": "integer"},
                    "coordinate_section": {"type": "boolean"},
                },
            },
        },
        "points": {
            "type": "array",
            "items": {
                "type": "object",
                "additionalProperties": False,
                "required": ["coordinates"],
                "properties": {
                    "coordinates": {"type": "array", "items": {"type": "string"}},
                    "modes": {"type": "integer"},
                    "operation_modes": {"type": "integer", "description": (
                        "orbits of the modes' primes under q -> -q on the rotation groups "
                        "(the same as modes without rotations)")},
                    "multiplicity": {"type": "integer"},
                    "tangent_cone_components": {"type": "array",
                                                "items": {"type": "integer"}},
                    "tangent_cone_lines": {"type": "integer"},
                    "intersection_multiplicities": {"type": "array",
                                                    "items": {"type": "integer"}},
                    "tangential_pairs": {"type": "integer"},
                },
            },
        },
    },
}
