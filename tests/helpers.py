"""Running mmode the way the CLI does and reading its JSON report."""

import copy
import io
import json
from functools import lru_cache

from mmode.cli import run_analyze


def analyze_json(spec, partial_ok=False, **options):
    """The JSON report; the same analysis asked for twice runs once (it is exact)."""
    if "keep_scripts" in options:
        return _analyze(str(spec), partial_ok, tuple(sorted(options.items())))
    return copy.deepcopy(_cached(str(spec), partial_ok, tuple(sorted(options.items()))))


def _analyze(spec, partial_ok, options):
    out = io.StringIO()
    status = run_analyze(spec, output_format="json", out=out, **dict(options))
    assert status == 0 or (partial_ok and status == 4), f"mmode exited {status}"
    return json.loads(out.getvalue())


_cached = lru_cache(maxsize=None)(_analyze)


def run_folder(keep):
    """The one folder a run made under --keep-scripts DIR (each run has its own)."""
    (folder,) = [p for p in keep.iterdir() if p.is_dir()]
    return folder
