"""The construction protocol and its registry: every construction is found, has sound parameter
specs, and ``monge check`` drafts on the plate's own frame (one layout, one scale)."""

from __future__ import annotations

from pathlib import Path

import pytest

from constructions.protocol import Construction, lazy
from constructions.registry import all_constructions, builtin, from_file
from drafting.core.errors import UserError
from drafting.sheet import Sheet, TitleBlock
from plates.catalogue import PLATES


def test_every_builtin_construction_is_a_construction() -> None:
    table = builtin()
    assert {"hashish-shebl", "hashish-shebl-transform", "abdel-messih", "demo"} <= set(table)
    for name, c in table.items():
        assert isinstance(c, Construction) and c.name == name and c.description
        keys = [s.key for s in c.specs]
        assert len(keys) == len(set(keys)), name


def _plate_scale(c: Construction) -> float:
    """The scale of the catalogue plate that draws construction ``c``."""
    pdef = next(p for p in PLATES.values() if p.construction is c and p.sheet and p.series)
    sheet = Sheet(pdef.sheet, pdef.orientation)  # type: ignore[arg-type]
    plate = pdef.load()(c.defaults, sheet, None, TitleBlock("t"))
    return float(plate.scale.model_per_mm)


@pytest.mark.parametrize("name", sorted(n for n, c in builtin().items() if c.draft is not None))
def test_check_draws_at_the_plates_scale(name: str) -> None:
    c = builtin()[name]
    frame = c.frame(c.defaults)
    plate = _plate_scale(c)
    # a plate may show its scale in other units (the Abdel-Messih axes plate: cm on the sheet)
    assert frame.scale == pytest.approx(plate) or frame.scale == pytest.approx(plate * 10)


def test_lazy_reference_imports_on_first_call() -> None:
    f = lazy("math:hypot")
    assert f(3.0, 4.0) == 5.0 and f.__name__ == "hypot"


def test_file_with_two_constructions_needs_a_name(tmp_path: Path) -> None:
    path = tmp_path / "two.py"
    path.write_text(
        "from constructions.protocol import Construction\n"
        "A = Construction('one', 'first', ())\nB = Construction('two', 'second', ())\n",
        encoding="utf-8",
    )
    with pytest.raises(UserError, match="found 2"):
        from_file(str(path))
    assert from_file(f"{path}:two").description == "second"
    with pytest.raises(UserError, match="no construction 'three'"):
        from_file(f"{path}:three")


def test_entry_point_constructions_join_the_registry(monkeypatch: pytest.MonkeyPatch) -> None:
    import importlib.metadata as md

    extra = Construction("plugin-example", "from an installed distribution", ())

    class EP:
        name, value = "plugin-example", "x:y"

        def load(self) -> Construction:
            return extra

    real = md.entry_points

    def fake(**kw: object) -> object:
        return [EP()] if kw.get("group") == "monge.constructions" else real(**kw)  # type: ignore[arg-type]

    monkeypatch.setattr(md, "entry_points", fake)
    assert all_constructions()["plugin-example"] is extra
