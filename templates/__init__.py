"""The Jinja templates mmode renders: ``singular/`` holds the Singular scripts (their
contexts are declared in mmode.singular.template_contexts), ``report/`` the HTML report.
Each folder is loaded by its own environment (strict for scripts, autoescaped for HTML);
mmode.resources says where they are."""
