"""``plane-intersection``: the analytic common segment on a hand-checkable pair, the drafted M
and N against it (at the defaults and over sampled configurations, on the plate's frame), every
edge's seen and hidden parts against a numpy ray test, the named degenerate cases, the SVG plate
and the protocol."""

from __future__ import annotations

import json
import random
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from classic_support import run_cli
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.plane_intersection.analytic import solve
from constructions.protocol import flat
from constructions.registry import get
from drafting.core.geometry import Segment
from drafting.dg.monge import MongeFrame
from drafting.tools.steps import LineClass, Step

NAME = "plane-intersection"
C = get(NAME)
KEYS = [r.key for r in C.results]
EDGES = ("AB", "BC", "CA", "DE", "EF", "FD")

#: ABC in the plane Z = 20; DE and EF pierce it at their midpoints
FLAT = {
    "A": (0, 0, 20),
    "B": (60, 0, 20),
    "C": (0, 60, 20),
    "D": (10, 12, 0),
    "E": (20, 15, 40),
    "F": (40, 35, 0),
}


# -- analytic --------------------------------------------------------------------------------


def test_analytic_a_triangle_through_a_horizontal_one() -> None:
    r = solve(FLAT)
    assert r["M"] == pytest.approx([15.0, 13.5, 20.0]) and r["N"] == pytest.approx([30.0, 25.0, 20.0])
    assert r["edges"] == ["DE", "EF"]
    assert r["length"] == pytest.approx(float(np.hypot(15.0, 11.5)))
    assert abs(r["direction"][2]) < 1e-12  # the common line of a horizontal plane is horizontal


def test_analytic_the_defaults_interlock() -> None:
    assert solve(C.defaults)["edges"] == ["CA", "DE"]  # one edge of each triangle


# -- graphical = analytic, and the visibility ----------------------------------------------------


def model_2d(pt: Any, view: str, frame: MongeFrame) -> np.ndarray:
    """A sheet point of the plan as model (X, Y), of the elevation as model (Y, Z)."""
    s = frame.scale
    if view == "plan":
        return np.array([(pt.y - frame.y_plan) * s, (pt.x - frame.x0) * s])
    return np.array([(pt.x - frame.x0) * s, (frame.y_elev - pt.y) * s])


def on_edge(u: np.ndarray, a: np.ndarray, b: np.ndarray) -> float | None:
    """The parameter of the 2D point u on segment ab, if it lies on it."""
    ab = b - a
    span = float(ab @ ab)
    if span < 1e-18:
        return None
    t = float((u - a) @ ab / span)
    off = float(np.linalg.norm(u - (a + t * ab)))
    return t if off < 1e-6 and -1e-9 <= t <= 1 + 1e-9 else None


def hidden_at(x: np.ndarray, toward_viewer: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> bool:
    n = np.cross(b - a, c - a)
    den = float(toward_viewer @ n)
    if abs(den) < 1e-12:
        return False
    t = float((a - x) @ n / den)
    if t <= 1e-9:
        return False
    y = x + t * toward_viewer
    areas = [np.cross(v - u, y - u) @ n for u, v in ((a, b), (b, c), (c, a))]
    return bool(all(ar > 0 for ar in areas) or all(ar < 0 for ar in areas))


def check_visibility(values: dict[str, Any], steps: tuple[Step, ...], frame: MongeFrame) -> int:
    """Each part of an edge drawn in steps 4 (plan) and 5 (elevation) is seen or hidden as a
    numpy ray from its midpoint towards the viewer says (against the other triangle); a part
    lying on two edges' projections at once (a triangle seen edge-on) is skipped. Returns the
    number of hidden parts checked."""
    __tracebackhide__ = True
    v = {k: np.asarray(values[k], dtype=float) for k in "ABCDEF"}
    hidden = 0
    views = (
        (steps[3], "plan", np.array([0, 0, 1.0]), [0, 1]),
        (steps[4], "elevation", np.array([1.0, 0, 0]), [1, 2]),
    )
    for step, view, toward, axes in views:
        for e in step.elements:
            if not isinstance(e.shape, Segment) or e.cls not in (LineClass.GIVEN, LineClass.HIDDEN):
                continue
            u0, u1 = model_2d(e.shape.p, view, frame), model_2d(e.shape.q, view, frame)
            owners = []
            for edge in EDGES:
                a, b = v[edge[0]][axes], v[edge[1]][axes]
                t0, t1 = on_edge(u0, a, b), on_edge(u1, a, b)
                if t0 is not None and t1 is not None:
                    owners.append((edge, t0, t1))
            if len(owners) != 1:
                continue
            edge, t0, t1 = owners[0]
            p, q = v[edge[0]], v[edge[1]]
            mid = p + 0.5 * (t0 + t1) * (q - p)
            tri = [v[k] for k in ("DEF" if edge[0] in "ABC" else "ABC")]
            assert (e.cls is LineClass.HIDDEN) == hidden_at(mid, toward, *tri), (view, edge, t0, t1)
            hidden += e.cls is LineClass.HIDDEN
    return hidden


def compare(values: dict[str, Any]) -> int:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got: dict[str, Any] = placed.result  # type: ignore[assignment]
    want = solve(values)
    for k in KEYS:
        assert flat(got)[k] == pytest.approx(flat(want)[k], abs=1e-9), k
    assert got["edges"] == want["edges"]
    return check_visibility(values, placed.steps, placed.frame)


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    assert compare(C.defaults) >= 4  # hidden parts in both views
    assert C.place(C.defaults).scale.text == "1:1"


def test_graphical_equals_analytic_on_a_horizontal_triangle() -> None:
    compare(FLAT)


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_configurations(seed: int) -> None:
    assert C.sample is not None
    values = C.sample(random.Random(seed))
    C.validate(values)
    compare(values)


def test_only_two_piercing_constructions_are_drawn_at_the_defaults() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    marks = {e.label for e in steps[1].elements if e.label and e.label[0].isdigit()}
    assert marks == {"1′", "1″", "2′", "2″", "3′", "3″", "4′", "4″"}


# -- validation ------------------------------------------------------------------------------


# -- CLI, plate, protocol --------------------------------------------------------------------


def test_solve_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "solve", NAME, "--format", "json")
    assert code == 0
    assert json.loads(out)["edges"] == ["CA", "DE"]


def test_build_svg_steps_labels_m_and_n(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run_cli(capsys, "build", NAME, "--format", "svg", "--steps", "--out", str(tmp_path))
    assert code == 0, err
    root = ET.parse(tmp_path / f"{NAME}.svg").getroot()
    labels = {e.get("data-label") for e in root.iter() if e.get("data-label")}
    assert {"M′", "M″", "N′", "N″", "A′", "F″"} <= labels
    assert any(e.get("class") == "hidden" for e in root.iter())
    assert len(list(tmp_path.glob(f"{NAME}-step-*.svg"))) == 5
