"""What each command does, as functions that tests call directly; :mod:`mmode.cli`
is the click layer over them.  Errors become one line on stderr and an exit status
here, in :func:`at_the_boundary`, and only here (see mmode.errors for the table)."""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path

import click

from mmode.errors import (EXIT_INTERNAL, EXIT_OK, EXIT_SINGULAR, BadOption,
                     MmodeError, SingularNotFound, SpecError)

MAX_REPORT_BYTES = 64 << 20
_SIZE = re.compile(r"(?i)^\s*(\d+(?:\.\d+)?)\s*([kmgt]?)i?b?\s*$")


def run_report(result, *, output_format="terminal", wide=False, scripts_dir=None,
               plots_dir=None, out=None, plot_axes=None) -> int:
    """What `mmode report` does; returns the exit status."""
    import json
    from mmode.report.formats import OutputFormat
    from mmode.report.document import from_json, to_json
    out = out or sys.stdout

    def work():
        name = "<stdin>" if str(result) == "-" else str(result)
        try:
            raw = (sys.stdin.buffer.read(MAX_REPORT_BYTES + 1) if name == "<stdin>"
                   else _read_regular_file(Path(result), MAX_REPORT_BYTES + 1, name))
            if len(raw) > MAX_REPORT_BYTES:
                raise BadOption(f"{name}: larger than {MAX_REPORT_BYTES >> 20} MiB: no "
                                "report mmode writes is that large")
            data = json.loads(raw.decode("utf-8"), parse_constant=_no_constant)
        except OSError as e:
            raise BadOption(f"{name}: cannot read it: {e.strerror}") from None
        except (UnicodeDecodeError, ValueError) as e:
            raise BadOption(f"{name}: not JSON ({e})") from None
        except RecursionError:
            raise BadOption(f"{name}: not a report: nested too deeply") from None
        if plot_axes:
            data = choose_plot_axes(data, plot_axes)
        try:
            loaded = from_json(data, name)
        except (KeyError, TypeError, ValueError, AttributeError, IndexError,
                RecursionError) as e:  # a shape from_json's checks let by (modes: 3)
            raise BadOption(f"{name}: not a complete mmode analysis report "
                            f"({type(e).__name__}: {e})") from None
        try:
            text = OutputFormat(output_format).formatter(out, wide, scripts_dir).format(loaded)
        except Exception as e:  # noqa: BLE001 - a crafted report that from_json let by
            raise BadOption(f"{name}: not a report mmode can show ({type(e).__name__}: "
                            f"{e})") from None
        out.write(text)
        if plots_dir is not None:
            _write_plots(to_json(loaded), plots_dir)
        return EXIT_OK

    return at_the_boundary(_writing(work))


def _read_regular_file(path: Path, limit: int, name: str) -> bytes:
    """At most ``limit`` bytes of a regular file, opened without blocking (a FIFO would
    wait for a writer for ever) and checked before it is read."""
    import stat
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise BadOption(f"{name}: not a regular file (a report is one)")
        os.set_blocking(fd, True)
        from mmode.batch.cache import read_at_most
        return read_at_most(fd, limit)
    finally:
        os.close(fd)


def _no_constant(name: str):
    raise ValueError(f"{name} is no number a report holds")


def choose_plot_axes(data: dict, plot_axes: str) -> dict:
    """data with its plot's coordinates set to plot_axes ("A,B"), kept in the report as
    mechanism.drawing.axes; BadOption for names that are no coordinate."""
    from mmode.report.figures import plot_axes as axes_of
    names = [n.strip() for n in plot_axes.split(",")]
    try:
        axes_of(data, names)
    except BadOption as e:
        raise BadOption(f"--plot-axes: {e}") from None
    mechanism = dict(data.get("mechanism") or {})
    mechanism["drawing"] = dict(mechanism.get("drawing") or {}, axes=names)
    return dict(data, mechanism=mechanism)


def _write_plots(data: dict, plots_dir) -> None:
    """--plots DIR of analyze and report: the figures as SVG files, said on stderr."""
    from mmode.report.html import write_plots
    try:
        written, why_none = write_plots(data, Path(plots_dir))
    except OSError as e:  # after the report: the figures are never worth it (a full disk)
        say(f"warning: --plots: cannot write {e.filename or plots_dir}: {e.strerror or e} "
            "(the report is written)")
        return
    say(f"{len(written)} figure{'s' if len(written) != 1 else ''} written to "
        f"{plots_dir}" if written else f"--plots: {why_none}")


def make_plots_folder(plots_dir) -> None:
    """--plots DIR made before the analysis: a folder that cannot be is bad input then,
    not after minutes of work."""
    if plots_dir is None:
        return
    try:
        Path(plots_dir).mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise BadOption(f"--plots {plots_dir}: cannot create the folder "
                        f"({e.strerror or e})") from None


def say(text: str) -> None:
    """One line on stderr; text from a spec (a key, a path) is escaped there too."""
    from mmode.report.escaping import printable
    click.echo(f"mmode: {printable(str(text))}", err=True)


def _interruption_behind(error: BaseException):
    """The Ctrl-C or termination signal an exception was raised in answer to, if any
    (a class being created when the signal came turns it into a RuntimeError)."""
    from mmode.singular import children as processes
    seen = set()
    while error is not None and id(error) not in seen:
        seen.add(id(error))
        if isinstance(error, (KeyboardInterrupt, processes.Terminated)):
            return error
        error = error.__cause__ or error.__context__
    return None


def at_the_boundary(work) -> int:
    """Run work() and turn what it raises into one line on stderr and an exit status:
    the one place errors become messages (see mmode.errors for the table)."""
    from mmode.singular import children as processes
    try:
        with processes.termination_handlers():
            return work()
    except SpecError as e:
        for problem in e.problems:
            say(problem)
        return e.exit_code
    except MmodeError as e:
        say(e.message())
        return e.exit_code
    except KeyboardInterrupt:
        say("interrupted")
        return 130
    except processes.Terminated as e:
        say(f"terminated by {e}")
        return 128 + e.signum
    except BrokenPipeError:  # `mmode ... | head`: the reader has gone, nothing to say
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # Python's flush at exit must not fail
        return 128 + 13  # as if killed by SIGPIPE, like any filter
    except Exception as e:  # a bug: say so, with where to look
        stopped = _interruption_behind(e)
        if stopped is not None:  # Python 3.11 wraps one raised inside __set_name__
            say("interrupted" if isinstance(stopped, KeyboardInterrupt)
                else f"terminated by {stopped}")
            return 130 if isinstance(stopped, KeyboardInterrupt) else 128 + stopped.signum
        import traceback
        from mmode.report.escaping import printable
        click.echo(f"mmode: internal error: {type(e).__name__}: {printable(str(e))}\n"
                   "Please report this with the spec and the output of "
                   "'mmode analyze --keep-scripts DIR'.", err=True)
        if "MMODE_DEBUG" in os.environ:
            traceback.print_exc()
        return EXIT_INTERNAL
    finally:
        processes.kill_all()  # whatever happened, no Singular outlives the command


def run_analyze(spec, *, output_format="terminal", keep_scripts=None, timeout=300.0,
                singular_path=None, decomposition="auto", out=None,
                multiplicity="auto", progress=False, max_time=None, memory_limit=None,
                wide=False, plots_dir=None, samples=False, plot_axes=None,
                cores=None) -> int:
    """What `mmode analyze` does; returns the exit status."""
    out = out or sys.stdout
    started = time.monotonic()
    return at_the_boundary(_writing(lambda: _analyze(
        spec, out, started, output_format=output_format, keep_scripts=keep_scripts,
        timeout=timeout, singular_path=singular_path, decomposition=decomposition,
        multiplicity=multiplicity, progress=progress, max_time=max_time,
        memory_limit=memory_limit, wide=wide, plots_dir=plots_dir, samples=samples,
        plot_axes=plot_axes, cores=cores)))


def _analyze(spec, out, started, *, output_format, keep_scripts, timeout, singular_path,
             decomposition, multiplicity, progress, max_time, memory_limit, wide, plots_dir,
             samples, plot_axes, cores) -> int:
    from mmode.singular import LIVE, Launch, Runner, WarmStarts, cpu_count, find_singular
    cores = cpu_count(cores)  # resolved once, here: the stages read Options.cores
    limit = parse_memory_limit(memory_limit, cores)
    warm, runner = None, LIVE
    try:
        try:
            singular = find_singular(singular_path)
        except SingularNotFound as e:
            singular, missing = None, e  # a bad spec is said first (exit 2)
        else:
            missing = None
            # Singular starts loading its libraries now, while the rest of mmode is imported.
            warm = WarmStarts(singular, cores, memory_limit=limit)
            warm.fill_in_background()
            runner = Runner.live(Launch(
                memory_limit=limit, warm=warm,
                deadline=None if max_time is None else started + max_time))

        from mmode.pipeline.analysis import Options, analyze as run
        from mmode.report.formats import OutputFormat
        from mmode.report.document import to_json
        from mmode.spec.reader import STDIN_NAME, load_spec, parse_spec_text, read_spec_stdin

        if str(spec) == "-":
            mechanism = parse_spec_text(read_spec_stdin(), STDIN_NAME)
        else:
            mechanism = load_spec(spec)
        if plot_axes:  # bad names are bad input before anything runs
            choose_plot_axes({"variables": mechanism.variables,
                              "mechanism": {"angles": [list(p) for p in mechanism.angles]}},
                             plot_axes)
        keep_dir = keep_folder(keep_scripts, mechanism.path)  # bad input before exit 3
        make_plots_folder(plots_dir)
        if missing is not None:
            raise missing
        if keep_dir is not None:
            say(f"keeping the scripts in {keep_dir}")
        options = Options(singular=singular, algorithm=decomposition,
                          timeout=timeout, keep_dir=keep_dir, multiplicity=multiplicity,
                          progress=say if progress else None,
                          pictures=samples or output_format == "html" or plots_dir is not None,
                          cores=cores, runner=runner)
        report = run(mechanism, options)
        if plot_axes:
            report.mechanism = choose_plot_axes(to_json(report), plot_axes)["mechanism"]
        out.write(OutputFormat(output_format).formatter(out, wide, keep_dir).format(report))
        if plots_dir is not None:
            _write_plots(to_json(report), plots_dir)
        # what finished is written; the status says what did not (one table: the API's)
        from mmode.api import EXIT_STATUS_OF
        if report.status != "ok":
            say(report.message)
        return EXIT_STATUS_OF.get(report.status, EXIT_SINGULAR)
    finally:
        if warm is not None:
            warm.close()


def parse_memory_limit(text: str | None, processes_at_once: int) -> int | None:
    """Bytes from '2G', '512M', '1.5g', '1000000' (bytes), 'none'; None: no limit."""
    from mmode.singular import children as processes
    if text is None:
        return processes.default_memory_limit(processes_at_once)
    if text.strip().lower() in ("none", "0", "unlimited"):
        return None
    m = _SIZE.match(text)
    if not m:
        raise BadOption(f"--memory-limit: {text!r} is not a size (e.g. 2G, 512M, none)")
    size = int(float(m.group(1)) * 1024 ** " kmgt".index((m.group(2) or " ").lower()))
    if size < 64 << 20:
        raise BadOption(f"--memory-limit: {text!r} is below 64M, too little for Singular")
    return size


def keep_folder(keep_scripts, spec_path) -> Path | None:
    """A folder of this run's own under --keep-scripts DIR: concurrent runs sharing DIR
    never mix their files.  Its name: the spec's stem, the time, the process id."""
    if keep_scripts is None:
        return None
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", Path(str(spec_path)).stem)[:60] or "spec"
    run_id = f"{time.strftime('%Y%m%dT%H%M%S')}-{os.getpid()}"
    folder = Path(keep_scripts) / f"{stem}-{run_id}"
    for suffix in [""] + [f"-{k}" for k in range(2, 100)]:
        candidate = folder.with_name(folder.name + suffix)
        try:
            candidate.mkdir(parents=True)
            return candidate
        except FileExistsError:
            continue  # the same spec twice in one second in this process
        except OSError as e:
            raise BadOption(f"--keep-scripts {keep_scripts}: cannot create a folder there "
                            f"({e.strerror or e})") from None
    raise BadOption(f"--keep-scripts: cannot create a folder of its own in {keep_scripts}")


def batch_options(*, jobs, cache_dir, no_cache, memory_limit, **given):
    """The BatchOptions of batch, check and sweep: a bad --memory-limit is said before
    any run; jobs default to the cores; the cache to its folder unless --no-cache."""
    from mmode.batch.run import BatchOptions, default_cache_dir
    from mmode.singular import cpu_count
    if memory_limit is not None:
        parse_memory_limit(memory_limit, 1)
    return BatchOptions(memory_limit=memory_limit, jobs=jobs or cpu_count(),
                        cache_dir=None if no_cache else (cache_dir or default_cache_dir()),
                        **given)


def batch_runner(*, scheduler, cluster, retries, jobs, cache_dir):
    """run_batch, or its Dask twin: a function (specs, options, progress) -> results."""
    from mmode.batch.run import run_batch
    if scheduler and cluster:
        raise BadOption("--scheduler and --cluster: give one of them")
    if scheduler and jobs:
        raise BadOption("--jobs: not with --scheduler (its workers decide how many "
                        "specs run at once)")
    if retries is not None and not (scheduler or cluster):
        raise BadOption("--retries: only with --scheduler or --cluster")
    if not (scheduler or cluster):
        return run_batch

    def on_dask(specs, options, progress):
        from mmode.batch.dask import run_batch_dask
        # a remote worker's own default cache, not this machine's home folder
        return run_batch_dask(specs, options, progress, scheduler=scheduler,
                              retries=2 if retries is None else retries,
                              worker_cache=bool(scheduler) and cache_dir is None)
    return on_dask


def run_batch_command(specs, *, check=False, jobs=None, out_dir=None, cache_dir=None,
                      no_cache=False, output_format="table", junit=None, quiet=False,
                      scheduler=None, cluster=None, retries=None, timeout=300.0,
                      max_time=None, memory_limit=None, singular_path=None,
                      decomposition="auto", multiplicity="auto", out=None, err=None) -> int:
    """What `mmode batch` and `mmode check` do; returns the exit status."""
    from mmode.batch.run import check_out_names, exit_status, find_specs
    from mmode.batch.output import Progress, as_json, table, write_junit
    out = out or sys.stdout

    def work():
        files = find_specs(specs)
        if not files:
            raise BadOption("no spec files (*.yaml, *.yml) in " + ", ".join(map(str, specs)))
        run = batch_runner(scheduler=scheduler, cluster=cluster, retries=retries, jobs=jobs,
                           cache_dir=cache_dir)
        if out_dir:
            check_out_names(files)
        options = batch_options(timeout=timeout, max_time=max_time, memory_limit=memory_limit,
                                decomposition=decomposition, multiplicity=multiplicity,
                                singular_path=singular_path, jobs=jobs, cache_dir=cache_dir,
                                no_cache=no_cache, out_dir=out_dir, check=check)
        results = run(files, options, Progress(len(files), quiet=quiet, stream=err))
        out.write(as_json(results) if output_format == "json" else table(results))
        if junit:
            write_junit(junit, results, suite="mmode check" if check else "mmode batch")
        return exit_status(results)

    return at_the_boundary(_writing(work))


def _writing(work):
    """--out, --junit, the cache or a plot that cannot be written is bad input."""
    def guarded():
        try:
            return work()
        except BrokenPipeError:
            raise  # the reader of stdout has gone: no file to blame
        except OSError as e:
            raise BadOption(f"cannot write {e.filename}: {e.strerror}") from None
    return guarded


def run_sweep_command(spec, *, plot_file=None, specs_dir=None, jobs=None, cache_dir=None,
                      no_cache=False, output_format="table", quiet=False, timeout=300.0,
                      max_time=None, memory_limit=None, singular_path=None,
                      decomposition="auto", multiplicity="auto", scheduler=None,
                      cluster=None, retries=None, out=None, err=None) -> int:
    """What `mmode sweep` does; returns the exit status."""
    import tempfile
    from mmode.batch.run import exit_status
    from mmode.batch.output import Progress
    from mmode.batch.sweep import load_sweep, grid, plot, run_sweep, sweep_json, sweep_table
    out = out or sys.stdout

    def work():
        _, axes = load_sweep(spec)  # a bad sweep is said before anything runs
        run = batch_runner(scheduler=scheduler, cluster=cluster, retries=retries, jobs=jobs,
                           cache_dir=cache_dir)
        options = batch_options(timeout=timeout, max_time=max_time, memory_limit=memory_limit,
                                decomposition=decomposition, multiplicity=multiplicity,
                                singular_path=singular_path, jobs=jobs, cache_dir=cache_dir,
                                no_cache=no_cache)
        progress = Progress(len(grid(axes)), quiet=quiet, stream=err)
        with tempfile.TemporaryDirectory(prefix="mmode-sweep-") as scratch:
            axes, points = run_sweep(spec, options, Path(specs_dir or scratch), progress,
                                     run=run)
        out.write(sweep_json(axes, points) if output_format == "json"
                  else sweep_table(axes, points))
        if plot_file:
            plot(axes, points, plot_file)
            say(f"plot written to {plot_file}")
        return exit_status([p.result for p in points])

    return at_the_boundary(_writing(work))
