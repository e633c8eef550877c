"""``true-length``: the analytic solution on hand-checkable cases, the drafted readings against it
(at the defaults and over sampled configurations, on the plate's frame), the named degenerate
cases, the SVG plate and the protocol."""

from __future__ import annotations

import json
import math
import random
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from classic_support import run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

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


def compare(values: dict[str, object]) -> None:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got = flat(placed.result)  # type: ignore[arg-type]
    want = flat(solve(values))
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    compare(C.defaults)
    assert C.place(C.defaults).scale.text == "1:1"


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_configurations(seed: int) -> None:
    assert C.sample is not None
    values = C.sample(random.Random(seed))
    C.validate(values)
    compare(values)


def test_a_vertical_segment_stays_put_in_the_revolution() -> None:
    values = {"A": (20.0, 30.0, 10.0), "B": (20.0, 30.0, 70.0)}
    got = flat(C.run(values, C.frame(values))[1])
    assert got["length_revolution"] == pytest.approx(60.0, abs=1e-9)
    assert got["alpha_deg"] == pytest.approx(90.0, abs=1e-9)
    assert got["beta_deg"] == pytest.approx(0.0, abs=1e-9)


def test_the_readings_are_taken_with_the_instruments() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    taken = {r.name: r.instrument for s in steps for r in s.readings}
    assert taken == {
        "length_revolution": "scale",
        "length_aux": "scale",
        "alpha_deg": "protractor",
        "beta_deg": "protractor",
    }
    assert [s.number for s in steps] == [1, 2, 3, 4, 5]


# -- validation ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["A=10,20,30", "B=10,20,30"], "coincides with A"),
        (["A=10,20,30", "B=50,20,30"], "perpendicular to V"),
        (["B=1,2"], "3 comma-separated numbers"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], args: list[str], words: str
) -> None:
    code, out, err = run_cli(capsys, "solve", NAME, *[x for a in args for x in ("--param", a)])
    assert code == 2 and out == ""
    assert words in err and err.count("\n") == 1


# -- CLI, plate, protocol --------------------------------------------------------------------


def test_solve_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "solve", NAME, "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert set(KEYS) <= set(data)


def test_check_at_the_defaults(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0
    assert "true-length at 1:1" in out
    for k in KEYS:
        assert k in out


def test_build_svg_steps_labels_the_results(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run_cli(capsys, "build", NAME, "--format", "svg", "--steps", "--out", str(tmp_path))
    assert code == 0, err
    root = ET.parse(tmp_path / f"{NAME}.svg").getroot()
    labels = {e.get("data-label") for e in root.iter() if e.get("data-label")}
    assert {"A′", "A″", "B′", "B″", "(B)′", "(B)″", "A₁", "B₁", "[AB]", "[A₁B₁]", "V/1"} <= labels
    assert len(list(tmp_path.glob(f"{NAME}-step-*.svg"))) == 5


def test_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0
    assert "1. The segment AB" in out
    assert "read: alpha_deg" in out and "with the protractor" in out


def test_the_protocol_log_is_checkable() -> None:
    """Every element is made by an instrument from logged inputs: none handed over
    (``unlogged``), no length or angle a bare number."""
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert not unchecked_operations(steps)
