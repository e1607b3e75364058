"""Sphinx configuration of relnet's documentation site.

Build: ``pip install ".[docs]"`` then ``sphinx-build -W -b html docs docs/_build/html``.
The API reference is generated from ``relnet.__all__`` and the subpackages' exports
(:mod:`docs._reference`); the gallery from the experiment scripts' docstrings
(:mod:`docs._gallery`). The tutorials are MyST notebooks; the test suite executes them
(``tests/test_tutorials.py``), and so does this build unless ``RELNET_DOCS_EXECUTE=off``
(CI's, since its test suite has run them).
"""
import os
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from _gallery import write_gallery          # noqa: E402
from _mentions import linked                # noqa: E402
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
html_static_path = ["_static"]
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

#: A default longer than this is shown elided in a signature (a model's equations are
#: its fields' defaults: the page documents them, the signature need not spell them).
LONGEST_DEFAULT = 60


def short_defaults(app, what, name, obj, options, signature, return_annotation):
    """``autodoc-process-signature``: each default longer than :data:`LONGEST_DEFAULT`
    characters elided to ``...``."""
    if not signature:
        return None
    shortened = re.sub(r"""=("(?:[^"\\]|\\.)*"|'(?:[^'\\]|\\.)*'|\{[^}]*\})""",
                       lambda m: "=..." if len(m.group(1)) > LONGEST_DEFAULT else m.group(0),
                       signature)
    return shortened, return_annotation


#: The docs pages a mention such as docs/plants.md may link to (by docname).
PAGES = {p.relative_to(HERE).with_suffix("").as_posix() for p in HERE.rglob("*.md")
         if "_build" not in p.parts and p.relative_to(HERE).as_posix() != "notes/README.md"}


def link_mentions(app, docname, source):
    """``source-read``: every plain mention of a page of this site (``docs/plants.md``,
    in prose or as code) becomes a link to it (:func:`_mentions.linked`)."""
    source[0] = linked(source[0], PAGES)


def link_included_mentions(app, relative_path, parent_docname, content):
    """``include-read``: the same for a file a page includes (the CHANGELOG)."""
    content[0] = linked(content[0], PAGES)


def link_docstring_mentions(app, what, name, obj, options, lines):
    """``autodoc-process-docstring``: the same for the docstrings the reference shows."""
    lines[:] = linked("\n".join(lines), PAGES, role=":doc:").split("\n")


def setup(app):
    app.connect("autodoc-process-signature", short_defaults)
    app.connect("source-read", link_mentions)
    app.connect("include-read", link_included_mentions)
    app.connect("autodoc-process-docstring", link_docstring_mentions)
