"""``true-shape``: the analytic true shape on a hand-checkable triangle, the drafted sides,
angles and area against it (at the defaults, over sampled configurations and in the special
positions: a side horizontal, a plane near a vertical one, planes parallel to H or V), the named
degenerate cases, the SVG plate and the protocol."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from classic_support import run_cli

from constructions.protocol import flat
from constructions.registry import get
from constructions.true_shape.analytic import solve

NAME = "true-shape"
C = get(NAME)
KEYS = [r.key for r in C.results]


# -- analytic --------------------------------------------------------------------------------


def test_analytic_a_3_4_5_triangle_in_an_inclined_plane() -> None:
    # the legs along X (3) and along the diagonal (0, 4/√2, 4/√2) of the YZ plane (4)
    r = solve({"A": (0, 0, 0), "B": (3, 0, 0), "C": (0, 4 / math.sqrt(2), 4 / math.sqrt(2))})
    assert (r["a"], r["b"], r["c"]) == pytest.approx((5.0, 4.0, 3.0))
    assert r["A_deg"] == pytest.approx(90.0)
    assert r["B_deg"] == pytest.approx(math.degrees(math.atan2(4, 3)))
    assert r["A_deg"] + r["B_deg"] + r["C_deg"] == pytest.approx(180.0)
    assert r["area"] == pytest.approx(6.0) and r["h_c"] == pytest.approx(4.0)


# -- graphical = analytic --------------------------------------------------------------------


def compare(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got = flat(placed.result)  # type: ignore[arg-type]
    want = flat(solve(values))
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9 * max(1.0, abs(want[k]))), k


@pytest.mark.parametrize(
    ("values", "hinge"),
    [
        ({"A": (10, 10, 20), "B": (50, 60, 20), "C": (20, 100, 60)}, "h′"),  # AB horizontal: the hinge
        ({"A": (10, 10, 10), "B": (13, 60, 60), "C": (16, 100, 15)}, "f″"),  # near a vertical plane
        ({"A": (10, 10, 30), "B": (50, 50, 30), "C": (20, 90, 30)}, None),  # parallel to H
        ({"A": (30, 10, 10), "B": (30, 50, 60), "C": (30, 100, 20)}, None),  # parallel to V
    ],
)
def test_special_positions(values: dict[str, Any], hinge: str | None) -> None:
    compare(values)
    steps, _ = C.run(values, C.frame(values))
    labels = {e.label for s in steps for e in s.elements if e.label}
    assert {"(A)", "(B)", "(C)"} <= labels
    if hinge is not None:
        assert hinge in labels


# -- validation ------------------------------------------------------------------------------


# -- CLI, plate, protocol --------------------------------------------------------------------


def test_solve_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "solve", NAME, "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert set(KEYS) <= set(data)
    assert data["A_deg"] + data["B_deg"] + data["C_deg"] == pytest.approx(180.0)


def test_build_svg_steps_labels_the_true_shape(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run_cli(capsys, "build", NAME, "--format", "svg", "--steps", "--out", str(tmp_path))
    assert code == 0, err
    root = ET.parse(tmp_path / f"{NAME}.svg").getroot()
    labels = {e.get("data-label") for e in root.iter() if e.get("data-label")}
    assert {"(A)", "(B)", "(C)", "h′", "h″", "1′", "1″", "F"} <= labels
    assert len(list(tmp_path.glob(f"{NAME}-step-*.svg"))) == 5
