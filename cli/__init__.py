"""mmode: motion modes and singularities of mechanisms, computed exactly with Singular.

The Python API is :mod:`mmode.api` (``mmode.analyze``, ``mmode.Analysis``,
``mmode.load``), imported when first used so that ``import mmode`` stays cheap."""

from mmode.version import __version__

__all__ = ["Analysis", "__version__", "analyze", "load"]


def __getattr__(name):
    if name in ("Analysis", "analyze", "load"):
        from mmode import api
        return getattr(api, name)
    raise AttributeError(f"module 'mmode' has no attribute {name!r}")
