"""Fuzz campaign: hostile and random specs through the real `mmode analyze`.

    python bench/fuzz.py --count 10000 --timeout 3 [--jobs 2] [--seed S] [--out DIR]
        [--max-time S] [--signal-share P] [--hard-limit S] [--mmode PATH] [--show K]

Spec k of a campaign is ``generate(random.Random(f"{seed}:{k}"))``: any finding is
made again from its seed and index (``--show K``), and a campaign stopped midway
resumes where it was (``--out`` keeps ``results.jsonl``).  Each spec runs as
``mmode analyze SPEC --format json --timeout T`` in a process of its own with
TMPDIR set to a folder of that run, so every Singular it starts (whose working
folder mmode puts under TMPDIR) is known by its cwd, even after it was orphaned.
A run is a failure when :func:`check` finds a problem, when it is still going at
``--hard-limit`` (then it gets SIGTERM, as from `timeout`, and SIGKILL 5 s later),
or when a Singular of that run is alive 2 s after mmode exited (it is then killed
by its pid).  Failing inputs go to ``DIR/failures/CATEGORY/K.yaml`` with their
stderr; the summary table is printed at the end.  ``--signal-share P`` sends
SIGINT, SIGTERM, SIGHUP or SIGKILL to that share of the runs 0.1-1.5 s in, and
counts the Singulars each leaves behind.  About 0.3-0.6 s a spec that is refused,
0.5-1 s one that is analysed: 10,000 specs take about 1.5 h with 2 jobs.

The generators and checks are tests/fuzzgen.py's, which tests/test_fuzz.py drives
with hypothesis (a small budget).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from fuzzgen import FAMILIES, check, generate, reap_singulars  # noqa: E402


SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGKILL)


def run_one(k: int, family: str, data: bytes, args) -> dict:
    """Run spec k through the CLI; the record of what happened.  With
    ``--signal-share``, that share of the runs gets SIGINT, SIGTERM, SIGHUP or
    SIGKILL 0.1-1.5 s after its start (if still running), to see that its Singulars die."""
    work = Path(args.out) / "work" / str(k)
    tmp = work / "tmp"
    tmp.mkdir(parents=True, exist_ok=True)
    spec = work / "spec.yaml"
    spec.write_bytes(data)
    cmd = [args.mmode, "analyze", str(spec), "--format", "json", "--timeout", str(args.timeout)]
    if args.max_time:
        cmd += ["--max-time", str(args.max_time)]
    env = dict(os.environ, TMPDIR=str(tmp))
    env.pop("MMODE_DEBUG", None)
    chance = random.Random(f"{args.seed}:{k}:signal")
    sig, delay = None, None
    if chance.random() < args.signal_share:
        sig, delay = chance.choice(SIGNALS), chance.uniform(0.1, 1.5)
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    hung = signalled = False
    try:
        try:
            out, err = proc.communicate(timeout=delay)
        except subprocess.TimeoutExpired:
            signalled = True
            proc.send_signal(sig)
            out, err = proc.communicate(timeout=max(args.hard_limit - delay, 1.0))
    except subprocess.TimeoutExpired:
        hung = True
        proc.send_signal(signal.SIGTERM)  # what `timeout` and CI runners send
        try:
            out, err = proc.communicate(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, err = proc.communicate()
    seconds = time.monotonic() - start
    stdout, stderr = out.decode("utf-8", "replace"), err.decode("utf-8", "replace")
    status = proc.returncode
    if signalled and status in (-sig, 128 + sig):
        status_ok = True  # stopped by the signal, as asked: only its Singulars count
        problems = ["traceback"] if "Traceback" in stderr else []
    else:
        status_ok = False
        problems = check(status, stdout, stderr, seconds, timeout=args.max_time or args.timeout,
                         spec_name=str(spec), data=data)
    if hung:
        problems.append("hang")
    left = reap_singulars(str(tmp))
    if left:
        after = signal.Signals(sig).name if signalled else ("SIGTERM" if hung else "")
        problems.append(f"singular-left-after-{after}" if after else "singular-left")
    record = {"k": k, "family": family, "status": status, "seconds": round(seconds, 3),
              "problems": problems, "stderr": stderr[:2000], "left": left,
              "signal": signal.Signals(sig).name if signalled else None,
              "stopped_by_signal": status_ok}
    if status == 3:
        record["singular_failed"] = _exit3_kind(stderr)
    for problem in problems:
        folder = Path(args.out) / "failures" / problem
        folder.mkdir(parents=True, exist_ok=True)
        (folder / f"{k}.yaml").write_bytes(data)
        sent = f", {record['signal']} after {delay:.1f} s" if signalled else ""
        (folder / f"{k}.stderr").write_text(f"{' '.join(cmd)}\nexit {status}, {seconds:.1f} s"
                                            f"{sent}\n{stderr}")
    shutil.rmtree(work, ignore_errors=True)
    return record


def _exit3_kind(stderr: str) -> str:
    """The message of an exit 3 with the variable parts taken out, to group them."""
    line = stderr.strip().splitlines()[-1] if stderr.strip() else ""
    line = re.sub(r"'[^']*'", "'...'", line)
    return re.sub(r"\d+", "N", line)[:160]


def summary(records: list[dict], args) -> str:
    """The campaign's figures as a plain table."""
    n = len(records)
    out = [f"fuzz campaign: {n} specs, seed {args.seed}, --timeout {args.timeout}, "
           f"{args.jobs} jobs, hard limit {args.hard_limit} s"
           + (f", --max-time {args.max_time}" if args.max_time else "")
           + (f", signal share {args.signal_share}" if args.signal_share else "")]
    statuses = Counter(r["status"] for r in records)
    out.append("\nexit status   count")
    for s, c in sorted(statuses.items()):
        out.append(f"{s:>11}   {c:5d}")
    out.append("\nfamily     " + " ".join(f"{s:>6}" for s in sorted(statuses)) + "  failing")
    for fam in FAMILIES:
        rs = [r for r in records if r["family"] == fam]
        if rs:
            by = Counter(r["status"] for r in rs)
            out.append(f"{fam:<10} " + " ".join(f"{by.get(s, 0):6d}" for s in sorted(statuses))
                       + f"  {sum(1 for r in rs if r['problems']):7d}")
    problems = Counter(p for r in records for p in r["problems"])
    out.append("\nproblem                        runs  first spec")
    for p, c in sorted(problems.items(), key=lambda t: -t[1]):
        first = min(r["k"] for r in records if p in r["problems"])
        out.append(f"{p:<30} {c:5d}  {first}")
    if not problems:
        out.append("(none)")
    signalled = Counter(r["signal"] for r in records if r.get("signal"))
    if signalled:
        out.append("\nsignalled runs: " + ", ".join(f"{c} {s}" for s, c in sorted(signalled.items()))
                   + "; of these, Singular left behind in "
                   + str(sum(1 for r in records if r.get("signal") and r["left"])))
    tracebacks = sum(1 for r in records if {"traceback", "internal-error"} & set(r["problems"]))
    over = sum(1 for r in records if {"over-time", "hang"} & set(r["problems"]))
    bound = (args.max_time or args.timeout) + 5
    left = sum(len(r["left"]) for r in records)
    out.append(f"\ntracebacks or internal errors: {tracebacks}; runs past {bound:g} s: {over}; "
               f"Singular processes left behind: {left}")
    kinds = Counter(r["singular_failed"] for r in records if "singular_failed" in r)
    if kinds:
        out.append("\nexit 3 messages (numbers as N)")
        for kind, c in kinds.most_common(10):
            out.append(f"{c:5d}  {kind}")
    for label, rs in (("exit 2", [r for r in records if r["status"] == 2]),
                      ("exit 0/4", [r for r in records if r["status"] in (0, 4)])):
        times = sorted(r["seconds"] for r in rs)
        if times:
            out.append(f"wall time, {label}: median {times[len(times) // 2]:.2f} s, "
                       f"95% {times[int(len(times) * 0.95)]:.2f} s, max {times[-1]:.2f} s")
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, default=10000)
    parser.add_argument("--timeout", type=float, default=3.0, help="mmode's --timeout")
    parser.add_argument("--max-time", type=float, help="pass --max-time to mmode")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--seed", default="12")
    parser.add_argument("--out", default="fuzz-out")
    parser.add_argument("--hard-limit", type=float, default=60.0,
                        help="SIGTERM a run still going after this many seconds")
    beside = Path(sys.executable).with_name("mmode")  # the mmode of this venv first
    parser.add_argument("--mmode", default=str(beside) if beside.exists() else shutil.which("mmode"),
                        help="the mmode command to run [default: the one next to this Python]")
    parser.add_argument("--signal-share", type=float, default=0.0, metavar="P",
                        help="send SIGINT/SIGTERM/SIGHUP/SIGKILL to this share of the runs, "
                             "0.1-1.5 s in (default 0)")
    parser.add_argument("--show", type=int, metavar="K", help="print spec K and exit")
    args = parser.parse_args(argv)
    if args.show is not None:
        family, data = generate(random.Random(f"{args.seed}:{args.show}"))
        sys.stdout.buffer.write(data)
        print(f"\n# family: {family}", file=sys.stderr)
        return 0
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    meta = {"seed": args.seed, "timeout": args.timeout, "max_time": args.max_time,
            "signal_share": args.signal_share}
    results = out / "results.jsonl"
    records = []
    if (out / "meta.json").exists() and json.loads((out / "meta.json").read_text()) != meta:
        raise SystemExit(f"{out} holds a campaign with other settings; use another --out")
    (out / "meta.json").write_text(json.dumps(meta))
    if results.exists():
        records = [json.loads(line) for line in results.read_text().splitlines() if line.strip()]
    done = {r["k"] for r in records}
    todo = [k for k in range(args.count) if k not in done]
    lock = threading.Lock()
    start = time.monotonic()

    def work(k):
        family, data = generate(random.Random(f"{args.seed}:{k}"))
        record = run_one(k, family, data, args)
        with lock, results.open("a") as f:
            f.write(json.dumps(record) + "\n")
            records.append(record)
            if len(records) % 100 == 0:
                bad = sum(1 for r in records if r["problems"])
                print(f"{len(records)}/{args.count} done, {bad} failing, "
                      f"{time.monotonic() - start:.0f} s", file=sys.stderr, flush=True)

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(work, todo))
    print(summary(sorted(records, key=lambda r: r["k"]), args))
    return 0


if __name__ == "__main__":
    sys.exit(main())
