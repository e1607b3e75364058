"""Sphinx configuration of relnet's documentation site.

Build: ``pip install ".[docs]"`` then ``sphinx-build -W -b html docs docs/_build/html``.
The API reference is generated from ``relnet.__all__`` and the subpackages' exports
(:mod:`docs._reference`); the gallery from the experiment scripts' docstrings
(:mod:`docs._gallery`). The tutorials are MyST notebooks; the test suite executes them
(``tests/test_tutorials.py``), and so does this build unless ``RELNET_DOCS_EXECUTE=off``
(CI's, since its test suite has run them).
"""
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from _gallery import write_gallery          # noqa: E402
from _notebooks import notebook_settings    # noqa: E402
from _reference import write_reference      # noqa: E402

project = "relnet"
author = "the relnet authors"
copyright = "2026, the relnet authors"
try:
    from importlib.metadata import version as _version
    release = _version("relnet")
except Exception:                            # building from a tree not installed
    release = "unreleased"

extensions = ["myst_nb", "sphinx.ext.autodoc", "numpydoc", "sphinx.ext.viewcode"]
source_suffix = {".md": "myst-nb", ".rst": "restructuredtext"}
exclude_patterns = ["_build", "notes/README.md", "**/.ipynb_checkpoints"]
myst_enable_extensions = ["dollarmath", "colon_fence"]
myst_heading_anchors = 3
globals().update(notebook_settings(os.environ.get("RELNET_DOCS_EXECUTE", "force")))
numpydoc_show_class_members = False
numpydoc_validation_checks = set()
autodoc_member_order = "bysource"
autodoc_typehints = "none"
autodoc_preserve_defaults = True     # a default is shown as written, not its value
html_theme = "furo"
html_title = "relnet"

write_reference(HERE / "reference")
write_gallery(HERE.parent / "experiments", HERE.parent / "figures", HERE / "gallery")
