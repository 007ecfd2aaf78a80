"""docs/cli.md, the command-line reference, generated from click's own help.

    python docs/make_cli_reference.py           # rewrite docs/cli.md
    python docs/make_cli_reference.py --check   # exit 1 if docs/cli.md is out of step

tests/test_docs.py fails when docs/cli.md differs from what this writes, so the
reference cannot drift from the code: change a command's help, then run this.
"""

from __future__ import annotations

import sys
from pathlib import Path

import click

from mmode.cli import cli

CLI_MD = Path(__file__).resolve().parent / "cli.md"
# A fixed width, so the text does not depend on the terminal that generated it: 78,
# what click prints on any terminal of 80 columns or more (its 80 less a margin of 2).
WIDTH = 78

HEAD = """\
# Command-line reference

Generated from the commands' own `--help` by `python docs/make_cli_reference.py`
(do not edit by hand: `tests/test_docs.py` checks that this file is in step with the
code). What the options do beyond one line: [options.md](options.md) for `analyze`,
[report.md](report.md) for `report`, [batch.md](batch.md) for `batch`, `check` and
`sweep`.
"""


def _help(command: click.Command, name: str,
          parent: click.Context | None) -> tuple[str, click.Context]:
    # The command's own context settings (-h beside --help), as a real invocation has.
    settings = {"terminal_width": WIDTH, "max_content_width": WIDTH,
                **command.context_settings}
    ctx = click.Context(command, info_name=name, parent=parent, **settings)
    return command.get_help(ctx), ctx


def reference() -> str:
    """The whole reference: `mmode --help`, then each command's, in the group's order."""
    top, top_ctx = _help(cli, "mmode", None)
    sections = [HEAD, "## mmode\n\n```text\n" + top + "\n```\n"]
    for name in cli.list_commands(top_ctx):
        text, _ = _help(cli.get_command(top_ctx, name), name, top_ctx)
        sections.append(f"## mmode {name}\n\n```text\n{text}\n```\n")
    return "\n".join(sections)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    text = reference()
    if argv == ["--check"]:
        if CLI_MD.read_text() != text:
            print(f"{CLI_MD} is out of step with the code: run python {__file__}",
                  file=sys.stderr)
            return 1
        return 0
    if argv:
        print(__doc__, file=sys.stderr)
        return 2
    CLI_MD.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
