"""Layering by imports.

- The graphical path of every construction (``constructions/<paper>/construction.py`` and
  everything it imports inside the project, transitively) never imports an ``analytic`` module:
  the drawing must find its results on the sheet, not copy them from the closed forms.
- The drafting kernel does not import the renderers' libraries (svgwrite, cairosvg) nor shapely.

The first is checked statically (the AST of every module reached, including imports inside
functions) and at run time (``sys.modules`` after running the construction in a fresh process).
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PROJECT = ("drafting", "constructions", "plates")
CONSTRUCTIONS = sorted(ROOT.glob("constructions/*/construction.py"))


def module_file(root: Path, name: str) -> Path | None:
    """The file of project module ``name`` under ``root`` (a package's ``__init__.py``), if any."""
    base = root.joinpath(*name.split("."))
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    return None


def module_name(root: Path, path: Path) -> str:
    rel = path.relative_to(root).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def imported_names(root: Path, path: Path) -> set[str]:
    """Every module ``path`` may import: ``import a.b``, ``from a import b`` (b a module or a
    name), relative imports, anywhere in the file (also inside functions)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    this = module_name(root, path)
    package = this if path.name == "__init__.py" else this.rpartition(".")[0]
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[: len(parts) - node.level + 1])
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module or ""
            names.add(mod)
            names.update(f"{mod}.{alias.name}" for alias in node.names)
    return names


def closure(root: Path, start: str, packages: tuple[str, ...] = PROJECT) -> dict[str, str | None]:
    """The project modules importing ``start`` runs, each with the module that first imports it
    (importing ``a.b.c`` runs ``a`` and ``a.b`` too)."""
    seen: dict[str, str | None] = {start: None}
    todo = [start]
    parts = start.split(".")
    for k in range(1, len(parts)):  # the packages holding ``start`` run first
        parent = ".".join(parts[:k])
        if module_file(root, parent) is not None:
            seen[parent] = start
            todo.append(parent)
    while todo:
        name = todo.pop()
        path = module_file(root, name)
        if path is None:
            continue
        for imp in sorted(imported_names(root, path)):
            parts = imp.split(".")
            if parts[0] not in packages:
                continue
            for k in range(1, len(parts) + 1):
                mod = ".".join(parts[:k])
                if mod not in seen and module_file(root, mod) is not None:
                    seen[mod] = name
                    todo.append(mod)
    return seen


def chain(seen: dict[str, str | None], name: str) -> str:
    out = [name]
    while (parent := seen[out[-1]]) is not None:
        out.append(parent)
    return " ← ".join(out)


def analytic_modules(seen: dict[str, str | None]) -> list[str]:
    return sorted(m for m in seen if "analytic" in m.split("."))


# ----------------------------------------------------------------------------------------------


def test_there_are_constructions_to_check() -> None:
    assert CONSTRUCTIONS, "no constructions/*/construction.py found"


@pytest.mark.parametrize("path", CONSTRUCTIONS, ids=lambda p: p.parent.name)
def test_the_graphical_path_never_imports_an_analytic_module(path: Path) -> None:
    start = module_name(ROOT, path)
    seen = closure(ROOT, start)
    # the walk does reach the kernel (else it would prove nothing)
    assert {"drafting.geometry", "drafting.instruments", "drafting.monge"} <= set(seen)
    assert "constructions" in seen  # the package's __init__ runs too
    bad = analytic_modules(seen)
    assert not bad, "graphical path imports " + "; ".join(chain(seen, m) for m in bad)


@pytest.mark.parametrize("path", CONSTRUCTIONS, ids=lambda p: p.parent.name)
def test_running_the_construction_loads_no_analytic_module(path: Path) -> None:
    """At run time too: import the construction and draft it (if it offers ``solve`` with
    the paper's defaults), then look at ``sys.modules``."""
    start = module_name(ROOT, path)
    code = f"""
import importlib, json, sys
m = importlib.import_module({start!r})
if {start!r} == "constructions.hashish_shebl.construction":
    from drafting.monge import MongeFrame
    m.solve(m.Given(60, 40, (40, 30, 42.5), 45, (8.1, -16.4)), MongeFrame(150, 150, 150, 1.0))
print(json.dumps(sorted(sys.modules)))
"""
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    loaded = json.loads(out.stdout)
    assert start in loaded
    assert not [m for m in loaded if "analytic" in m.split(".")]


def test_the_walk_finds_an_analytic_import_hidden_two_modules_deep(tmp_path: Path) -> None:
    """The checker itself: a construction importing a helper that, inside a function and by a
    relative import, imports the analytic module is caught, with the chain of imports."""
    pkg = tmp_path / "constructions" / "paper"
    pkg.mkdir(parents=True)
    (tmp_path / "constructions" / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text("")
    (pkg / "construction.py").write_text("from constructions.paper import helper\n")
    (pkg / "helper.py").write_text("def f():\n    from . import analytic\n    return analytic\n")
    (pkg / "analytic.py").write_text("X = 1\n")
    seen = closure(tmp_path, "constructions.paper.construction")
    assert analytic_modules(seen) == ["constructions.paper.analytic"]
    assert chain(seen, "constructions.paper.analytic") == (
        "constructions.paper.analytic ← constructions.paper.helper ← constructions.paper.construction"
    )
    # and a clean one passes
    (pkg / "helper.py").write_text("import math\n")
    assert analytic_modules(closure(tmp_path, "constructions.paper.construction")) == []


def test_the_kernel_does_not_import_renderers_or_shapely() -> None:
    code = """
import json, sys
import drafting.geometry, drafting.instruments, drafting.monge, drafting.surfaces, drafting.steps
print(json.dumps(sorted(sys.modules)))
"""
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    loaded = set(json.loads(out.stdout))
    assert "drafting.surfaces" in loaded
    heavy = sorted(m for m in loaded if m.split(".")[0] in {"svgwrite", "cairosvg", "cairocffi", "shapely"})
    assert not heavy, f"the kernel imports {heavy}"
