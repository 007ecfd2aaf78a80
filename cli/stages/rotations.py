"""Rotations counted once: q and -q are the same pose.

A spec's ``rotations:`` groups are Euler parameters (4) or half-angle planar
parameters (2); the sign change q -> -q on a group does not move the mechanism.
The stage ``count_operation_modes`` maps every mode's prime and every
positive-dimensional part of the singular set by each sign change (one Singular
run, ``orbits.sing.j2``: standard bases compared by mutual reduction) and records
which prime each one goes to (``Mode.images``, ``SingularSetPart.images``).  The
report derives the rest from those images (``mmode.report.operation_modes``).
"""

from __future__ import annotations

from mmode.errors import ResourceLimit, SingularFailed, SpecError
from mmode.stages.context import Stopped
from mmode.stages.records import OperationImages, frozen_map

STAGE_NAME = "operation modes (q and -q the same pose)"
NOT_COMPUTED = "the operation modes (which primes are the same poses under q -> -q)"


def unit_constraint_text(group) -> str:
    """sum q_i^2 - 1, as the spec's parser adds it."""
    return " + ".join(f"{name}^2" for name in group) + " - 1"


def mechanism_rotations(mechanism) -> list[dict]:
    """The report's ``mechanism.rotations``: each group, its unit constraint and whether
    mmode added it."""
    return [{"variables": list(group), "unit_constraint": unit_constraint_text(group),
             "added": added}
            for group, added in zip(mechanism.rotations, mechanism.rotations_added)]


def count_operation_modes(ctx, dec, *, zero_dimensional_as_parts: bool = False):
    """Which prime each sign change q -> -q maps each mode and singular-set part to
    (an OperationImages); only where the spec declares rotations (otherwise no
    Singular run, None).  ``zero_dimensional_as_parts``: after a limit stopped the
    decomposition, its zero-dimensional primes are reported as parts, and mapped so."""
    m = ctx.mechanism
    if not m.rotations or dec is None or not dec.modes:
        return None
    index = {name: k + 1 for k, name in enumerate(m.variables)}
    signs = [[index[name] for name in group] for group in m.rotations]
    parts = dec.parts + (dec.zero_dimensional if zero_dimensional_as_parts else ())
    orbits = () if zero_dimensional_as_parts else dec.zero_dimensional
    try:
        v = ctx.run("orbits.sing.j2", "rotations", modes=[ctx.text(g.ideal) for g in dec.modes],
                    parts=[ctx.text(part.ideal) for part in parts],
                    orbits=[ctx.text(o.ideal) for o in orbits], signs=signs)
    except ResourceLimit as e:
        # The modes stand without it; later stages say if the whole run is out of time.
        ctx.log.stopped(e)
        return OperationImages(not_computed=(NOT_COMPUTED,))
    mode_images = {mode.id: [] for mode in dec.modes}
    part_images = {i: [] for i in range(1, len(parts) + 1)}
    orbit_images = {i: [] for i in range(1, len(orbits) + 1)}
    for k, group in enumerate(m.rotations, start=1):
        images = [_image(v, f"sign.{k}.mode.{i}") for i in range(1, len(dec.modes) + 1)]
        if 0 in images:
            place = m.rotation_places[k - 1] if k <= len(m.rotation_places) else m.path
            shown = ", ".join(group)
            # Found only after Singular ran: the modes found stand (a partial report,
            # status bad-input, exit 2), the operation modes are not computed.
            error = SpecError([f"{place}: rotations[{k - 1}]: the c-space is not invariant "
                               f"under ({shown}) -> -({shown}) (the image of "
                               f"V{images.index(0) + 1} is no mode), so q and -q are not the "
                               "same configuration of this system"])
            raise Stopped(error, None, (NOT_COMPUTED,))
        for mode, image in zip(dec.modes, images):
            mode_images[mode.id].append({"negated": list(group), "mode": image})
        for i in part_images:
            image = _image(v, f"sign.{k}.part.{i}")
            if image:  # else the part's image was not computed (a time limit upstream)
                part_images[i].append({"negated": list(group), "part": image})
        for i in orbit_images:
            image = _image(v, f"sign.{k}.orbit.{i}")
            if image:  # the points of orbit i go to those of orbit image
                orbit_images[i].append({"negated": list(group), "orbit": image})
    return OperationImages(modes=frozen_map({k: tuple(x) for k, x in mode_images.items()}),
                           parts=frozen_map({k: tuple(x) for k, x in part_images.items()}),
                           orbits=frozen_map({k: tuple(x) for k, x in orbit_images.items()}))


def _image(v: dict, key: str) -> int:
    try:
        return int(v[key])
    except (KeyError, ValueError):
        raise SingularFailed("rotations", f"missing or bad result '{key}'") from None
