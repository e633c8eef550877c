"""``piercing-point``: the analytic piercing point on hand-checkable cases, the drafted point
against it (at the defaults and over sampled configurations, on the plate's frame), the line's
seen and hidden parts against a numpy ray test, the named degenerate cases, the SVG plate and
the protocol."""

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

from constructions.piercing_point.analytic import solve
from constructions.protocol import flat
from constructions.registry import get
from drafting.core.geometry import Segment
from drafting.dg.monge import MongeFrame
from drafting.tools.steps import LineClass, Step

NAME = "piercing-point"
C = get(NAME)
KEYS = [r.key for r in C.results]


def with_(**kw: tuple[float, float, float]) -> dict[str, Any]:
    return {**C.defaults, **kw}


# -- analytic --------------------------------------------------------------------------------


def test_analytic_a_vertical_line_through_a_horizontal_triangle() -> None:
    r = solve(with_(A=(0, 0, 10), B=(40, 0, 10), C=(0, 40, 10), D=(10, 10, 0), E=(10, 10, 20)))
    assert r["I"] == pytest.approx([10.0, 10.0, 10.0])
    assert r["t"] == pytest.approx(0.5) and r["inside"] and r["on_segment"]


def test_analytic_the_diagonal_through_the_plane_x_y_z_60() -> None:
    r = solve(with_(A=(60, 0, 0), B=(0, 60, 0), C=(0, 0, 60), D=(0, 0, 0), E=(40, 40, 40)))
    assert r["I"] == pytest.approx([20.0, 20.0, 20.0])
    assert r["barycentric"] == pytest.approx([1 / 3, 1 / 3, 1 / 3])


def test_analytic_a_point_outside_the_triangle_and_beyond_e() -> None:
    r = solve(with_(A=(60, 0, 0), B=(0, 60, 0), C=(0, 0, 60), D=(0, 0, 0), E=(5, 10, 0)))
    assert r["I"] == pytest.approx([20.0, 40.0, 0.0])
    assert r["t"] == pytest.approx(4.0) and not r["inside"] and not r["on_segment"]


# -- graphical = analytic, and the visibility ----------------------------------------------------


def model_t(seg_point: Any, view: str, frame: MongeFrame, d: np.ndarray, e: np.ndarray) -> float:
    """The parameter along D → E of the point of DE drawn at ``seg_point`` in ``view``."""
    s = frame.scale
    if view == "plan":
        u = np.array([(seg_point.y - frame.y_plan) * s, (seg_point.x - frame.x0) * s])
        a, b = d[[0, 1]], e[[0, 1]]
    else:
        u = np.array([(seg_point.x - frame.x0) * s, (frame.y_elev - seg_point.y) * s])
        a, b = d[[1, 2]], e[[1, 2]]
    return float((u - a) @ (b - a) / ((b - a) @ (b - a)))


def hidden_at(p: np.ndarray, toward_viewer: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> bool:
    n = np.cross(b - a, c - a)
    t = float((a - p) @ n / (toward_viewer @ n))
    if t <= 0:
        return False
    x = p + t * toward_viewer
    areas = [np.cross(v - u, x - u) @ n for u, v in ((a, b), (b, c), (c, a))]
    return bool(all(ar > 0 for ar in areas) or all(ar < 0 for ar in areas))


def check_visibility(values: dict[str, Any], steps: tuple[Step, ...], frame: MongeFrame) -> int:
    """Every part of DE drawn in steps 4 (plan) and 5 (elevation) is seen or hidden as a numpy
    ray towards the viewer says at its midpoint; returns the number of hidden parts."""
    __tracebackhide__ = True
    a, b, c, d, e = (np.asarray(values[k], dtype=float) for k in "ABCDE")
    hidden = 0
    for step, view, toward in (
        (steps[3], "plan", np.array([0, 0, 1.0])),
        (steps[4], "elevation", np.array([1.0, 0, 0])),
    ):
        for el in step.elements:
            if not isinstance(el.shape, Segment) or el.cls not in (LineClass.GIVEN, LineClass.HIDDEN):
                continue
            t0 = model_t(el.shape.p, view, frame, d, e)
            t1 = model_t(el.shape.q, view, frame, d, e)
            mid = d + 0.5 * (t0 + t1) * (e - d)
            assert (el.cls is LineClass.HIDDEN) == hidden_at(mid, toward, a, b, c), (view, t0, t1)
            hidden += el.cls is LineClass.HIDDEN
    return hidden


def compare(values: dict[str, Any]) -> int:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got = flat(placed.result)  # type: ignore[arg-type]
    want = flat(solve(values))
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k
    return check_visibility(values, placed.steps, placed.frame)


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    assert compare(C.defaults) >= 2  # hidden parts in both views
    assert C.place(C.defaults).scale.text == "1:1"


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_configurations(seed: int) -> None:
    assert C.sample is not None
    values = C.sample(random.Random(seed))
    C.validate(values)
    compare(values)


@pytest.mark.parametrize(
    "kw",
    [
        {"D": (30.0, 55.0, 5.0), "E": (30.0, 55.0, 70.0)},  # vertical: a point in the plan
        {"D": (5.0, 55.0, 30.0), "E": (60.0, 55.0, 30.0)},  # perpendicular to V: a point in the elevation
        {"D": (50.0, 20.0, 60.0), "E": (40.0, 30.0, 55.0)},  # pierces beyond E, outside the triangle
    ],
)
def test_special_lines(kw: dict[str, tuple[float, float, float]]) -> None:
    values = with_(**kw)
    frame = C.frame(values)
    steps, got = C.run(values, frame)
    assert flat(got)["I.X"] == pytest.approx(solve(values)["I"][0], abs=1e-9)
    assert got["I"] == pytest.approx(solve(values)["I"], abs=1e-9)
    labels = {e.label for s in steps for e in s.elements if e.label}
    assert {"I′", "I″"} <= labels


# -- validation ------------------------------------------------------------------------------


# -- CLI, plate, protocol --------------------------------------------------------------------


def test_solve_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "solve", NAME, "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert data["inside"] is True and data["on_segment"] is True


def test_build_svg_steps_labels_the_piercing_point(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run_cli(capsys, "build", NAME, "--format", "svg", "--steps", "--out", str(tmp_path))
    assert code == 0, err
    root = ET.parse(tmp_path / f"{NAME}.svg").getroot()
    labels = {e.get("data-label") for e in root.iter() if e.get("data-label")}
    assert {"I′", "I″", "1′", "1″", "2′", "2″", "D′", "E″"} <= labels
    assert any(e.get("class") == "hidden" for e in root.iter())
    assert len(list(tmp_path.glob(f"{NAME}-step-*.svg"))) == 5


def test_a_triangle_with_a_profile_edge() -> None:
    """CA lies in a profile plane (Y_A = Y_C): no recall line carries a point of it, so where DE
    crosses it the visibility is decided at a point of the part against a line of the face."""
    values = {
        "A": (25.3, 91.8, 60.8),
        "B": (22.2, 56.0, 8.0),
        "C": (47.1, 91.8, 17.3),
        "D": (33.7, 48.7, 13.8),
        "E": (21.7, 96.3, 44.5),
    }
    assert compare(values) >= 1
