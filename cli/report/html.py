"""The HTML report: one self-contained file (styles inline, pictures as data: URIs, no
script, no external resource), readable offline.

It has its own Jinja environment, autoescaped (not the Singular-script environment of
:mod:`mmode.singular.render`, which must not escape).  ``report.html.j2`` expects:

``report``
    the report's JSON dict (:meth:`Report.to_json`): every number and word it shows
    that is not listed below comes from there;
``summary``: list[str], the analysis in sentences (:func:`mmode.report.wording.summary`);
``glossary``: str;
``angle_names``: list[str], the joint angles' names (empty without ``angles``);
``held``: list[str], per mode what it keeps fixed ('' if nothing read off);
``points``: list of {``point``: the JSON point, ``angles``: list[str] (degrees, or
    empty at a complex point), ``mobility``: str | None (the instantaneous DOF beside
    the modes' DOF, :func:`mmode.report.text.mobility_words`), ``components``: list of {``component``, ``words``: str,
    real or complex}};
``mobility_label``: str, what the mobility line at each point says it is;
``figures``: {``modes``: data URI | None, ``graph``: data URI | None,
    ``linkages``: list of (label, data URI), ``note``: str | None (why none)};
``scripts``: list of {``name``, ``text``, ``output``}, and ``scripts_hint``: str (how
    to get them when there are none).

Text from the spec (name, source, description) and Singular's path pass the ``text``
filter (control and bidi characters shown escaped, as on the terminal) before Jinja
escapes them.
"""

from __future__ import annotations

import base64
import contextlib
from dataclasses import asdict
from functools import lru_cache
from pathlib import Path

import jinja2

from mmode.report.derived import angle_name, joint_angles
from mmode.report.escaping import printable
from mmode.report.interface import Formatter
from mmode.model.report import Report
from mmode.report.document import to_json
from mmode.report.text import MOBILITY_LABEL, mobility_words
from mmode.report.wording import GLOSSARY, _real_lines_words, carried_words, held_constant, summary

SCRIPTS_HINT = ("The JSON report does not keep the Singular scripts: run `mmode analyze "
                "SPEC --keep-scripts DIR --format html`, or `mmode report RESULT.json "
                "--scripts DIR/<run folder>` with a folder kept by an earlier run.")
MAX_SCRIPT_CHARS = 400_000  # a kept script past this is cut in the page (never on disk)


def register_filters(env: jinja2.Environment) -> None:
    """All filters of the HTML environment, in one place."""
    env.filters["text"] = lambda s: printable(str(s), multiline=True)
    env.filters["gens"] = lambda polys: ", ".join(polys) if polys else "0 (the whole space)"
    env.filters["yesno"] = lambda v: {True: "yes", False: "no"}.get(v, "?")
    env.filters["modes"] = lambda ids: ", ".join(f"V{m}" for m in ids)


@lru_cache(maxsize=None)
def html_environment() -> jinja2.Environment:
    from mmode.resources import report_templates
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(report_templates()),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    register_filters(env)
    return env


def svg_data_uri(svg: str) -> str:
    """An SVG as an <img> source: shown, never run (no script of an SVG in an img runs)."""
    return "data:image/svg+xml;base64," + base64.b64encode(svg.encode("utf-8")).decode("ascii")


def _why_no_figures(e: ImportError) -> str:
    return ("this mmode has no figures module" if e.name == "mmode.report.figures" else
            f"{e} (the pictures need matplotlib: pip install matplotlib)")


def draw_figures(data: dict) -> dict:
    """The SVG figures of :mod:`mmode.report.figures` (another module; absent: none drawn)."""
    try:
        from mmode.report.figures import linkage_figures, mode_figure, transition_graph_figure
    except ImportError as e:
        return {"modes": None, "graph": None, "linkages": [],
                "note": f"no figures: {_why_no_figures(e)}"}
    from mmode.errors import MissingDependency
    try:
        with _quiet_matplotlib():
            return {"modes": mode_figure(data), "graph": transition_graph_figure(data),
                    "linkages": list(linkage_figures(data)), "note": None}
    except MissingDependency as e:  # an installation to complete, not a bug to report
        return {"modes": None, "graph": None, "linkages": [], "note": f"no figures: {e}"}
    except Exception as e:  # a drawing bug must not cost the analysis it would show
        return {"modes": None, "graph": None, "linkages": [],
                "note": f"the figures could not be drawn ({type(e).__name__}: {e}); "
                        "please report this with the JSON report"}


@contextlib.contextmanager
def _quiet_matplotlib():
    """matplotlib's warnings (a glyph missing for a character of a name, a layout that
    does not fit) went to stderr with the report's own characters, controls included:
    a picture's imperfection is not the user's business, and stderr is mmode's."""
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        yield


def write_plots(data: dict, folder: Path) -> tuple[list[Path], str | None]:
    """The figures as SVG and PNG files in ``folder`` (mmode.report.figures.write_plots): the
    paths written, and why there are none where there are none."""
    try:
        from mmode.report.figures import write_plots as write
    except ImportError as e:
        return [], _why_no_figures(e)
    try:
        with _quiet_matplotlib():
            written = write(data, folder)
    except OSError:
        raise  # the folder: bad input, said by the CLI
    except Exception as e:  # noqa: BLE001 - a picture is never worth the report
        return [], f"the figures could not be drawn ({type(e).__name__}: {e})"
    return written, None if written else "nothing to draw"


def kept_scripts(folder: Path | None) -> list[dict]:
    """The scripts (``NN-step.sing``) of a --keep-scripts run folder, with their output."""
    if folder is None:
        return []
    out = []
    for script in sorted(Path(folder).glob("*.sing")):
        output = script.with_suffix(".out")
        out.append({"name": script.name, "text": _read(script),
                    "output": _read(output) if output.exists() else ""})
    return out


def _read(path: Path) -> str:
    text = path.read_text(encoding="utf-8", errors="replace")
    if len(text) > MAX_SCRIPT_CHARS:
        text = text[:MAX_SCRIPT_CHARS] + f"\n... (cut here; the whole file is {path})"
    return text


def design_page(design: dict, context: dict) -> str:
    """The HTML report of ``mmode design`` (templates/report/design.html.j2): ``design``
    its JSON (docs/design.md), ``context`` what the design layer words from it:
    ``parameter`` (the name), ``range`` (text), ``generic`` (the generic modes, text),
    ``values`` (list of {``text``, ``polynomial``, ``interval``, ``numeric``}: the
    special values, their minimal polynomial where irrational), ``rows`` (list of
    {``kind``: value or interval, ``label``, ``sample``, ``modes``, ``dof``,
    ``singular_points``, ``real_motions``, ``meetings``, ``status``,
    ``what_changes``}), ``tangential`` (the one line), ``notes`` (list[str]).  The
    picture of the parameter line (:func:`mmode.report.figures.design_figure`) is
    drawn here; without matplotlib the page says why there is none."""
    figure, note = None, None
    try:
        from mmode.report.figures import design_figure
        with _quiet_matplotlib():
            figure = svg_data_uri(design_figure(design))
    except ImportError as e:
        note = f"no picture: {_why_no_figures(e)}"
    except Exception as e:  # noqa: BLE001 - MissingDependency, or a drawing bug
        from mmode.errors import MissingDependency
        note = (f"no picture: {e}" if isinstance(e, MissingDependency) else
                f"the picture could not be drawn ({type(e).__name__}: {e}); please report "
                "this with the JSON of mmode design")
    return html_environment().get_template("design.html.j2").render(
        design=design, figure=figure, figure_note=note, **context)


class HtmlFormatter(Formatter):
    """The HTML report; ``scripts_dir`` is a --keep-scripts run folder to include."""

    def __init__(self, scripts_dir: Path | None = None):
        self.scripts_dir = scripts_dir

    def format(self, report: Report) -> str:
        data = to_json(report)
        figures = draw_figures(data)
        figures = dict(figures,
                       modes=figures["modes"] and svg_data_uri(figures["modes"]),
                       graph=figures["graph"] and svg_data_uri(figures["graph"]),
                       linkages=[(label, svg_data_uri(svg)) for label, svg in figures["linkages"]])
        points = []
        for p, point in zip(report.singular_points, data["singular_points"]):
            angles = joint_angles(report, p)
            comps = [c for c in (p.tangent_cone.components if p.tangent_cone else [])
                     if not c.embedded]
            points.append({
                "point": point,
                "angles": ["%.4g°" % a["degrees"] for a in angles] if p.real else [],
                "carried": carried_words(point["carried_from"]) if point.get("carried_from")
                else None,
                "mobility": mobility_words(report, p),
                "components": [{"component": asdict(c),
                                "words": _cone_words(c, report.variables, p)} for c in comps]})
        return html_environment().get_template("report.html.j2").render(
            report=data, summary=summary(report), glossary=GLOSSARY,
            angle_names=[angle_name(pair) for pair in report.angles], points=points,
            mobility_label=MOBILITY_LABEL,
            held=[held_constant(report, m) for m in report.modes],
            figures=figures, scripts=kept_scripts(self.scripts_dir),
            scripts_hint=SCRIPTS_HINT)


def _cone_words(component, variables, point) -> str:
    words = _real_lines_words(component, variables, point).lstrip(", ")
    if component.dimension == 1 and component.degree:
        lines = f"{component.degree} line{'s' if component.degree > 1 else ''} over C"
        return f"{lines}, {words}" if words else f"{lines}; real or complex: not determined"
    if component.degree == 1:
        return f"linear, {words}" if words else "linear; real or complex: not determined"
    return words or "real or complex: not determined"
