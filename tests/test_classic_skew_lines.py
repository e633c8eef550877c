"""``skew-lines``: analytic against hand-checkable cases, the drafting against the analytic
solution (defaults, both base views, sampled configurations), validation, plate and protocol."""

from __future__ import annotations

import pytest
from classic_support import (
    assert_results_match,
)

from constructions.protocol import flat
from constructions.skew_lines import SKEW_LINES as C
from constructions.skew_lines.analytic import solve

NAME = "skew-lines"
TOL = 1e-9
ELEVATION_BASED = {
    "A": (15.0, -50.0, 10.0),
    "B": (45.0, 30.0, 40.0),
    "C": (50.0, -40.0, 35.0),
    "D": (10.0, 25.0, 55.0),
}


def run(values: dict) -> tuple[tuple, dict[str, float]]:
    steps, result = C.run(values, C.frame(values))
    return steps, flat(result)


def assert_matches(values: dict) -> None:
    assert_results_match(C, solve, values, TOL)


def test_analytic_a_line_along_y_and_a_vertical() -> None:
    r = solve({"A": (10, -20, 10), "B": (10, 20, 10), "C": (30, 0, 0), "D": (30, 0, 40)})
    assert r["distance"] == pytest.approx(20.0)
    assert r["M"] == pytest.approx([10, 0, 10])
    assert r["N"] == pytest.approx([30, 0, 10])
    assert r["angle_deg"] == pytest.approx(90.0)


def test_analytic_crossed_diagonals_at_two_heights() -> None:
    r = solve({"A": (0, 0, 0), "B": (10, 10, 0), "C": (0, 10, 5), "D": (10, 0, 5)})
    assert r["distance"] == pytest.approx(5.0)
    assert r["M"] == pytest.approx([5, 5, 0])
    assert r["N"] == pytest.approx([5, 5, 5])
    assert (r["s"], r["t"]) == pytest.approx((0.5, 0.5))


def test_from_the_elevation_when_the_plans_cross_steeply() -> None:
    assert_matches(ELEVATION_BASED)
    labels = {e.label for s in run(ELEVATION_BASED)[0] for e in s.elements if e.label}
    assert {"V|1", "1|2"} <= labels and "H|1" not in labels


def test_a_vertical_cd_gives_n_prime_at_once() -> None:
    values = {
        "A": (10.0, -40.0, 10.0),
        "B": (40.0, 30.0, 45.0),
        "C": (30.0, 0.0, 5.0),
        "D": (30.0, 0.0, 50.0),
    }
    assert_matches(values)
