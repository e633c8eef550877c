"""Construction.from_package: a construction from its package's modules by convention, without
the boilerplate of naming each of them (constructions/package.py)."""

from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import pytest

from constructions.checking import check
from constructions.protocol import Construction, Result
from drafting.core.errors import UserError

PARAMS = """
from constructions.params import Spec

NAME = "pkg-true-length"
DESCRIPTION = "True length of AB, a package by convention"
TITLE = "True length"
SPECS = (
    Spec("A", "vector", (10.0, -40.0, 30.0), "end point A", size=3),
    Spec("B", "vector", (38.0, 28.0, 8.0), "end point B", size=3),
)
"""
CONSTRUCTION = """
from drafting.dg.surfaces import true_length
from drafting.tools.instruments import EXACT, Drafter
from drafting.tools.steps import LineClass, readings


def draft(values, frame, pencil=EXACT):
    d = Drafter(pencil)
    frame.draw(d, -60.0, 60.0)
    a = frame.place(d, values["A"], "A")
    b = frame.place(d, values["B"], "B")
    d.ruler(a.plan, b.plan, LineClass.GIVEN)
    d.ruler(a.elev, b.elev, LineClass.GIVEN)
    d.step(1, "Given: AB.")
    true_length(d, frame, a, b, "AB", label="[AB]")
    d.step(2, "The true length of AB.")
    return d.steps, {"AB": readings(d.steps)["AB"].value}
"""
ANALYTIC = """
def solve(values):
    (xa, ya, za), (xb, yb, zb) = values["A"], values["B"]
    return {"AB": ((xa - xb) ** 2 + (ya - yb) ** 2 + (za - zb) ** 2) ** 0.5}
"""
INIT = """
from constructions.protocol import Construction, Result

PKG = Construction.from_package(__name__, results=(Result("AB", label="|AB|"),))
CONSTRUCTIONS = (PKG,)
"""


def package(root: Path, name: str, files: dict[str, str]) -> None:
    folder = root / name
    folder.mkdir()
    for stem, text in {"__init__": INIT, **files}.items():
        (folder / f"{stem}.py").write_text(textwrap.dedent(text), encoding="utf-8")


def test_the_modules_are_found_and_loaded_on_first_use(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    package(tmp_path, "pkg_full", {"params": PARAMS, "construction": CONSTRUCTION, "analytic": ANALYTIC})
    monkeypatch.syspath_prepend(str(tmp_path))
    import pkg_full  # type: ignore[import-not-found]

    c: Construction = pkg_full.PKG
    assert (c.name, c.title, c.results) == ("pkg-true-length", "True length", (Result("AB", label="|AB|"),))
    assert "pkg_full.construction" not in sys.modules and "pkg_full.analytic" not in sys.modules
    assert c.sample is None  # no sampler.py
    report = check(c, c.defaults)
    assert abs(report.graphical["AB"] - report.analytic["AB"]) < 1e-9
    assert "pkg_full.construction" in sys.modules


def test_a_package_without_an_analytic_module_has_no_solve(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    package(tmp_path, "pkg_drawn", {"params": PARAMS, "construction": CONSTRUCTION})
    monkeypatch.syspath_prepend(str(tmp_path))
    import pkg_drawn  # type: ignore[import-not-found]

    assert pkg_drawn.PKG.solve is None and pkg_drawn.PKG.draft is not None


def test_a_package_without_params_is_one_clear_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "pkg_bare").mkdir()
    (tmp_path / "pkg_bare" / "__init__.py").write_text("", encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(UserError, match=r"package pkg_bare: no params\.py"):
        Construction.from_package("pkg_bare")


def test_the_shipped_classics_follow_the_convention() -> None:
    """A shipped package's construction is what the convention finds, field for field."""
    from constructions.registry import builtin

    same = 0
    for c in builtin().values():
        module = f"constructions.{c.name.replace('-', '_')}"
        try:
            found = Construction.from_package(module)
        except UserError:
            continue  # a paper's package, with several constructions of its own
        for field in ("draft", "solve", "validate", "sample"):
            assert (getattr(found, field) is None) == (
                getattr(c, field) is None or getattr(c, field).__name__ == "no_check"
            ), (c.name, field)
        same += 1
    assert same >= 13
