"""The Jinja templates mmode renders: ``singular/`` holds the Singular scripts (their
contexts are declared in mmode.singular.template_contexts), ``report/`` the HTML report.
Each folder is loaded by its own environment (strict for scripts, autoescaped for HTML)."""

import os

_HERE = os.path.dirname(os.path.abspath(__file__))
SINGULAR = os.path.join(_HERE, "singular")
REPORT = os.path.join(_HERE, "report")
