"""``perspective``: the analytic images against a hand-worked corner and a numpy central
projection, the drafted readings against them (at the defaults and over sampled boxes, on the
plate's frame), the perspective's hidden edges against a ray cast through the box, the named
degenerate cases, the CLI and the protocol."""

from __future__ import annotations

import random
from typing import Any

import numpy as np
import pytest
from classic_support import assert_one_line_error, run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.perspective.analytic import solve
from constructions.perspective.construction import EDGES
from constructions.perspective.geometry import NAMES, corners
from constructions.protocol import flat
from constructions.registry import get
from drafting.core.geometry import Segment
from drafting.tools.steps import LineClass

NAME = "perspective"
C = get(NAME)
KEYS = [r.key for r in C.results]


def test_analytic_by_hand_at_the_defaults() -> None:
    r = solve(C.defaults)
    # B = (25, 65, 0) from S = (100, 45, 40) onto X = 55: t = 45/75 = 0.6
    assert (r["b.x"], r["b.y"]) == pytest.approx((12.0, -24.0))
    assert (r["b1.x"], r["b1.y"]) == pytest.approx((12.0, -6.0))
    # AB runs (−20, 35): its vanishing point at x = −45·35/−20
    assert r["V1.x"] == pytest.approx(78.75) and r["V2.x"] == pytest.approx(-45 * -20 / -35)


def numpy_images(values: dict[str, Any]) -> dict[str, tuple[float, float]]:
    """Central projection by a line–plane intersection in numpy: π through (p, 0, 0), normal X."""
    S = np.array(values["S"], dtype=float)
    n, q = np.array([1.0, 0, 0]), np.array([float(values["p"]), 0, 0])
    out = {}
    for k, P in corners(values).items():
        P_ = np.array(P)
        t = (q - S) @ n / ((P_ - S) @ n)
        X = S + t * (P_ - S)
        out[k] = (float(X[1] - S[1]), float(X[2] - S[2]))
    return out


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_analytic_equals_a_numpy_central_projection(seed: int) -> None:
    values = C.sample(random.Random(seed))  # type: ignore[misc]
    r, want = solve(values), numpy_images(values)
    for k in NAMES:
        assert (r[f"{k.lower()}.x"], r[f"{k.lower()}.y"]) == pytest.approx(want[k], abs=1e-9)


def hidden_by_ray(values: dict[str, Any], a: str, b: str) -> bool:
    """Whether the midpoint of edge ab is hidden from S: the segment from S to it passes through
    the inside of the box (slab test in the box's own frame, the endpoint excluded)."""
    P = {k: np.array(v) for k, v in corners(values).items()}
    o, e1, e2, e3 = P["A"], P["B"] - P["A"], P["D"] - P["A"], P["A1"] - P["A"]
    M = np.column_stack([e1, e2, e3])
    S = np.linalg.solve(M, np.array(values["S"], dtype=float) - o)
    m = np.linalg.solve(M, (P[a] + P[b]) / 2 - o)
    lo, hi = 0.0, 1.0 - 1e-6
    for i in range(3):
        dv = m[i] - S[i]
        if abs(dv) < 1e-12:
            if not 0 < S[i] < 1:
                return False
            continue
        t0, t1 = sorted(((0 - S[i]) / dv, (1 - S[i]) / dv))
        lo, hi = max(lo, t0), min(hi, t1)
    return lo < hi - 1e-9


def check_visibility(values: dict[str, Any], steps: Any) -> int:
    __tracebackhide__ = True
    drawn = [
        el
        for el in steps[4].elements
        if isinstance(el.shape, Segment) and el.cls in (LineClass.RESULT, LineClass.HIDDEN)
    ]
    assert len(drawn) == len(EDGES)
    hidden = 0
    for el, (a, b, _) in zip(drawn, EDGES, strict=True):
        assert (el.cls is LineClass.HIDDEN) == hidden_by_ray(values, a, b), (a, b)
        hidden += el.cls is LineClass.HIDDEN
    return hidden


def compare(values: dict[str, Any]) -> int:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got, want = flat(placed.result), flat(solve(values))  # type: ignore[arg-type]
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k
    return check_visibility(values, placed.steps)


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    assert compare(C.defaults) == 3  # the back corner C: its three edges
    assert C.place(C.defaults).scale.text == "1:1"


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_boxes(seed: int) -> None:
    assert C.sample is not None
    compare(C.sample(random.Random(seed)))


def test_an_eye_below_the_top_hides_the_top_edges_behind() -> None:
    """Below the top, S sees only two walls: the back corner's vertical and its four horizontal
    edges, at the bottom and at the top, are hidden."""
    values = {**C.defaults, "S": (100.0, 45.0, 20.0)}
    assert compare(values) == 5


@pytest.mark.parametrize("seed", range(3))
def test_the_readings_do_not_depend_on_the_freely_chosen_points(seed: int) -> None:
    from drafting.tools.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    moved = flat(C.run(C.defaults, frame, Pencil(free_mm=5.0, seed=seed))[1])
    for k in KEYS:
        assert moved[k] == pytest.approx(exact[k], abs=1e-9), k


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["B=45,70"], "with the picture plane"),
        (["B=25,30.5"], "with the picture plane"),
        (["S=50,45,40"], "in front of π"),
        (["S=100,45,0"], "above the ground"),
        (["p=40"], "not behind the picture plane"),
        (["S=100,65.5,40"], "profile plane of S"),
        (["B=45,30.5"], "within 1 of A"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


def test_check_and_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0 and "V1.x" in out
    code, _, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0


def test_the_protocol_log_is_checkable() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert unchecked_operations(steps) == []
    assert len(steps) == 5
