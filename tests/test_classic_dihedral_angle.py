"""``dihedral-angle``: analytic against hand-checkable cases, the drafting against the analytic
solution (defaults, both base views, sampled configurations), validation, plate and protocol."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from classic_support import assert_one_line_error, built_point_labels, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.dihedral_angle import DIHEDRAL_ANGLE as C
from constructions.dihedral_angle.analytic import solve
from constructions.protocol import flat
from drafting.sheet import parse_scale
from plates.cli import main

NAME = "dihedral-angle"
TOL = 1e-9
ELEVATION_BASED = {
    "A": (20.0, -10.0, 5.0),
    "B": (30.0, 0.0, 55.0),
    "C": (55.0, -40.0, 30.0),
    "D": (10.0, 30.0, 35.0),
}


def run(values: dict) -> tuple[tuple, dict[str, float]]:
    steps, result = C.run(values, C.frame(values))
    return steps, flat(result)


def assert_matches(values: dict) -> None:
    got, want = run(values)[1], flat(solve(values))
    assert got["angle_deg"] == pytest.approx(want["angle_deg"], abs=TOL)


@pytest.mark.parametrize(
    ("C_", "D", "angle"),
    [((10, 5, 0), (0, 5, 10), 90.0), ((10, 0, 0), (-10, 3, 10), 135.0), ((10, 0, 0), (10, 7, 10), 45.0)],
)
def test_analytic_faces_about_the_y_axis(C_: tuple, D: tuple, angle: float) -> None:
    r = solve({"A": (0, 0, 0), "B": (0, 10, 0), "C": C_, "D": D})
    assert r["angle_deg"] == pytest.approx(angle)
    assert r["normals_angle_deg"] == pytest.approx(180 - angle)


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    assert C.place(C.defaults).scale.model_per_mm == 1.0
    assert_matches(C.defaults)
    steps = run(C.defaults)[0]
    labels = {e.label for s in steps for e in s.elements if e.label}
    assert {"H|1", "1|2", "A₁", "B₁", "C₁", "D₁", "A₂ = B₂", "C₂", "D₂"} <= labels
    (reading,) = steps[-1].readings
    assert reading.instrument == "protractor"


def test_from_the_elevation_when_the_edge_is_steep() -> None:
    assert_matches(ELEVATION_BASED)
    labels = {e.label for s in run(ELEVATION_BASED)[0] for e in s.elements if e.label}
    assert {"V|1", "1|2"} <= labels and "H|1" not in labels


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
        (["B=15,-45,10"], "coincides with A"),
        (["C=25,-5,20"], "the face ABC is no triangle"),
        (["D=35,35,30"], "the face ABD is no triangle"),
        (["D=35,-32.5,12.5"], "lies in the plane ABC"),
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
    assert {"A₂ = B₂", "C₂", "D₂", "A′", "D″"} <= labels
    assert (tmp_path / f"{NAME}-step-4.svg").is_file()


def test_protocol_lists_the_steps_and_readings(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", NAME]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given: the faces ABC and ABD")
    assert "read: angle = 126.9659° (with the protractor)" in out


@pytest.mark.parametrize("seed", [None, 0, 1, 2])
def test_the_protocol_log_is_checkable(seed: int | None) -> None:
    """Every element is made by an instrument from logged inputs: none handed over
    (``unlogged``), no length or angle a bare number; at the defaults and at sampled values."""
    values = C.defaults if seed is None else C.sample(random.Random(seed))  # type: ignore[misc]
    steps, _ = C.run(values, C.frame(values))
    assert not unchecked_operations(steps)
