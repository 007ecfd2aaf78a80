"""The engine's dialect on recorded output (no Singular runs here): the typed value
reader, the prelude's one source, the kept script's re-run line, and a Ctrl-C that
Python wraps in another exception."""

import shlex

import pytest

from conftest import ROOT

from mmode.cli import at_the_boundary
from mmode.errors import SingularFailed
from mmode.singular.render import render_script
from mmode.singular import PRELUDE, MissingResult, Singular, command, values_of
from mmode.singular.dialect import parse_output

RECORDED = """\
                     SINGULAR                                 /
 A Computer Algebra System for Polynomial Computations       /   version 4.3.1
@@MMODE_BEGIN@@
@@R singular.version 4313
@@R ideal.dim 1
@@R ideal.radical 1
@@R mode.1.gens x2-1,x1
@@R odd 7
@@MMODE_OK@@
"""


def _recorded():
    return parse_output("01-decompose", ["Singular"], 0, RECORDED, "", 0.1, "", "Singular")


def test_values_are_read_by_type_from_recorded_output():
    result = _recorded()
    v = result.values
    assert result.version == "4.3.1p3"
    assert v.int("ideal.dim") == 1
    assert v.flag("ideal.radical") is True
    assert v.ideal("mode.1.gens") == ["x2-1", "x1"]


def test_a_missing_key_is_a_failed_step_that_names_the_key():
    v = _recorded().values
    with pytest.raises(SingularFailed) as e:
        v.int("modes.count")
    assert isinstance(e.value, MissingResult)
    assert e.value.step == "01-decompose"
    assert e.value.reason == "missing result 'modes.count'"
    with pytest.raises(KeyError):  # callers that treat an absent result as optional
        v["mode.2.gens"]
    assert v.get("mode.2.gens") is None


def test_a_flag_that_is_not_zero_or_one_is_a_failure():
    with pytest.raises(SingularFailed, match="'odd' is not 0 or 1: 7"):
        _recorded().values.flag("odd")
    with pytest.raises(SingularFailed, match="'mode.1.gens' is not an integer"):
        _recorded().values.int("mode.1.gens")


def test_a_missing_key_reaches_the_user_as_a_singular_failure_not_an_internal_error(capsys):
    def work():
        values_of("03-local", {})["p1.multiplicity"]
    assert at_the_boundary(work) == 3
    err = capsys.readouterr().err
    assert "missing result 'p1.multiplicity'" in err and "internal error" not in err


def test_every_script_begins_with_the_one_prelude_and_says_how_to_rerun_it():
    singular = Singular("/usr/bin/Singular")
    rerun = shlex.join(command(singular, "01-points.sing"))
    script = render_script("points.sing.j2", step="01-points", mmode_version="0",
                           names=["v1"], primes=[], sections=[], mode_sections=[],
                           candidates=["v1"], rerun=rerun)
    assert script.startswith(PRELUDE)
    assert f"// Re-run by hand with:  {rerun}\n" in script
    assert "--no-shell" in rerun and " -q" not in rerun


@pytest.mark.parametrize("stop", ["interrupt", "terminate"])
def test_a_signal_wrapped_by_python_while_a_class_is_made_still_ends_as_that_signal(stop,
                                                                                   capsys):
    from mmode.singular import children as processes

    class Descriptor:
        def __set_name__(self, owner, name):
            raise KeyboardInterrupt if stop == "interrupt" else processes.Terminated(15)

    def work():
        class Made:  # noqa: F841 - being created when the signal lands
            field = Descriptor()

    code = at_the_boundary(work)
    err = capsys.readouterr().err
    if stop == "interrupt":
        assert (code, err) == (130, "mmode: interrupted\n")
    else:
        assert (code, err) == (143, "mmode: terminated by SIGTERM\n")


def _points_context(**change):
    context = dict(step="s", mmode_version="0", rerun="Singular s.sing", names=["v1"],
                   primes=[], sections=[], mode_sections=[], candidates=["v1"])
    context.update(change)
    return context


@pytest.mark.parametrize("change, message", [
    ({"sectoins": []}, "points.sing.j2: unknown key 'sectoins'"),
    ({"candidates": None}, "points.sing.j2: 'candidates' is NoneType, not list[str]"),
    ({"candidates": ["v1", 2]}, "points.sing.j2: 'candidates' is list, not list[str]"),
    ({"small_forms": "v1"}, "points.sing.j2: 'small_forms' is str, not list[str] or None"),
], ids=["misspelt", "none", "not-text", "not-a-list"])
def test_a_template_context_not_as_declared_fails_before_singular(change, message):
    """The contexts are declared (template_contexts.py) and checked when rendering."""
    from mmode.singular.template_contexts import check_context
    with pytest.raises(TypeError) as e:
        check_context("points.sing.j2", _points_context(**change))
    assert str(e.value) == message


def test_a_missing_key_and_the_optional_ones():
    from mmode.singular.template_contexts import check_context
    context = _points_context()
    check_context("points.sing.j2", context)  # the optional keys may be left out
    check_context("points.sing.j2", dict(context, small_forms=None, modes=[["v1"]]))
    with pytest.raises(TypeError, match=r"^points.sing.j2: missing key 'modes' \(needed "
                       r"with 'sections'\); missing key 'others'"):
        check_context("points.sing.j2", dict(context, sections=[{"prime": ["v1"]}]))
    del context["primes"]
    with pytest.raises(TypeError, match=r"^points.sing.j2: missing key 'primes'$"):
        render_script("points.sing.j2", **context)
    with pytest.raises(TypeError, match="no declared context"):
        check_context("nonesuch.sing.j2", {})


def test_every_script_template_has_a_declared_context():
    from mmode.singular.template_contexts import CONTEXTS
    folder = ROOT / "templates" / "singular"
    scripts = {p.name for p in folder.glob("*.sing.j2") if not p.name.startswith("_")}
    assert scripts == set(CONTEXTS)
