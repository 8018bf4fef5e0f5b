"""Sphinx configuration of symnum's documentation site (``sphinx-build -W -b html docs docs/_build/html``).

Pages generated at build time, never edited by hand (all under ``docs/generated/``, git-ignored):
the API reference (one page per name of every subpackage's ``__all__``), the reproduction items with
their printed values and tolerances, the errata, the proving corpora's results, and the notebooks
(copied from ``notebooks/``, executed by MyST-NB with a cache).
"""

import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS))

import _generate  # noqa: E402  (docs/_generate.py writes docs/generated/)

project = "symnum"
author = "the symnum developers"
copyright = "2026, the symnum developers"
release = _generate.version()

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "myst_nb",
    "sphinx.ext.mathjax",
]

# MyST-NB: notebooks executed at build time, cached between builds; a failing cell fails the build
nb_execution_mode = "cache"
nb_execution_cache_path = str(DOCS / "_build" / ".jupyter_cache")
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_merge_streams = True
myst_enable_extensions = ["dollarmath", "colon_fence"]

autosummary_generate = True
autodoc_default_options = {"members": False}
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

exclude_patterns = ["_build", "Thumbs.db", ".DS_Store", "**.ipynb_checkpoints"]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}

html_theme = "pydata_sphinx_theme"
html_title = "symnum"
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "icon_links": [],
}
html_static_path = []


def _literal_bars(app, what, name, obj, options, lines):
    """Docstrings write |x| for absolute values and norms; in reST that is a substitution reference.

    Escape the bars outside inline literals and outside table rows, so they print as written.
    """
    for i, line in enumerate(lines):
        if "|" not in line or line.lstrip().startswith(("|", "+")):
            continue
        parts = line.split("``")
        parts[::2] = [part.replace("|", "\\|") for part in parts[::2]]
        lines[i] = "``".join(parts)


def setup(app):
    _generate.write_all(DOCS / "generated")
    app.connect("autodoc-process-docstring", _literal_bars)
