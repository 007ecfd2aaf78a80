"""The HTML report: rendered from recorded reports (no Singular), escaped, self-contained,
and opened in a real headless Chromium (Debian's `chromium` package): no console errors,
no request leaves the file, the transition graph (and the figures, where mmode has its
figures module) present and non-empty; a screenshot is kept as a test artifact
(`<pytest tmp path>/.../<mechanism>.png`, printed with -s)."""

import base64
import io
import json
import os
import re
import shutil
import subprocess
import sys
import time
from html.parser import HTMLParser
from pathlib import Path

import pytest

from conftest import FIXTURES
from mmode.report.document import from_json
from mmode.cli import run_report
from mmode.report.html import HtmlFormatter, html_environment
from mmode.model.report import Report

REPORTS = FIXTURES / "reports"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
try:
    import mmode.report.figures  # noqa: F401  (another module, drawn in the report where present)
    HAVE_FIGURES = True
except ImportError:
    HAVE_FIGURES = False


def recorded(name: str) -> Report:
    return from_json(json.loads((REPORTS / f"{name}.json").read_text()))


class _Tags(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags, self.text = [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        self.text.append(data)


def parsed(html: str) -> _Tags:
    tags = _Tags()
    tags.feed(html)
    return tags


def test_the_environment_escapes_and_is_strict():
    env = html_environment()
    assert env.autoescape is True or env.autoescape("report.html.j2")
    template = env.from_string("{{ x }}")
    assert template.render(x="<b>&") == "&lt;b&gt;&amp;"
    with pytest.raises(Exception, match="undefined"):
        env.from_string("{{ missing }}").render()


def test_the_report_is_self_contained():
    """No script, no stylesheet or image from elsewhere: every src is a data: URI."""
    html = HtmlFormatter().format(recorded("four-bar-equal-links"))
    tags = parsed(html)
    assert "script" not in {t for t, _ in tags.tags}
    assert not [a for t, a in tags.tags if t == "link"]
    assert all(a["src"].startswith("data:") for t, a in tags.tags if "src" in a)
    assert not re.search(r"(?i)(https?:)?//[a-z0-9.-]+\.[a-z]{2,}/", html.replace(
        "https://no-color.org", ""))


def test_the_report_says_what_a_kinematician_reads_first():
    html = HtmlFormatter().format(recorded("slider-crank-two-circles"))
    text = " ".join(" ".join(parsed(html).text).split())
    summary = text.split("Summary", 1)[1].split("Pictures", 1)[0]
    # The paper (Sec. 3.1): two modes meeting tangentially, i = 2, at q+ and q-.
    assert "2 operation modes, each of 1 DOF" in summary
    assert "V1 and V2 meet at q1.1 (tangential, i = 2) and q1.2 (tangential, i = 2)" in summary
    assert "change mode smoothly" in summary
    # Joint angles: q1.1 = (1/2, -sqrt(3)/2, ...): theta1 = -60, theta2 = 60 degrees.
    assert "-60°" in text and "60°" in text
    assert "Singular scripts" in text and "--keep-scripts" in text


def test_sections_that_are_empty_say_none():
    text = " ".join(parsed(HtmlFormatter().format(recorded("slider-crank"))).text)
    assert "none: every mode is smooth and no two modes meet" in " ".join(text.split())
    assert "Edges: none" in text


def test_spec_text_is_escaped_in_html():
    report = recorded("slider-crank")
    report.mechanism = dict(report.mechanism, name="<script>alert(1)</script>\u202e",
                            source='"><img src=x onerror=alert(1)>')
    html = HtmlFormatter().format(report)
    assert "<script>" not in html and "<img src=x" not in html and "\u202e" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;\\u202e" in html


def test_kept_scripts_are_included_collapsed(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "01-decompose-minAssChar.sing").write_text("ring r = 0, (x), dp;\n")
    (run / "01-decompose-minAssChar.out").write_text("<b>out</b>\n")
    out = io.StringIO()
    assert run_report(REPORTS / "slider-crank.json", output_format="html",
                      scripts_dir=run, out=out) == 0
    html = out.getvalue()
    assert "<details><summary><code>01-decompose-minAssChar.sing</code></summary>" in html
    assert "ring r = 0, (x), dp;" in html and "&lt;b&gt;out&lt;/b&gt;" in html


# -- the browser ------------------------------------------------------------------------

class Chromium:
    """Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe:
    it reads NUL-terminated JSON on fd 3 and writes on fd 4); no package needed."""

    def __init__(self, profile: Path):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def fds():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.proc = subprocess.Popen(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
             "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--no-first-run", "--remote-debugging-pipe",
             f"--user-data-dir={profile}", "--window-size=1200,1600", "about:blank"],
            preexec_fn=fds, pass_fds=(3, 4), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer, self._next_id, self.events = b"", 0, []

    def send(self, method: str, session: str | None = None, timeout: float = 30, **params):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply["result"]
            self.events.append(reply)

    def wait_for(self, method: str, timeout: float = 30) -> dict:
        deadline = time.monotonic() + timeout
        for event in self.events:
            if event.get("method") == method:
                return event
        while True:
            event = self._read(deadline)
            self.events.append(event)
            if event.get("method") == method:
                return event

    def _read(self, deadline: float) -> dict:
        import select
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_browser], [], [], left)[0]:
                raise TimeoutError("chromium did not answer")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._to_browser)
        os.close(self._from_browser)


def open_in_chromium(html_file: Path, screenshot: Path, profile: Path) -> dict:
    """Load the file; return what the page logged and requested and a few DOM facts."""
    browser = Chromium(profile)
    try:
        target = next(t for t in browser.send("Target.getTargets")["targetInfos"]
                      if t["type"] == "page")
        session = browser.send("Target.attachToTarget", targetId=target["targetId"],
                               flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            browser.send(f"{domain}.enable", session)
        browser.send("Page.navigate", session, url=html_file.as_uri())
        browser.wait_for("Page.loadEventFired")
        facts = browser.send("Runtime.evaluate", session, returnByValue=True, expression="""({
            edges: document.querySelectorAll('#transition-graph tr.edge').length,
            nodes: document.querySelectorAll('#transition-graph .graph-nodes td').length,
            images: Array.from(document.images).map(i => [i.id || i.alt, i.complete,
                                                           i.naturalWidth, i.naturalHeight]),
            title: document.title,
            summary: document.querySelector('#summary').innerText})""")["result"]["value"]
        shot = browser.send("Page.captureScreenshot", session, format="png",
                            captureBeyondViewport=True)
        screenshot.write_bytes(base64.b64decode(shot["data"]))
        time.sleep(0.2)  # late console messages
        browser.send("Runtime.evaluate", session, expression="1")
        events = browser.events
    finally:
        browser.close()
    errors = [e["params"] for e in events if e.get("method") == "Runtime.exceptionThrown"
              or (e.get("method") == "Runtime.consoleAPICalled"
                  and e["params"]["type"] in ("error", "assert"))
              or (e.get("method") == "Log.entryAdded"
                  and e["params"]["entry"]["level"] == "error")]
    requests = [e["params"]["request"]["url"] for e in events
                if e.get("method") == "Network.requestWillBeSent"]
    return dict(facts, errors=errors, requests=requests)


@pytest.mark.skipif(CHROMIUM is None, reason="no chromium on PATH (Debian: apt-get install "
                                              "-y --no-install-recommends chromium)")
@pytest.mark.parametrize("name, edges", [("slider-crank-two-circles", 2),
                                         ("four-bar-equal-links", 3)])
@pytest.mark.slow  # 3-5 s each: out of the quick loop (pytest -m 'not slow'), run in CI
def test_the_report_in_a_real_browser(tmp_path, name, edges):
    page = tmp_path / f"{name}.html"
    out = io.StringIO()
    assert run_report(REPORTS / f"{name}.json", output_format="html", out=out) == 0
    page.write_text(out.getvalue(), encoding="utf-8")
    screenshot = tmp_path / f"{name}.png"
    facts = open_in_chromium(page, screenshot, tmp_path / "profile")
    print(f"screenshot: {screenshot}")
    assert facts["errors"] == []
    assert all(u.startswith(("file:", "data:")) for u in facts["requests"]), facts["requests"]
    assert facts["title"].startswith("mmode: ")
    # The paper's graphs: slider-crank V1-V2 at q+ and q-; 4-bar a triangle V1, V2, V3.
    assert facts["edges"] == edges and facts["nodes"] > 0
    assert "operation modes" in facts["summary"]
    for image_id, complete, width, height in facts["images"]:
        assert complete and width > 0 and height > 0, image_id
    if HAVE_FIGURES:
        ids = {i[0] for i in facts["images"]}
        assert {"modes-figure", "graph-figure"} <= ids
    assert screenshot.stat().st_size > 10_000  # a page was drawn, not a blank


@pytest.mark.skipif(CHROMIUM is None, reason="no chromium on PATH (Debian: apt-get install "
                                              "-y --no-install-recommends chromium)")
def test_the_browser_check_sees_errors_and_outside_requests(tmp_path):
    """The harness above can fail: a page with a script error, a console error and an
    image from elsewhere is caught on all three."""
    page = tmp_path / "bad.html"
    page.write_text("<!DOCTYPE html><title>bad</title><div id=summary>x</div>"
                    "<img src='http://127.0.0.1:9/x.png'>"
                    "<script>console.error('seen'); notDefined();</script>")
    facts = open_in_chromium(page, tmp_path / "bad.png", tmp_path / "profile")
    texts = json.dumps(facts["errors"])
    assert "seen" in texts and "notDefined" in texts
    assert "http://127.0.0.1:9/x.png" in facts["requests"]
    assert facts["images"] and not facts["images"][0][2]  # the broken image has no width


SVG = '<svg xmlns="http://www.w3.org/2000/svg" width="40" height="30"><rect width="40" height="30"/></svg>'


@pytest.fixture
def fake_figures(monkeypatch):
    """A stand-in for mmode.report.figures with its contract: each function takes the report's
    JSON dict and returns SVG text (linkage_figures: a list of (label, svg))."""
    import types
    module = types.ModuleType("mmode.report.figures")
    seen = []

    def mode_figure(data):
        seen.append(data["transition_graph"])
        return SVG

    module.mode_figure = mode_figure
    module.transition_graph_figure = lambda data: SVG
    module.linkage_figures = lambda data: [("q1 <flat>", SVG)]

    def write_plots(data, folder):
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "modes.svg").write_text(mode_figure(data))
        return [folder / "modes.svg"]

    module.write_plots = write_plots
    monkeypatch.setitem(sys.modules, "mmode.report.figures", module)
    return module, seen


def test_figures_are_embedded_and_written(fake_figures, tmp_path):
    module, seen = fake_figures
    html = HtmlFormatter().format(recorded("four-bar-equal-links"))
    assert seen and seen[0]["edges"]  # the JSON dict, with the transition graph
    uri = "data:image/svg+xml;base64," + base64.b64encode(SVG.encode()).decode()
    assert html.count(f'src="{uri}"') == 3
    assert 'alt="the linkage q1 &lt;flat&gt;"' in html
    out = io.StringIO()
    assert run_report(REPORTS / "four-bar-equal-links.json", output_format="json",
                      plots_dir=tmp_path / "plots", out=out) == 0
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == ["modes.svg"]
    assert (tmp_path / "plots" / "modes.svg").read_text() == SVG


def test_a_figure_that_fails_leaves_the_report_and_says_so(fake_figures):
    module, _ = fake_figures

    def broken(data):
        raise ValueError("no real points")

    module.mode_figure = broken
    html = HtmlFormatter().format(recorded("four-bar-equal-links"))
    assert "the figures could not be drawn (ValueError: no real points)" in html
    assert "Singular points" in html


@pytest.mark.singular
def test_analyze_html_with_kept_scripts_includes_them(tmp_path):
    from conftest import ROOT
    from mmode.cli import run_analyze
    out = io.StringIO()
    assert run_analyze(ROOT / "mechanisms/four-bar-equal-links.yaml", output_format="html",
                       keep_scripts=tmp_path / "keep", out=out) == 0
    (run,) = (tmp_path / "keep").iterdir()
    names = sorted(p.name for p in run.glob("*.sing"))
    html = out.getvalue()
    assert names and all(f"<summary><code>{n}</code></summary>" in html for n in names)
    assert "does not keep the Singular scripts" not in html


def test_a_partial_report_says_what_is_missing():
    report = recorded("four-bar-equal-links")
    report.status, report.message = "timeout", "the points step hit --timeout 1 s"
    report.singular_points, report.not_computed = [], ["where V1 and V2 meet"]
    text = " ".join(" ".join(parsed(HtmlFormatter().format(report)).text).split())
    assert "INCOMPLETE: the points step hit --timeout 1 s" in text
    assert "Singular points none found before the limit." in text
    assert "Not computed What is not shown here is unknown, not absent: where V1 and V2 meet" in text


def test_the_pictures_say_nothing_on_stderr_whatever_the_names(tmp_path):
    # a name with a control character made matplotlib warn on stderr, raw ESC included
    data = json.loads((REPORTS / "slider-crank.json").read_text())
    data["mechanism"]["name"] = "slider \x1b]0;pwned\x07 crank"
    path = tmp_path / "r.json"
    path.write_text(json.dumps(data))
    r = subprocess.run([sys.executable, "-m", "mmode", "report", str(path), "--format", "html"],
                       capture_output=True, text=True, timeout=120)
    assert (r.returncode, r.stderr) == (0, "")
