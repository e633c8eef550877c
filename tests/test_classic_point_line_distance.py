"""``point-line-distance``: analytic against hand-checkable cases, the drafting against the
analytic solution (defaults and sampled configurations), validation, the plate and the protocol."""

from __future__ import annotations

import math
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

from constructions.point_line_distance import POINT_LINE_DISTANCE as C
from constructions.point_line_distance.analytic import solve
from constructions.protocol import flat
from drafting.sheet import parse_scale
from drafting.tools.steps import LineClass
from plates.cli import main

NAME = "point-line-distance"
TOL = 1e-9


def graphical(values: dict) -> dict[str, float]:
    return flat(C.run(values, C.frame(values))[1])


def assert_matches(values: dict) -> None:
    assert_results_match(C, solve, values, TOL)


def test_analytic_distance_to_the_y_axis_direction() -> None:
    # AB along Y through the origin; P = (3, 5, 4) is 5 from it, its foot (0, 5, 0)
    r = solve({"A": (0, 0, 0), "B": (0, 10, 0), "P": (3, 5, 4)})
    assert r["distance"] == pytest.approx(5.0)
    assert r["F"] == pytest.approx([0, 5, 0])
    assert r["t"] == pytest.approx(0.5)


def test_analytic_foot_beyond_b() -> None:
    # AB along the diagonal (1, 1, 1); P = (6, 6, 6) + a perpendicular offset (1, −1, 0)
    r = solve({"A": (0, 0, 0), "B": (3, 3, 3), "P": (7, 5, 6)})
    assert r["F"] == pytest.approx([6, 6, 6])
    assert r["distance"] == pytest.approx(math.sqrt(2))
    assert r["t"] == pytest.approx(2.0)


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    assert C.place(C.defaults).scale.model_per_mm == 1.0
    assert_matches(C.defaults)


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_configurations(seed: int) -> None:
    values = C.sample(random.Random(seed))  # type: ignore[misc]
    C.validate(values)
    assert_matches(values)


@pytest.mark.parametrize("seed", range(8))
def test_sampled_configurations_draw_at_1_to_1_on_a3(seed: int) -> None:
    values = C.sample(random.Random(seed))  # type: ignore[misc]
    assert C.place(values, scale=parse_scale("1:1")).scale.model_per_mm == 1.0  # else a UserError


def test_the_plane_rho_is_drawn_by_two_horizontals_and_a_frontal() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    labels = {e.label for e in steps[1].elements if e.label}
    assert {"h′", "h″", "f′", "f″", "k′", "k″", "Q′", "Q″"} <= labels
    assert {e.label for e in steps[-1].elements if e.cls is LineClass.CONSTRUCTION and e.label} == {"[PF]"}


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["A=10,20,30", "B=10,20,30"], "coincides with A"),
        (["A=10,20,30", "B=10,20,60"], "AB is vertical"),
        (["A=10,20,30", "B=40,20,30"], "perpendicular to the vertical plane"),
        (["A=10,20,30", "B=40,20,60"], "profile line"),
        (["A=10,20,30", "B=30,40,50", "P=20,30,40"], "lies on the line AB"),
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
    assert {"F′", "F″", "P′", "P″", "1′", "2″"} <= labels
    assert (tmp_path / f"{NAME}-step-4.svg").is_file()


def test_protocol_lists_the_steps_and_readings(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", NAME]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given: the line AB")
    assert "read: distance = 59.4828 (with the scale)" in out  # the analytic |PF| of the defaults
    assert "4. PF, the perpendicular" in out


@pytest.mark.parametrize("seed", [None, 0, 1, 2])
def test_the_protocol_log_is_checkable(seed: int | None) -> None:
    """Every element is made by an instrument from logged inputs: none handed over
    (``unlogged``), no length or angle a bare number; at the defaults and at sampled values."""
    values = C.defaults if seed is None else C.sample(random.Random(seed))  # type: ignore[misc]
    steps, _ = C.run(values, C.frame(values))
    assert not unchecked_operations(steps)
