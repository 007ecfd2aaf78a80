"""What ``mmode design`` does (issue 25, one parameter): the exact special values of
the spec's range parameter, an analysis at each rational one and inside each interval,
the table and the tangential summary, or the JSON, Markdown or HTML of docs/design.md,
and with ``--plot FILE`` the picture of the parameter line as SVG."""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from mmode.commands.run import (_writing, at_the_boundary, batch_options, batch_runner,
                                keep_folder, say)
from mmode.errors import EXIT_INCOMPLETE, EXIT_OK


def run_design_command(spec, *, output_format="terminal", keep_scripts=None, specs_dir=None,
                       jobs=None, cache_dir=None, no_cache=False, quiet=False, timeout=300.0,
                       max_time=None, memory_limit=None, singular_path=None,
                       decomposition="auto", multiplicity="auto", scheduler=None,
                       cluster=None, retries=None, plot_file=None, out=None,
                       err=None) -> int:
    """What `mmode design` does; returns the exit status."""
    out = out or sys.stdout
    started = time.monotonic()

    def work():
        from mmode.batch.output import Progress
        from mmode.batch.run import exit_status
        from mmode.design.reading import load_design
        from mmode.design.run import as_json, run_design, table
        from mmode.singular import Launch, Runner, find_singular
        from mmode.stages.context import Options
        design_spec = load_design(spec)  # bad input is said before anything runs
        check_plot(plot_file)
        run = batch_runner(scheduler=scheduler, cluster=cluster, retries=retries, jobs=jobs,
                           cache_dir=cache_dir)
        options = batch_options(timeout=timeout, max_time=max_time, memory_limit=memory_limit,
                                decomposition=decomposition, multiplicity=multiplicity,
                                singular_path=singular_path, jobs=jobs, cache_dir=cache_dir,
                                no_cache=no_cache)
        keep_dir = keep_folder(keep_scripts, spec)
        singular = find_singular(singular_path)  # SingularNotFound: exit 3, said once
        runner = Runner.live(Launch(deadline=None if max_time is None else started + max_time))
        if keep_dir is not None:
            say(f"keeping the design step's scripts in {keep_dir}")
        engine = Options(singular=singular, timeout=timeout, keep_dir=keep_dir,
                         progress=None if quiet else say, runner=runner)
        if not quiet:
            say(f"design: the special values of {design_spec.parameter}")
        progress = _Progress(quiet, err)
        with tempfile.TemporaryDirectory(prefix="mmode-design-") as scratch:
            design = run_design(Path(spec), options, engine, Path(specs_dir or scratch),
                                progress, run=run, spec=design_spec)
        out.write(render(design, output_format, as_json, table))
        if plot_file is not None:
            write_plot_file(design, plot_file)
        status = exit_status(design.results) if design.results else EXIT_OK
        if status == EXIT_OK and design.not_computed:  # ok means all of it was done
            say(f"incomplete: {len(design.not_computed)} thing"
                f"{'s' if len(design.not_computed) > 1 else ''} not computed "
                "(see not_computed)")
            return EXIT_INCOMPLETE
        return status

    return at_the_boundary(_writing(work))


def render(design, output_format, as_json, table) -> str:
    if output_format == "json":
        return as_json(design)
    if output_format in ("markdown", "html"):
        from mmode.design import formats
        return getattr(formats, output_format)(design)
    return table(design)


def check_plot(plot_file) -> None:
    """--plot FILE is an SVG file and needs matplotlib: said before anything runs."""
    from mmode.errors import BadOption
    if plot_file is None:
        return
    if Path(plot_file).suffix.lower() != ".svg":
        raise BadOption(f"--plot {plot_file}: the picture is written as SVG: give a file "
                        "name ending in .svg")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        from mmode.errors import MissingDependency
        from mmode.report.figures import MATPLOTLIB_MISSING
        raise MissingDependency(f"--plot: {MATPLOTLIB_MISSING}") from None


def write_plot_file(design, plot_file) -> None:
    import warnings
    from mmode.design.formats import write_plot
    from mmode.errors import BadOption, MissingDependency
    try:
        with warnings.catch_warnings():  # matplotlib's, with the spec's characters in them
            warnings.simplefilter("ignore")
            write_plot(design, Path(plot_file))
    except OSError as e:
        raise BadOption(f"--plot {plot_file}: cannot write the file "
                        f"({e.strerror or e})") from None
    except MissingDependency:
        raise
    except Exception as e:  # noqa: BLE001 - a drawing bug costs the picture, not the report
        say(f"--plot {plot_file}: the picture could not be drawn ({type(e).__name__}: "
            f"{e}); please report this with the design's JSON")
        return
    say(f"wrote the picture of {design.spec.parameter}'s range to {plot_file}")


class _Progress:
    """One line on stderr per analysis as it ends (the batch's own Progress needs
    the count before the special values are known)."""

    def __init__(self, quiet, stream):
        self.quiet, self.stream = quiet, stream

    def __call__(self, result, done, total):
        if self.quiet:
            return
        from mmode.report.escaping import printable
        stream = self.stream or sys.stderr
        stream.write(printable(f"mmode: [{done}/{total}] {result.name}: {result.status} "
                               f"({result.seconds:.1f} s)") + "\n")
        stream.flush()
