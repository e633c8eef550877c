"""Layering by imports, over every module of the project.

What counts as a reference from one module to another: ``import a.b`` and ``from a import b``
(relative too) anywhere in the file — also inside functions, but not under ``if TYPE_CHECKING:``
— and the string references that import later: ``importlib.import_module("a.b")``,
``__import__("a.b")`` and ``lazy("a.b:function")``.

- **Layers**: ``drafting`` (the kernel) references only ``drafting``; ``constructions`` only
  ``drafting`` and ``constructions``; ``plates`` anything.
- **No construction module references another construction's analytic module.**
- **A construction's graphical path never reaches its own analytic module**: from
  ``constructions/<paper>/construction.py``, following every reference (a package entered only
  as the parent of a module runs its imports, not its lazy references), no ``analytic`` module is
  reached. Checked statically and at run time (``sys.modules`` after drafting every construction
  at its defaults in a fresh process).
- The kernel does not import the renderers' libraries nor shapely.

The modules a construction's graphical path reaches inside its own package are also read for the
ways round this walk — ``exec``, ``eval``, ``compile``, ``importlib`` with a computed name,
``sys.modules``, ``subprocess``/``os.system``, ``setattr`` — and for the kernel's private log
(:func:`honesty_checks.code_problems`, applied in ``tests/test_honesty_rules.py``).
"""

from __future__ import annotations

import ast
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from drafting.core.record import record

ROOT = Path(__file__).resolve().parents[1]
PROJECT = ("drafting", "constructions", "plates")
LAYER = {"drafting": 0, "constructions": 1, "plates": 2}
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


def all_modules(root: Path) -> list[str]:
    return sorted(
        module_name(root, p)
        for pkg in PROJECT
        for p in (root / pkg).rglob("*.py")
        if "out" not in p.relative_to(root).parts
    )


@record
class Ref:
    """A reference from a module: the name referred to, the line, and whether it is an import
    (run when the module runs, or when its function does) or a lazy string reference."""

    name: str
    line: int
    lazy: bool


def _type_checking_lines(tree: ast.AST) -> set[int]:
    lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If):
            t = node.test
            name = t.id if isinstance(t, ast.Name) else t.attr if isinstance(t, ast.Attribute) else ""
            if name == "TYPE_CHECKING":
                for sub in node.body:
                    lines.update(range(sub.lineno, (sub.end_lineno or sub.lineno) + 1))
    return lines


def _call_name(func: ast.expr) -> str:
    return func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else ""


def references(root: Path, path: Path) -> list[Ref]:
    """Every module ``path`` refers to (see the module docstring); ``from a import b`` refers to
    ``a.b`` if that is a module (``a`` then only runs, as its package), else to ``a``."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    this = module_name(root, path)
    package = this if path.name == "__init__.py" else this.rpartition(".")[0]
    skip = _type_checking_lines(tree)
    out: list[Ref] = []
    for node in ast.walk(tree):
        if getattr(node, "lineno", None) in skip:
            continue
        if isinstance(node, ast.Import):
            out += [Ref(alias.name, node.lineno, False) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[: len(parts) - node.level + 1])
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module or ""
            for alias in node.names:  # a submodule, whose package only runs; or a name of ``mod``
                sub = f"{mod}.{alias.name}"
                out.append(Ref(sub if module_file(root, sub) is not None else mod, node.lineno, False))
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            arg, name = node.args[0].value, _call_name(node.func)
            if isinstance(arg, str) and name in ("import_module", "__import__"):
                out.append(Ref(arg, node.lineno, False))
            elif isinstance(arg, str) and name == "lazy" and ":" in arg:
                out.append(Ref(arg.partition(":")[0], node.lineno, True))
    return out


def project_modules(root: Path, name: str) -> list[str]:
    """The project modules a reference to ``name`` runs: ``a.b.c`` runs a, a.b and a.b.c."""
    parts = name.split(".")
    if parts[0] not in PROJECT:
        return []
    return [m for k in range(1, len(parts) + 1) if module_file(root, m := ".".join(parts[:k])) is not None]


def closure(root: Path, start: str) -> dict[str, str | None]:
    """The project modules ``start`` reaches, each with the module that first reaches it. A
    package entered only as the parent of a module runs its imports, not its lazy references."""
    seen: dict[str, str | None] = {start: None}
    full = {start}  # modules referred to themselves: all their references count
    todo = [start]
    parts = start.split(".")
    for k in range(1, len(parts)):  # the packages holding ``start`` run first
        parent = ".".join(parts[:k])
        if module_file(root, parent) is not None:
            seen.setdefault(parent, start)
            todo.append(parent)
    while todo:
        name = todo.pop()
        path = module_file(root, name)
        if path is None:
            continue
        for ref in references(root, path):
            if ref.lazy and name not in full:
                continue
            mods = project_modules(root, ref.name)
            for i, mod in enumerate(mods):
                target = i == len(mods) - 1
                if target and mod not in full:
                    full.add(mod)
                    todo.append(mod)
                if mod not in seen:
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


#: the kernel's old names of modules that moved up a layer, kept for construction files written
#: for them (also ``ignored_imports`` of the import-linter contract in pyproject.toml)
COMPAT_ALIASES = {"drafting.params": "constructions.params"}


def layer_violations(root: Path) -> list[str]:
    """Every reference of a module to a module of a higher layer, and of a construction's module
    to another construction's analytic module (a compatibility alias to its own new place
    excepted)."""
    out = []
    for name in all_modules(root):
        path = module_file(root, name)
        assert path is not None
        layer = LAYER[name.split(".")[0]]
        paper = name.split(".")[1] if name.startswith("constructions.") and name.count(".") >= 1 else None
        for ref in references(root, path):
            for mod in project_modules(root, ref.name)[-1:]:  # the module referred to
                if LAYER[mod.split(".")[0]] > layer and COMPAT_ALIASES.get(name) != mod:
                    out.append(f"{name}:{ref.line} refers to {mod} (a higher layer)")
                p = mod.split(".")
                if p[0] == "constructions" and "analytic" in p and len(p) > 2 and paper and p[1] != paper:
                    out.append(f"{name}:{ref.line} refers to {mod}, another construction's analytic module")
    return sorted(set(out))


# ----------------------------------------------------------------------------------------------


def test_there_are_constructions_to_check() -> None:
    assert len(CONSTRUCTIONS) >= 2, "no constructions/*/construction.py found"


def test_every_module_keeps_to_its_layer() -> None:
    modules = all_modules(ROOT)
    assert {"drafting.tools.instruments", "constructions.checking", "plates.cli"} <= set(modules)
    assert layer_violations(ROOT) == []


@pytest.mark.parametrize("path", CONSTRUCTIONS, ids=lambda p: p.parent.name)
def test_the_graphical_path_never_reaches_an_analytic_module(path: Path) -> None:
    start = module_name(ROOT, path)
    seen = closure(ROOT, start)
    # the walk does reach the kernel (else it would prove nothing)
    assert {"drafting.core.geometry", "drafting.tools.instruments"} <= set(seen)
    assert "constructions" in seen  # the package's __init__ runs too
    bad = analytic_modules(seen)
    assert not bad, "graphical path reaches " + "; ".join(chain(seen, m) for m in bad)


def test_every_construction_drafted_loads_no_analytic_module_of_its_own() -> None:
    """At run time: in a fresh process, import each construction module and draft its
    construction at its defaults, then look at ``sys.modules``."""
    code = """
import json, sys
from constructions.registry import builtin
from drafting.sheet import Scale
out = {}
for name, c in builtin().items():
    if c.draft is None:
        continue
    package = c.draft.__doc__.partition(":")[0].rpartition(".")[0]
    before = set(sys.modules)
    c.run(dict(c.defaults), c.frame(dict(c.defaults), Scale(1.0, "1:1")))
    new = set(sys.modules) - before
    out[name] = sorted(m for m in new if m.startswith(package + ".") and "analytic" in m.split("."))
print(json.dumps(out))
"""
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    loaded = json.loads(proc.stdout)
    assert {"hashish-shebl", "abdel-messih"} <= set(loaded)
    assert {k: v for k, v in loaded.items() if v} == {}


# -- the walk itself ------------------------------------------------------------------------------


def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    for pkg in PROJECT:
        (tmp_path / pkg).mkdir(exist_ok=True)
        (tmp_path / pkg / "__init__.py").touch()
    return tmp_path


def test_the_walk_finds_an_analytic_import_hidden_two_modules_deep(tmp_path: Path) -> None:
    """A construction importing a helper that, inside a function and by a relative import,
    imports the analytic module is caught, with the chain of imports."""
    root = _tree(
        tmp_path,
        {
            "constructions/paper/__init__.py": "",
            "constructions/paper/construction.py": "from constructions.paper import helper\n",
            "constructions/paper/helper.py": "def f():\n    from . import analytic\n    return analytic\n",
            "constructions/paper/analytic.py": "X = 1\n",
        },
    )
    seen = closure(root, "constructions.paper.construction")
    assert analytic_modules(seen) == ["constructions.paper.analytic"]
    assert chain(seen, "constructions.paper.analytic") == (
        "constructions.paper.analytic ← constructions.paper.helper ← constructions.paper.construction"
    )
    (root / "constructions/paper/helper.py").write_text("import math\n")
    assert analytic_modules(closure(root, "constructions.paper.construction")) == []


@pytest.mark.parametrize(
    "line",
    [
        "import importlib\nA = importlib.import_module('constructions.paper.analytic')\n",
        "from importlib import import_module\ndef f():\n    return import_module('constructions.paper.analytic')\n",
        "from constructions.protocol import lazy\nb = lazy('constructions.paper.analytic:axes')\n",
        "A = __import__('constructions.paper.analytic')\n",
        "from constructions.paper.solver import solve\n",
    ],
    ids=["import_module", "import_module-in-a-function", "lazy", "__import__", "through-the-solver"],
)
def test_the_walk_follows_string_references(tmp_path: Path, line: str) -> None:
    root = _tree(
        tmp_path,
        {
            "constructions/protocol.py": "def lazy(ref):\n    return ref\n",
            "constructions/paper/__init__.py": "from constructions.protocol import lazy\nS = lazy('constructions.paper.solver:solve')\n",
            "constructions/paper/construction.py": line,
            "constructions/paper/solver.py": "from constructions.paper import analytic\n",
            "constructions/paper/analytic.py": "X = 1\n",
        },
    )
    assert analytic_modules(closure(root, "constructions.paper.construction")) == [
        "constructions.paper.analytic"
    ]
    # the package's own lazy reference to its solver does not count: it runs only when called
    (root / "constructions/paper/construction.py").write_text("import math\n")
    assert analytic_modules(closure(root, "constructions.paper.construction")) == []


def test_the_am_shortcut_importing_its_analytic_module_is_caught(tmp_path: Path) -> None:
    """Issue #11's third shortcut as a reviewer would write it: Abdel-Messih's construction module
    copying b from the analytic module."""
    shutil.copytree(
        ROOT / "constructions", tmp_path / "constructions", ignore=shutil.ignore_patterns("__pycache__")
    )
    shutil.copytree(
        ROOT / "drafting", tmp_path / "drafting", ignore=shutil.ignore_patterns("__pycache__", "data")
    )
    path = tmp_path / "constructions/abdel_messih/construction.py"
    source = path.read_text(encoding="utf-8")
    assert analytic_modules(closure(tmp_path, "constructions.abdel_messih.construction")) == []
    path.write_text(
        source.replace(
            "from constructions.abdel_messih import distortion",
            "from constructions.abdel_messih import analytic, distortion",
        )
    )
    seen = closure(tmp_path, "constructions.abdel_messih.construction")
    assert analytic_modules(seen) == ["constructions.abdel_messih.analytic"]


def test_the_layers_are_checked(tmp_path: Path) -> None:
    root = _tree(
        tmp_path,
        {
            "drafting/kernel.py": "def f():\n    from plates import cli\n",
            "drafting/ok.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from constructions import x\n",
            "constructions/x.py": "import importlib\nm = importlib.import_module('plates.cli')\n",
            "constructions/one/__init__.py": "",
            "constructions/one/construction.py": "from constructions.two import analytic\n",
            "constructions/two/__init__.py": "",
            "constructions/two/analytic.py": "",
            "plates/cli.py": "import drafting.kernel, constructions.x\n",
        },
    )
    got = layer_violations(root)
    assert got == [
        "constructions.one.construction:1 refers to constructions.two.analytic, another construction's analytic module",
        "constructions.x:2 refers to plates.cli (a higher layer)",
        "drafting.kernel:2 refers to plates.cli (a higher layer)",
    ]


def test_the_kernel_does_not_import_renderers_or_shapely() -> None:
    code = """
import json, sys
import drafting.core.geometry, drafting.tools.instruments, drafting.dg.monge, drafting.dg.surfaces, drafting.tools.steps
print(json.dumps(sorted(sys.modules)))
"""
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    loaded = set(json.loads(out.stdout))
    assert "drafting.dg.surfaces" in loaded
    heavy = sorted(m for m in loaded if m.split(".")[0] in {"svgwrite", "cairosvg", "cairocffi", "shapely"})
    assert not heavy, f"the kernel imports {heavy}"
