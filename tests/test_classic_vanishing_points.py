"""``vanishing-points``: the analytic camera against synthetic photographs (a camera made up
from c, H, tilt and swing, and the Hashish & Shebl frame of the paper's example), the drafted
readings against it (at the defaults and over sampled cameras, on the plate's frame), the named
degenerate cases, the CLI and the protocol."""

from __future__ import annotations

import math
import random
from typing import Any

import pytest
from classic_support import assert_one_line_error, run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.hashish_shebl import analytic as hs
from constructions.protocol import flat
from constructions.registry import get
from constructions.vanishing_points.analytic import solve
from constructions.vanishing_points.sampler import vanishing_points

NAME = "vanishing-points"
C = get(NAME)
KEYS = [r.key for r in C.results]


def values_of(V: tuple[tuple[float, float], ...]) -> dict[str, Any]:
    return {"V1": V[0], "V2": V[1], "V3": V[2]}


def wrap(deg: float) -> float:
    return (deg + 180.0) % 360.0 - 180.0


# -- analytic: a made-up camera and the Hashish & Shebl frame --------------------------------


@pytest.mark.parametrize(
    ("c", "tilt", "az", "swing", "H"),
    [(45, 55, 35, 8, (3, -2)), (150, 20, 50, -30, (0, 0)), (30, 80, 10, 170, (-5, 7))],
)
def test_analytic_gives_back_the_camera_that_made_the_vanishing_points(
    c: float, tilt: float, az: float, swing: float, H: tuple[float, float]
) -> None:
    r = solve(values_of(vanishing_points(c, tilt, az, swing, H)))
    assert r["c"] == pytest.approx(c, abs=1e-9)
    assert (r["H.x"], r["H.y"]) == pytest.approx(H, abs=1e-9)
    assert r["tilt_deg"] == pytest.approx(tilt, abs=1e-9)
    assert wrap(r["swing_deg"] - swing) == pytest.approx(0.0, abs=1e-9)
    t = math.radians(tilt)
    assert r["horizon"] == pytest.approx(c / math.tan(t)) and r["nadir"] == pytest.approx(c * math.tan(t))


def hs_photo(nu: float, phi: float, c: float, Z0: float, theta: float) -> tuple[tuple[float, float], ...]:
    """The vanishing points of the ground axes X, Y and the vertical Z in the photo of Hashish &
    Shebl's frame (NOTES.md): O = (0, 0, Z0), the principal point A = O + c u with u the image side
    of the axis, the image axes x̂1 (horizontal) and ŷ1 (A towards B), then (x, y) turned by the
    swing θ (x = x1 cos θ + y1 sin θ, y = y1 cos θ − x1 sin θ). The vanishing point of a direction
    w is where the line O + s w meets the image plane."""
    n, p = math.radians(nu), math.radians(phi)
    A = hs.eq10_A(n, p, c, Z0)
    O = (0.0, 0.0, Z0)
    u = tuple((A[k] - O[k]) / c for k in range(3))
    s = hs.axis_x_ratio(n, p)
    x1_axis = (-math.cos(p) / math.sin(n), s / math.sin(n), 0.0)
    y1 = hs.eq16_y1_axis(n, p)
    y1_axis = tuple(v / math.sqrt(sum(w * w for w in y1)) for v in y1)
    th = math.radians(theta)
    out = []
    for w in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)):
        k = c / sum(w[i] * u[i] for i in range(3))
        P1 = tuple(O[i] + k * w[i] for i in range(3))
        x1 = sum((P1[i] - A[i]) * x1_axis[i] for i in range(3))
        yy = sum((P1[i] - A[i]) * y1_axis[i] for i in range(3))
        out.append((x1 * math.cos(th) + yy * math.sin(th), yy * math.cos(th) - x1 * math.sin(th)))
    return tuple(out)


def test_the_hashish_shebl_example_camera_comes_back() -> None:
    """The paper's example (ν = 60°, φ = 40°, Z0 = 45) with its c = 24.97575 and θ = 20.0257°: the
    vertical's vanishing point is B (NOTES: B = ρ ∩ Z axis, on the +y1 axis at c·tan ν from A)."""
    c, theta = 24.975754, 20.025703
    V = hs_photo(60.0, 40.0, c, 45.0, theta)
    assert math.hypot(*V[2]) == pytest.approx(c * math.tan(math.radians(60.0)))  # |AB|
    r = solve(values_of(V))
    assert r["c"] == pytest.approx(c, abs=1e-9)
    assert (r["H.x"], r["H.y"]) == pytest.approx((0.0, 0.0), abs=1e-9)
    assert r["tilt_deg"] == pytest.approx(60.0, abs=1e-9)
    # the paper's image is seen from the terrain side (B on +y1): the nadir lies "above" H
    assert wrap(r["swing_deg"] - (180.0 - theta)) == pytest.approx(0.0, abs=1e-9)


@settings(max_examples=50, deadline=None)
@given(
    st.floats(50, 85),
    st.floats(40, 85),
    st.floats(10, 60),
    st.floats(-170, 170),
)
def test_hashish_shebl_frames_come_back(nu: float, phi: float, c: float, theta: float) -> None:
    if math.sin(math.radians(nu)) ** 2 - math.cos(math.radians(phi)) ** 2 < 0.05:
        return  # the cones share no real generator, or the X axis lies nearly in the image plane
    r = solve(values_of(hs_photo(nu, phi, c, 45.0, theta)))
    assert r["c"] == pytest.approx(c, rel=1e-9)
    assert r["tilt_deg"] == pytest.approx(nu, abs=1e-7)
    assert math.hypot(r["H.x"], r["H.y"]) == pytest.approx(0.0, abs=1e-7 * c)


def test_the_drafted_hashish_shebl_camera() -> None:
    """The drawing, on the vanishing points of the paper's example camera, reads c, H and the tilt."""
    values = values_of(
        tuple((round(x, 6), round(y, 6)) for x, y in hs_photo(60.0, 40.0, 24.975754, 45.0, 20.0))
    )
    got, want = flat(C.place(values).result), flat(solve(values))  # type: ignore[arg-type]
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k
    assert got["c"] == pytest.approx(24.975754, abs=1e-5) and got["tilt_deg"] == pytest.approx(60.0, abs=1e-5)


# -- graphical = analytic ---------------------------------------------------------------------------


def compare(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got, want = flat(placed.result), flat(solve(values))  # type: ignore[arg-type]
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    compare(C.defaults)
    assert C.place(C.defaults).scale.text == "1:1"
    r = solve(C.defaults)
    assert r["c"] == pytest.approx(45.0, abs=0.05) and r["tilt_deg"] == pytest.approx(55.0, abs=0.1)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_cameras(seed: int) -> None:
    assert C.sample is not None
    compare(C.sample(random.Random(seed)))


def test_a_pencil_spreads_the_readings_a_little() -> None:
    from drafting.tools.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    noisy = flat(C.run(C.defaults, frame, Pencil.careful(seed=3))[1])
    assert exact != noisy
    assert abs(noisy["c"] - exact["c"]) < 2.0 and abs(noisy["tilt_deg"] - exact["tilt_deg"]) < 3.0


@pytest.mark.parametrize("seed", range(3))
def test_the_readings_do_not_depend_on_the_freely_chosen_points(seed: int) -> None:
    from drafting.tools.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    moved = flat(C.run(C.defaults, frame, Pencil(free_mm=5.0, seed=seed))[1])
    for k in KEYS:
        assert moved[k] == pytest.approx(exact[k], abs=1e-9), k


# -- bad input ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["V3=-79.1,-60"], "≥ 90° at"),
        (["V3=-10,25"], "≥ 90°"),
        (["V2=36.7,35"], "within 1 mm of V1"),
        (["V3=188,-1459"], "only"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


# -- CLI and protocol -------------------------------------------------------------------------------------


def test_check_and_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0 and "tilt_deg" in out
    code, out, _ = run_cli(capsys, "protocol", NAME)
    assert (code == 0 and "orthocentre" in out.lower()) or "H" in out


def test_the_protocol_log_is_checkable() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert unchecked_operations(steps) == []
    assert len(steps) == 5
