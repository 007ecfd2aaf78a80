"""The ``planar_linkage:`` spec form: rigid bodies, revolute and prismatic joints.

Each moving body B gets an angle (c_B, s_B); a point X of B sits at
``anchor + R_B (X - anchor)`` in the plane, R_B the rotation by that angle.
Points shared by bodies are revolute joints.  A prismatic joint puts a point
on a line of a body, at a signed distance that becomes a variable.  Walking
from the ground locates every point; each time a point is reached a second
way, its two positions are equated: the loop-closure equations, in (c, s) form.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from mmode.algebra.polynomials import Poly, exact_rational, shown

_ROOT = ("planar_linkage",)


@dataclass
class LinkageProblem:
    """Where in the spec a problem is, and what it is."""

    keys: tuple
    message: str


def loop_equations(spec: dict, max_variables: int = 200):
    """Return (variables, angle pairs, equations as Polys) or raise ValueError
    with a list of LinkageProblem in ``args[0]``."""
    problems: list[LinkageProblem] = []
    ground, bodies, sliders = _read(spec, problems)
    variables = [f"{cs}_{b}" for b in bodies for cs in ("c", "s")]
    for k, slider in enumerate(sliders):
        var = slider["variable"]
        if var in variables:
            problems.append(LinkageProblem(_ROOT + ("prismatic", k, "variable"),
                                           f"'{var}' is already a variable"))
        variables.append(var)
    if len(variables) > max_variables:
        problems.append(LinkageProblem(_ROOT, f"the linkage has {len(variables)} variables "
                                       f"(2 a body, 1 a prismatic joint), more than {max_variables}"))
    if problems:
        raise ValueError(problems)
    equations, unplaced, unguided, _ = _close_loops(ground, bodies, sliders, variables)
    for name in unplaced:
        problems.append(LinkageProblem(_ROOT + ("bodies", name),
                                       "this body is not connected to the ground"))
    for k in unguided:
        problems.append(LinkageProblem(_ROOT + ("prismatic", k, "guide"),
                                       f"the guide '{sliders[k]['guide']}' is not connected "
                                       "to the ground"))
    if problems:
        raise ValueError(problems)
    out = [p for pair in equations for p in pair if not p.is_zero()]
    if not out:
        raise ValueError(_no_loop(ground, bodies, sliders, equations))
    return variables, [(f"c_{b}", f"s_{b}") for b in bodies], out


def linkage_drawing(spec: dict, variables: list[str]):
    """The linkage's picture (a :class:`mmode.spec.drawing.Drawing`): every named point's
    position as polynomials in ``variables`` (as the loop equations place it), each
    body's points joined in the order given, the ground points, and the guides of
    prismatic joints.  Call it on a spec that :func:`loop_equations` accepted."""
    from mmode.spec.drawing import Drawing
    ground, bodies, sliders = _read(spec, [])
    *_, position = _close_loops(ground, bodies, sliders, variables)
    points = {p: xy for p, xy in position.items() if p[0] not in "@#"}
    links = []
    for names in bodies.values():
        names = list(names)
        links += [(names[k], names[k + 1]) for k in range(len(names) - 1)]
        if len(names) > 2:
            links.append((names[-1], names[0]))  # a plate: its outline
    lines = [guide for guide in (position.get(f"#guide{k}") for k in range(len(sliders)))
             if guide is not None]
    return Drawing(points=points, links=links, ground=list(ground), lines=lines)


def _number(problems, keys, text) -> Fraction | None:
    try:
        return exact_rational(str(text))
    except ZeroDivisionError:
        problems.append(LinkageProblem(keys, f"{shown(str(text))} divides by zero"))
    except ValueError:
        problems.append(LinkageProblem(keys, f"{shown(str(text))} is not an exact rational"))
    return None


def _point(problems, keys, xy) -> tuple[Fraction, Fraction] | None:
    """The coordinates, or None (and a problem for each bad one)."""
    point = tuple(_number(problems, keys + (i,), v) for i, v in enumerate(xy))
    return None if None in point else point


def _read(spec, problems):
    """The coordinates as Fractions, and the problems a walk would not find."""
    ground = {p: _point(problems, _ROOT + ("ground", p), xy)
              for p, xy in (spec.get("ground") or {}).items()}
    bodies = {}
    for b, points in (spec.get("bodies") or {}).items():
        keys = _ROOT + ("bodies", b)
        if b == "ground":
            problems.append(LinkageProblem(keys, "'ground' is the fixed frame "
                                           "(of prismatic guides): give the body another name"))
        if not points:
            problems.append(LinkageProblem(keys, "a body needs at least one point"))
        bodies[b] = {p: _point(problems, keys + (p,), xy) for p, xy in points.items()}
    if not bodies:
        problems.append(LinkageProblem(_ROOT + ("bodies",), "needs at least one body"))
    sliders = []
    for k, slider in enumerate(spec.get("prismatic") or []):
        keys = _ROOT + ("prismatic", k)
        slider = dict(slider, through=_point(problems, keys + ("through",), slider["through"]),
                      direction=_point(problems, keys + ("direction",), slider["direction"]))
        if slider["direction"] == (0, 0):  # not None: a bad number is reported already
            problems.append(LinkageProblem(keys + ("direction",), "the direction is zero"))
        point = slider["point"]
        if not any(point in points for points in bodies.values()):
            problems.append(LinkageProblem(keys + ("point",), f"'{point}' is on no body (a "
                                           "prismatic joint moves a point of a body along a line)"))
        guide = slider["guide"]
        if guide != "ground" and guide not in bodies:
            problems.append(LinkageProblem(keys + ("guide",), f"'{guide}' is not a body "
                                           "(give 'ground' or the name of a body)"))
        sliders.append(slider)
    return ground, bodies, sliders


def _close_loops(ground, bodies, sliders, variables):
    """Walk from the ground: the pairs of loop-closure equations, the bodies and
    the prismatic joints (by index) that the walk did not reach, and where the walk
    placed each point (and, under ``#guide<k>``, each guide's point and direction)."""
    n = len(variables)
    index = {v: i for i, v in enumerate(variables)}

    def const(x):
        return Poly.const(n, x)

    def var(name):
        return Poly.var(n, index[name])

    position: dict[str, tuple[Poly, Poly]] = {p: (const(x), const(y))
                                              for p, (x, y) in ground.items()}
    equations: list[tuple[Poly, Poly]] = []

    def place(point, xy):
        if point in position:
            px, py = position[point]
            equations.append((xy[0] - px, xy[1] - py))
        else:
            position[point] = xy

    pending = dict(bodies)
    pending_sliders = dict(enumerate(sliders))
    progress = True
    while progress and (pending or pending_sliders):
        progress = False
        for name, points in list(pending.items()):
            anchor = next((p for p in points if p in position), None)
            if anchor is None:
                continue
            ax, ay = points[anchor]
            c, s = var(f"c_{name}"), var(f"s_{name}")
            bx, by = position[anchor]
            for point, (x, y) in points.items():
                if point != anchor:
                    dx, dy = x - ax, y - ay
                    place(point, (bx + c.scale(dx) - s.scale(dy), by + s.scale(dx) + c.scale(dy)))
            position.setdefault(f"@{name}", (c, s))  # the body's orientation
            del pending[name]
            progress = True
        for k, slider in list(pending_sliders.items()):
            guide = slider["guide"]
            if guide != "ground" and f"@{guide}" not in position:
                continue
            t = var(slider["variable"])
            (ox, oy), (ux, uy) = slider["through"], slider["direction"]
            if guide == "ground":
                xy = (const(ox) + t.scale(ux), const(oy) + t.scale(uy))
                position[f"#guide{k}"] = ((const(ox), const(oy)), (const(ux), const(uy)))
            else:
                # through/direction are in the guide body's frame, about its first point
                g0, (gx, gy) = next(iter(bodies[guide].items()))
                c, s = position[f"@{guide}"]
                bx, by = position[g0]
                lx, ly = const(ox - gx) + t.scale(ux), const(oy - gy) + t.scale(uy)
                xy = (bx + c * lx - s * ly, by + s * lx + c * ly)
                gx0, gy0 = const(ox - gx), const(oy - gy)
                position[f"#guide{k}"] = ((bx + c * gx0 - s * gy0, by + s * gx0 + c * gy0),
                                          (c.scale(ux) - s.scale(uy), s.scale(ux) + c.scale(uy)))
            place(slider["point"], xy)
            del pending_sliders[k]
            progress = True
    return equations, list(pending), list(pending_sliders), position


def _no_loop(ground, bodies, sliders, equations) -> list[LinkageProblem]:
    """What to fix when no loop closes: the chains' loose ends, each where it is."""
    if equations:
        return [LinkageProblem(_ROOT, "the loop-closure equations are identically zero (every "
                               "loop closes whatever the angles): check the coordinates")]
    out = [LinkageProblem(_ROOT, "the linkage has no closed loop")]
    holders: dict[str, int] = {p: 1 for p in ground}
    for points in bodies.values():
        for p in points:
            holders[p] = holders.get(p, 0) + 1
    for slider in sliders:
        holders[slider["point"]] += 1
    for p in ground:
        if holders[p] == 1:
            out.append(LinkageProblem(_ROOT + ("ground", p), f"ground point '{p}' is on no body"))
    for b, points in bodies.items():
        for p in points:
            if holders[p] == 1:
                out.append(LinkageProblem(_ROOT + ("bodies", b, p), (
                    f"'{p}' is only on body '{b}': no loop closes through it (put it on another "
                    "body or on the ground, or leave it out)")))
    if len(out) == 1:  # every point is shared: some body hangs from a single joint
        out += [LinkageProblem(_ROOT + ("bodies", b), "this body is joined to the rest at one "
                               "point only") for b, points in bodies.items()
                if sum(holders[p] > 1 for p in points) < 2]
    return out
