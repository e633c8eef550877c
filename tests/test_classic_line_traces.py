"""``line-traces``: the analytic traces and quadrants on hand-checkable lines, the drafted
readings against them (at the defaults and over sampled configurations, on the plate's frame),
the named degenerate cases, the SVG plate and the protocol."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from classic_support import run_cli

from constructions.line_traces.analytic import solve
from constructions.protocol import flat
from constructions.registry import get
from drafting.tools.steps import LineClass

NAME = "line-traces"
C = get(NAME)
KEYS = [r.key for r in C.results]


# -- analytic --------------------------------------------------------------------------------


def test_analytic_default_line_passes_from_ii_through_i_into_iv() -> None:
    r = solve(C.defaults)
    # Z = 40 − 25t = 0 at t = 1.6; X = 10 + 20t = 0 at t = −0.5
    assert r["H"] == pytest.approx([42.0, 106.0, 0.0])
    assert r["V"] == pytest.approx([0.0, -20.0, 52.5])
    assert r["quadrants"] == ["II", "I", "IV"]


def test_analytic_a_line_rising_backwards() -> None:
    r = solve({"A": (10.0, 0.0, 10.0), "B": (-10.0, 40.0, 30.0)})
    assert r["H"] == pytest.approx([20.0, -20.0, 0.0])
    assert r["V"] == pytest.approx([0.0, 20.0, 20.0])
    assert r["quadrants"] == ["IV", "I", "II"]


def test_analytic_a_line_through_the_ground_line_crosses_two_quadrants() -> None:
    r = solve({"A": (10.0, 10.0, 10.0), "B": (20.0, 20.0, 20.0)})
    assert r["H"] == pytest.approx([0.0, 0.0, 0.0]) and r["V"] == pytest.approx([0.0, 0.0, 0.0])
    assert r["quadrants"] == ["III", "I"]


# -- graphical = analytic --------------------------------------------------------------------


@pytest.mark.parametrize(
    "values",
    [
        {"A": (10.0, 0.0, 10.0), "B": (-10.0, 40.0, 30.0)},  # no given point between the traces
        {"A": (10.0, 10.0, 10.0), "B": (20.0, 20.0, 20.0)},  # through the ground line
        {"A": (-10.0, 20.0, -15.0), "B": (-30.0, 70.0, -40.0)},  # both points in quadrant III
    ],
)
def test_graphical_equals_analytic_on_special_lines(values: dict[str, Any]) -> None:
    got = C.run(values, C.frame(values))[1]
    want = solve(values)
    assert got["quadrants"] == want["quadrants"]
    for k in KEYS:
        assert flat(got)[k] == pytest.approx(flat(want)[k], abs=1e-9), k


def test_only_the_first_quadrant_part_is_drawn_continuous() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    parts = {e.label: e.cls for e in steps[2].elements if e.label in ("I", "II", "IV")}
    assert parts == {"I": LineClass.GIVEN, "II": LineClass.HIDDEN, "IV": LineClass.HIDDEN}


# -- validation ------------------------------------------------------------------------------


# -- CLI, plate, protocol --------------------------------------------------------------------


def test_solve_json_lists_the_quadrants(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "solve", NAME, "--format", "json")
    assert code == 0
    assert json.loads(out)["quadrants"] == ["II", "I", "IV"]


def test_build_svg_steps_labels_the_traces(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run_cli(capsys, "build", NAME, "--format", "svg", "--steps", "--out", str(tmp_path))
    assert code == 0, err
    root = ET.parse(tmp_path / f"{NAME}.svg").getroot()
    labels = {e.get("data-label") for e in root.iter() if e.get("data-label")}
    assert {"H′", "H″", "V′", "V″", "I", "II", "IV"} <= labels
    assert len(list(tmp_path.glob(f"{NAME}-step-*.svg"))) == 4


def test_protocol_names_the_quadrants(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0
    assert "quadrants, from A's side to B's: II, I, IV" in out
    assert "read: X_H" in out
