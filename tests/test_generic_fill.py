"""Every catalogue plate uses its sheet: the drawing's box fills at least 60 % of its room across
or down (issue 13's goal; the legibility report's ``fill_best``, :mod:`drafting.sheet.legibility`), at
its default sheet, scale and data.

point-line-distance was the one below it (0.50 × 0.48: its defaults drew a 100 × 120 mm figure
at 1:1 in a 200 × 251 mm room, and 2:1 does not fit); its defaults are now the same figure 1.4
times larger.
"""

from __future__ import annotations

from typing import Any

import pytest

from drafting.render.scene import layout_plate
from drafting.sheet import Sheet, TitleBlock
from drafting.sheet.legibility import report
from plates.catalogue import PLATES

SHEET_PLATES = sorted(n for n, p in PLATES.items() if p.sheet)
GOAL = 0.60


def _report(name: str, values: dict[str, Any] | None = None) -> Any:
    pdef = PLATES[name]
    c = pdef.construction
    sheet = Sheet(pdef.sheet, pdef.orientation)  # type: ignore[arg-type]
    p = pdef.load()(values if values is not None else (c.defaults if c else {}), sheet, None, TitleBlock("t"))
    return report(p, layout_plate(p))


@pytest.mark.parametrize("name", SHEET_PLATES)
def test_catalogue_plate_fills_its_room(name: str) -> None:
    r = _report(name)
    assert r.fill_best >= GOAL, r.fill


def test_the_measure_sees_a_small_drawing() -> None:
    """The fill can fail: point-line-distance's former defaults (the same figure at 1/1.4) fill
    half their room, at the same 1:1; the defaults fill more of it both ways."""
    small = {"A": (10.0, 25.0, 40.0), "B": (70.0, -45.0, 15.0), "P": (10.0, -35.0, 45.0)}
    before, after = _report("point-line-distance", small), _report("point-line-distance")
    assert before.scale == after.scale == "1:1"
    assert before.fill_best < GOAL
    assert after.fill[0] > before.fill[0] + 0.1 and after.fill[1] > before.fill[1] + 0.1
    assert not after.contacts and not after.crossings


def test_generic_table_names_greek_parameters_and_drops_negative_zero() -> None:
    from plates.generic import _given, _num, _symbol

    assert (
        _symbol("theta") == "θ" and _symbol("phi") == "φ" and _symbol("omega") == "ω" and _symbol("a") == "a"
    )
    assert _num(-0.0001) == "0.000" and _num(-1.25) == "−1.250" and _given(-0.0) == "0"
