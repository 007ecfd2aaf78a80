"""The Jinja environment for Singular scripts.

Templates are code: they receive only text that mmode generated itself
(polynomials re-emitted by :func:`mmode.algebra.polynomials.to_singular`, generated
names, integers).  The context each script template expects (declared as TypedDicts in
template_contexts.py and checked by render_script):

``decompose.sing.j2`` (includes ``_split.sing.j2`` for ``minAssSplit``)
    names: list[str] (ring variables), equations: list[str], algorithm: str,
    sub_algorithm: str (for singular loci, intersections, split pieces),
    split: {variables: list[str], rows: list[int]} | None, slocus: str (optional: the
    singular-locus route, "auto" where not given; the tests force each route)
``points.sing.j2``
    names, primes: list[list[str]] (zero-dimensional primes),
    sections: list[{prime, dimension: int, values: list[list[int]] (the small values tried
    for the section's coordinate planes, in order), tries: list[hyperplanes] (the random
    fallback)}] (positive-dimensional singular parts), modes: list[list[str]] and
    others: list[list[str]] (primes a section's point must lie on exactly as the part does:
    the modes, then the other parts and the zero-dimensional primes), other_parts:
    list[int] (each of others' part number, 0 for a zero-dimensional prime),
    mode_sections: list[{prime, hyperplanes, singular: list[list[str]]}] (real motion),
    candidates: list[str] (linear forms tried as primitive elements), small_forms:
    list[str] (optional: the small forms among which the one of the smallest field is
    taken, see points.candidates)
``realpoints.sing.j2``
    names, modes: list[{prime, singular: list[list[str]], centre: list[str]}],
    candidates
``local.sing.j2`` (includes ``_localgens.sing.j2``; one proc, mmodeAtPoint, for every
point and a loop in Singular over the pairs; results of the k-th point printed as
``p<k>.*``)
    names, modes: list[list[str]] (reduced Groebner bases), mode_dims: list[int],
    radical: list[str], equations: list[str] (the input equations), input_radical: bool
    (they generate the radical), pairs: list[tuple[int, int]] (the pairs to compute,
    where both modes pass through the point), form: the formulation
    of the local steps, {names: list[str] (the local rings' variables, in order),
    indices: list[int] (their places in names), kept: list[bool] (per variable),
    substituted: list[int] (places of the variables given as functions of the others),
    images: list[str] (each variable's image under that substitution), simple: bool
    (few generators, else the Groebner bases), lazard: bool (local standard bases by
    Lazard's method, else Mora's), label, route, place, and where they were made once
    for the analysis (the stage ``local.few_generators``) gens: {radical: list[str],
    modes: list[list[str]]} (the few generators, substituted, in names)} (see
    ``formulations.formulations``), emit_gens: bool (optional: print RADS and RMS<k> as
    ``gens.radical``, ``gens.mode.<k>``; the run that makes gens, with no points),
    points: list of, for each point (passed to mmodeAtPoint as arguments):
    {minpoly: str | None (in the parameter ``a``), coordinates: list[str],
    force_delta_adic: bool, defer_delta_adic: bool (leave it to a later run),
    modular: list[{prime: int, coordinates: list[str]}] (the delta-adic route modulo
    these primes instead of over the point's field), pairs_only: bool (skip the point's
    own tangent cone), section: list[(name, value)] (a generic point of a part: the
    analysis is within the coordinate planes name = value), codim: int (their number: the
    modes' dimensions drop by it), formulation (the same for every point of a run)}.
    The minimal reductions' random coefficients are drawn in Singular, seeded per point.
``orbits.sing.j2`` (the sign changes of rotation groups, cli/rotations.py)
    names, modes: list[list[str]] (the modes' primes), parts: list[list[str]] (the
    positive-dimensional singular-set parts), orbits: list[list[str]] (the
    zero-dimensional primes), signs: list[list[int]] (per rotation group,
    the 1-based places of its variables)
``sample.sing.j2`` (real points of the modes for the pictures, cli/sampling.py)
    names, modes: list[{prime, probes}], sections: list[(mode index, section index,
    planes)], candidates
``mobility.sing.j2`` (the instantaneous DOF at the singular points, cli/stages/mobility.py)
    names, equations: list[str] (the spec's), radical: list[str] (the radical's
    generators; empty where they are not asked), points: list[{minpoly: str | None,
    coordinates: list[str]}] (each orbit's, in the parameter ``a``)
Every template also gets step: str, mmode_version: str and rerun: str (the command that
re-runs the kept script by hand; ``_base.sing.j2``), and the global prelude (the lines
every script begins with, :data:`mmode.singular.PRELUDE`: warm starts feed them early).
"""

from __future__ import annotations

import os
from functools import lru_cache

import jinja2

from mmode.version import __version__
from mmode.singular.dialect import PRELUDE
from mmode.singular.template_contexts import check_context

def _ideal(polys) -> str:
    text = ", ".join(polys)
    return text if text else "0"


def register_filters(env: jinja2.Environment) -> None:
    """All filters of the script environment, in one place."""
    env.filters["ideal"] = _ideal


def _bytecode_cache():
    """Compiled templates kept between runs (compiling costs about 0.1 s a run)."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    folder = os.path.join(base, "mmode", f"jinja-{__version__}")
    try:
        os.makedirs(folder, exist_ok=True)
        if not os.access(folder, os.W_OK):
            return None
    except OSError:
        return None  # a read-only home (containers): compile every time
    return jinja2.FileSystemBytecodeCache(folder)


def _templates_folder() -> str:
    from mmode.resources import singular_templates
    return singular_templates()


@lru_cache(maxsize=None)
def script_environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(_templates_folder()),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
        bytecode_cache=_bytecode_cache(),
    )
    register_filters(env)
    env.globals["prelude"] = PRELUDE
    return env


def render_script(template: str, **context) -> str:
    """A script from its template; ``rerun`` defaults to the plain command."""
    context.setdefault("rerun", f"Singular --no-shell --no-rc {context.get('step', 'script')}.sing")
    check_context(template, context)  # the declared context (template_contexts.py)
    return script_environment().get_template(template).render(**context)
