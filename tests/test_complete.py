"""'ok' only when all is done: a report is ``ok`` only when nothing is under
not_computed and every value printed is proven, else ``incomplete`` with the reasons
under not_computed; a key a finished run must print is read strictly (a missing one
is a failed step, MissingResult, never a mathematical default).  Each case replays a
golden recording with one step's output changed through the Runner seam."""

from recordings import GOLDEN

from mmode.errors import SingularTimeout
from mmode.pipeline import analysis
from mmode.singular import Replay, Runner, Singular
from mmode.singular.dialect import parse_output
from mmode.spec.reader import load_spec


def _replayed_with(case, change):
    """case's analysis replayed, each step's outcome passed through change(step, answer)
    where answer(edit) gives the recorded result, its printed lines passed through
    edit(lines) first (the script digest is checked as in the replay)."""
    replay = Replay.of_recording(case / "recorded")

    def run(singular, script, *, step, **kw):
        def answer(edit=None):
            result = replay.run(singular, script, step=step, **kw)
            if edit is None:
                return result
            text = (case / "recorded" / f"{step}.out").read_text()
            text = "\n".join(edit(text.splitlines())) + "\n"
            return parse_output(step, ["replay"], 0, text, "", 0.0, script, "replay")
        return change(step, answer)

    options = analysis.Options(Singular("replay"), timeout=300,
                               runner=Runner(run, replay.first))
    return analysis.analyze(load_spec(case / "spec.yaml"), options)


def _without(prefix):
    return lambda lines: [line for line in lines if not line.startswith(prefix)]


def test_a_real_points_certificate_cut_off_is_incomplete_not_ok():
    """The four-bar that cannot close: its real-points certificate (the last step) hit
    the time limit.  Before, status ok (exit 0) with the mode's realness listed under
    not_computed."""
    def cut_off(step, answer):
        if step.endswith("-realpoints"):
            raise SingularTimeout(step, 5.0, {})
        return answer()

    report = _replayed_with(GOLDEN / "four-bar-that-cannot-close", cut_off)
    assert report.status == "incomplete"
    assert report.not_computed and all("real points" in line for line in report.not_computed)
    assert "not computed" in report.message


def test_the_finished_replay_is_ok_with_nothing_not_computed():
    report = _replayed_with(GOLDEN / "four-bar-that-cannot-close", lambda s, a: a())
    assert report.status == "ok" and report.not_computed == []


def test_an_unlucky_centre_is_said_and_incomplete():
    """The centre's nearest points not finitely many (generic 0): the mode is left
    undecided; before, with no note at all and status ok."""
    def unlucky(step, answer):
        if not step.endswith("-realpoints"):
            return answer()
        return answer(lambda lines: [
            {"@@R nearest.1.generic 1": "@@R nearest.1.generic 0",
             "@@R nearest.1.count 1": "@@R nearest.1.count 0"}.get(line, line)
            for line in lines if not line.startswith("@@R nearest.1.1.")])

    report = _replayed_with(GOLDEN / "four-bar-that-cannot-close", unlucky)
    assert report.status == "incomplete"
    assert any("nearest" in line and "V1" in line for line in report.not_computed)


def test_a_missing_minimal_polynomial_of_a_nearest_point_is_a_failed_step():
    """Before, a missing minpoly counted as a point with no real root."""
    def no_minpoly(step, answer):
        if step.endswith("-realpoints"):
            return answer(_without("@@R nearest.1.1.minpoly "))
        return answer()

    report = _replayed_with(GOLDEN / "four-bar-that-cannot-close", no_minpoly)
    assert report.status == "failed"
    assert "missing result 'nearest.1.1.minpoly'" in report.message


def test_a_missing_method_of_a_pair_is_a_failed_step():
    """Before, a missing method read as 'none of the minimal reductions could be
    verified' (and Rees' bound stood in)."""
    case = GOLDEN / "cusp-and-tangent-circle"

    def no_method(step, answer):
        if step == "06-point2":
            return answer(_without("@@R p1.pair.1.2.method "))
        return answer()

    report = _replayed_with(case, no_method)
    assert report.status == "failed"
    assert "missing result 'pair.1.2.method'" in report.message


def test_a_missing_rees_bound_of_a_pair_through_the_point_is_a_failed_step():
    """Before, a pair whose rees_bound was missing was skipped: the point read as one
    where the two modes have no intersection multiplicity."""
    case = GOLDEN / "cusp-and-tangent-circle"

    def no_bound(step, answer):
        if step == "06-point2":
            return answer(_without("@@R p1.pair.1.2.rees_bound "))
        return answer()

    report = _replayed_with(case, no_bound)
    assert report.status == "failed"
    assert "missing result 'pair.1.2.rees_bound'" in report.message


def test_a_modular_value_whose_exact_confirmation_timed_out_is_not_ok():
    """The cone and the tangent curve over Q(sqrt 2): the exact confirmation of the
    value found modulo two primes hit its bound.  Before: status ok, the value standing
    as 'strong evidence'."""
    def exact_times_out(step, answer):
        if "-exact" in step:
            raise SingularTimeout(step, 60.0, {})
        return answer()

    report = _replayed_with(GOLDEN / "cone-surface-and-tangent-curve-at-sqrt2",
                            exact_times_out)
    assert report.status == "incomplete"
    unconfirmed = [line for line in report.not_computed if "not confirmed exactly" in line]
    assert len(unconfirmed) == 2 and all("q2." in line for line in unconfirmed)
