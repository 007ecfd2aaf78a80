"""The point scripts run: each batch of orbits in a Singular process of its own,
concurrently, each raced by the formulations (formulations.race), in an order that
keeps the cores busy (a probe first where there are more batches than cores, then
the costliest batches first).  Split out of local.py, which makes the scripts and
reads what they print."""

from __future__ import annotations

import threading

from mmode.stages.context import Context, as_values
from mmode.errors import MmodeError, ResourceLimit
from mmode.stages.formulations import LEAD_CAP, race, race_order
from mmode.singular import RunResult


def run_point_batches(ctx: Context, script, contexts: list[dict], batches: list[list[int]],
                      forms: list[dict] | None = None, degrees: list[int] | None = None):
    """Run each batch of points (indices into the orbits) in a Singular process of its
    own, concurrently, each raced by the other formulations (race: at once on cores to
    spare, else once it has had a slice of time); yield (batch, values printed, the
    error or None, the formulation that printed them) in order.  ``script(step,
    points)`` renders the script for those points' contexts; ``degrees``: each orbit's
    field degree (the order the batches start in, see below)."""
    forms = forms or [None]
    jobs = []
    for b, batch in enumerate(batches, start=1):
        label = ("point" + "+".join(str(k + 1) for k in batch) if len(batch) <= 4
                 else f"points-batch{b}")
        step = ctx.log.next_step(label)
        runs = []
        for place, form in enumerate(forms):
            name = step if place == 0 else f"{step}-{form['label']}"
            points = [dict(contexts[k], formulation=form) if form else contexts[k]
                      for k in batch]
            runs.append((name, lambda name=name, points=points: script(name, points)))
        jobs.append((batch, runs))
    if not jobs:
        return

    cores = max(1, ctx.options.cores)  # how many run at once: speed only
    outcomes: list = [None] * len(jobs)
    finished = [threading.Event() for _ in jobs]
    # Cores to spare (fewer batches than cores) race formulations from the start.
    together = max(1, cores // len(jobs))
    # More batches than cores, with formulations to race: the first batch of the least
    # field degree runs alone first, its formulations at once on every core (a probe);
    # the others wait for it, then lead with its winner (race_order).  Before, one
    # batch per core raced every formulation, four or six processes on two cores: on
    # the unit-quaternion Tsai the first two orbits took 14 s each where Lazard's
    # method alone takes 4 s.
    costs = [max((degrees[k] for k in batch), default=1) if degrees else 1
             for batch, _ in jobs]
    probing = len(jobs) > cores and len(forms) > 1
    probe = min(range(len(jobs)), key=lambda k: (costs[k], k))
    # Then the costliest first (the field degree, the index's order among equals), so
    # that the cheap ones fill the cores at the end rather than one long orbit running
    # alone; the labels keep the orbits' order.
    order = sorted(range(len(jobs)), key=lambda k: (-costs[k], k))
    if probing:
        order = [probe] + [k for k in order if k != probe]
    queue = list(order)
    lock = threading.Lock()
    probed = threading.Event()
    # Set when the caller is done or gone (Ctrl-C, an error): the runs still going are
    # killed, not left running on their own.
    cancel = threading.Event()
    options = ctx.options
    # each race's winner so far: (place, seconds, the batch's cost); a race's slices
    # come from the winners at batches of its cost where there are some (over Q(sqrt 3)
    # the Tsai's orbits take 10-15 s, over Q 4-8 s)
    wins: list[tuple[int, float, int]] = []

    def run(k, runs):
        try:
            if cancel.is_set():  # the caller is gone: it reads no outcome
                return
            alike = [(p, t) for p, t, c in list(wins) if c == costs[k]]
            # over Q(a) of degree d the same steps cost more (the Tsai's orbits over
            # Q(sqrt 3): 10-15 s in Lazard's method, over Q 4-8 s): the leader's cap
            # is d times LEAD_CAP, where a racer joining at 10 s only took a core
            order_k, slice_seconds = race_order(
                len(runs), alike or [(p, t) for p, t, _ in list(wins)],
                cap=LEAD_CAP * max(1, costs[k]))
            place, outcome = race(options.runner.run, options.singular,
                                  [runs[p] for p in order_k], timeout=options.timeout,
                                  keep_dir=options.keep_dir, stop=cancel,
                                  together=cores if probing and k == probe
                                  else together, slice_seconds=slice_seconds)
            if isinstance(outcome, RunResult):
                wins.append((order_k[place], outcome.seconds, costs[k]))
            outcomes[k] = (order_k[place], outcome, place)
        except BaseException as e:  # noqa: BLE001 - handed to the caller below
            outcomes[k] = (0, e, 0)
        finally:
            finished[k].set()
            if k == probe:
                probed.set()

    def worker(first: bool):
        # At most one batch per core at a time (there can be more batches than cores).
        if probing and not first:
            while not probed.wait(0.05):
                if cancel.is_set():
                    return
        while not cancel.is_set():
            with lock:
                if not queue:
                    return
                k = queue.pop(0)
            run(k, jobs[k][1])

    # Plain threads (concurrent.futures would cost ~10 ms of imports on every run).
    threads = [threading.Thread(target=worker, args=(w == 0,), daemon=True)
               for w in range(min(cores, len(jobs)))]
    started = []
    try:
        for t in threads:
            t.start()
            started.append(t)
        for k, (batch, _) in enumerate(jobs):
            while not finished[k].wait(0.1):
                if not any(t.is_alive() for t in started) and not finished[k].is_set():
                    raise RuntimeError("the point runs' workers ended early")
            place, outcome, tried_before = outcomes[k]
            form = (dict(forms[place], place=place, tried_before=tried_before)
                    if forms[place] else None)
            if isinstance(outcome, ResourceLimit):  # keep the points that finished
                yield batch, ctx.log.stopped(outcome), outcome, form
            elif isinstance(outcome, MmodeError):
                yield batch, as_values({}, ""), outcome, form
            elif isinstance(outcome, BaseException):
                raise outcome
            else:
                yield batch, ctx.log.record(outcome), None, form
    finally:
        cancel.set()
        for t in started:
            t.join()
