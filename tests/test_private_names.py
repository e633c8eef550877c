"""Small rooms, private stays private: no production module is over 600 lines, and no module
imports a ``_name`` from another module of the project (a name other modules need is public, in
the module where it belongs)."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_no_private_name_crosses_a_module() -> None:
    crossing = []
    for top in ("drafting", "constructions", "plates"):
        for path in sorted((ROOT / top).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if isinstance(node, ast.ImportFrom) and (
                    node.level or (node.module or "").split(".")[0] in {"drafting", "constructions", "plates"}
                ):
                    for a in node.names:
                        if a.name.startswith("_") and not a.name.startswith("__"):
                            crossing.append(
                                f"{path.relative_to(ROOT)}:{node.lineno} imports {a.name} from {node.module}"
                            )
    assert crossing == []


def test_no_production_file_over_600_lines() -> None:
    """A module does one thing: past 600 lines it is a package waiting to be made."""
    long = {
        str(path.relative_to(ROOT)): n
        for top in ("drafting", "constructions", "plates")
        for path in sorted((ROOT / top).rglob("*.py"))
        if (n := len(path.read_text(encoding="utf-8").splitlines())) > 600
    }
    assert long == {}
