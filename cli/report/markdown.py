"""The Markdown report (--format markdown), with the transition graph in Mermaid."""

from __future__ import annotations

from mmode.report.derived import transition_graph
from mmode.report.escaping import markdown_text
from mmode.model.report import Report
from mmode.report.text import _TextFormatter
from mmode.report.wording import plural


class MarkdownFormatter(_TextFormatter):
    heading = "# {}"
    subheading = "## {}"
    code = "`{}`"

    def text(self, text: str, multiline: bool = False) -> str:
        return markdown_text(text, multiline)

    def table(self, header, rows) -> list[str]:
        esc = [[str(c).replace("|", "\\|") for c in r] for r in rows]
        # The blank line ends the table: a text line right after it would be a row.
        return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + \
            ["| " + " | ".join(r) + " |" for r in esc] + [""]

    def format(self, report: Report) -> str:
        # Markdown needs blank lines around tables and hard breaks between lines
        # (not inside the fenced Mermaid block).
        lines, fenced = [], False
        for line in super().format(report).splitlines():
            if line.startswith("```"):
                fenced = not fenced
            elif line and not fenced and not line.startswith(("|", "#")):
                line += "  "
            lines.append(line)
        return "\n".join(lines) + "\n"

    def graph(self, report: Report) -> list[str]:
        if not report.modes:
            return []
        return ["", "Mode-transition graph (thick: tangential, thin: transversal, dotted: "
                "not determined; labels: where, and i_q):", ""] + mermaid(report)


def mermaid(report: Report) -> list[str]:
    """The transition graph as a Mermaid flowchart (every label is mmode's own text)."""
    graph = transition_graph(report)
    lines = ["```mermaid", "graph LR"]
    for node in graph["nodes"]:
        real = {True: "", False: ", no real motion"}.get(node["real_motion"], ", real?")
        lines.append(f'  {node["id"]}(["{node["id"]}: {plural(node["dof"], "DOF", "DOF")}{real}"])')
    for e in graph["edges"]:
        value = "?" if e["value"] is None else e["value"]
        link = {True: "===", False: "---"}.get(e["tangential"], "-.-")
        how = {True: ", tangential", False: ""}.get(e["tangential"], "")
        if e["real"] is False:  # no configuration of the real mechanism
            link, how = "-.-", how + ", complex"
        lines.append(f'  {e["modes"][0]} {link}|"{e["at"]}: i = {value}{how}"| {e["modes"][1]}')
    return lines + ["```"]
