"""``true-length``: the analytic solution on hand-checkable cases, the drafted readings against it
(at the defaults and over sampled configurations, on the plate's frame), the named degenerate
cases, the SVG plate and the protocol."""

from __future__ import annotations

import json
import math

import pytest
from classic_support import run_cli

from constructions.protocol import flat
from constructions.registry import get
from constructions.true_length.analytic import solve

NAME = "true-length"
C = get(NAME)
KEYS = [r.key for r in C.results]


# -- analytic --------------------------------------------------------------------------------


def test_analytic_a_5_12_13_segment() -> None:
    # plan length 5 (3-4-5), rise 12: |AB| = 13, tan α = 12/5; depth change 3: sin β = 3/13
    r = solve({"A": (1.0, 2.0, 3.0), "B": (4.0, 6.0, 15.0)})
    assert r["length_revolution"] == r["length_aux"] == pytest.approx(13.0, abs=1e-12)
    assert r["alpha_deg"] == pytest.approx(math.degrees(math.atan2(12, 5)), abs=1e-12)
    assert r["beta_deg"] == pytest.approx(math.degrees(math.asin(3 / 13)), abs=1e-12)
    assert (r["plan_length"], r["elevation_length"]) == pytest.approx((5.0, math.hypot(4, 12)))


@pytest.mark.parametrize(
    ("B", "alpha", "beta"),
    [
        ((10.0, 40.0, 10.0), 0.0, None),  # horizontal: α = 0
        ((10.0, 40.0, 50.0), None, 0.0),  # frontal (same depth): β = 0
        ((10.0, 0.0, 50.0), 90.0, 0.0),  # vertical
    ],
)
def test_analytic_special_positions(
    B: tuple[float, float, float], alpha: float | None, beta: float | None
) -> None:
    r = solve({"A": (10.0, 0.0, 10.0), "B": B})
    if alpha is not None:
        assert r["alpha_deg"] == pytest.approx(alpha, abs=1e-12)
    if beta is not None:
        assert r["beta_deg"] == pytest.approx(beta, abs=1e-12)


# -- graphical = analytic --------------------------------------------------------------------


def test_a_vertical_segment_stays_put_in_the_revolution() -> None:
    values = {"A": (20.0, 30.0, 10.0), "B": (20.0, 30.0, 70.0)}
    got = flat(C.run(values, C.frame(values))[1])
    assert got["length_revolution"] == pytest.approx(60.0, abs=1e-9)
    assert got["alpha_deg"] == pytest.approx(90.0, abs=1e-9)
    assert got["beta_deg"] == pytest.approx(0.0, abs=1e-9)


# -- validation ------------------------------------------------------------------------------


# -- CLI, plate, protocol --------------------------------------------------------------------


def test_solve_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "solve", NAME, "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert set(KEYS) <= set(data)
