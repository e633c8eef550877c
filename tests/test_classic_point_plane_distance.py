"""``point-plane-distance``: analytic against hand-checkable cases, the drafting against the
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

from constructions.point_plane_distance import POINT_PLANE_DISTANCE as C
from constructions.point_plane_distance.analytic import solve
from constructions.protocol import flat
from drafting.sheet import parse_scale
from drafting.tools.steps import LineClass
from plates.cli import main

NAME = "point-plane-distance"
TOL = 1e-9


def graphical(values: dict) -> dict[str, float]:
    return flat(C.run(values, C.frame(values))[1])


def assert_matches(values: dict) -> None:
    assert_results_match(C, solve, values, TOL)


def test_analytic_on_the_plane_x_plus_y_plus_z_equals_30() -> None:
    v = {"A": (30, 0, 0), "B": (0, 30, 0), "C": (0, 0, 30), "P": (20, 20, 20)}
    r = solve(v)
    assert r["distance"] == pytest.approx(30 / math.sqrt(3))
    assert r["F"] == pytest.approx([10, 10, 10])
    assert r["P_above_plane"] is True


def test_analytic_foot_of_a_point_below_a_tilted_plane() -> None:
    # the plane Z = X through the Y axis; P = (10, 5, 0) lies below it at distance 10/√2
    v = {"A": (0, 0, 0), "B": (0, 10, 0), "C": (10, 0, 10), "P": (10, 5, 0)}
    r = solve(v)
    assert r["distance"] == pytest.approx(10 / math.sqrt(2))
    assert r["F"] == pytest.approx([5, 5, 5])
    assert r["P_above_plane"] is False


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


def test_the_part_of_pf_under_the_plane_is_hidden_in_the_plan() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    last = steps[-1]
    hidden = [e for e in last.elements if e.cls is LineClass.HIDDEN]
    assert solve(C.defaults)["P_above_plane"] is False  # P is below: PF runs under the plane
    assert len(hidden) == 1 and hidden[0].shape.view == "plan"
    assert {e.label for e in last.elements if e.cls is LineClass.RESULT} == {"n′", "n″"}


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["A=0,0,0", "B=10,10,10", "C=20,20,20"], "lie on one line"),
        (["P=55,-55,30"], "lies in the plane ABC"),
        (["A=10,0,20", "B=30,20,20", "C=5,40,20"], "is horizontal"),
        (["A=10,0,20", "B=10,20,5", "C=10,40,30"], "is frontal"),
        (["A=10,0,20", "B=30,0,5", "C=5,0,30"], "profile plane"),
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
    assert (tmp_path / f"{NAME}-step-5.svg").is_file()


def test_protocol_lists_the_steps_and_readings(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", NAME]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given: the plane")
    assert "read: distance = 39.1115 (with the scale)" in out
    assert "5. PF drawn" in out


@pytest.mark.parametrize("seed", [None, 0, 1, 2])
def test_the_protocol_log_is_checkable(seed: int | None) -> None:
    """Every element is made by an instrument from logged inputs: none handed over
    (``unlogged``), no length or angle a bare number; at the defaults and at sampled values."""
    values = C.defaults if seed is None else C.sample(random.Random(seed))  # type: ignore[misc]
    steps, _ = C.run(values, C.frame(values))
    assert not unchecked_operations(steps)
