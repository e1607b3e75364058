"""The gallery: one page per experiment script, made from its docstring and the
published figures and tables it declares (``FIGURES``), as Brian2's examples pages
are made from its example scripts."""
import ast
from pathlib import Path


def script_info(path: Path) -> dict:
    """The script's docstring and its ``FIGURES``, read without running it."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    figures = ()
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "FIGURES"
                                                for t in node.targets):
            figures = ast.literal_eval(node.value)
    return {"doc": ast.get_docstring(tree) or "", "figures": tuple(figures)}


def page(path: Path, figures_dir: Path) -> str:
    """The gallery page of the script at ``path``."""
    info = script_info(path)
    title, _, rest = info["doc"].partition("\n\n")
    body = [f"# {path.stem}\n", " ".join(title.split()) + "\n", _literal_blocks(rest),
            f"Source: `experiments/{path.name}`.\n"]
    for name in info["figures"]:
        png, table = figures_dir / f"{name}.png", figures_dir / f"{name}.md"
        if png.is_file():
            body.append(f"![{name}](../../figures/{name}.png)\n")
        if table.is_file():
            body.append(f"```{{include}} ../../figures/{name}.md\n```\n")
    if not info["figures"]:
        body.append("It prints its table; the user guide gives the numbers it measured.\n")
    return "\n".join(body)


def _literal_blocks(text: str) -> str:
    """A docstring's indented usage lines as a code block, the rest as it is."""
    out, block = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("    "):
            block.append(line[4:])
            continue
        if block and line.strip():
            out += ["```bash", *block, "```"]
            block = []
        elif block:
            out += ["```bash", *block, "```"]
            block = []
        out.append(line)
    return "\n".join(out) + "\n"


def write_gallery(scripts_dir: Path, figures_dir: Path, folder: Path) -> None:
    """Write one page per script of ``scripts_dir`` and an index into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    scripts = sorted(p for p in scripts_dir.glob("*.py") if not p.name.startswith("_"))
    pages = {f"{p.stem}.md": page(p, figures_dir) for p in scripts}
    toc = "\n".join(p.stem for p in scripts)
    pages["index.md"] = ("# Gallery of experiments\n\nEach script of `experiments/`, what it "
                         "measures, how to run it, and the figures and tables it made for "
                         "this documentation.\n\n```{toctree}\n:maxdepth: 1\n\n"
                         + toc + "\n```\n")
    for name, text in pages.items():
        path = folder / name
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
