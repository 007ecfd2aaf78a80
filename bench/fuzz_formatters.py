"""Formatter fuzz: random and mutated JSON reports through the real `mmode report`.

    python bench/fuzz_formatters.py --count 1000 [--seed S] [--jobs 1] [--out DIR]
        [--cpu-bound S] [--hard-limit S] [--mmode PATH] [--show K]

Report k of a campaign is ``generate(random.Random(f"{seed}:{k}"))``: any finding is
made again from its seed and index (``--show K`` writes report k to stdout).  The
reports start from the recorded ones (tests/golden/*/recorded/report.json and
tests/fixtures/reports/*.json) and are damaged: values, lengths and types changed,
huge numbers, 121-digit coefficients inside the polynomials, long generator lists,
deep nesting, strings with markup and controls (in the free-text fields the
formatters must escape, and elsewhere, where the reader must refuse them), parts of
two reports crossed, byte-level damage; some are random JSON documents with the
top-level keys of a report.

Each report goes through ``mmode report FILE --format F`` for every format
(terminal, terminal --wide, json, markdown, html; --wide added at random to the
last three, where it must change nothing), now and then from standard input
(``-``), each in a session of its own.  A run is counted by exit status; its problems:

    internal-error      exit 1, or any other status than 0 and 2
    traceback           "Traceback" on stderr
    over-cpu            more than --cpu-bound s of CPU (user+system, the run and
                        what it reaped)
    hang                still going at --hard-limit s wall clock (SIGKILLed)
    stdout-on-refusal   exit 2 (or 1) with anything on stdout
    control-in-stdout   a C0/C1 control, DEL or bidi control in a report (exit 0)
    control-in-stderr   the same on stderr
    unprefixed-stderr   a line on stderr not starting "mmode: " (a warning of a library)
    markup-html         the injected tag ``<mmfz`` unescaped in the HTML report
    markup-markdown     ``<mmfz`` unescaped (no backslash, outside code) in Markdown
    bad-json            --format json whose stdout is not a JSON report
    process-left        a process of the run's session alive after it exited

Failing inputs go to ``DIR/failures/PROBLEM/K-FORMAT.json`` with the command and
stderr; the summary table is printed at the end.
"""

from __future__ import annotations

import argparse
import copy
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
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = (("terminal", False), ("terminal", True), ("json", None), ("markdown", None),
        ("html", None))

# ---------------------------------------------------------------- generators

BIG = "1" + "0" * 120  # a 121-digit coefficient
MARKUP = ["<mmfz-tag>", "</td></tr></table><mmfz-script>alert(1)</mmfz-script>",
          '"><mmfz-img src=x onerror=alert(1)>', "<!--", "-->", "]]>", "&amp;", "&#x202e;",
          "**bold**", "_em_", "`code`", "``", "|cell|", "[link](javascript:alert(1))",
          "![i](x)", "# heading", "\n# heading", "\n---\n", "\n    indented", "\\", "$x$",
          "{{ x }}", "{% raw %}", "\n```\n<mmfz-fence>\n```\n", "<mmfz-a href='x'>"]
CONTROLS = ["\x1b[2J\x1b[H", "\x1b]0;pwned\x07", "\x07", "\x00", "\r", "\x08", "\x0b",
            "\x0c", "\x7f", "\x85", "\x9b31m", "\u202e", "\u2066", "\u200b", "\ufeff",
            "\u2028", "\U0010ffff", "\t"]
HUGE_INTS = [10 ** 121, -(10 ** 121), 2 ** 63, 2 ** 64, -1, 0, 10 ** 4000, 2 ** 31]
FLOATS = [1e308, -0.0, 0.5, 1e-320, 3.0, -1e308]
# Python's own json reads these tokens (NaN and the infinities the reader refuses)
RAW_TOKENS = ["NaN", "Infinity", "-Infinity", "1e999", "-1e999", "1" * 5000]


def hostile_string(rng) -> str:
    r = rng.random()
    if r < 0.3:
        return rng.choice(MARKUP)
    if r < 0.55:
        return rng.choice(CONTROLS)
    if r < 0.65:
        return rng.choice(["x", "y"]) + " - " + BIG + "*" + rng.choice(["x", "y", "z"])
    if r < 0.75:
        return "x" * rng.choice([200, 5000, 100000])
    if r < 0.85:
        return " + ".join(f"{BIG}*x^{k}" for k in range(rng.randint(2, 60)))
    if r < 0.9:
        return ""
    return rng.choice(["\ud800", "1/0", "0/0", "(", ")", "x^99999999999999999999", "a", "v1", "-",
                       "?", "x y", "é", "😀", "9" * 1200])


def hostile_value(rng, depth: int = 0):
    """A value of any JSON type, often a hostile one."""
    r = rng.random()
    if r < 0.2:
        return rng.choice(HUGE_INTS) + rng.randint(-1, 1)
    if r < 0.3:
        return rng.choice(FLOATS)
    if r < 0.5:
        return hostile_string(rng)
    if r < 0.6:
        return rng.choice([None, True, False, {}, [], "", 0, "1", [[]], {"": ""}])
    if r < 0.7:
        if depth == 0 and rng.random() < 0.3:  # long: one short value many times
            return [rng.choice([0, "x", BIG, None, [], "x - y"])] * rng.choice([1000, 100000])
        return [hostile_value(rng, depth + 1) if depth < 2 else "x"
                for _ in range(rng.choice([1, 2, 10]))]
    if r < 0.78:
        return nested(rng, rng.choice([50, 500, 990, 5000, 100000]))
    if r < 0.9:
        return {rng.choice(["id", "dimension", "generators", "", "<mmfz-k>", "\x1b",
                            "field", "real", "kind"]): hostile_value(rng, depth + 1)
                for _ in range(rng.randint(0, 3))} if depth < 2 else {}
    return rng.randint(-5, 50)


def nested(rng, depth: int):
    """A value nested ``depth`` deep (lists or dicts): a marker object made into text later."""
    return f"__nested__:{depth}:{'d' if rng.random() < 0.5 else 'l'}"


def paths(node, prefix=()):
    """Every (path, value) of a JSON tree, the root first."""
    out = [(prefix, node)]
    stack = [(prefix, node)]
    while stack:
        p, v = stack.pop()
        items = v.items() if isinstance(v, dict) else enumerate(v) if isinstance(v, list) else ()
        for k, child in items:
            out.append((p + (k,), child))
            if len(out) > 20000:
                return out
            stack.append((p + (k,), child))
    return out


def get(node, path):
    for k in path:
        node = node[k]
    return node


def put(root, path, value):
    if not path:
        return value
    get(root, path[:-1])[path[-1]] = value
    return root


_NUMBER = re.compile(r"(?<![\w^])\d+")


def bloat_polynomial(rng, text: str) -> str:
    """A polynomial text with its coefficients made 121 digits long (or more terms)."""
    r = rng.random()
    if r < 0.5:
        return _NUMBER.sub(lambda m: BIG if rng.random() < 0.7 else m.group(0), text) \
            if _NUMBER.search(text) else f"{text} - {BIG}*{text.split()[0] if text else 'x'}"
    if r < 0.8:
        return " + ".join([text] * rng.randint(2, 40))
    return f"{BIG}*({text})"


def mutate(rng, report):
    """1-6 mutations of a parsed report."""
    for _ in range(rng.randint(1, 6)):
        nodes = paths(report)
        path, value = rng.choice(nodes)
        op = rng.random()
        strings = [(p, v) for p, v in nodes if isinstance(v, str)]
        if op < 0.25 and strings:  # a hostile substring in a string: free text or not
            free = [(p, v) for p, v in strings if p[:1] == ("mechanism",) and len(p) == 2
                    or p[:1] in (("message",), ("not_computed",))]
            p, v = rng.choice(free if free and rng.random() < 0.6 else strings)
            k = rng.randint(0, len(v))
            report = put(report, p, v[:k] + hostile_string(rng) + v[k:])
        elif op < 0.45:  # coefficients and terms: what the wrapping and tables meet
            polys = [(p, v) for p, v in strings if any(c in v for c in "+-*^") and
                     {"generators", "equations", "coordinates", "numeric"} & set(p)]
            if polys:
                for p, v in rng.sample(polys, min(len(polys), rng.randint(1, 20))):
                    report = put(report, p, bloat_polynomial(rng, v))
        elif op < 0.55:  # a long generator (or other) list
            lists = [(p, v) for p, v in nodes if isinstance(v, list) and v]
            if lists:
                p, v = rng.choice([pv for pv in lists if pv[0][-1:] == ("generators",)] or lists)
                n = rng.choice([10, 200, 2000, 20000])
                report = put(report, p, [rng.choice(v) for _ in range(n)])
        elif op < 0.7 and path:  # a value of another type or size
            report = put(report, path, hostile_value(rng))
        elif op < 0.78 and path:  # a key or element gone
            parent = get(report, path[:-1])
            del parent[path[-1]]
        elif op < 0.84 and path:  # an empty list or mapping
            report = put(report, path, [] if isinstance(value, list) else
                         {} if isinstance(value, dict) else None)
        elif op < 0.92:  # a part of another report at this place (crossed over)
            other = paths(rng.choice(corpus())[1])
            same = [pv for pv in other if pv[0][-1:] == path[-1:]] or other
            if path:
                report = put(report, path, copy.deepcopy(rng.choice(same)[1]))
        elif path and isinstance(value, (int, float)) and not isinstance(value, bool):
            report = put(report, path, rng.choice([value + 1, -value, value * 10 ** 121,
                                                   0, -1, len(str(value)), 1e308]))
        elif path:
            report = put(report, path, nested(rng, rng.choice([100, 900, 3000, 200000])))
    return report


def random_report(rng):
    """A random document with the top-level keys of a report."""
    keys = ["schema_version", "mmode_version", "status", "mechanism", "variables",
            "equations", "ideal", "modes", "singular_points", "singular_set",
            "transition_graph", "symmetries", "timings", "singular", "message",
            "not_computed", "operation_modes", "methods"]
    doc = {"schema_version": 1 if rng.random() < 0.9 else hostile_value(rng),
           "modes": hostile_value(rng)}
    for k in rng.sample(keys, rng.randint(0, len(keys))):
        doc[k] = hostile_value(rng)
    if rng.random() < 0.5:
        doc["variables"] = rng.sample(["x", "y", "z", "t", "a", "v1"], rng.randint(0, 6))
    return doc


def to_text(rng, doc) -> str:
    """The JSON text of a document, with its deep-nesting markers written out."""
    text = json.dumps(doc, ensure_ascii=rng.random() < 0.5, allow_nan=True,
                      indent=2 if rng.random() < 0.3 else None)

    def expand(m):
        depth, is_dict = int(m.group(1)), m.group(2) == "d"
        opening, closing = ('{"a":', "}") if is_dict else ("[", "]")
        return opening * depth + "1" + closing * depth
    return re.sub(r'"__nested__:(\d+):([dl])"', expand, text)


def damage_bytes(rng, data: bytes) -> bytes:
    data = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        k = rng.randint(0, len(data))
        op = rng.randint(0, 5)
        if op == 0:
            del data[k:]
        elif op == 1:
            data[k:k] = rng.choice([b"\xff", b"\xc3\x28", b"\xed\xa0\x80", b"\x00", b"\x1b[2J"])
        elif op == 2:
            data[0:0] = rng.choice([b"\xef\xbb\xbf", b"\xff\xfe", b" \n", b"[", b"//"])
        elif op == 3:
            data += rng.choice([b"\n{}", b"garbage", b"\x00", b"]"])
        elif op == 4:  # a NaN, infinity or over-long integer token where a number was
            m = list(re.finditer(rb"(?<=: )-?\d+(\.\d+)?", bytes(data)))
            if m:
                hit = rng.choice(m)
                data[hit.start():hit.end()] = rng.choice(RAW_TOKENS).encode()
        else:  # a duplicate key
            m = list(re.finditer(rb'"(\w+)": ', bytes(data)))
            if m:
                hit = rng.choice(m)
                data[hit.start():hit.start()] = hit.group(0) + b'"dup", '
    return bytes(data)


@lru_cache(maxsize=None)
def corpus() -> tuple:
    files = sorted(ROOT.glob("tests/golden/*/recorded/report.json")) + \
        sorted(ROOT.glob("tests/fixtures/reports/*.json"))
    return tuple((f.relative_to(ROOT).as_posix(), json.loads(f.read_text(encoding="utf-8")))
                 for f in files)


FAMILIES = ("mutated", "values", "escaping", "random", "bytes", "pristine")
WEIGHTS = (0.3, 0.2, 0.3, 0.05, 0.1, 0.05)
FREE_TEXT = (("mechanism", "name"), ("mechanism", "source"), ("mechanism", "description"),
             ("mechanism", "file"), ("message",), ("not_computed",))


def generate(rng) -> tuple[str, str, bytes]:
    """One report as (family, the recorded report it came from, file content)."""
    family = rng.choices(FAMILIES, WEIGHTS)[0]
    base_name, base = rng.choice(corpus())
    base = copy.deepcopy(base)
    if family == "random":
        return family, "-", to_text(rng, random_report(rng)).encode("utf-8", "surrogatepass")
    if family == "pristine":
        return family, base_name, to_text(rng, base).encode("utf-8")
    if family == "escaping":  # what a report may hold: hostile free text, huge terms
        for _ in range(rng.randint(1, 6)):
            r = rng.random()
            if r < 0.4:
                key = rng.choice(FREE_TEXT)
                holder = base if len(key) == 1 else base.setdefault(key[0], {})
                if isinstance(holder, dict):
                    old = holder.get(key[-1]) if isinstance(holder.get(key[-1]), str) else ""
                    holder[key[-1]] = "".join(rng.choice([old, hostile_string(rng)])
                                              for _ in range(rng.randint(1, 4)))
            elif r < 0.8:
                polys = [(p, v) for p, v in paths(base) if isinstance(v, str) and
                         {"generators", "equations", "coordinates", "numeric"} & set(p)]
                for p, v in rng.sample(polys, min(len(polys), rng.randint(1, 30))):
                    base = put(base, p, bloat_polynomial(rng, v))
            else:
                lists = [(p, v) for p, v in paths(base) if p[-1:] == ("generators",) and v]
                if lists:
                    p, v = rng.choice(lists)
                    base = put(base, p, [rng.choice(v) for _ in range(rng.choice([50, 500, 5000]))])
        return family, base_name, to_text(rng, base).encode("utf-8", "surrogatepass")
    if family == "values":  # the shape kept, only strings and numbers made hostile
        for _ in range(rng.randint(1, 8)):
            nodes = [(p, v) for p, v in paths(base) if isinstance(v, (str, int, float))
                     and not isinstance(v, bool)]
            p, v = rng.choice(nodes)
            if isinstance(v, str):
                new = bloat_polynomial(rng, v) if rng.random() < 0.4 else \
                    v + hostile_string(rng) if rng.random() < 0.5 else hostile_string(rng)
            else:
                new = rng.choice(HUGE_INTS + FLOATS + [v + 1, -v])
            base = put(base, p, new)
        return family, base_name, to_text(rng, base).encode("utf-8", "surrogatepass")
    doc = mutate(rng, base)
    data = to_text(rng, doc).encode("utf-8", "surrogatepass")
    if family == "bytes":
        data = damage_bytes(rng, data)
    return family, base_name, data


# ---------------------------------------------------------------- one run

_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
_CODE = re.compile(r"(`+)(?:(?!\1).)*?\1|^```.*?^```", re.S | re.M)


def session_pids(sid: int) -> list[int]:
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                if int(fields[3]) == sid and fields[0] != "Z":  # session id, not a zombie
                    found.append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    return found


def run(cmd, stdin_data, env, hard_limit):
    """(status, stdout, stderr, cpu seconds, wall seconds, hung, pids left)."""
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE if stdin_data is not None else
                            subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env, start_new_session=True)
    sid = proc.pid
    chunks = {1: [], 2: []}

    def pump(stream, key):
        for block in iter(lambda: stream.read(1 << 16), b""):
            chunks[key].append(block)

    readers = [threading.Thread(target=pump, args=(proc.stdout, 1), daemon=True),
               threading.Thread(target=pump, args=(proc.stderr, 2), daemon=True)]
    for t in readers:
        t.start()
    if stdin_data is not None:
        def feed():
            try:
                proc.stdin.write(stdin_data)
                proc.stdin.close()
            except OSError:
                pass
        threading.Thread(target=feed, daemon=True).start()
    hung = []

    def kill():
        hung.append(True)
        try:
            os.killpg(sid, signal.SIGKILL)
        except OSError:
            pass
    timer = threading.Timer(hard_limit, kill)
    timer.start()
    start = time.monotonic()
    _, wstatus, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - start
    timer.cancel()
    proc.returncode = os.waitstatus_to_exitcode(wstatus)
    left = []
    deadline = time.monotonic() + 1.0
    while True:
        left = session_pids(sid)
        if not left or time.monotonic() > deadline:
            break
        time.sleep(0.1)
    if left:
        cmdlines = []
        for pid in left:
            try:
                cmdlines.append(Path(f"/proc/{pid}/cmdline").read_bytes()
                                .replace(b"\0", b" ").decode(errors="replace"))
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        left = cmdlines
    for t in readers:
        t.join(5)
    out = b"".join(chunks[1]).decode("utf-8", "replace")
    err = b"".join(chunks[2]).decode("utf-8", "replace")
    return (proc.returncode, out, err, usage.ru_utime + usage.ru_stime, wall, bool(hung), left)


def check(fmt, status, out, err, cpu, hung, left, cpu_bound) -> list[str]:
    problems = []
    if status not in (0, 2):
        problems.append("internal-error")
    if "Traceback" in err:
        problems.append("traceback")
    if cpu > cpu_bound:
        problems.append("over-cpu")
    if hung:
        problems.append("hang")
    if left:
        problems.append("process-left")
    if status != 0 and out:
        problems.append("stdout-on-refusal")
    if _CONTROL.search(err):
        problems.append("control-in-stderr")
    if any(not line.startswith("mmode: ") for line in err.splitlines()):
        problems.append("unprefixed-stderr")
    if status == 0:
        if _CONTROL.search(out):
            problems.append("control-in-stdout")
        if fmt == "html" and "<mmfz" in out.lower():
            problems.append("markup-html")
        if fmt == "markdown" and re.search(r"(?<!\\)<mmfz", _CODE.sub("", out), re.I):
            problems.append("markup-markdown")
        if fmt == "json":
            try:
                if "schema_version" not in json.loads(out):
                    problems.append("bad-json")
            except ValueError:
                problems.append("bad-json")
    return problems


def run_report(k, family, base, data, args) -> list[dict]:
    work = Path(args.out) / "work" / str(k)
    work.mkdir(parents=True, exist_ok=True)
    path = work / "report.json"
    path.write_bytes(data)
    env = dict(os.environ, TMPDIR=str(work), COLUMNS=str(args.columns))
    for key in ("MMODE_DEBUG", "NO_COLOR"):
        env.pop(key, None)
    chance = random.Random(f"{args.seed}:{k}:runs")
    records = []
    for fmt, wide in RUNS:
        wide = chance.random() < 0.5 if wide is None else wide
        stdin = chance.random() < 0.05
        cmd = [args.mmode, "report", "-" if stdin else str(path), "--format", fmt] + \
            (["--wide"] if wide else [])
        status, out, err, cpu, wall, hung, left = run(cmd, data if stdin else None, env,
                                                     args.hard_limit)
        problems = check(fmt, status, out, err, cpu, hung, left, args.cpu_bound)
        label = fmt + (" --wide" if wide else "")
        rec = {"k": k, "family": family, "base": base, "format": label, "stdin": stdin,
               "status": status, "cpu": round(cpu, 3), "wall": round(wall, 3),
               "problems": problems, "stderr": err[-1500:], "left": left,
               "bytes": len(data), "out_bytes": len(out)}
        records.append(rec)
        for problem in problems:
            folder = Path(args.out) / "failures" / problem
            folder.mkdir(parents=True, exist_ok=True)
            stem = f"{k}-{fmt}{'-wide' if wide else ''}"
            (folder / f"{stem}.json").write_bytes(data)
            (folder / f"{stem}.txt").write_text(
                f"{' '.join(cmd)}{' < ' + str(path) if stdin else ''}\nfamily {family}, "
                f"from {base}\nexit {status}, {cpu:.2f} s CPU, {wall:.2f} s wall\n"
                f"left: {left}\n--- stderr (tail)\n{err[-4000:]}\n--- stdout (head)\n"
                f"{out[:2000]}", errors="replace")
    shutil.rmtree(work, ignore_errors=True)
    return records


# ---------------------------------------------------------------- campaign

def summary(records, args, seconds) -> str:
    reports = len({r["k"] for r in records})
    out = [f"formatter fuzz: {reports} reports, {len(records)} runs of mmode report, seed "
           f"{args.seed}, {args.jobs} jobs, CPU bound {args.cpu_bound:g} s, hard limit "
           f"{args.hard_limit:g} s, {seconds:.0f} s"]
    statuses = sorted({r["status"] for r in records})
    out.append("\nformat            " + " ".join(f"{'exit ' + str(s):>8}" for s in statuses)
               + "   failing   max CPU s")
    by_format = defaultdict(list)
    for r in records:
        by_format[r["format"]].append(r)
    for fmt in sorted(by_format):
        rs = by_format[fmt]
        c = Counter(r["status"] for r in rs)
        out.append(f"{fmt:<17} " + " ".join(f"{c.get(s, 0):8d}" for s in statuses)
                   + f"   {sum(1 for r in rs if r['problems']):7d}   "
                   f"{max(r['cpu'] for r in rs):9.2f}")
    c = Counter(r["status"] for r in records)
    out.append(f"{'all':<17} " + " ".join(f"{c.get(s, 0):8d}" for s in statuses)
               + f"   {sum(1 for r in records if r['problems']):7d}   "
               f"{max(r['cpu'] for r in records):9.2f}")
    out.append("\nfamily      reports   runs exit 0   runs exit 2   failing runs")
    for fam in FAMILIES:
        rs = [r for r in records if r["family"] == fam]
        if rs:
            out.append(f"{fam:<10} {len({r['k'] for r in rs}):8d}  "
                       f"{sum(r['status'] == 0 for r in rs):12d}  "
                       f"{sum(r['status'] == 2 for r in rs):12d}  "
                       f"{sum(bool(r['problems']) for r in rs):13d}")
    problems = Counter(p for r in records for p in r["problems"])
    out.append("\nproblem              runs  first (report k, format)")
    for p, n in problems.most_common():
        first = min((r for r in records if p in r["problems"]), key=lambda r: r["k"])
        out.append(f"{p:<20} {n:5d}  {first['k']}, {first['format']}")
    if not problems:
        out.append("(none)")
    internal = sum(1 for r in records if {"internal-error", "traceback"} & set(r["problems"]))
    over = sum(1 for r in records if {"over-cpu", "hang"} & set(r["problems"]))
    left = sum(len(r["left"]) for r in records)
    out.append(f"\ninternal errors (exit 1 or traceback): {internal}; runs past "
               f"{args.cpu_bound:g} s CPU or killed: {over}; processes left: {left}")
    cpus = sorted(r["cpu"] for r in records)
    out.append(f"CPU per run: median {cpus[len(cpus) // 2]:.2f} s, 99% "
               f"{cpus[int(len(cpus) * 0.99)]:.2f} s, max {cpus[-1]:.2f} s")
    reasons = Counter(re.sub(r"\d+", "N", re.sub(r"'[^']*'", "'...'", (
        r["stderr"].strip().splitlines() or [""])[-1].split(": ", 2)[-1]))[:100]
        for r in records if r["status"] == 2)
    if reasons:
        out.append("\nexit 2 messages (numbers as N, the 12 most frequent)")
        for why, n in reasons.most_common(12):
            out.append(f"{n:6d}  {why}")
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, default=1000, help="reports (5 runs each)")
    parser.add_argument("--seed", default="23")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--out", default="fuzz-formatters-out")
    parser.add_argument("--cpu-bound", type=float, default=10.0,
                        help="a run over this many CPU seconds is a problem")
    parser.add_argument("--hard-limit", type=float, default=60.0,
                        help="SIGKILL a run still going after this many wall seconds")
    parser.add_argument("--columns", type=int, default=100, help="COLUMNS for the runs")
    beside = Path(sys.executable).with_name("mmode")
    parser.add_argument("--mmode", default=str(beside) if beside.exists() else shutil.which("mmode"))
    parser.add_argument("--show", type=int, metavar="K", help="write report K to stdout and exit")
    args = parser.parse_args(argv)
    if args.show is not None:
        family, base, data = generate(random.Random(f"{args.seed}:{args.show}"))
        sys.stdout.buffer.write(data)
        print(f"\n# family {family}, from {base}", file=sys.stderr)
        return 0
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = out / "results.jsonl"
    meta = {"seed": args.seed, "cpu_bound": args.cpu_bound, "columns": args.columns}
    if (out / "meta.json").exists() and json.loads((out / "meta.json").read_text()) != meta:
        raise SystemExit(f"{out} holds a campaign with other settings; use another --out")
    (out / "meta.json").write_text(json.dumps(meta))
    records = []
    if results.exists():
        records = [json.loads(line) for line in results.read_text().splitlines() if line.strip()]
    done = {r["k"] for r in records}
    lock = threading.Lock()
    start = time.monotonic()

    def work(k):
        family, base, data = generate(random.Random(f"{args.seed}:{k}"))
        recs = run_report(k, family, base, data, args)
        with lock, results.open("a") as f:
            for r in recs:
                f.write(json.dumps(r) + "\n")
            records.extend(recs)
            n = len({r["k"] for r in records})
            if n % 20 == 0:
                bad = sum(1 for r in records if r["problems"])
                print(f"{n}/{args.count} reports, {bad} failing runs, "
                      f"{time.monotonic() - start:.0f} s", file=sys.stderr, flush=True)

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(work, [k for k in range(args.count) if k not in done]))
    records = [r for r in records if r["k"] < args.count]
    print(summary(sorted(records, key=lambda r: (r["k"], r["format"])), args,
                  time.monotonic() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
