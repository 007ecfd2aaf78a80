"""Generators of hostile and random specs, and the checks every run must pass:
shared by the fuzz test (tests/test_fuzz.py, driven by hypothesis) and the long
campaign through the real CLI (bench/fuzz.py, driven by random.Random).

Every generator takes a random.Random or hypothesis' st.randoms() and uses only
random(), randint() and choice(), so that hypothesis can drive it.
"""

from __future__ import annotations

import json
import os
import re
import signal
import time
from functools import lru_cache
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
MAX_STDERR_LINES = 100
# ---------------------------------------------------------------- generators

NAMES = ["x", "y", "z", "t", "u", "w", "c1", "s1", "c2", "s2", "x1", "y_2"]
# Valid names that collide with what mmode or Singular use: the field generator a,
# the internal v1, the point ids, Singular's reserved words.
TRICKY_NAMES = ["a", "v1", "v2", "q1", "T", "ring", "dim", "std", "minpoly", "basering",
                "par", "i", "e", "Q"]
BAD_NAMES = ["2y", "_x", "x y", "x-1", "é", "x\x00", "X" * 33, "", "x;", "a(1)", "\u202ex"]
FREE_TEXT = ["plain text", "\x1b[2J\x1b[H cleared", "\x1b]0;pwned\x07 title", "bidi \u202eevil",
             "nul \x00 inside", "bell \x07", "cr \r overwrite", "C1 \x9b31m red",
             'x"); system("sh", "touch pwned"); //', "\ufeffbom", "zero\u200bwidth",
             "long " * 2000, "tab\tand\vvtab", "\U0001F600 emoji", "del \x7f"]
SPECIAL_STRINGS = [
    "\x00", "\x1b", "\x1b[31m", "\x07", "\x0c", "\x7f", "\x85", "\u2028", "\u202e",
    "\ufeff", "\ud7ff", "\U0010ffff", "!!python/object/apply:os.system ['touch pwned'] ",
    "!!python/name:os.system ", "!!binary aGVsbG8= ", "!!set {a, b} ", "!!str ", "!!int ",
    "!!float ", "!!timestamp 2001-12-14 ", "!local ", "!<tag:yaml.org,2002:str> ", "&anchor ",
    "*anchor", "<<: *anchor\n", "? ", "| ", "> ", "--- ", "\n...\n", "%YAML 1.1\n",
    "%TAG ! tag:evil.com,2000:\n", "[" * 200, "{" * 200, "- " * 200, "~", "null", ".inf",
    ".nan", "1e999", "0x1F", "0o17", "1_000", "True", "9" * 1200, "1/0", "0/0", "-0",
    "x^99999999999999999999", "(x+y+1)^61*(x+y+1)^61", "(10^64)^64", "x**64", "\t",
    "\r\n", " # comment", "'", '"', "\\", "=", ";", "//", "$(touch pwned)", "`id`",
]
# The cases issue 12 names, and other known-hostile inputs, with the exit status each
# must give (2: refused as bad input; 0: a valid spec, analysed): part of the test.
BOMB = "(x+y+1)^61*(x+y+1)^61 - x"
HOSTILE = {
    "expansion-bomb": (2, f"name: t\nvariables: [x, y]\nequations: ['{BOMB}']\n"),
    "4097-digit-coefficient": (0, "name: t\nvariables: [x]\nequations: ['(10^64)^64 * x - 1']\n"),
    "linkage-ground-1/0": (2, "name: t\nplanar_linkage:\n  ground: {O: [0, 0], D: [1/0, 0]}\n"
                              "  bodies:\n    crank: {O: [0, 0], A: [1, 0]}\n"
                              "    coupler: {A: [0, 0], B: [1, 0]}\n    rocker: {B: [0, 0], D: [1, 0]}\n"),
    "linkage-body-0/0": (2, "name: t\nplanar_linkage:\n  ground: {O: [0, 0], D: [1, 0]}\n"
                            "  bodies:\n    crank: {O: [0, 0], A: [0/0, 0]}\n"
                            "    coupler: {A: [0, 0], B: [1, 0]}\n    rocker: {B: [0, 0], D: [1, 0]}\n"),
    "linkage-direction-1/0": (2, "name: t\nplanar_linkage:\n  ground: {O: [0, 0]}\n  bodies:\n"
                                 "    crank: {O: [0, 0], A: [1, 0]}\n    rod: {A: [0, 0], B: [2, 0]}\n"
                                 "  prismatic:\n    - {point: B, guide: ground, through: [0, 0], "
                                 "direction: [1/0, 0], variable: x}\n"),
    "linkage-zero-direction": (2, "name: t\nplanar_linkage:\n  ground: {O: [0, 0]}\n  bodies:\n"
                                  "    crank: {O: [0, 0], A: [1, 0]}\n    rod: {A: [0, 0], B: [2, 0]}\n"
                                  "  prismatic:\n    - {point: B, guide: ground, through: [0, 0], "
                                  "direction: [0, 0], variable: x}\n"),
    "linkage-slider-on-no-body": (2, "name: t\nplanar_linkage:\n  ground: {O: [0, 0], D: [1, 0]}\n"
                                     "  bodies:\n    crank: {O: [0, 0], A: [1, 0]}\n"
                                     "    rocker: {A: [0, 0], D: [1, 0]}\n  prismatic:\n"
                                     "    - {point: Z, guide: ground, through: [0, 0], "
                                     "direction: [1, 0], variable: x}\n"),
    "linkage-open-chain": (2, "name: t\nplanar_linkage:\n  ground: {O: [0, 0]}\n  bodies:\n"
                              "    crank: {O: [0, 0], A: [1, 0]}\n"),
    "parameter-1/0": (2, "name: t\nvariables: [x]\nparameters: {r: 1/0}\nequations: [x - r]\n"),
    "nul-in-file": (2, "name: t\x00\nvariables: [x]\nequations: [x]\n"),
    "esc-in-file-key": (2, "name: t\nvariables: [x]\nequations: [x]\n\x1b[2J: 1\n"),
    "yaml-tag-apply": (2, "name: !!python/object/apply:os.system ['touch pwned']\n"
                          "variables: [x]\nequations: [x]\n"),
    "yaml-tag-on-mapping": (2, "name: t\nvariables: [x]\nequations: [x^2 - 1]\n"
                               "expected: !!python/object:os.system {}\n"),
    "yaml-tag-on-string": (2, "name: !!str t\nvariables: [x]\nequations: [x^2 - 1]\n"),
    "yaml-alias": (2, "name: &n t\nsource: *n\nvariables: [x]\nequations: [x]\n"),
    "deep-nesting": (2, "name: t\nvariables: [x]\nequations: " + "[" * 5000 + "]" * 5000 + "\n"),
    "deep-parentheses": (2, "name: t\nvariables: [x]\nequations: ['" + "(" * 100 + "x"
                            + ")" * 100 + "']\n"),
    "huge-exponent": (2, "name: t\nvariables: [x]\nequations: ['x^99999999999999999999']\n"),
    "huge-literal": (2, "name: t\nvariables: [x]\nequations: ['" + "9" * 1001 + " * x']\n"),
    "terminal-escapes-in-text": (0, 'name: "\\e]0;pwned\\a\\e[2J"\nsource: "\\u202eevil"\n'
                                    'description: "\\x9b31m"\nvariables: [x]\nequations: [x^2 - 1]\n'),
    "variable-named-a": (0, "name: t\nvariables: [a, x]\nequations: ['a^2 - 3', 'x - a']\n"),
    "not-utf8": (2, b"name: t\xff\nvariables: [x]\nequations: [x]\n"),
    "utf16": (2, "name: t\nvariables: [x]\nequations: [x]\n".encode("utf-16")),
    "empty": (2, ""),
    "only-a-scalar": (2, "42\n"),
    # Grashof 4-bar whose ground pivot is out of reach: no real point, decided by the
    # real-points certificate (issue 12: 41 s of Python in its Sturm count).
    "grashof-far-ground": (0, "name: t\nplanar_linkage:\n  ground: {O: [0, 0], D: [0, 40]}\n"
                              "  bodies:\n    crank: {O: [0, 0], A: [2, 0]}\n"
                              "    coupler: {A: [0, 0], B: [4, 0]}\n    rocker: {B: [0, 0], D: [3, 0]}\n"),
}


def hostile(label: str) -> tuple[int, bytes]:
    """(the exit status it must give, the file content) of a known-hostile spec."""
    status, data = HOSTILE[label]
    return status, data.encode("utf-8") if isinstance(data, str) else data



@lru_cache(maxsize=None)
def corpus() -> tuple[str, ...]:
    """The real specs: the library and the golden cases."""
    files = sorted(ROOT.glob("mechanisms/*.yaml")) + sorted(ROOT.glob("tests/golden/*/spec.yaml"))
    return tuple(f.read_text(encoding="utf-8") for f in files)


def rational(rng, hostile: float = 0.05) -> str:
    """An exact rational as spec text; now and then a hostile one."""
    if rng.random() < hostile:
        return rng.choice(["1/0", "0/0", "-0", "9" * rng.choice([30, 400, 1001]), "1e5",
                           ".5", "1/-2", "0.", "2^3", "1/3/4", "0x10", "1_0", "+3"])
    r = rng.random()
    if r < 0.5:
        return str(rng.randint(-3, 5))
    if r < 0.8:
        return f"{rng.randint(-5, 5)}/{rng.randint(1, 7)}"
    return f"{rng.randint(-2, 2)}.{rng.choice(['5', '25', '125', '1'])}"


def expression(rng, symbols: list[str], depth: int = 0, hostile: float = 0.05) -> str:
    """A polynomial text from a small grammar: sums, products and powers of
    symbols and rationals (division by constants, `**`, unary signs)."""
    r = rng.random()
    if depth >= 3 or r < 0.35:
        if symbols and rng.random() < 0.75:
            return rng.choice(symbols)
        return rational(rng, hostile)
    if r < 0.6:
        parts = [expression(rng, symbols, depth + 1, hostile) for _ in range(rng.randint(2, 3))]
        text = parts[0]
        for p in parts[1:]:
            text += rng.choice([" + ", " - ", "+", "-"]) + p
        return f"({text})" if rng.random() < 0.5 else text
    if r < 0.85:
        left = expression(rng, symbols, depth + 1, hostile)
        right = expression(rng, symbols, depth + 1, hostile)
        if rng.random() < 0.1:
            return f"{left}/{rational(rng, hostile)}"
        return f"{left}*{right}" if rng.random() < 0.8 else f"({left})*({right})"
    k = rng.randint(0, 3)
    if rng.random() < hostile:
        k = rng.choice([61, 64, 65, 1000, 10 ** 20])
    return f"({expression(rng, symbols, depth + 1, hostile)}){rng.choice(['^', '**'])}{k}"


def grammar_spec(rng, hostile: float = 0.05) -> str:
    """A spec with variables, angles, parameters and equations from the grammar."""
    pool = NAMES + TRICKY_NAMES
    variables = []
    big = rng.random() < 0.15  # enough variables and equations to keep Singular busy
    for _ in range(rng.randint(4, 8) if big else rng.randint(1, 4)):
        name = rng.choice(BAD_NAMES) if rng.random() < hostile else rng.choice(pool)
        if name not in variables or rng.random() < hostile:
            variables.append(name)
    spec: dict = {"name": rng.choice(FREE_TEXT) if rng.random() < 0.1 else "fuzz"}
    if rng.random() < 0.1:
        spec["source"] = rng.choice(FREE_TEXT)
    if rng.random() < 0.1:
        spec["description"] = rng.choice(FREE_TEXT)
    spec["variables"] = variables
    if len(variables) >= 2 and rng.random() < 0.3:
        spec["angles"] = [[variables[0], variables[1]]]
    params = {}
    if rng.random() < 0.3:
        for _ in range(rng.randint(1, 2)):
            params[rng.choice(["r", "l", "h", "k"])] = rational(rng, hostile)
        spec["parameters"] = params
    symbols = variables + list(params)
    equations = []
    for _ in range(rng.randint(3, 6) if big else rng.randint(1, 3)):
        eq = expression(rng, symbols, -1 if big else 0, hostile)
        if rng.random() < 0.1:
            eq += " = " + expression(rng, symbols, 1, hostile)
        equations.append(eq)
    spec["equations"] = equations
    return yaml.safe_dump(spec, sort_keys=False, allow_unicode=rng.random() < 0.5, width=10 ** 6)


def linkage_spec(rng, hostile: float = 0.05) -> str:
    """A planar_linkage spec: a chain of bodies from ground point O to D, maybe a
    slider; coordinates are rationals, now and then 1/0, 0/0 or huge."""

    def coordinate():
        if rng.random() < 0.7:
            return rng.randint(-2, 3)
        return rational(rng, hostile)

    def point():
        return [coordinate(), coordinate()]

    n = rng.randint(1, 3)
    ground = {"O": [0, 0], "D": point()}
    bodies = {}
    ends = ["O"] + [f"P{k}" for k in range(1, n)] + ["D"]
    for k in range(n):
        name = f"b{k}" if rng.random() > hostile else rng.choice(BAD_NAMES + ["ground"])
        bodies[name] = {ends[k]: [0, 0], ends[k + 1]: [rng.randint(1, 3), 0]}
        if rng.random() < 0.2:
            bodies[name]["M"] = point()
    linkage: dict = {"ground": ground, "bodies": bodies}
    if rng.random() < 0.3:
        guide = rng.choice(["ground"] + list(bodies) + ["nowhere"])
        linkage["prismatic"] = [{
            "point": rng.choice(ends + ["Z"]), "guide": guide, "through": point(),
            "direction": [0, 0] if rng.random() < hostile else point(),
            "variable": rng.choice(["x", "c_b0", "d"])}]
        if rng.random() < 0.5:
            del ground["D"]
    return yaml.safe_dump({"name": "fuzz linkage", "planar_linkage": linkage},
                          sort_keys=False, width=10 ** 6, default_flow_style=rng.random() < 0.5)


_TOKENS = re.compile(r"\w+|\s+|[^\w\s]", re.UNICODE)


def mutate_text(rng, text: str) -> str:
    """1-4 token or line mutations: delete, duplicate or replace a token, insert a
    hostile string (controls, tags, anchors, nesting, huge numbers), shuffle lines."""
    for _ in range(rng.randint(1, 4)):
        tokens = _TOKENS.findall(text) or [""]
        k = rng.randint(0, len(tokens) - 1)
        op = rng.randint(0, 7)
        if op == 0:
            del tokens[k]
        elif op == 1:
            tokens.insert(k, tokens[k])
        elif op == 2:
            tokens[k] = rng.choice(tokens)
        elif op in (3, 4):
            tokens.insert(k, rng.choice(SPECIAL_STRINGS))
        elif op == 5:
            tokens[k] = rng.choice(["[1, 2]", "{a: 1}", "true", "~", "12", "1.5e3", "-", "''",
                                    "x", "[]", "{}", "!!binary aGk=", rational(rng, 0.5)])
        text = "".join(tokens)
        if op in (6, 7):
            lines = text.split("\n")
            i, j = rng.randint(0, len(lines) - 1), rng.randint(0, len(lines) - 1)
            if op == 6:
                lines.insert(j, lines[i])  # a duplicate key, or a line out of place
            else:
                lines[i] = rng.choice(["", "  ", "\t"]) + lines[i].lstrip()
            text = "\n".join(lines)
    return text


def mutate_bytes(rng, data: bytes) -> bytes:
    """Byte-level damage: bad UTF-8, NUL and control bytes, truncation, BOM, CRLF."""
    data = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        k = rng.randint(0, len(data))
        op = rng.randint(0, 5)
        if op == 0 and data:
            data[min(k, len(data) - 1)] = rng.randint(0, 255)
        elif op == 1:
            data[k:k] = rng.choice([b"\xff", b"\xc3\x28", b"\xed\xa0\x80", b"\x00", b"\x1b[2J",
                                    b"\xe2\x80\xae", b"\xc2\x9b", b"\xf4\x90\x80\x80"])
        elif op == 2:
            del data[k:]
        elif op == 3:
            data[0:0] = rng.choice([b"\xef\xbb\xbf", b"\xff\xfe", b"\xfe\xff"])
        elif op == 4:
            data = bytearray(bytes(data).replace(b"\n", rng.choice([b"\r\n", b"\r", b"\x85"])))
        else:
            data[k:k] = bytes([rng.randint(0, 31)])
    return bytes(data)


FAMILIES = ("grammar", "linkage", "mutated", "bytes", "hostile")
WEIGHTS = (0.3, 0.2, 0.3, 0.1, 0.1)


def generate(rng, families=FAMILIES) -> tuple[str, bytes]:
    """One spec as (family, file content)."""
    r, total = rng.random() * sum(WEIGHTS[FAMILIES.index(f)] for f in families), 0.0
    family = families[-1]
    for f in families:
        total += WEIGHTS[FAMILIES.index(f)]
        if r < total:
            family = f
            break
    if family == "grammar":
        return family, grammar_spec(rng).encode("utf-8")
    if family == "linkage":
        return family, linkage_spec(rng).encode("utf-8")
    base = rng.choice(corpus() + (grammar_spec(rng, 0.0), linkage_spec(rng, 0.0)))
    if family == "mutated":
        return family, mutate_text(rng, base).encode("utf-8", "surrogatepass")
    if family == "bytes":
        return family, mutate_bytes(rng, base.encode("utf-8"))
    _, data = hostile(rng.choice(sorted(HOSTILE)))
    if rng.random() < 0.5:
        data = mutate_text(rng, data.decode("utf-8", "replace")).encode("utf-8", "surrogatepass")
    return family, data


# ---------------------------------------------------------------- checks

_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
_FILE_LEVEL = ("the spec is ", "cannot read the spec")


def has_yaml_tag(data: bytes) -> bool:
    """Whether the file uses an explicit YAML tag (``!!str``, ``!local`` ...)."""
    try:
        return any(isinstance(t, yaml.TagToken) for t in yaml.scan(data.decode("utf-8")))
    except (yaml.YAMLError, UnicodeDecodeError, RecursionError):
        return False


def check(status: int, stdout: str, stderr: str, seconds: float, *, timeout: float,
          spec_name: str, data: bytes = b"", output_format: str = "json") -> list[str]:
    """The problems of one run of `mmode analyze SPEC --format FORMAT` (empty: fine)."""
    problems = []
    lines = stderr.splitlines()
    if status == 1:
        problems.append("internal-error")
    elif status not in (0, 2, 3, 4):
        problems.append(f"exit-{status}")
    if "Traceback" in stderr:
        problems.append("traceback")
    if len(lines) > MAX_STDERR_LINES:
        problems.append("too-many-lines")
    if status in (2, 3) and any(not line.startswith("mmode: ") for line in lines):
        problems.append("unprefixed-line")
    if status == 2:
        prefix = f"mmode: {spec_name}:"
        for line in lines:
            rest = line[len(prefix):] if line.startswith(prefix) else None
            if rest is None or not (re.match(r"\d+:\d+: ", rest) or
                                    rest.lstrip().startswith(_FILE_LEVEL)):
                problems.append("no-position")
                break
    if _CONTROL.search(stderr):
        problems.append("control-char-in-stderr")
    if status in (0, 4) and output_format == "json":
        try:
            if "schema_version" not in json.loads(stdout):
                problems.append("bad-json")
        except ValueError:
            problems.append("bad-json")
    if status in (0, 4):
        if _CONTROL.search(stdout):
            problems.append("control-char-in-stdout")
        if data and has_yaml_tag(data):
            problems.append("yaml-tag-accepted")
    elif stdout.strip():
        problems.append("stdout-on-error")
    if seconds > timeout + 5:
        problems.append("over-time")  # --timeout, or the whole-analysis bound, plus 5 s
    return problems


def singular_pids(folder: str) -> list[int]:
    """Live Singular processes whose working folder is in ``folder`` (mmode puts
    every Singular's cwd under TMPDIR; orphans keep it)."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            exe = os.readlink(f"/proc/{entry}/exe")
            cwd = os.readlink(f"/proc/{entry}/cwd")
        except OSError:  # gone, a zombie, or a kernel thread
            continue
        if os.path.basename(exe.replace(" (deleted)", "")) == "Singular" and \
                (cwd + "/").startswith(folder.rstrip("/") + "/"):
            found.append(int(entry))
    return found


def reap_singulars(folder: str, grace: float = 2.0) -> list[str]:
    """Wait up to ``grace`` s for the Singulars of a finished run to go; kill those
    still there (by pid) and return their command lines."""
    deadline = time.monotonic() + grace
    while True:
        pids = singular_pids(folder)
        if not pids or time.monotonic() > deadline:
            break
        time.sleep(0.1)
    left = []
    for pid in pids:
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                left.append(f.read().replace(b"\0", b" ").decode(errors="replace").strip())
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    return left
