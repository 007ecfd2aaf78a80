"""Pictures of an analysis, from its JSON report alone (no Singular): the real
points of the modes, the mode-transition graph, and the linkage drawn at its
singular and sample configurations.  Each figure is SVG text (matplotlib's SVG
backend, no pyplot state); :func:`write_plots` also writes PNGs.
"""

from __future__ import annotations

import io
import math
import warnings
from pathlib import Path

from mmode.spec.drawing import angle_names, parse_expression
from mmode.errors import BadOption

# One colour per mode, V1 always the first (mode_colour); they repeat after ten.
COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
           "#e377c2", "#17becf", "#bcbd22", "#7f7f7f")
TANGENTIAL = "#e6550d"
MAX_SAMPLES_DRAWN = 400  # per mode: what the sampling stage makes at most
MAX_LINKAGE_FIGURES = 24  # a crafted report with thousands of modes must not take minutes
TRANSVERSAL = "#636363"


def mode_colour(mode_id: int) -> str:
    """The colour of mode V<mode_id> in every picture."""
    return COLOURS[(int(mode_id) - 1) % len(COLOURS)]


MATPLOTLIB_MISSING = ("the pictures need matplotlib, which is not installed here: "
                      "pip install matplotlib (a dependency of mmode since 0.1)")


def _matplotlib():
    try:
        import matplotlib
    except ImportError:
        from mmode.errors import MissingDependency
        raise MissingDependency(MATPLOTLIB_MISSING) from None
    # Names from a spec are text, never TeX: "$\sqrt{$" in a name crashed the figures.
    matplotlib.rcParams["text.parse_math"] = False
    from matplotlib.figure import Figure
    return matplotlib, Figure


def _svg(fig) -> str:
    matplotlib, _ = _matplotlib()
    out = io.StringIO()
    # Text stays text (small, selectable); fixed ids and no date: the same report
    # gives the same file.
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": "mmode"}), \
            warnings.catch_warnings():
        warnings.simplefilter("ignore")  # e.g. "tight layout not applied": nothing to say
        fig.savefig(out, format="svg", metadata={"Date": None})
    return out.getvalue()


def _real(values) -> list[float] | None:
    """Numeric coordinates as floats (numbers or the report's strings); None if one
    is complex or missing."""
    try:
        out = [float(v) for v in values]
    except (TypeError, ValueError):
        return None
    return out if all(math.isfinite(v) for v in out) else None


def _real_points(report: dict) -> list[tuple[str, list[float], list[int]]]:
    return [(p["id"], xy, p.get("modes") or []) for p in report.get("singular_points", [])
            if p.get("real") and (xy := _real(p.get("numeric", []))) is not None]


# -- the modes' real points ---------------------------------------------------------

def plot_axes(report: dict, projection=None) -> list[tuple[str, object]]:
    """The two coordinates of the mode plot as (label, value of a configuration):
    ``projection`` (two names, or "a,b"), else the drawing's ``axes``, else the first
    two angles, else the first two variables.  BadOption for an unknown name."""
    variables = report["variables"]
    angles = (report.get("mechanism") or {}).get("angles") or []
    names = angle_names(angles)
    if isinstance(projection, str):
        projection = [p.strip() for p in projection.split(",")]
    drawing = (report.get("mechanism") or {}).get("drawing") or {}
    chosen = projection or drawing.get("axes")
    if not chosen:
        in_angles = {v for pair in angles for v in pair}
        chosen = (names + [v for v in variables if v not in in_angles])[:2]
    if len(chosen) != 2:
        raise BadOption(f"a plot needs two coordinates, not {len(chosen)}")
    out = []
    for name in chosen:
        if name in variables:
            k = variables.index(name)
            out.append((name, lambda x, k=k: x[k]))
        elif name in names:
            c, s = angles[names.index(name)]
            i, j = variables.index(c), variables.index(s)
            out.append((f"{name.replace('theta', 'θ', 1)} = atan2({s}, {c}) (degrees)",
                        lambda x, i=i, j=j: math.degrees(math.atan2(x[j], x[i]))))
        else:
            raise BadOption(f"'{name}' is not a coordinate of the plot: give a variable "
                            f"({', '.join(variables)}) or an angle "
                            f"({', '.join(names) or 'none declared'})")
    return out


def _mode_fig(report: dict, projection=None):
    _, Figure = _matplotlib()
    (xlabel, fx), (ylabel, fy) = plot_axes(report, projection)
    fig = Figure(figsize=(6.4, 5.2))
    ax = fig.add_subplot()
    shown = [m for m in report["modes"] if m.get("real_samples")]
    # Modes that move in the reals but got no sample are said, never silently left out.
    missing = [m["id"] for m in report["modes"] if m.get("real_motion") and
               m.get("dimension") in (1, 2) and not m.get("real_samples")]
    for k, mode in enumerate(shown):
        samples = mode["real_samples"][:MAX_SAMPLES_DRAWN]
        surface = mode["dimension"] == 2
        # larger underneath: a mode that a later one covers in this projection shows
        # as a ring around it
        size = 6 + 10 * (len(shown) - 1 - k) / max(1, len(shown) - 1)
        ax.scatter([fx(p) for p in samples], [fy(p) for p in samples],
                   s=size * (0.6 if surface else 1),
                   color=mode_colour(mode["id"]), alpha=0.45 if surface else 0.9,
                   linewidths=0, label=f"V{mode['id']} ({mode['dimension']} DOF)", zorder=2)
    # conjugate points can project onto one spot: one marker, one label for them
    spots: dict[tuple, list[str]] = {}
    wrap = ["degrees" in xlabel, "degrees" in ylabel]
    for pid, xy, _ in _real_points(report):
        for spot in _wrapped((round(fx(xy), 6), round(fy(xy), 6)), wrap):
            spots.setdefault(spot, []).append(pid)
    for (x, y), ids in spots.items():
        ax.scatter([x], [y], s=60, facecolor="white", edgecolor="black", linewidths=1.6,
                   zorder=4)
        ax.annotate(", ".join(ids), (x, y), xytext=(6, 6), textcoords="offset points",
                    fontsize=10, fontweight="bold", zorder=5,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none",
                          "alpha": 0.8})
    if spots:
        ax.scatter([], [], s=30, facecolor="white", edgecolor="black", linewidths=1.4,
                   label="singular points")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    for label, setter, ticks in ((xlabel, ax.set_xlim, ax.set_xticks),
                                 (ylabel, ax.set_ylim, ax.set_yticks)):
        if "degrees" in label:
            setter(-185, 185)
            ticks(range(-180, 181, 90))
    if "degrees" not in xlabel and "degrees" not in ylabel:
        ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, color="#dddddd", linewidth=0.6, zorder=0)
    ax.set_title(_title(report, "real points of the modes"), fontsize=11, pad=14)
    if not shown:
        ax.text(0.5, 0.5, "no sampled real curve or surface mode to show", ha="center",
                transform=ax.transAxes)
    if missing:
        ax.text(0.0, -0.16, "not drawn (no real point sampled, though the mode moves in "
                "the reals): " + ", ".join(f"V{m}" for m in missing), fontsize=8,
                color="crimson", transform=ax.transAxes)
    if ax.get_legend_handles_labels()[0]:
        legend = ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=9,
                           frameon=False)
        for handle in legend.legend_handles[:-1] if spots else legend.legend_handles:
            handle.set_sizes([30])
    fig.tight_layout()
    return fig


def _title(report: dict, what: str) -> str:
    import textwrap
    name = (report.get("mechanism") or {}).get("name") or ""
    return "\n".join(textwrap.wrap(f"{name}: {what}" if name else what, 60))


def _wrapped(spot, wrap) -> list[tuple]:
    """A point at an angle of +-180 degrees also at the other end of the axis."""
    out = [spot]
    for axis in (0, 1):
        if wrap[axis]:
            out += [tuple(-v if k == axis else v for k, v in enumerate(p)) for p in out
                    if abs(abs(p[axis]) - 180) < 1e-6]
    return out


def mode_figure(report: dict, projection=None) -> str:
    """SVG: every mode's real sample points projected on two coordinates, one colour
    per mode, the real singular points marked and labelled."""
    return _svg(_mode_fig(report, projection))


# -- the mode-transition graph ----------------------------------------------------

def _mode_name(m) -> str:
    return m if isinstance(m, str) else f"V{m}"


def _transition_graph(report: dict) -> dict:
    """``report["transition_graph"]``, or the same built from the report: the modes,
    and an edge for each pair of modes meeting at a singular point."""
    graph = report.get("transition_graph")
    if graph:
        return graph
    nodes = [{"id": f"V{m['id']}", "dof": m["dimension"], "real_motion": m.get("real_motion")}
             for m in report["modes"]]
    edges = [{"modes": [_mode_name(i) for i in im["modes"]], "at": p["id"],
              "value": im.get("value"), "tangential": im.get("tangential"),
              "real": p.get("real")}
             for p in report.get("singular_points", [])
             for im in p.get("intersection_multiplicities", [])]
    return {"nodes": nodes, "edges": edges}


def _transition_fig(report: dict):
    _, Figure = _matplotlib()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, FancyArrowPatch
    graph = _transition_graph(report)
    nodes = graph["nodes"]
    count = max(1, len(nodes))
    place = {}
    for k, node in enumerate(nodes):
        angle = math.pi / 2 + 2 * math.pi * k / count + (math.pi / count if count == 2 else 0)
        place[node["id"]] = (0.0, 0.0) if count == 1 else (math.cos(angle), math.sin(angle))
    fig = Figure(figsize=(5.6, 3.4 if count <= 2 else 5.0))
    ax = fig.add_subplot()
    radius = 0.27
    singular_alone = {}
    for p in report.get("singular_points", []):
        if len(p.get("modes") or []) == 1 and p.get("real"):
            singular_alone.setdefault(_mode_name(p["modes"][0]), []).append(p["id"])
    for node in nodes:
        x, y = place[node["id"]]
        number = int(str(node["id"]).lstrip("V") or 1)
        real = node.get("real_motion") is not False
        ax.add_patch(Circle((x, y), radius, facecolor=mode_colour(number) if real else "white",
                            edgecolor=mode_colour(number), linewidth=2,
                            linestyle="-" if real else "--", alpha=0.9, zorder=3))
        text = f"{node['id']}\n{node['dof']} DOF"
        ax.text(x, y, text, ha="center", va="center", fontsize=10, zorder=4,
                color="white" if real else "black", fontweight="bold")
        if node["id"] in singular_alone:
            ax.text(x, y - radius - 0.08, "singular at " + ", ".join(singular_alone[node["id"]]),
                    ha="center", va="top", fontsize=8, zorder=4)
    groups: dict[tuple, list[dict]] = {}
    for edge in graph["edges"]:
        key = tuple(sorted(_mode_name(m) for m in edge["modes"]))
        groups.setdefault(key, []).append(edge)
    for (a, b), edges in groups.items():
        if a not in place or b not in place:
            continue
        (xa, ya), (xb, yb) = place[a], place[b]
        for k, edge in enumerate(edges):
            bend = 0.0 if len(edges) == 1 else 0.45 * (k - (len(edges) - 1) / 2)
            tangential = edge.get("tangential")
            style = {"color": TANGENTIAL if tangential else TRANSVERSAL,
                     "linewidth": 3.2 if tangential else 1.6,
                     "linestyle": "-" if tangential else (":" if tangential is None else "--")}
            if edge.get("real") is False:
                style.update(linestyle=":", linewidth=1.0)
            ax.add_patch(FancyArrowPatch((xa, ya), (xb, yb), arrowstyle="-",
                                         connectionstyle=f"arc3,rad={bend}",
                                         shrinkA=radius * 72 * 1.1, shrinkB=radius * 72 * 1.1,
                                         zorder=2, **style))
            # the midpoint of arc3's quadratic curve: half the bend off the chord
            mx, my = (xa + xb) / 2, (ya + yb) / 2
            dx, dy = xb - xa, yb - ya
            mx, my = mx + bend / 2 * dy, my - bend / 2 * dx
            value = edge.get("value")
            label = f"{edge.get('at', '')}: i = {'?' if value is None else value}"
            ax.text(mx, my, label, ha="center", va="center", fontsize=9, zorder=5,
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white",
                          "ec": style["color"], "lw": 0.8})
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(*((-0.9, 0.9) if count <= 2 else (-1.6, 1.6)))
    ax.set_aspect("equal")
    ax.axis("off")
    if graph["edges"]:
        ax.legend(handles=[Line2D([], [], color=TANGENTIAL, linewidth=3.2,
                                  label="tangential meeting (smooth transition possible)"),
                           Line2D([], [], color=TRANSVERSAL, linewidth=1.6, linestyle="--",
                                  label="transversal meeting")],
                  loc="lower center", bbox_to_anchor=(0.5, -0.06), fontsize=8, frameon=False)
    ax.set_title(_title(report, "mode transitions (i: intersection multiplicity)"),
                 fontsize=10)
    fig.tight_layout()
    return fig


def transition_graph_figure(report: dict) -> str:
    """SVG: the operation modes as nodes (with their DOF), each meeting of two modes at
    a singular point an edge labelled with the point and i; tangential edges thick."""
    return _svg(_transition_fig(report))


# -- the linkage --------------------------------------------------------------------

def configurations(report: dict) -> list[tuple[str, list[float], int | None]]:
    """(label, configuration, mode id or None): each real singular point, then for each
    sampled mode the sample farthest from every singular point (a typical pose)."""
    points = _real_points(report)
    out = [(f"{pid} (mode{'s' if len(modes) > 1 else ''} "
            f"{', '.join(f'V{m}' for m in modes)})" if modes else pid, xy, None)
           for pid, xy, modes in points]
    for mode in report["modes"]:
        samples = mode.get("real_samples") or []
        if samples:
            best = max(samples, key=lambda x: min((math.dist(x, q) for _, q, _ in points),
                                                  default=0.0))
            out.append((f"V{mode['id']}: a configuration", best, mode["id"]))
    return out


def _drawing_of(report: dict):
    drawing = (report.get("mechanism") or {}).get("drawing")
    if not drawing or not drawing.get("points"):
        return None
    variables = report["variables"]
    parsed = {name: [parse_expression(t, variables) for t in xy]
              for name, xy in drawing["points"].items()}
    circles = [[float(parse_expression(t, variables).evaluate([0.0] * len(variables)))
                for t in c] for c in drawing.get("circles", [])]
    lines = [[[parse_expression(t, variables) for t in line[key]]
              for key in ("through", "direction")] for line in drawing.get("lines", [])]
    return parsed, drawing.get("links", []), drawing.get("ground", []), circles, lines


def _linkage_fig(drawing, configuration, title: str, colour: str, limits):
    _, Figure = _matplotlib()
    from matplotlib.patches import Circle
    points, links, ground, circles, lines = drawing
    where = {name: (xy[0].evaluate(configuration), xy[1].evaluate(configuration))
             for name, xy in points.items()}
    (x0, x1), (y0, y1) = limits
    fig = Figure(figsize=(3.6, min(3.6, max(2.0, 3.6 * (y1 - y0) / (x1 - x0)) + 0.5)))
    ax = fig.add_subplot()
    for cx, cy, r in circles:
        ax.add_patch(Circle((cx, cy), abs(r), fill=False, edgecolor="#999999",
                            linestyle="--", linewidth=1.0, zorder=1))
    for (px, py), (dx, dy) in lines:
        bx, by = px.evaluate(configuration), py.evaluate(configuration)
        ux, uy = dx.evaluate(configuration), dy.evaluate(configuration)
        span = 2 * (x1 - x0 + y1 - y0) / max(math.hypot(ux, uy), 1e-12)
        ax.plot([bx - span * ux, bx + span * ux], [by - span * uy, by + span * uy],
                color="#999999", linestyle="-.", linewidth=1.0, zorder=1)
    fixed = [where[g] for g in ground if g in where]
    if len(fixed) > 1:
        ax.plot(*zip(*fixed), color="#bbbbbb", linewidth=5, solid_capstyle="round", zorder=1)
    for k, (a, b) in enumerate(links):
        if a in where and b in where:
            # narrower in turn: links folded onto each other (a singular pose) still show
            width = 7.0 - 4.5 * k / max(1, len(links) - 1)
            ax.plot([where[a][0], where[b][0]], [where[a][1], where[b][1]], color=colour,
                    linewidth=width, alpha=0.55 + 0.45 * k / max(1, len(links) - 1),
                    solid_capstyle="round", zorder=2)
    together: dict[tuple, list[str]] = {}  # a folded pose puts joints on one spot
    for name, (x, y) in where.items():
        is_ground = name in ground
        ax.scatter([x], [y], s=70 if is_ground else 36, marker="^" if is_ground else "o",
                   facecolor="#444444" if is_ground else "white", edgecolor="black", zorder=3)
        together.setdefault((round(x, 6), round(y, 6)), []).append(name)
    for (x, y), names in together.items():
        ax.annotate(" = ".join(names), (x, y), xytext=(5, 5), textcoords="offset points",
                    fontsize=9, zorder=4)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)
    ax.grid(True, color="#eeeeee", linewidth=0.5, zorder=0)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return fig


def _linkage_figs(report: dict) -> list[tuple[str, object]]:
    drawing = _drawing_of(report)
    if drawing is None:
        return []
    poses = configurations(report)
    xs, ys = [], []
    for _, configuration, _ in poses:
        for x, y in drawing[0].values():
            xs.append(x.evaluate(configuration))
            ys.append(y.evaluate(configuration))
    for cx, cy, r in drawing[3]:
        xs += [cx - abs(r), cx + abs(r)]
        ys += [cy - abs(r), cy + abs(r)]
    if not xs:
        return []
    # One frame for all the poses, so that they compare at a glance.
    pad = 0.12 * max(max(xs) - min(xs), max(ys) - min(ys), 1e-6)
    limits = ((min(xs) - pad, max(xs) + pad), (min(ys) - pad, max(ys) + pad))
    return [(label, _linkage_fig(drawing, configuration, label,
                                 "black" if mode is None else mode_colour(mode), limits))
            for label, configuration, mode in poses[:MAX_LINKAGE_FIGURES]]


def linkage_figures(report: dict) -> list[tuple[str, str]]:
    """(label, SVG) of the linkage at each real singular configuration and at a
    configuration of each sampled mode; [] if the report has no drawing."""
    return [(label, _svg(fig)) for label, fig in _linkage_figs(report)]


# -- the parameter line of mmode design ---------------------------------------------

NOT_COMPUTED_COLOUR = "#d9d9d9"


def design_type(facts: dict | None) -> str | None:
    """What colours an interval of the design picture: the number of modes, their DOF,
    real or not (None: not analysed)."""
    if not facts:
        return None
    modes = facts.get("modes", 0)
    dof = ",".join(map(str, facts.get("dof") or [])) or "-"
    real = "real" if facts.get("real_motions") else "no real motion"
    return f"{modes} mode{'' if modes == 1 else 's'}, DOF {dof}, {real}"


def _design_fig(design: dict):
    """The range of the design parameter (``design``: the JSON of mmode design), each
    special value marked and labelled, each open interval coloured by its type."""
    from fractions import Fraction
    from matplotlib.patches import Patch
    from mmode.report.escaping import printable
    _, Figure = _matplotlib()
    (name, ends), = design["parameters"].items()
    low, high = float(Fraction(ends["from"])), float(Fraction(ends["to"]))
    specials = design.get("special_values", [])
    cuts = [low] + [float(s["numeric"][name]) for s in specials] + [high]
    types: dict = {}  # type -> colour, in the order met along the line

    def colour(facts):
        kind = design_type(facts)
        if kind is None:
            return NOT_COMPUTED_COLOUR
        return types.setdefault(kind, COLOURS[len(types) % len(COLOURS)])

    fig = Figure(figsize=(8, 2.6))
    ax = fig.add_subplot(1, 1, 1)
    for k, cell in enumerate(design.get("cells", [])[:len(cuts) - 1]):
        facts = cell.get("facts")
        ax.add_patch(_rectangle(cuts[k], cuts[k + 1], colour(facts), facts is None))
    label_y = (0.78, 0.94)
    for k, s in enumerate(specials):
        x, facts = cuts[k + 1], s.get("facts")
        tangential = bool(facts and any(m.get("tangential") for m in facts.get("meetings", [])))
        ax.plot([x, x], [0.22, 0.68], color=TANGENTIAL if tangential else "black",
                linewidth=1.4 if tangential else 0.9, zorder=3)
        ax.plot([x], [0.45], marker="o", markersize=8, zorder=4,
                markeredgecolor=TANGENTIAL if tangential else "black",
                markerfacecolor="white" if facts is None else colour(facts))
        text = printable(f"{name} = {s['values'][name]}") + (" (tangential)" if tangential
                                                             else "")
        ax.text(x, label_y[k % 2], text, ha="center", va="center", fontsize=8,
                color=TANGENTIAL if tangential else "black")
    ax.set_xlim(low, high)
    ax.set_ylim(0, 1.05)
    ax.set_yticks([])
    for side in ("left", "right", "top"):
        ax.spines[side].set_visible(False)
    ax.set_xlabel(printable(name))
    handles = [Patch(facecolor=c, edgecolor="none", label=t) for t, c in types.items()]
    if any(c.get("facts") is None for c in design.get("cells", [])):
        handles.append(Patch(facecolor=NOT_COMPUTED_COLOUR, edgecolor="none", hatch="//",
                             label="interval not analysed"))
    if any(s.get("facts") is None for s in specials):
        from matplotlib.lines import Line2D
        handles.append(Line2D([], [], linestyle="none", marker="o", markersize=7,
                              markerfacecolor="white", markeredgecolor="black",
                              label="value not analysed (irrational)"))
    if handles:
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.32),
                  ncol=min(3, len(handles)), fontsize=8, frameon=False)
    mechanism = (design.get("mechanism") or {}).get("name") or ""
    import textwrap
    ax.set_title("\n".join(textwrap.wrap(f"{printable(mechanism)}: design of "
                                         f"{printable(name)}", 90)), fontsize=9)
    fig.tight_layout()
    return fig


def _rectangle(left: float, right: float, colour: str, hatched: bool):
    from matplotlib.patches import Rectangle
    return Rectangle((left, 0.35), right - left, 0.2, facecolor=colour, edgecolor="none",
                     hatch="//" if hatched else None, zorder=2)


def design_figure(design: dict) -> str:
    """SVG of :func:`_design_fig`: the parameter line of an mmode design run."""
    return _svg(_design_fig(design))


# -- files --------------------------------------------------------------------------

def write_plots(report: dict, folder, projection=None) -> list[Path]:
    """Every figure as SVG and PNG into ``folder``: modes, transitions, linkage-k."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    figures = [("modes", _mode_fig(report, projection)), ("transitions", _transition_fig(report))]
    figures += [(f"linkage-{k}", fig) for k, (_, fig) in enumerate(_linkage_figs(report), 1)]
    written = []
    for stem, fig in figures:
        svg = folder / f"{stem}.svg"
        svg.write_text(_svg(fig), encoding="utf-8")
        png = folder / f"{stem}.png"
        fig.savefig(png, format="png", dpi=110)
        written += [svg, png]
    return written
