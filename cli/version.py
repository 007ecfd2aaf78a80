"""The version of mmode (a leaf: every layer may read it)."""

__version__ = "0.1.0"
