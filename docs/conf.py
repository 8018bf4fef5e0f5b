"""Sphinx configuration of symnum's documentation site (``sphinx-build -W -b html docs docs/_build/html``).

Pages generated at build time, never edited by hand (all under ``docs/generated/``, git-ignored):
the API reference (one page per name of every subpackage's ``__all__``), the reproduction items with
their printed values and tolerances, the errata, the proving corpora's results, and the notebooks
(copied from ``notebooks/``, executed by MyST-NB with a cache).
"""

import os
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

#: SYMNUM_DOCS_QUICK=1 (the browser test's build): notebooks and guide pages are rendered without running
#: them, and the corpus page proves with Wu only; everything else is built as in the full site
QUICK = os.environ.get("SYMNUM_DOCS_QUICK") == "1"
# the notebooks' small matrices: one BLAS thread each (several threads on a shared machine are much slower);
# the executing kernels inherit this environment
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")

# MyST-NB: notebooks executed at build time, cached between builds; a failing cell fails the build
nb_execution_mode = "off" if QUICK else "cache"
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
# an explicit light/dark default: with none the theme logs a console error on a fresh browser profile
html_context = {"default_mode": "light"}


def _literal_bars(app, what, name, obj, options, lines):
    """Docstrings write |x| for absolute values and norms; in reST that is a substitution reference.

    Escape the bars outside inline literals and outside table rows, so they print as written.
    """
    for i, line in enumerate(lines):
        stripped = line.lstrip()
        if "|" not in line or stripped.startswith(("| ", "+-", "+=")) or stripped == "|":
            continue  # a table row or a line block, where the bars are markup
        parts = line.split("``")
        parts[::2] = [part.replace("|", "\\|") for part in parts[::2]]
        lines[i] = "``".join(parts)


def setup(app):
    _generate.write_all(DOCS / "generated", quick=QUICK)
    app.connect("autodoc-process-docstring", _literal_bars)
