"""The decompose stage: Mechanism -> Decomposition.

The motion modes (minimal primes, a portfolio of algorithms raced), whether the
constraint ideal is radical, each mode's singular locus, and where modes meet
(decompose.sing.j2).  Modes and parts are numbered on the mathematics.
"""

from __future__ import annotations

from mmode.stages.context import Context, Stopped
from mmode.errors import ResourceLimit, SingularFailed, SpecError
from mmode.stages.records import Decomposition, ModeFacts, Part
from mmode.algebra.polynomials import Poly
from mmode.singular import Values

PORTFOLIO = ("minAssChar", "minAssGTZ")  # raced by --decomposition auto (with minAssSplit)
# The second runner of the race joins only if the first has not finished by then:
# minAssChar, first, decomposes most small mechanisms in a few hundredths of a second
# (31 of the 34 golden cases' recorded races), and a runner started for nothing costs
# a core that another analysis of a batch, or the next step, could use.
HEAD_START = 0.25


def decompose(ctx: Context) -> Decomposition:
    """Motion modes, radicality, singular loci of modes, where modes meet.

    On a limit, what the run printed is read (the modes, say, without their
    singular loci) and handed to the pipeline with the limit (``Stopped``)."""
    algorithm = ctx.options.algorithm
    try:
        algorithm, values = _run(ctx)
    except ResourceLimit as e:
        values = ctx.log.stopped(e)
        if not values.get("modes.count"):
            raise Stopped(e, None, ["the motion modes"]) from None
        try:
            if algorithm == "auto":  # the race's runner that printed most
                algorithm = next((alg for alg in (*PORTFOLIO, "minAssSplit")
                                  if e.step.endswith(f"-{alg}")), algorithm)
            found = read_decomposition(ctx, values, algorithm)
        except (KeyError, SingularFailed):
            raise Stopped(e, None, ["the motion modes"]) from None
        raise Stopped(e, found) from None
    return read_decomposition(ctx, values, algorithm)


def _run(ctx: Context) -> tuple[str, Values]:
    """The decomposition's run (raced under --decomposition auto): (algorithm, values)."""
    equations = ctx.text(ctx.mechanism.equations)
    split = linear_split(ctx.mechanism.equations, ctx.names)
    common = {"equations": equations, "split": split}

    def sub_algorithm(algorithm: str) -> str:
        # Each runner of the race keeps its algorithm for the intersections and singular
        # loci too, so the race picks the faster whole pipeline (minAssChar halves the
        # 4-bar's intersections); the split's pieces go to minAssGTZ.
        return algorithm if algorithm in PORTFOLIO else "minAssGTZ"

    options = ctx.options
    if options.algorithm == "auto":
        # No algorithm wins everywhere (minAssChar is 300x faster on the slider-crank,
        # minAssGTZ is the one that finishes on a Bricard 6R, and only the split on
        # linear variables decomposes the Tsai 3-UPU): race them.
        step = ctx.log.next_step("decompose")
        # Two runners for two cores: where the split applies it replaces minAssGTZ,
        # which did not finish on any such system here (the Tsai 3-UPU); minAssChar
        # still leads (2-3x faster than the split on the small ones and on Kong's
        # 3-RER; on the Tsai, where only the split finishes, 0.25 s is nothing).
        algorithms = ("minAssChar", "minAssSplit") if split else PORTFOLIO
        runners = {f"{step}-{alg}": alg for alg in algorithms}
        scripts = {label: ctx.script("decompose.sing.j2", label, algorithm=alg,
                                     sub_algorithm=sub_algorithm(alg), **common)
                   for label, alg in runners.items()}
        label, result = options.runner.first(options.singular, scripts,
                                             timeout=options.timeout,
                                             keep_dir=options.keep_dir,
                                             head_start=HEAD_START)
        return runners[label], ctx.log.record(result)
    if options.algorithm == "minAssSplit" and not split:
        raise SpecError([f"{ctx.mechanism.path}: --decomposition minAssSplit needs variables "
                         "that enter the equations linearly"])
    return options.algorithm, ctx.run("decompose.sing.j2", "decompose",
                                      algorithm=options.algorithm,
                                      sub_algorithm=sub_algorithm(options.algorithm), **common)


def read_decomposition(ctx: Context, v: Values, algorithm: str) -> Decomposition:
    """The Decomposition a (finished or stopped) decompose.sing.j2 run printed."""
    dim = v.int("ideal.dim")
    if dim < 0:
        return Decomposition(algorithm=algorithm, dimension=dim, radical=True)
    count = v.int("modes.count")
    not_computed: list[str] = []
    raw = []
    for k in range(1, count + 1):
        gens = ctx.parse(v[f"mode.{k}.gens"])
        smooth = v.get(f"mode.{k}.smooth")  # missing: the run stopped before slocus
        raw.append((k, gens, v.int(f"mode.{k}.dim"), None if smooth is None else smooth == "1"))
    # Canonical order, on the mathematics: larger modes first, then by their reduced
    # Groebner bases in the internal variables v1..vn (not the user's names, so that
    # renaming a variable cannot renumber the modes).
    raw.sort(key=lambda m: (-m[2], len(m[1]), ctx.text(m[1])))
    new_id = {k: i + 1 for i, (k, *_rest) in enumerate(raw)}
    radical_ideal = tuple(ctx.parse(v.get("ideal.radical_gens", "0")))
    radical = v.get("ideal.radical") == "1" if "ideal.radical" in v else None
    if radical is None:
        not_computed.append("whether the constraint ideal is radical")
    parts: dict[tuple, tuple[list[Poly], int, list[str]]] = {}

    def add_part(gens, dimension, source, meeting=None):
        key = tuple(sorted(ctx.text(gens)))
        if key not in parts:
            parts[key] = (gens, dimension, [], [])
        parts[key][2].append(source)
        if meeting is not None and meeting not in parts[key][3]:
            parts[key][3].append(meeting)

    modes = []
    for k, gens, dimension, smooth in raw:
        i = new_id[k]
        found = "" if smooth is None else _missing_from(v, f"mode.{k}.sing", smooth)
        if found is not None:
            not_computed.append(f"the singular locus of V{i}" + found)
        printed = []
        for m in range(1, v.int(f"mode.{k}.sing.count", 0) + 1):
            if f"mode.{k}.sing.{m}.dim" not in v:
                break  # the run stopped here (time limit)
            printed.append((tuple(ctx.parse(v[f"mode.{k}.sing.{m}.gens"])),
                            v.int(f"mode.{k}.sing.{m}.dim")))
        # Canonical order: the two routes for singular loci (from the input equations or
        # after elimpart, see decompose.sing.j2) find the same primes in other orders.
        locus = tuple(sorted(printed, key=lambda t: (-t[1], ctx.text(t[0]))))
        for sgens, sdim in locus:
            add_part(sgens, sdim, f"singular locus of mode {i}")
        modes.append(ModeFacts(id=i, dimension=dimension, smooth=smooth, ideal=tuple(gens),
                               singular_locus=locus,
                               singular_locus_route=v.get(f"mode.{k}.sing.route") or None))
    for k in range(1, count + 1):
        for j in range(k + 1, count + 1):
            lo, hi = sorted((new_id[k], new_id[j]))
            found = _missing_from(v, f"meet.{k}.{j}", False)
            if found is not None:
                not_computed.append(f"where V{lo} and V{hi} meet" + found)
            for m in range(1, v.int(f"meet.{k}.{j}.count", 0) + 1):
                key = f"meet.{k}.{j}.{m}"
                if f"{key}.dim" not in v:
                    break  # the run stopped here (time limit)
                add_part(ctx.parse(v[f"{key}.gens"]), v.int(f"{key}.dim"),
                         f"modes {lo} and {hi} meet", (lo, hi))
    # Canonical order, whatever order Singular returned the primes in.
    ordered = [Part(tuple(gens), dimension, tuple(sources), tuple(sorted(meetings)))
               for gens, dimension, sources, meetings in sorted(
                   parts.values(), key=lambda t: (sorted(t[2]), ctx.text(t[0])))]
    return Decomposition(
        algorithm=algorithm, dimension=dim, radical=radical, radical_ideal=radical_ideal,
        modes=tuple(modes), parts=tuple(p for p in ordered if p.dimension > 0),
        zero_dimensional=tuple(p for p in ordered if p.dimension == 0),
        not_computed=tuple(not_computed))


def _missing_from(v: dict, prefix: str, none_expected: bool) -> str | None:
    """None if the list of primes under prefix was printed whole (or is known empty:
    none_expected); else what part of it the run printed before it stopped."""
    if none_expected:
        return None
    if f"{prefix}.count" not in v:
        return ""
    count = int(v[f"{prefix}.count"])
    done = next((m - 1 for m in range(1, count + 1) if f"{prefix}.{m}.dim" not in v), count)
    return None if done == count else f" ({done} of its {count} components printed)"


def linear_split(equations: list[Poly], names: list[str]) -> dict | None:
    """Variables that enter every equation at most linearly and never multiply each
    other (a translation, say), with as many equations holding them: the data of
    the split on their determinant, or None."""
    n = len(names)
    candidates = [j for j in range(n) if all(e[j] <= 1 for p in equations for e in p.terms)]

    def conflict(i, j):
        return any(e[i] and e[j] for p in equations for e in p.terms)

    # Fewest conflicts first: a greedy pass in plain order can pick a variable
    # that spoils a better set (the Tsai chart's x0).
    conflicts = {j: sum(conflict(j, k) for k in candidates if k != j) for j in candidates}
    candidates.sort(key=conflicts.get)
    chosen: list[int] = []
    for j in candidates:
        if not any(conflict(j, k) for k in chosen):
            chosen.append(j)
    rows = [r for r, p in enumerate(equations, start=1)
            if any(e[j] for e in p.terms for j in chosen)]
    if not chosen or len(rows) < len(chosen):
        return None
    chosen.sort()
    return {"variables": [names[j] for j in chosen], "rows": rows[:len(chosen)]}
