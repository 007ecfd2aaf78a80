"""The command line: a thin click layer over the functions of mmode.commands.run,
which tests call directly (errors become messages there, at the boundary)."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from mmode.singular.limits import NO_LIMIT_SECONDS
from mmode.version import __version__
from mmode.commands.run import (at_the_boundary, run_analyze, run_batch_command, run_report,
                       run_sweep_command)

__all__ = ["at_the_boundary", "cli", "main", "run_analyze", "run_batch_command",
           "run_report", "run_sweep_command"]


def _version_message() -> str:
    return (f"mmode {__version__} (from {Path(__file__).parent}; "
            f"Python {sys.version.split()[0]})")


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "-V", "--version", message=_version_message())
def cli():
    """Motion modes, singularities and intersection multiplicities of mechanisms,
    computed exactly with Singular."""


# "No limit" is this many seconds (11.6 days) inside: every wait mmode asks of the OS
# (poll's milliseconds in a C int, setrlimit, Event.wait) takes it, where inf or 1e308
# overflowed; a longer limit is no limit in practice.
class Seconds(click.ParamType):
    """A time limit (mmode.singular.limits.time_limit): a finite number of seconds, at
    least 0.1, or inf/none for no limit (``unlimited`` stands for it); anything else
    (nan, negative, 1e400, text) is bad input."""

    name = "SECONDS"

    def __init__(self, unlimited: float | None):
        self.unlimited = unlimited

    def convert(self, value, param, ctx):
        from mmode.singular.limits import time_limit
        if value is None:
            return None
        try:
            return time_limit(value, self.unlimited)
        except ValueError as e:
            self.fail(f"{e}.", param, ctx)


def analysis_options(command):
    """The options every command that analyses takes (analyze, batch, check)."""
    options = [
        click.option("--timeout", type=Seconds(unlimited=NO_LIMIT_SECONDS), default=300.0,
                     show_default=True, help="Time limit in seconds for each Singular run; "
                                             "inf or none: no limit."),
        click.option("--max-time", type=Seconds(unlimited=None), default=None,
                     help="Time limit in seconds for the whole analysis of a spec, or inf or "
                          "none: no limit (the default; each run still has --timeout).  What "
                          "finished is reported, exit status 4."),
        click.option("--memory-limit", metavar="SIZE", default=None,
                     help="Address-space limit of each Singular process, e.g. 2G or 512M, "
                          "or 'none' [default: three quarters of the machine's memory, "
                          "shared by the processes that run at once]."),
        click.option("--singular", "singular_path", metavar="PATH",
                     help="The Singular binary (default: $MMODE_SINGULAR, then Singular on "
                          "PATH)."),
        click.option("--decomposition",
                     type=click.Choice(["auto", "minAssGTZ", "minAssChar", "minAssSplit"]),
                     default="auto", show_default=True,
                     help="Singular's algorithm for the minimal associated primes; auto races "
                          "minAssChar and minAssGTZ (minAssChar and minAssSplit, a split "
                          "on variables that enter linearly, where there are such), the "
                          "second joining after 0.25 s, and takes the first answer."),
        click.option("--multiplicity", type=click.Choice(["auto", "delta-adic", "modular"]),
                     default="auto", show_default=True,
                     help="How intersection multiplicities are computed: auto takes the "
                          "fastest exact route (parameter ideal or verified minimal "
                          "reduction where the product is Cohen-Macaulay, Rees' equality for "
                          "transversal cones, else the delta-adic standard basis, over a "
                          "number field first modulo two primes and then confirmed exactly "
                          "within 60 s); delta-adic uses the exact delta-adic route "
                          "everywhere, modular that route modulo two primes, then confirmed, "
                          "everywhere (cross-checks)."),
    ]
    for option in reversed(options):
        command = option(command)
    return command


REPORT_FORMATS = ["terminal", "json", "markdown", "html"]
WIDE_HELP = ("Terminal report: never wrap the generators [default: wrapped to the terminal, "
             "100 columns off one; colour on a terminal unless NO_COLOR is set].")


@cli.command()
@click.argument("spec", type=click.Path(dir_okay=False, allow_dash=True, path_type=Path))
@click.option("--format", "output_format", type=click.Choice(REPORT_FORMATS),
              default="terminal", show_default=True,
              help="Report format (on stdout); html is one self-contained file.")
@click.option("--wide", is_flag=True, help=WIDE_HELP)
@click.option("--keep-scripts", type=click.Path(file_okay=False, path_type=Path),
              help="Write every generated Singular script and its raw output into a "
                   "folder of this run's own under this one.")
@click.option("--plots", "plots_dir", type=click.Path(file_okay=False, path_type=Path),
              help="Also write the pictures (the modes' real points, the mode-transition "
                   "graph, the linkage) as SVG files into this folder.")
@click.option("--plot-axes", metavar="A,B",
              help="The two coordinates of the modes' plot: variables, or joint angles "
                   "theta1, theta_crank, ... [default: the spec's drawing axes, else the "
                   "first two angles, else the first two variables].")
@click.option("--samples", is_flag=True,
              help="Sample the modes' real points for the pictures even without html or "
                   "--plots, so that 'mmode report' can draw them later (0.3-3 s more).")
@analysis_options
@click.option("--cores", type=click.IntRange(min=1), default=None, metavar="N",
              help="Singular processes at once [default: $MMODE_CORES, else the cores this "
                   "process may use]. It changes how fast, never what is reported.")
@click.option("--progress/--no-progress", default=None,
              help="Say on stderr which step runs and how long each took "
                   "[default: when stderr is a terminal].")
def analyze(spec, output_format, wide, keep_scripts, plots_dir, plot_axes, samples, timeout,
            max_time, memory_limit, singular_path, decomposition, multiplicity, cores, progress):
    """Analyse the mechanism in SPEC (a YAML file, or - for standard input): modes,
    singular points, tangent cones and intersection multiplicities.

    Exit status: 0 done, 1 internal error, 2 bad input, 3 Singular missing or
    a run failed (the report of what finished before it is still written),
    4 a time or memory limit hit (the partial report is still written),
    128+N killed by signal N (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP)."""
    if progress is None:
        progress = sys.stderr.isatty()
    sys.exit(run_analyze(spec, output_format=output_format, keep_scripts=keep_scripts,
                         timeout=timeout, max_time=max_time, memory_limit=memory_limit,
                         singular_path=singular_path, decomposition=decomposition,
                         multiplicity=multiplicity, progress=progress, wide=wide,
                         plots_dir=plots_dir, samples=samples, plot_axes=plot_axes,
                         cores=cores))


@cli.command()
@click.argument("result", type=click.Path(dir_okay=False, allow_dash=True, path_type=Path))
@click.option("--format", "output_format", type=click.Choice(REPORT_FORMATS),
              default="terminal", show_default=True, help="Report format (on stdout).")
@click.option("--wide", is_flag=True, help=WIDE_HELP)
@click.option("--scripts", "scripts_dir", type=click.Path(file_okay=False, exists=True,
                                                          path_type=Path),
              help="A run folder kept by --keep-scripts: its scripts go into the HTML report.")
@click.option("--plots", "plots_dir", type=click.Path(file_okay=False, path_type=Path),
              help="Also write the figures (modes, transition graph, linkages) as SVG "
                   "files into this folder.")
@click.option("--plot-axes", metavar="A,B",
              help="The two coordinates of the modes' plot (see analyze --plot-axes).")
def report(result, output_format, wide, scripts_dir, plots_dir, plot_axes):
    """Show a finished analysis again, from its JSON report (RESULT.json, or - for
    standard input), in any format: no Singular runs.

    Exit status: 0 done, 2 the file is not an mmode JSON report, 1 internal error."""
    sys.exit(run_report(result, output_format=output_format, wide=wide,
                        scripts_dir=scripts_dir, plots_dir=plots_dir, plot_axes=plot_axes))


def _batch_command(check: bool):
    def command(specs, jobs, out_dir, cache_dir, no_cache, output_format, junit, quiet,
                scheduler, cluster, retries, timeout, max_time, memory_limit, singular_path,
                decomposition, multiplicity):
        sys.exit(run_batch_command(
            specs, check=check, jobs=jobs, out_dir=out_dir, cache_dir=cache_dir,
            no_cache=no_cache, output_format=output_format, junit=junit, quiet=quiet,
            scheduler=scheduler, cluster=cluster, retries=retries,
            timeout=timeout, max_time=max_time, memory_limit=memory_limit,
            singular_path=singular_path, decomposition=decomposition,
            multiplicity=multiplicity))

    command = analysis_options(command)
    for option in reversed([
        click.argument("specs", nargs=-1, required=True,
                       type=click.Path(exists=True, path_type=Path)),
        click.option("--jobs", "-j", type=click.IntRange(min=1), default=None,
                     help="Specs analysed at once [default: the cores]; each gets its "
                          "share of the cores and of the memory."),
        click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
                     help="Write each spec's JSON report (the analyze schema) here, as "
                          "<spec stem>.json, atomically."),
        click.option("--cache-dir", type=click.Path(file_okay=False, path_type=Path),
                     help="Where finished analyses are kept [default: "
                          "$XDG_CACHE_HOME/mmode, else ~/.cache/mmode]."),
        click.option("--no-cache", is_flag=True, help="Neither read nor write the cache."),
        click.option("--format", "output_format", type=click.Choice(["table", "json"]),
                     default="table", show_default=True, help="The summary on stdout."),
        click.option("--junit", type=click.Path(dir_okay=False, path_type=Path),
                     help="Write JUnit XML here: one test case per spec."),
        click.option("--quiet", "-q", is_flag=True, help="No progress on stderr."),
    ]):
        command = option(command)
    return dask_options(command)


def dask_options(command):
    """Where the specs of batch, check and sweep run: here, or on a Dask cluster."""
    for option in reversed([
        click.option("--scheduler", metavar="tcp://HOST:PORT",
                     help="Run each spec as a task on the Dask cluster of this scheduler; "
                          "its workers need mmode, Singular, and the specs, the cache and "
                          "--out at the same paths (see the README)."),
        click.option("--cluster", type=click.Choice(["local"]),
                     help="local: run the specs on a Dask cluster started here, of --jobs "
                          "worker processes."),
        click.option("--retries", type=click.IntRange(min=0), default=None,
                     help="On a Dask cluster: how many more times a spec's task runs when "
                          "its worker dies or the task fails (an analysis that fails is "
                          "reported, not rerun) [default: 2].  With --scheduler, how "
                          "many deaths a task survives is the scheduler's own setting "
                          "(distributed.scheduler.allowed-failures)."),
    ]):
        command = option(command)
    return command


def batch_check_doc(check: bool) -> str:
    what = ("Analyse every spec and compare it with its expected: block: each key is "
            "compared and each difference printed (key, expected, got)." if check else
            "Analyse every spec (files, or the *.yaml files under folders), several at once.")
    return (what + "  A spec that fails or hits a limit is reported while the others go "
            "on; finished analyses are cached, so a rerun (also after a kill) recomputes "
            "only what changed or had not finished.\n\nExit status: 0 all ok, "
            + ("5 an expectation differs, " if check else "")
            + "else the most severe of the specs' (1 internal error, 3 Singular failed, "
            "2 bad input, 4 a limit hit), 128+N killed by signal N.")


def _register_batch_commands():
    for name, check in (("batch", False), ("check", True)):
        command = _batch_command(check)
        command.__doc__ = batch_check_doc(check)
        cli.command(name=name, help=command.__doc__)(command)


_register_batch_commands()


@cli.command()
@click.argument("spec", type=click.Path(dir_okay=False, exists=True, path_type=Path))
@click.option("--plot", "plot_file", type=click.Path(dir_okay=False, path_type=Path),
              help="Draw modes, singular points and tangential meetings against the "
                   "first swept parameter into this PNG or SVG file.")
@click.option("--specs-dir", type=click.Path(file_okay=False, path_type=Path),
              help="Keep the spec of each combination here [default: a temporary folder].")
@click.option("--jobs", "-j", type=click.IntRange(min=1), default=None,
              help="Combinations analysed at once [default: the cores].")
@click.option("--cache-dir", type=click.Path(file_okay=False, path_type=Path),
              help="Where finished analyses are kept [default: $XDG_CACHE_HOME/mmode].")
@click.option("--no-cache", is_flag=True, help="Neither read nor write the cache.")
@click.option("--format", "output_format", type=click.Choice(["table", "json"]),
              default="table", show_default=True, help="The table on stdout.")
@click.option("--quiet", "-q", is_flag=True, help="No progress on stderr.")
@analysis_options
@dask_options
def sweep(spec, plot_file, specs_dir, jobs, cache_dir, no_cache, output_format, quiet,
          timeout, max_time, memory_limit, singular_path, decomposition, multiplicity,
          scheduler, cluster, retries):
    """Analyse SPEC at every combination of its swept parameters (lists, [1/2, 1, 2],
    or exact ranges, {from: 1/2, to: 2, step: 1/4}) and show how the modes, their DOF,
    the singular points and the multiplicities change; the special values, where the
    c-space differs from the one at most values, are marked.

    Exit status as for batch."""
    sys.exit(run_sweep_command(
        spec, plot_file=plot_file, specs_dir=specs_dir, jobs=jobs, cache_dir=cache_dir,
        no_cache=no_cache, output_format=output_format, quiet=quiet, timeout=timeout,
        max_time=max_time, memory_limit=memory_limit, singular_path=singular_path,
        decomposition=decomposition, multiplicity=multiplicity, scheduler=scheduler,
        cluster=cluster, retries=retries))


@cli.command()
def schema():
    """Print the JSON Schema of mechanism specs."""
    from mmode.spec.reader import schema_json
    click.echo(schema_json(), nl=False)


@cli.command()
@click.argument("spec", type=click.Path(dir_okay=False, exists=True, path_type=Path))
@click.option("--format", "output_format",
              type=click.Choice(["terminal", "json", "markdown", "html"]),
              default="terminal", show_default=True,
              help="The report on stdout (HTML: one page with the picture of the range).")
@click.option("--plot", "plot_file", type=click.Path(dir_okay=False, path_type=Path),
              help="Draw the parameter's range (the special values marked, the intervals "
                   "coloured by their type) into this SVG file.")
@click.option("--keep-scripts", type=click.Path(file_okay=False, path_type=Path),
              help="Write the design step's Singular script and its output into a folder "
                   "of this run's own under this one.")
@click.option("--specs-dir", type=click.Path(file_okay=False, path_type=Path),
              help="Keep the spec of each value analysed here [default: a temporary folder].")
@click.option("--jobs", "-j", type=click.IntRange(min=1), default=None,
              help="Values analysed at once [default: the cores].")
@click.option("--cache-dir", type=click.Path(file_okay=False, path_type=Path),
              help="Where finished analyses are kept [default: $XDG_CACHE_HOME/mmode].")
@click.option("--no-cache", is_flag=True, help="Neither read nor write the cache.")
@click.option("--quiet", "-q", is_flag=True, help="No progress on stderr.")
@analysis_options
@dask_options
def design(spec, output_format, plot_file, keep_scripts, specs_dir, jobs, cache_dir, no_cache,
           quiet, timeout, max_time, memory_limit, singular_path, decomposition, multiplicity,
           scheduler, cluster, retries):
    """The exact values of SPEC's parameter, given as an open range {from: A, to: B},
    where the c-space changes (a singular fibre, a meeting of modes that changes, the
    generic modes not specialising), an analysis at each rational one and at a rational
    inside each interval between them, and where two modes meet tangentially.  One
    parameter for now (see docs/design.md).

    Exit status as for batch; 2 for bad input."""
    from mmode.commands.design import run_design_command
    sys.exit(run_design_command(
        spec, output_format=output_format, keep_scripts=keep_scripts, specs_dir=specs_dir,
        jobs=jobs, cache_dir=cache_dir, no_cache=no_cache, quiet=quiet, timeout=timeout,
        max_time=max_time, memory_limit=memory_limit, singular_path=singular_path,
        decomposition=decomposition, multiplicity=multiplicity, scheduler=scheduler,
        cluster=cluster, retries=retries, plot_file=plot_file))


def main():
    """Click without its own handling of Ctrl-C (it says 'Aborted!' and exits 1):
    an interrupt between our boundaries reaches mmode.entry, which exits 130."""
    try:
        cli.main(prog_name="mmode", standalone_mode=False)
    except click.exceptions.Abort:
        raise KeyboardInterrupt from None
    except click.ClickException as e:
        e.show()
        sys.exit(e.exit_code)
