"""``shadow``: analytic against hand-checkable cases, the drafting against the analytic solution
(defaults and sampled configurations), the break at the ground line, the hidden edge,
validation, plate and protocol."""

from __future__ import annotations

import math

import numpy as np
import pytest
from classic_support import (
    assert_one_line_error,
)

from constructions.protocol import flat
from constructions.shadow import SHADOW as C
from constructions.shadow.analytic import cast, prism, solve
from drafting.tools.steps import LineClass

NAME = "shadow"
TOL = 1e-9


def run(values: dict) -> tuple[tuple, dict[str, float]]:
    steps, result = C.run(values, C.frame(values))
    return steps, flat(result)


def test_analytic_shadows_of_single_points() -> None:
    s, on = cast(np.array([30.0, 0.0, 10.0]))  # nearer H than V: 10 steps down, 30 back
    assert on == "H" and s == pytest.approx([20, 10, 0])
    s, on = cast(np.array([10.0, 0.0, 30.0]))
    assert on == "V" and s == pytest.approx([0, 10, 20])


def test_analytic_prism_corners() -> None:
    c = prism({"K": (20, -60), "a": 30, "theta": 30, "h": 28})
    assert c["1"] == pytest.approx([20, -60, 0])
    assert c["2"] == pytest.approx([20 + 15, -60 + 15 * math.sqrt(3), 0])
    assert c["4"] == pytest.approx([20 + 15 * math.sqrt(3), -60 - 15, 0])
    assert c["7"] - c["3"] == pytest.approx([0, 0, 28])
    assert np.linalg.norm(c["3"] - c["1"]) == pytest.approx(30 * math.sqrt(2))


def test_analytic_break_of_the_defaults() -> None:
    r = solve(C.defaults)
    assert r["on"] == {"A": "V", "B": "H", "5": "V", "6": "H", "7": "H", "8": "H"}
    assert r["break"][0] == pytest.approx(0) and r["break"][2] == pytest.approx(0)


def test_the_shadow_of_ab_breaks_at_the_analytic_point_on_the_ground_line() -> None:
    frame = C.frame(C.defaults)
    steps, _ = C.run(C.defaults, frame)
    (k,) = [e.shape for e in steps[2].elements if e.label == "K"]
    Y = solve(C.defaults)["break"][1]
    assert (k.x, k.y) == pytest.approx((frame.x0 + Y / frame.scale, frame.y_plan), abs=1e-9)
    labels = {e.label for e in steps[2].elements if e.label}
    assert "(Aₛ)′" in labels  # A's virtual shadow on H, behind V


def test_the_back_vertical_edge_is_hidden_in_the_elevation() -> None:
    steps, _ = run(C.defaults)
    hidden = [e for e in steps[0].elements if e.cls is LineClass.HIDDEN]
    assert len(hidden) == 1 and hidden[0].shape.view == "elevation"
    frame = C.frame(C.defaults)
    assert hidden[0].shape.p.x == pytest.approx(frame.x0 + C.defaults["K"][1] / frame.scale)  # over 1′


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["A=-5,10,45"], "must lie in front of V and above H"),
        (["B=50,35,-1"], "must lie in front of V and above H"),
        (["B=15,10,45"], "coincides with A"),
        (["K=-3,-60"], "puts the prism behind V"),
        (["theta=90"], "must lie in (0°, 90°)"),
        (["a=0"], "must be > 0"),
    ],
)
def test_bad_parameters_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)
