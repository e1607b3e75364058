"""The documentation: the API reference carries every name ``import relnet`` exports
with its docstring (built with Sphinx, ``pip install ".[docs]"``); the gallery has a
page per experiment script; no page speaks of how the work was organised."""
import html
import importlib
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs"))


def _text(page: str) -> str:
    """A page's or docstring's words, without markup."""
    plain = html.unescape(re.sub(r"<[^>]+>", " ", page))
    plain = re.sub(r":[a-z]+:`~?|`+|\*+", "", plain).replace("\u2019", "'")
    words = " ".join(plain.replace("(", " ( ").replace(")", " ) ").split())
    return re.sub(r" ([.,;:])", r"\1", words)


def _first_line(package, name):
    import _reference
    obj = getattr(importlib.import_module(package), name)
    doc = (_reference.data_doc(package, name) if not callable(obj)
           else (obj.__doc__ or "")).strip()
    return " ".join(doc.split("\n\n")[0].split())[:60]


@pytest.fixture(scope="module")
def reference_html(tmp_path_factory):
    """The reference pages alone, built as the site builds them."""
    sphinx = pytest.importorskip("sphinx.cmd.build")
    import _reference
    src = tmp_path_factory.mktemp("docs")
    _reference.write_reference(src / "reference")
    (src / "index.md").write_text("# relnet\n\n```{toctree}\nreference/index\n```\n")
    (src / "conf.py").write_text(
        'extensions = ["myst_parser", "sphinx.ext.autodoc", "numpydoc"]\n'
        "numpydoc_show_class_members = False\nautodoc_typehints = 'none'\n"
        "autodoc_preserve_defaults = True\n")
    out = src / "_build"
    assert sphinx.build_main(["-q", "-W", "-b", "html", str(src), str(out)]) == 0
    return {p.stem: p.read_text(encoding="utf-8") for p in (out / "reference").glob("*.html")}


@pytest.mark.slow
def test_every_name_relnet_exports_is_in_the_reference_with_its_docstring(reference_html):
    import relnet
    page = reference_html["relnet"]
    text = _text(page)
    for name in relnet.__all__:
        assert f'id="relnet.{name}"' in page, name
        first = _first_line("relnet", name)
        assert first, f"relnet.{name} has no docstring"
        assert _text(first)[:30] in text, (name, _text(first)[:30])


@pytest.mark.slow
def test_every_subpackage_name_is_on_its_page_or_relnets(reference_html):
    import _reference
    for package in _reference.PACKAGES[1:]:
        mod = importlib.import_module(package)
        page = reference_html[package]
        for name in mod.__all__:
            assert (f'id="{package}.{name}"' in page or f"relnet.{name}" in page), (package, name)


def test_the_gallery_has_a_page_per_experiment_with_what_it_declares(tmp_path):
    import _gallery
    _gallery.write_gallery(ROOT / "experiments", ROOT / "figures", tmp_path)
    scripts = sorted(p.stem for p in (ROOT / "experiments").glob("*.py")
                     if not p.name.startswith("_"))
    assert sorted(p.stem for p in tmp_path.glob("*.md") if p.stem != "index") == scripts
    step = (tmp_path / "step_response.md").read_text()
    assert "../../figures/step_kp.png" in step and "rise_time_vs_kp.md" in step
    for script in scripts:
        for name in _gallery.script_info(ROOT / "experiments" / f"{script}.py")["figures"]:
            assert any((ROOT / "figures" / f"{name}{ext}").is_file() for ext in (".png", ".md")), name


#: what the docs, code and scripts must not say: the work's organisation and history
#: belong in docs/notes/ and CHANGELOG.md
HISTORY = re.compile(r"\bsession \d+|\(issue \d+\)|\bissue #?\d+|the issue's acceptance|"
                     r"--acceptance-only|0\.\d's defaults|the defaults of 0\.\d|"
                     r"\bat 0\.\d's last commit", re.I)


def test_no_page_or_module_speaks_of_the_work_s_history():
    places = [ROOT / "README.md", *(ROOT / "docs").glob("*.md"),
              *(ROOT / "docs" / "tutorials").glob("*.md")]
    for folder in ("relnet", "experiments", "figures"):
        places += [p for p in (ROOT / folder).rglob("*") if p.suffix in (".py", ".md")]
    found = [f"{p.relative_to(ROOT)}: {m.group(0)}" for p in places
             for m in HISTORY.finditer(p.read_text(encoding="utf-8"))]
    assert not found, found


def test_every_user_guide_page_is_linked_from_the_site_index_and_the_readme():
    guide = {p.stem for p in (ROOT / "docs").glob("*.md")} - {"index", "changelog"}
    index = (ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for page in sorted(guide):
        assert re.search(rf"^{re.escape(page)}$", index, re.M), f"{page} not in docs/index.md"
        assert f"(docs/{page}.md)" in readme, f"{page} not linked from the README"
