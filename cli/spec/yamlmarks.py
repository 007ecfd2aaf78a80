"""Reading YAML as a spec is read: a safe loader that keeps marks (FILE:LINE:COL) and
refuses aliases, tags and documents too large or too deep, and the key paths and
places that messages name."""

from __future__ import annotations

import re
import unicodedata

import yaml

from mmode.errors import SpecError
from mmode.algebra.polynomials import shown

# PyYAML in Python takes about 50 us a node: 5,000 nodes (the largest spec in
# mechanisms/ has 333) keep reading any spec well under a second.
MAX_YAML_NODES = 5_000
MAX_YAML_DEPTH = 32


class SpecLoader(yaml.SafeLoader):
    """A safe loader that refuses aliases (no alias bombs), explicit tags (a spec
    has no use for them, and they would be silently ignored), duplicate anchors,
    and documents too large or too deep to be a spec."""

    def __init__(self, stream):
        super().__init__(stream)
        self.keys, self.nodes, self.tagged = (), 0, []

    def compose_node(self, parent, index):
        event = self.peek_event()
        keys = self.keys
        if isinstance(parent, yaml.SequenceNode):
            keys += (index,)
        elif isinstance(index, yaml.ScalarNode):  # the value of that key
            keys += (index.value,)
        if isinstance(event, yaml.AliasEvent):
            raise yaml.MarkedYAMLError(None, None, "YAML aliases (*name) are not allowed in a spec",
                                       event.start_mark)
        if event.tag is not None:  # reported after the problems the value has
            self.tagged.append((event.start_mark, keys))
        if event.anchor is not None and event.anchor in self.anchors:
            anchor = event.anchor if len(event.anchor) <= 40 else event.anchor[:40] + "..."
            raise yaml.MarkedYAMLError(None, None, f"duplicate YAML anchor &{anchor}",
                                       event.start_mark)
        self.nodes += 1
        if self.nodes > MAX_YAML_NODES:
            raise yaml.MarkedYAMLError(None, None, f"the spec has more than {MAX_YAML_NODES} "
                                       "YAML values", event.start_mark)
        if len(keys) > MAX_YAML_DEPTH:
            raise yaml.MarkedYAMLError(None, None, "the document is nested too deeply "
                                       f"(more than {MAX_YAML_DEPTH} levels)", event.start_mark)
        outer, self.keys = self.keys, keys
        try:
            return super().compose_node(parent, index)
        finally:
            self.keys = outer


def _line_column(text: str, position: int) -> tuple[int, int]:
    """1-based line and column of a character, counted as PyYAML's marks count them."""
    before = text[:position]
    breaks = list(re.finditer(r"\r\n|[\n\r\x85\u2028\u2029]", before))
    start = breaks[-1].end() if breaks else 0
    return len(breaks) + 1, position - start - before.count("\ufeff", start) + 1


def compose(text: str, filename: str):
    """The YAML node tree of a spec and the problems of its explicit tags, or
    SpecError with one line ``FILE:LINE:COL: ...``."""
    loader = None
    try:
        loader = SpecLoader(text)
        root = loader.get_single_node()
        return root, [f"{filename}:{mark.line + 1}:{mark.column + 1}: {key_text(keys)}: "
                      "YAML tags are not allowed in a spec" for mark, keys in loader.tagged]
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark or loader
        problem = f"{filename}:{mark.line + 1}:{mark.column + 1}: YAML error: {e.problem or e.context}"
    except yaml.reader.ReaderError as e:
        line, column = _line_column(text, e.position)
        kind = "control character" if unicodedata.category(chr(e.character)) == "Cc" else "character"
        problem = (f"{filename}:{line}:{column}: YAML error: {kind} U+{e.character:04X} is not "
                   "allowed in a spec")
    except (yaml.YAMLError, RecursionError) as e:
        where = f"{loader.line + 1}:{loader.column + 1}" if loader else "1:1"
        what = "the document is nested too deeply" if isinstance(e, RecursionError) else e
        problem = f"{filename}:{where}: YAML error: {what}"
    finally:
        if loader is not None:
            loader.dispose()
    raise SpecError([" ".join(problem.split())])  # one line, whatever PyYAML wrote


def place(filename: str, node) -> str:
    """``FILE:LINE:COL`` of a node, for messages."""
    m = node.start_mark
    return f"{filename}:{m.line + 1}:{m.column + 1}"


def key_text(keys) -> str:
    """A key path as messages name it: ``parameters.a``, ``equations[2]``."""
    out = ""
    for k in keys:
        if isinstance(k, int):
            out += f"[{k}]"
            continue
        if not (isinstance(k, str) and k.isascii() and k.isprintable() and 0 < len(k) <= 40):
            k = shown(k)  # no newline, escape sequence or page-long key in a message
        out += f".{k}" if out else k
    return out or "(top level)"


def plain_data(node):
    """The plain Python value of a composed node (tags were refused when composing)."""
    return yaml.SafeLoader("").construct_document(node) if node is not None else None


class Locator:
    """The YAML node at a key path (for marks of semantic errors); each mapping
    is indexed once, so that thousands of problems do not take quadratic time."""

    def __init__(self, root):
        self.root, self.tables = root, {}

    def find(self, keys):
        node = self.root
        for k in keys:
            if isinstance(node, yaml.MappingNode):
                table = self.tables.get(id(node))
                if table is None:
                    table = self.tables[id(node)] = {}
                    for kn, v in node.value:
                        if isinstance(kn, yaml.ScalarNode):
                            table.setdefault(kn.value, v)
                node = table.get(k, node)
            elif isinstance(node, yaml.SequenceNode) and isinstance(k, int) and k < len(node.value):
                node = node.value[k]
        return node
