"""Sphinx configuration of the fourail documentation site.

Build (from the repository root)::

    .venv/bin/pip install -e '.[docs]'
    .venv/bin/sphinx-build -W --keep-going -b html docs docs/_build/html

The gallery (`examples/plot_*.py`) is executed by sphinx-gallery during the
build; ``FOURAIL_EXAMPLES_QUICK=1`` makes the long examples use their reduced
settings, ``-D plot_gallery=0`` shows the code without running it.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))  # the checkout's own fourail, installed or not
os.environ.setdefault("MPLBACKEND", "Agg")  # the site is built without a display

import fourail  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

# The examples run in a scratch copy of examples/ (their figures and tables are
# written to the working folder), so a build leaves the source tree as it was.
GALLERY_SOURCE = Path(__file__).parent / "_build" / "examples"
shutil.rmtree(GALLERY_SOURCE, ignore_errors=True)
shutil.copytree(ROOT / "examples", GALLERY_SOURCE, ignore=shutil.ignore_patterns("__pycache__"))

project = "fourail"
author = "the fourail developers"
copyright = "the fourail developers"
release = version = fourail.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "**/sg_execution_times.rst", "auto_examples/*.ipynb", "auto_examples/*.py",
                    "auto_examples/*.zip", "auto_examples/*.md5"]
templates_path = ["_templates"]

# Markdown pages (the engineering notes stay plain Markdown): headings get anchors for links.
myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 3

# API reference: one page per public name, written by autosummary from the docstrings (numpydoc).
autosummary_generate = True
autosummary_imported_members = True
autodoc_typehints = "none"  # the numpydoc Parameters sections give the types and units
numpydoc_show_class_members = False  # the class template lists the members itself
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# No intersphinx: the site builds offline, from a clean clone, with warnings as errors.
# Every cross-reference must resolve (nitpicky), except private base classes shown by
# "Bases:" and two functions of fourail.receptance.continuous that the package does
# not export (named in the docstring of winkler_moving_receptance).
nitpicky = True
nitpick_ignore_regex = [("py:class", r"fourail(\.\w+)*\._\w+(\.\w+)*")]
nitpick_ignore = [("py:func", "track_foundation"), ("py:func", "winkler_critical_speed")]

# Gallery: every examples/plot_*.py runs in the build and shows its code, output and figures.
sphinx_gallery_conf = {
    "examples_dirs": str(GALLERY_SOURCE),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "ignore_pattern": r"__init__\.py",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "abort_on_example_error": False,
    "only_warn_on_example_error": False,
    "matplotlib_animations": False,
    "capture_repr": (),
    "image_scrapers": ("gallery_png.png_scraper",),
    "reset_modules": ("matplotlib",),
    "show_memory": False,
    "write_computation_times": False,
}

html_theme = "pydata_sphinx_theme"
html_title = f"fourail {release}"
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
}
html_show_sourcelink = False
html_static_path: list[str] = []


def _no_type_docstring(app, what, name, obj, options, lines) -> None:
    """A constant without its own doc comment shows its value only, not the docstring of its type (tuple, float)."""
    type_doc = " ".join((type(obj).__doc__ or "").split())
    text = " ".join(" ".join(lines).split())
    if what in ("data", "attribute") and text and type_doc and text in type_doc:
        lines.clear()


def setup(app) -> None:
    """Connect the docstring hook.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application.
    """
    app.connect("autodoc-process-docstring", _no_type_docstring, priority=100)  # before numpydoc
