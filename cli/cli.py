"""The command line: a thin click layer over mmode.analysis.

Errors become one line on stderr and an exit status here, and only here
(see mmode.errors for the table).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import click

from . import __version__
from .errors import EXIT_INTERNAL, EXIT_OK, EXIT_TIMEOUT, MmodeError, SpecError


def _version_message() -> str:
    return (f"mmode {__version__} (from {Path(__file__).parent}; "
            f"Python {sys.version.split()[0]})")


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "-V", "--version", message=_version_message())
def cli():
    """Motion modes, singularities and intersection multiplicities of mechanisms,
    computed exactly with Singular."""


@cli.command()
@click.argument("spec", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--format", "output_format", type=click.Choice(["terminal", "json", "markdown"]),
              default="terminal", show_default=True, help="Report format (on stdout).")
@click.option("--keep-scripts", type=click.Path(file_okay=False, path_type=Path),
              help="Write every generated Singular script and its raw output here.")
@click.option("--timeout", type=click.FloatRange(min=0.1), default=300.0, show_default=True,
              help="Time limit in seconds for each Singular run.")
@click.option("--singular", "singular_path", metavar="PATH",
              help="The Singular binary (default: $MMODE_SINGULAR, then Singular on PATH).")
@click.option("--decomposition",
              type=click.Choice(["auto", "minAssGTZ", "minAssChar", "minAssSplit"]),
              default="auto", show_default=True,
              help="Singular's algorithm for the minimal associated primes; auto runs "
                   "minAssChar and minAssGTZ side by side (minAssChar and minAssSplit, "
                   "a split on variables that enter linearly, where there are such) and "
                   "takes the first answer.")
@click.option("--multiplicity", type=click.Choice(["auto", "delta-adic", "modular"]),
              default="auto", show_default=True,
              help="How intersection multiplicities are computed: auto takes the fastest "
                   "exact route (parameter ideal or verified minimal reduction where the "
                   "product is Cohen-Macaulay, Rees' equality for transversal cones, else "
                   "the delta-adic standard basis, over a number field first modulo two "
                   "primes and then confirmed exactly within 60 s); delta-adic uses the "
                   "exact delta-adic route everywhere, modular that route modulo two "
                   "primes, then confirmed, everywhere (cross-checks).")
@click.option("--progress/--no-progress", default=None,
              help="Say on stderr which step runs and how long each took "
                   "[default: when stderr is a terminal].")
def analyze(spec, output_format, keep_scripts, timeout, singular_path, decomposition,
            multiplicity, progress):
    """Analyse the mechanism in SPEC (a YAML file): modes, singular points,
    tangent cones and intersection multiplicities.

    Exit status: 0 done, 1 internal error, 2 bad input, 3 Singular missing or
    failed, 4 time limit hit (the partial report is still written)."""
    if progress is None:
        progress = sys.stderr.isatty()
    sys.exit(run_analyze(spec, output_format=output_format, keep_scripts=keep_scripts,
                         timeout=timeout, singular_path=singular_path,
                         decomposition=decomposition, multiplicity=multiplicity,
                         progress=progress))


def _progress_line(text: str) -> None:
    click.echo(f"mmode: {text}", err=True)


def run_analyze(spec, *, output_format="terminal", keep_scripts=None, timeout=300.0,
                singular_path=None, decomposition="auto", out=None,
                multiplicity="auto", progress=False) -> int:
    """What `mmode analyze` does; returns the exit status."""
    out = out or sys.stdout
    warm = None
    try:
        from .singular import WarmStarts, cpu_count, find_singular
        singular = find_singular(singular_path)
        # Singular starts loading its libraries now, while the rest of mmode is imported.
        warm = singular.warm = WarmStarts(singular, cpu_count())
        warm.fill_in_background()

        from .analysis import Options, analyze as run
        from .report import OutputFormat
        from .spec import load_spec

        mechanism = load_spec(spec)
        options = Options(singular=singular, algorithm=decomposition,
                          timeout=timeout, keep_dir=keep_scripts, multiplicity=multiplicity,
                          progress=_progress_line if progress else None)
        report = run(mechanism, options)
        out.write(OutputFormat(output_format).formatter().format(report))
        if report.status == "timeout":
            click.echo(f"mmode: {report.message}", err=True)
            return EXIT_TIMEOUT
        return EXIT_OK
    except SpecError as e:
        for problem in e.problems:
            click.echo(f"mmode: {problem}", err=True)
        return e.exit_code
    except MmodeError as e:
        click.echo(f"mmode: {e.message()}", err=True)
        return e.exit_code
    except KeyboardInterrupt:
        click.echo("mmode: interrupted", err=True)
        return 130
    except Exception as e:  # a bug: say so, with where to look
        import traceback
        click.echo(f"mmode: internal error: {type(e).__name__}: {e}\n"
                   "Please report this with the spec and the output of "
                   "'mmode analyze --keep-scripts DIR'.", err=True)
        if "MMODE_DEBUG" in os.environ:
            traceback.print_exc()
        return EXIT_INTERNAL
    finally:
        if warm is not None:
            warm.close()


@cli.command()
def schema():
    """Print the JSON Schema of mechanism specs."""
    from .spec import schema_json
    click.echo(schema_json(), nl=False)


def main():
    cli(prog_name="mmode")
