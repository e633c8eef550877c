"""``skew-lines``: analytic against hand-checkable cases, the drafting against the analytic
solution (defaults, both base views, sampled configurations), validation, plate and protocol."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from classic_support import (
    assert_one_line_error,
    assert_results_match,
    built_point_labels,
    unchecked_operations,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.protocol import flat
from constructions.skew_lines import SKEW_LINES as C
from constructions.skew_lines.analytic import solve
from drafting.sheet import parse_scale
from plates.cli import main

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


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    assert C.place(C.defaults).scale.model_per_mm == 1.0
    assert_matches(C.defaults)
    labels = {e.label for s in run(C.defaults)[0] for e in s.elements if e.label}
    assert {"H|1", "1|2", "A₂ = B₂", "N₂", "M₁", "N₁", "M′", "N′", "M″", "N″"} <= labels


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


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_configurations(seed: int) -> None:
    values = C.sample(random.Random(seed))  # type: ignore[misc]
    C.validate(values)
    assert_matches(values)


@pytest.mark.parametrize("seed", range(6))
def test_sampled_configurations_draw_at_1_to_1_on_a3(seed: int) -> None:
    values = C.sample(random.Random(seed))  # type: ignore[misc]
    assert C.place(values, scale=parse_scale("1:1")).scale.model_per_mm == 1.0  # else a UserError


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["B=20,-50,30"], "coincides with A"),
        (["D=55,-35,35"], "coincides with C"),
        (["C=30,-50,30", "D=35,40,50"], "are parallel"),
        (["C=22.5,-5,40", "D=40,0,0"], "intersect"),
    ],
)
def test_degenerate_parameters_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


def test_build_svg_with_steps_holds_the_labelled_results(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    labels = built_point_labels(tmp_path, capsys, NAME)
    assert {"M′", "M″", "N′", "N″", "N₂", "A₂ = B₂"} <= labels
    assert (tmp_path / f"{NAME}-step-6.svg").is_file()


def test_protocol_lists_the_steps_and_readings(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", NAME]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given: the skew lines AB and CD")
    assert "read: distance = 22.4333 (with the scale)" in out
    assert "fold line H|1" in out


@pytest.mark.parametrize("seed", [None, 0, 1, 2])
def test_the_protocol_log_is_checkable(seed: int | None) -> None:
    """Every element is made by an instrument from logged inputs: none handed over
    (``unlogged``), no length or angle a bare number; at the defaults and at sampled values."""
    values = C.defaults if seed is None else C.sample(random.Random(seed))  # type: ignore[misc]
    steps, _ = C.run(values, C.frame(values))
    assert not unchecked_operations(steps)
