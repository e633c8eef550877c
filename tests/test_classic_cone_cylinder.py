"""``cone-cylinder-intersection``: the analytic points on both surfaces, the drafted points
against them (at the defaults and over sampled solids, on the plate's frame), the curve's
pieces, the named degenerate cases, the CLI and the protocol."""

from __future__ import annotations

import math
import random
from typing import Any

import numpy as np
import pytest
from classic_support import assert_one_line_error, run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.cone_cylinder.analytic import division, points, solve, trace_T
from constructions.cone_cylinder.construction import curve_runs
from constructions.protocol import flat
from constructions.registry import get

NAME = "cone-cylinder-intersection"
C = get(NAME)


def on_cone(values: dict[str, Any], P: np.ndarray) -> float:
    """How far P is off the cone: the generator from S through P meets the ground on the base circle."""
    S = np.array(values["S"], dtype=float)
    foot = S + (P - S) * (S[2] / (S[2] - P[2]))
    return abs(math.dist(foot[:2], values["O1"]) - float(values["r1"]))


def on_cylinder(values: dict[str, Any], P: np.ndarray) -> float:
    O2 = np.array([*values["O2"], 0.0])
    gv = np.array(values["G"], dtype=float) - O2
    foot = P - gv * (P[2] / gv[2])
    return abs(math.dist(foot[:2], values["O2"]) - float(values["r2"]))


@pytest.mark.parametrize("seed", range(5))
def test_analytic_points_lie_on_both_surfaces_and_in_their_plane(seed: int) -> None:
    values = C.defaults if seed == 0 else C.sample(random.Random(seed))  # type: ignore[misc]
    T = np.array(trace_T(values))
    S = np.array(values["S"], dtype=float)
    g = np.array(values["G"], dtype=float) - np.array([*values["O2"], 0.0])
    assert np.cross(T - S, g) == pytest.approx(np.zeros(3), abs=1e-9)  # T on the line l ∥ g
    for key, P in points(values).items():
        P_ = np.array(P)
        assert on_cone(values, P_) < 1e-9 and on_cylinder(values, P_) < 1e-9, key
        # the plane through l and the generator through K_k holds P
        K = np.array(division(values, int(key[:-1])))
        n = np.cross(K - T, g)
        assert abs(n @ (P_ - T)) < 1e-9 * np.linalg.norm(n) * max(1.0, np.linalg.norm(P_ - T))


def test_the_division_starts_at_the_smallest_y_and_turns_as_the_plan_shows() -> None:
    v = C.defaults
    K0, K1 = division(v, 0), division(v, 1)
    assert K0[:2] == pytest.approx((44.0, 108.0 - 8.0))
    # counter-clockwise as seen on the plan (Y right, X down): from the left towards the bottom
    assert K1[0] > 44.0 and K1[1] < 108.0


def compare(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got, want = flat(placed.result), flat(solve(values), [k for k in solve(values) if k.startswith("P")])  # type: ignore[arg-type]
    assert sorted(got) == sorted(want)
    for k in want:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k


def test_graphical_equals_analytic_at_the_defaults() -> None:
    compare(C.defaults)
    assert C.place(C.defaults).scale.text == "1:1"
    assert solve(C.defaults)["count"] == 24


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_solids(seed: int) -> None:
    assert C.sample is not None
    compare(C.sample(random.Random(seed)))


def test_a_bite_is_drawn_as_one_loop_out_and_back() -> None:
    """Planes 2–5 cut the cone: one loop, out along the a-points and back along the b-points."""
    roots = {k: None for k in (2, 3, 4, 5)}
    pts = {f"{k}{t}": None for k in roots for t in "ab"}
    assert curve_runs(12, roots, pts) == [(["2a", "3a", "4a", "5a", "5b", "4b", "3b", "2b"], True)]  # type: ignore[arg-type]
    full = {k: None for k in range(8)}
    runs = curve_runs(8, full, {f"{k}{t}": None for k in range(8) for t in "ab"})  # type: ignore[arg-type]
    assert [closed for _, closed in runs] == [True, True] and runs[0][0][0] == "0a"
    del pts["4a"]  # beyond a solid: the loop opens there
    assert curve_runs(12, roots, pts) == [(["5a", "5b", "4b", "3b", "2b", "2a", "3a"], False)]


@pytest.mark.parametrize("seed", range(2))
def test_the_readings_do_not_depend_on_the_freely_chosen_points(seed: int) -> None:
    from drafting.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    moved = flat(C.run(C.defaults, frame, Pencil(free_mm=5.0, seed=seed))[1])
    assert moved == pytest.approx(exact, abs=1e-9)


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["S=40,60,0"], "above the ground"),
        (["n=7"], "even"),
        (["read=0,13"], "division points"),
        (["O2=40,80"], "overlap"),
        (["O2=40,180", "G=40,170,60"], "misses the cone"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


def test_check_and_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0 and "P6b.Z" in out
    code, _, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0


def test_the_protocol_log_is_checkable() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert unchecked_operations(steps) == []
    assert len(steps) == 5
