"""The formulations of the local steps, and the race between them.

No formulation of the local analysis finishes everywhere (each tried stalls
somewhere): the same points run in several, at once on cores to spare, else each
after a slice of time, and the first to finish is taken (``race``).
"""

from __future__ import annotations

import threading
import time

from mmode.errors import MmodeError, ResourceLimit, SingularFailed, SingularTimeout
from mmode.stages.records import Decomposition
from mmode.algebra.polynomials import Poly, format_poly, to_singular
from mmode.singular import RunResult
from mmode.singular import Cancelled

SLICE_SECONDS = 0.5  # a formulation's head start before the next one joins the race


def substitution(equations: list[Poly], n: int) -> dict[int, Poly]:
    """Variables the equations give as polynomials in the others, as Singular's
    elimpart finds them: an equation c*v + h, c a constant, h free of v, gives
    v = -h/c, substituted into the rest; repeated while one is left.  Of the
    choices, the one that leaves the fewest terms (x = c1 + c2 rather than
    c1 = x - c2 when x enters a quartic).  Returns {v: its polynomial in the
    variables that are kept}."""
    eqs = [p for p in equations if not p.is_zero()]
    found: dict[int, Poly] = {}
    while True:
        best = None
        for index, p in enumerate(eqs):
            for v in sorted(p.variables_used()):
                unit = tuple(int(k == v) for k in range(n))
                c = p.terms.get(unit)
                if not c or any(e[v] and e != unit for e in p.terms):
                    continue
                image = Poly(n, {e: -x / c for e, x in p.terms.items() if e != unit})
                rest = [_substitute(q, v, image) for k, q in enumerate(eqs) if k != index]
                cost = (sum(len(q.terms) for q in rest), -v)
                if best is None or cost < best[0]:
                    best = (cost, v, image, rest)
        if best is None:
            return found
        _, v, image, rest = best
        found = {k: _substitute(g, v, image) for k, g in found.items()}
        found[v] = image
        eqs = [q for q in rest if not q.is_zero()]


def _substitute(p: Poly, v: int, image: Poly) -> Poly:
    out = Poly(p.nvars)
    powers = {0: Poly.const(p.nvars, 1)}
    for e, c in p.terms.items():
        if e[v] not in powers:
            powers[e[v]] = image ** e[v]
        rest = Poly(p.nvars, {tuple(0 if k == v else x for k, x in enumerate(e)): c})
        out = out + rest * powers[e[v]]
    return out


def formulations(ctx, dec: Decomposition) -> list[dict]:
    """The formulations of the local steps, in the order they join the race (each
    as local.sing.j2 reads it, see render.py, with a ``label`` and ``route`` text)."""
    names, n = ctx.names, len(ctx.names)
    subs = substitution(ctx.mechanism.equations, n)
    kept = [k for k in range(n) if k not in subs]
    shown = ctx.mechanism.variables
    if subs and kept:
        where = (f"in {', '.join(shown[k] for k in kept)} after substituting "
                 + ", ".join(f"{shown[k]} = {format_poly(subs[k], shown)}" for k in sorted(subs)))
        images = [to_singular(subs[k], names) if k in subs else names[k] for k in range(n)]
    else:
        kept, subs, where, images = list(range(n)), {}, "in all variables", list(names)
    radical = "the input equations" if dec.radical else "few generators of the radical"
    simple = f"{radical} and few generators of each mode, {where}"

    def form(label, order, route, simplify=True, substituted=True, lazard=False):
        use = order if substituted else list(range(n))
        return {"label": label, "route": route, "names": [names[k] for k in use],
                "indices": use, "kept": [k in use for k in range(n)],
                "substituted": sorted(subs) if substituted else [],
                "images": images if substituted else list(names), "simple": simplify,
                "lazard": lazard}

    mora_text, lazard_text = ("; local standard bases by Mora's algorithm",
                              "; local standard bases by Lazard's method (homogenised)")
    basis = f"the reduced Groebner bases of the radical and the modes, {where}"
    # No formulation finishes everywhere (measured: the first stalls on the Kong 3-RER
    # and the Watt six-bar, the second, the route before issue 11, on the slot
    # mechanisms, the third on a slot and the fourth on the Watt six-bar): they race.
    forms = [form("simple", kept, simple + mora_text),
             form("groebner", None, "the reduced Groebner bases of the radical and the "
                  "modes in all variables" + mora_text, simplify=False, substituted=False),
             form("basis", kept, basis + mora_text, simplify=False),
             form("lazard", kept, simple + lazard_text, lazard=True)]
    if not subs:  # the third is the second then
        del forms[2]
    for place, f in enumerate(forms):
        f["place"] = place
    return forms


LEAD_FACTOR = 2.0  # the leader's slice: this many times its median time at earlier orbits
LEAD_CAP = 10.0  # but no longer: a leader that stalls at one unusual orbit is overtaken


def race_order(count: int, wins: list[tuple[int, float]],
               cap: float = LEAD_CAP) -> tuple[list[int], float | None]:
    """The order the ``count`` formulations join the next orbit's race in, and the slice
    each waits (None: SLICE_SECONDS), from the earlier races' winners [(place,
    seconds)]: the formulation that won most of them first (ties: the listed order),
    the others each after LEAD_FACTOR times its median time there, at least a slice and
    at most ``cap`` (LEAD_CAP; the local stage scales it by the orbit's field degree).
    Orbits of one analysis are alike: on the unit-quaternion Tsai Lazard's method won
    every point, in 5-16 s each, while the two formulations joining half a second
    ahead of it stalled beside it on the same core, taking two thirds of it."""
    if not wins:
        return list(range(count)), None
    tally = {p: sum(1 for q, _ in wins if q == p) for p in range(count)}
    leader = min(range(count), key=lambda p: (-tally[p], p))
    times = sorted(s for p, s in wins if p == leader)
    order = [leader] + [p for p in range(count) if p != leader]
    return order, max(SLICE_SECONDS, min(cap, LEAD_FACTOR * times[len(times) // 2]))


def race(run, singular, runs: list, *, timeout: float, keep_dir, stop: threading.Event,
         together: int = 1, slice_seconds: float | None = None):
    """Run [(step, script thunk)] for the same points: the first ``together`` at once
    (the cores there are to spare), each next one after another slice (``slice_seconds``,
    default SLICE_SECONDS) while none has finished, all within the first's time limit.
    Returns (index, outcome): the first RunResult; else, once every run started has
    ended, the run stopped by a limit that printed the most (a time limit ends the race:
    they share it; out of memory is one process's, so the next formulation starts), or
    if all runs failed, the first one's error.  A failing run lets the next one start at once.
    ``stop`` (set by the caller when it is done or gone) kills every run still going."""
    inner = threading.Event()
    threading.Thread(target=lambda: (stop.wait(), inner.set()), daemon=True).start()
    done = threading.Condition()
    outcomes: dict[int, object] = {}
    threads: list[threading.Thread] = []
    start = time.monotonic()

    def work(k, step, thunk, bound):
        try:
            result = run(singular, thunk(), step=step, timeout=bound, keep_dir=keep_dir,
                         cancel=inner)
        except BaseException as e:  # noqa: BLE001 - handed to the caller below
            result = e
        with done:
            outcomes[k] = result
            done.notify_all()

    def launch():
        k = len(threads)
        step, thunk = runs[k]
        bound = timeout - (time.monotonic() - start)
        threads.append(threading.Thread(target=work, args=(k, step, thunk, bound), daemon=True))
        threads[-1].start()

    try:
        for _ in range(max(1, min(together, len(runs)))):
            launch()
        with done:
            while True:
                winner = next((k for k, r in outcomes.items() if isinstance(r, RunResult)), None)
                # a time limit is shared by all (their deadline); out of memory is one
                # process's: the next formulation still gets its chance
                timeouts = [k for k, r in outcomes.items() if isinstance(r, SingularTimeout)]
                ended = len(outcomes) == len(threads)
                if winner is not None or (ended and (timeouts or len(threads) == len(runs)
                                                     or inner.is_set())):
                    break
                left = timeout - (time.monotonic() - start)
                slice_ = SLICE_SECONDS if slice_seconds is None else slice_seconds
                due = (len(threads) - max(1, together) + 1) * slice_ - (timeout - left)
                if len(threads) < len(runs) and left < 0.5:
                    runs = runs[:len(threads)]  # no time left to start another
                elif len(threads) < len(runs) and (ended or due <= 0):
                    launch()
                else:
                    done.wait(due if len(threads) < len(runs) else None)
        if winner is not None:
            return winner, outcomes[winner]
        limited = [k for k, r in outcomes.items() if isinstance(r, ResourceLimit)]
        if limited:
            k = max(limited, key=lambda t: len(outcomes[t].values))
            return k, outcomes[k]
        failed = [k for k, r in outcomes.items() if isinstance(r, MmodeError)]
        if failed:
            return failed[0], outcomes[failed[0]]
        if all(isinstance(r, Cancelled) for r in outcomes.values()) and not stop.is_set():
            # every run was cancelled though the caller is still waiting (a replay
            # whose recording has none of these steps): a failed step, not a crash
            return 0, SingularFailed(runs[0][0], "every run of the race was cancelled, "
                                     "none finished")
        return 0, outcomes[0]
    finally:
        inner.set()
        for t in threads:
            t.join()


