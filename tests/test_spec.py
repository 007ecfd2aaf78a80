"""Spec validation: one clear line per problem, with file:line:col, all at once."""

import time
from fractions import Fraction

import pytest

from mmode.cli import run_analyze
from mmode.errors import EXIT_BAD_INPUT, SpecError
from mmode.spec.reader import load_spec, parse_spec_text, schema_json
from conftest import FIXTURES, ROOT


def problems(name):
    with pytest.raises(SpecError) as e:
        load_spec(FIXTURES / name)
    prefix = str(FIXTURES / name)
    return [line.replace(prefix, "F") for line in e.value.problems]


@pytest.mark.parametrize("fixture, expected", [
    ("unknown-key.yaml",
     ["F:4:1: equation: unknown key (known keys: name, description, source, variables, "
      "angles, rotations, symmetries, parameters, equations, planar_linkage, "
      "spatial_linkage, drawing, expected)"]),
    ("undefined-symbol.yaml", ["F:5:5: equations[1]: undefined symbol 'z' (column 5 of the equation)"]),
    ("duplicate-variable.yaml", ["F:2:19: variables[2]: duplicate variable 'x'"]),
    ("non-polynomial-term.yaml",
     ["F:4:5: equations[0]: 'sin(...)' is not a polynomial term (only + - * / ^ and "
      "parentheses) (column 1 of the equation)"]),
    ("division-by-variable.yaml",
     ["F:4:5: equations[0]: division by a non-constant is not polynomial (column 2 of the equation)"]),
    ("yaml-syntax-error.yaml", ["F:3:10: YAML error: expected ',' or ']', but got ':'"]),
    ("alias-bomb.yaml", ["F:3:8: YAML error: YAML aliases (*name) are not allowed in a spec"]),
    ("empty-system.yaml", ["F:3:12: equations: needs at least 1 item"]),
    ("wrong-types.yaml", ["F:1:7: name: must be a string", "F:2:12: variables: must be a list",
                          "F:4:5: equations[0]: must be a string"]),
    ("several-problems.yaml", [
        "F:2:16: variables[1]: '2y' is not a valid name (a letter, then letters, digits or _, "
        "at most 32 characters)",
        "F:4:6: parameters.r: 'one half' is not an exact rational (write 1/2, -3, 5/4 or 0.25)",
    ]),
    ("nul-character.yaml", ["F:3:17: YAML error: control character U+0000 is not allowed in a spec"]),
    ("yaml-tags.yaml", [
        "F:1:7: name: must be a string",
        "F:3:13: equations[0]: must be a string",
        "F:1:7: name: YAML tags are not allowed in a spec",
        "F:2:12: variables: YAML tags are not allowed in a spec",
        "F:3:13: equations[0]: YAML tags are not allowed in a spec",
    ]),
])
def test_bad_spec_messages(fixture, expected):
    assert problems(fixture) == expected


def text_problems(text):
    """Every problem reported for spec text given as t.yaml."""
    with pytest.raises(SpecError) as e:
        parse_spec_text(text, "t.yaml")
    return e.value.problems


def test_semantic_problems_are_all_reported():
    text = ("name: t\nvariables: [x, y]\nparameters: {x: 1}\nangles: [[x, w]]\n"
            "equations:\n  - x^2 + 1/y\n  - q\n")
    assert text_problems(text) == [
        "t.yaml:3:17: parameters.x: 'x' is already a variable",
        "t.yaml:4:14: angles[0][1]: undefined variable 'w'",
        "t.yaml:6:5: equations[0]: division by a non-constant is not polynomial (column 8 of the equation)",
        "t.yaml:7:5: equations[1]: undefined symbol 'q' (column 1 of the equation)",
    ]


def test_empty_system_after_parsing():
    with pytest.raises(SpecError) as e:
        parse_spec_text("name: t\nvariables: [x]\nequations: ['0', '1 - 1']\n", "t.yaml")
    assert e.value.problems == [
        "t.yaml:3:13: equations[0]: the equation is identically zero",
        "t.yaml:3:18: equations[1]: the equation is identically zero",
    ]


def test_constant_system_is_refused():
    with pytest.raises(SpecError) as e:
        parse_spec_text("name: t\nvariables: [x]\nequations: ['2']\n", "t.yaml")
    assert e.value.problems == ["t.yaml:3:12: equations: the system has no equation in the variables"]


def test_parameters_and_angles():
    m = parse_spec_text("name: t\nvariables: [c, s, x]\nangles: [[c, s]]\n"
                        "parameters: {r: 1/2, k: -3, d: 0.25}\nequations: ['c - r*x + k*d']\n")
    assert m.parameters == {"r": Fraction(1, 2), "k": Fraction(-3), "d": Fraction(1, 4)}
    assert len(m.equations) == 2 and m.equation_texts[1] == "c^2 + s^2 - 1"


def test_missing_file():
    with pytest.raises(SpecError) as e:
        load_spec(FIXTURES / "no-such-file.yaml")
    assert e.value.problems == [f"{FIXTURES / 'no-such-file.yaml'}: cannot read the spec: "
                                "No such file or directory"]


def test_cli_bad_input_is_one_line_and_exit_2(capsys):
    status = run_analyze(FIXTURES / "non-polynomial-term.yaml")
    captured = capsys.readouterr()
    assert status == EXIT_BAD_INPUT
    assert captured.out == ""
    assert captured.err.count("\n") == 1 and "Traceback" not in captured.err
    assert captured.err.startswith("mmode: ")


def test_schema_file_is_current():
    assert (ROOT / "mechanisms" / "spec.schema.json").read_text() == schema_json()


def test_every_mechanism_validates():
    for path in sorted((ROOT / "mechanisms").glob("*.yaml")):
        load_spec(path)


def _one_problem(text):
    return text_problems(text)[0]


@pytest.mark.parametrize("text, message", [
    # found in review: each used to end in an internal error or to run unbounded
    ("name: t\nvariables: [x, y]\nequations: ['((x^64)^64)^64 - y']\n", "total degree above 256"),
    ("name: t\nvariables: [x]\nequations: ['((((9^64)^64)^64)^64)*x']\n", "a coefficient is too large"),
    ("name: t\nvariables: [a,b,c,d,e,f,g,h]\nequations: ['(a+b+c+d+e+f+g+h+1)^64']\n",
     "polynomial too large"),
    ("name: t\nvariables: [x]\nequations: ['" + "9" * 1200 + "*x - 1']\n",
     "a number with more than 1000 digits"),
    ("name: t\nvariables: [x]\nparameters: {a: !!int abc}\nequations: [x]\n",
     "'abc' is not an exact rational"),
    ("name: t\nvariables: [x]\nequations: [x]\nexpected: {radical: !!bool maybe}\n",
     "'maybe' is not true or false"),
    ("name: t\nvariables: [x]\nequations: " + "[" * 2000 + "]" * 2000 + "\n",
     "nested too deeply"),
    ("name: t\nvariables: [\"x\\n\", y]\nequations: [y]\n", "is not a valid name"),
    ("name: t\nvariables: [x]\nparameters: {a: 0x10}\nequations: [x - a]\n",
     "'0x10' is not an exact rational"),
    ("name: t\nvariables: [x]\nparameters: {a: 1_0}\nequations: [x - a]\n",
     "'1_0' is not an exact rational"),
    ("name: t\nvariables: [x]\nequations: ['\u0663*x']\n", "is not allowed"),
])
def test_hostile_specs_are_refused_cleanly(text, message):
    assert message in _one_problem(text)


def test_long_sign_chains_are_fine():
    m = parse_spec_text("name: t\nvariables: [x]\nequations: ['" + "-" * 5000 + "x']\n")
    assert len(m.equations) == 1
    m = parse_spec_text("name: t\nvariables: [x]\nequations: ['" + "-(" * 40 + "x" + ")" * 40 + "']\n")
    assert len(m.equations) == 1


def test_integer_parameters_are_read_as_decimal_text():
    m = parse_spec_text("name: t\nvariables: [x]\nparameters: {a: 010}\nequations: [x - a]\n")
    assert m.parameters == {"a": Fraction(10)}


def test_schema_and_semantic_problems_together():
    text = "name: t\nvariables: [c, s, q]\nangles: [c, [c, c], [q, w]]\nequations: [c + z]\n"
    assert text_problems(text) == [
        "t.yaml:3:10: angles[0]: must be a list",
        "t.yaml:3:13: angles[1]: a pair needs two different variables",
        "t.yaml:3:25: angles[2][1]: undefined variable 'w'",
        "t.yaml:4:13: equations[0]: undefined symbol 'z' (column 5 of the equation)",
    ]


@pytest.mark.parametrize("text, expected", [
    # a character PyYAML refuses: one line with line and column, not a byte position
    ("name: t\nvariables: [x]\nequations: [x]\nfoo: \x00\n",
     "t.yaml:4:6: YAML error: control character U+0000 is not allowed in a spec"),
    ("name: t\x07\nvariables: [x]\nequations: [x]\n",
     "t.yaml:1:8: YAML error: control character U+0007 is not allowed in a spec"),
    ("name: t\r\nvariables: [x]\r\nequations: [x\x1b]\r\n",
     "t.yaml:3:14: YAML error: control character U+001B is not allowed in a spec"),
    ("\ufeffname: t\x9b\nvariables: [x]\nequations: [x]\n",  # PyYAML counts no column for a BOM
     "t.yaml:1:8: YAML error: control character U+009B is not allowed in a spec"),
    ("name: t\x85variables: [\x00]\nequations: [x]\n",  # NEL is a line break in YAML 1.1
     "t.yaml:2:13: YAML error: control character U+0000 is not allowed in a spec"),
    ("name: t\nvariables: [x]\nequations: [x]\ndescription: \ufffe\n",
     "t.yaml:4:14: YAML error: character U+FFFE is not allowed in a spec"),
    # every explicit tag, whatever its value
    ("name: !!str t\nvariables: [x]\nequations: [x]\n",
     "t.yaml:1:7: name: YAML tags are not allowed in a spec"),
    ("name: ! t\nvariables: [x]\nequations: [x]\n",
     "t.yaml:1:7: name: YAML tags are not allowed in a spec"),
    ("--- !!map\nname: t\nvariables: [x]\nequations: [x]\n",
     "t.yaml:1:5: (top level): YAML tags are not allowed in a spec"),
    # other YAML errors: one line each, with line and column
    ("name: t\nvariables: [x]\nequations: " + "[" * 2000 + "]" * 2000 + "\n",
     "t.yaml:3:44: YAML error: the document is nested too deeply (more than 32 levels)"),
    ("name: &a t\nsource: &a u\nvariables: [x]\nequations: [x]\n",
     "t.yaml:2:9: YAML error: duplicate YAML anchor &a"),
    ('name: t\nvariables: [x]\nequations: [x]\n"a\\nb\\e[2J": 1\n',
     "t.yaml:4:1: 'a\\nb\\x1b[2J': unknown key (known keys: name, description, source, "
     "variables, angles, rotations, symmetries, parameters, equations, planar_linkage, "
     "spatial_linkage, drawing, expected)"),
])
def test_yaml_problems_are_one_line_with_line_and_column(text, expected):
    assert text_problems(text)[0] == expected


@pytest.mark.parametrize("line, problem", [
    ("name: !!python/object/apply:os.system ['touch pwned']", "t.yaml:1:7: name: must be a string"),
    ("description: !!binary aGVsbG8=", "t.yaml:1:14: description: must be a string"),
    ("parameters: {r: !foo 1}", "t.yaml:1:17: parameters.r: must be an integer or a number or a string"),
    ("expected: {modes: !!int ''}", "t.yaml:1:19: expected.modes: '' is not an integer"),  # IndexError
])
def test_tagged_values_are_refused_after_their_other_problems(line, problem):
    text = line + ("\n" if line.startswith("name:") else "\nname: t\n") + "variables: [x]\nequations: [x]\n"
    where, key = problem.split(": ")[:2]
    assert text_problems(text) == [problem, f"{where}: {key}: YAML tags are not allowed in a spec"]


def test_a_file_that_is_not_utf8_says_where(tmp_path):
    spec = tmp_path / "latin1.yaml"
    spec.write_bytes(b"name: t\nsource: Universit\xe9\nvariables: [x]\nequations: [x]\n")
    with pytest.raises(SpecError) as e:
        load_spec(spec)
    assert e.value.problems == [f"{spec}:2:18: the spec is not UTF-8 text (byte 0xE9)"]


def test_cli_reports_a_control_character_on_one_line(capsys):
    status = run_analyze(FIXTURES / "nul-character.yaml")
    err = capsys.readouterr().err
    assert status == EXIT_BAD_INPUT
    assert err == (f"mmode: {FIXTURES / 'nul-character.yaml'}:3:17: YAML error: control "
                   "character U+0000 is not allowed in a spec\n")


def test_parameters_that_divide_by_zero():
    text = "name: t\nvariables: [x]\nparameters: {r: 1/0, k: 0/0}\nequations: [x - r*k]\n"
    assert text_problems(text) == [  # and no "undefined symbol 'r'" after them
        "t.yaml:3:17: parameters.r: '1/0' divides by zero",
        "t.yaml:3:25: parameters.k: '0/0' divides by zero",
    ]


TOO_LARGE = ("polynomial too large to expand (more than 50000 term operations for all the "
             "equations of the spec)")


def test_expansion_work_is_bounded_for_the_whole_spec():
    one = "name: t\nvariables: [x, y]\nequations: ['(x+y+1)^61*(x+y+1)^61 - x']\n"
    assert text_problems(one) == [f"t.yaml:3:13: equations[0]: {TOO_LARGE} (column 9 of the equation)"]
    # each needs 22,017 units: any two are fine, the third is refused, and only it
    three = "name: t\nvariables: [x, y]\nequations:\n" + "  - (x+y+1)^30 - x\n" * 3
    assert text_problems(three) == [f"t.yaml:6:5: equations[2]: {TOO_LARGE} (column 9 of the equation)"]
    assert len(parse_spec_text(three.replace("  - (x+y+1)^30 - x\n", "", 1)).equations) == 2


@pytest.mark.parametrize("text, expected", [
    # each of these used to be read, or to run for seconds
    ("name: t\nvariables: [x]\nequations: [x]\nexpected: {mode_dimensions: [" + "1, " * 5000 + "1]}\n",
     "t.yaml:4:14991: YAML error: the spec has more than 5000 YAML values"),  # item 4,988
    ("name: t\nvariables: [x]\nequations: [x]\n" + "\n" * (256 << 10),
     "t.yaml: the spec is larger than 262144 bytes"),
    ("name: t\nvariables: [x]\nequations:\n" + ("  - 'x" + " " * 19000 + "'\n") * 6,
     "t.yaml:9:5: equations[5]: the equations are longer than 100000 characters in total"),
    ("name: t\nvariables: [x]\nequations: [x]\nexpected: {modes: 1" + ":11" * 100 + "}\n",
     "t.yaml:4:19: expected.modes: '1:11:11:11:11:11:11:11:11:11:11:11:11:11:11:11:11:11:11:11:1'"
     "... (301 characters) is not an integer"),
    ("name: t\nvariables: [x, y]\nangles: [" + "[x, y], " * 200 + "[x, y]]\nequations: [x]\n",
     "t.yaml:3:9: angles: has more than 200 items"),
])
def test_large_specs_are_refused_fast(text, expected):
    start = time.perf_counter()
    assert text_problems(text)[0] == expected
    assert time.perf_counter() - start < 10  # against a hang, not a speed claim


def test_every_library_and_golden_spec_is_read_fast():
    paths = sorted((ROOT / "mechanisms").glob("*.yaml")) + sorted((ROOT / "tests" / "golden").glob("*/spec.yaml"))
    assert len(paths) > 25
    for path in paths:
        start = time.perf_counter()
        load_spec(path)
        assert time.perf_counter() - start < 5, path  # against a hang
