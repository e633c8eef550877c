"""Hashish & Shebl (1989) §2.3–2.4: the equations of transformation, forward and back."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from constructions.hashish_shebl import analytic as hs
from constructions.hashish_shebl import transform
from constructions.params import resolve
from drafting.core.errors import ParamError


def close(a: float, b: float, scale: float = 1.0, tol: float = 1e-9) -> bool:
    return abs(a - b) <= tol * max(1.0, scale, abs(a), abs(b))


@st.composite
def cameras(draw: st.DrawFn) -> dict[str, float]:
    nu = draw(st.floats(5.0, 85.0))
    phi = draw(st.floats(max(5.0, 91.0 - nu), 90.0))
    cam = {
        "nu": nu,
        "phi": phi,
        "c": draw(st.floats(1.0, 300.0)),
        "Z0": draw(st.floats(1.0, 1000.0)),
        "theta": draw(st.floats(-180.0, 180.0)),
        "a": draw(st.floats(-1.0, 1.0)),
        "b": draw(st.floats(-1.0, 1.0)),
    }
    k = hs.eq8_k(math.radians(nu), math.radians(phi), cam["Z0"], cam["a"], cam["b"])
    assume(abs(k + cam["Z0"]) > 0.05 * cam["Z0"])  # π clearly off O
    return cam


def _args(cam: dict[str, float]) -> tuple[float, float, float, float, float, float, float]:
    return (cam["nu"], cam["phi"], cam["c"], cam["Z0"], cam["theta"], cam["a"], cam["b"])


@settings(max_examples=500, deadline=None)
@given(cameras(), st.floats(-1000.0, 1000.0), st.floats(-1000.0, 1000.0))
def test_round_trip_ground_image_ground(cam: dict[str, float], X: float, Y: float) -> None:
    nu, phi = math.radians(cam["nu"]), math.radians(cam["phi"])
    Z = hs.eq9_Z(nu, phi, cam["Z0"], cam["a"], cam["b"], X, Y)
    H, _, size = hs.depth_and_offset(cam["nu"], cam["phi"], (X, Y, Z), cam["Z0"])
    assume(0.05 * size < H)  # in front of the camera, not near the vanishing plane
    # not grazing: the ray meets π at an angle of at least a few degrees
    n = (cam["a"], cam["b"], -1.0)
    d = (X, Y, Z - cam["Z0"])
    cos_n_d = sum(p * q for p, q in zip(n, d, strict=True)) / math.hypot(*n) / math.hypot(*d)
    assume(abs(cos_n_d) > 0.05)
    fwd = hs.ground_to_image(*_args(cam), (X, Y))
    back = hs.image_to_ground(*_args(cam), (fwd.x, fwd.y))
    scale = max(size, cam["Z0"])
    for p, q in zip(back.P, fwd.P, strict=True):
        assert close(p, q, scale)
    for p, q in zip(back.P1, fwd.P1, strict=True):
        assert close(p, q, scale)
    assert close(back.x1, fwd.x1, cam["c"]) and close(back.y1, fwd.y1, cam["c"])


@settings(max_examples=300, deadline=None)
@given(cameras(), st.floats(-100.0, 100.0), st.floats(-100.0, 100.0))
def test_round_trip_image_ground_image(cam: dict[str, float], x: float, y: float) -> None:
    try:
        back = hs.image_to_ground(*_args(cam), (x, y))
    except hs.NoIntersection:
        assume(False)
        return
    P = back.P
    H, _, size = hs.depth_and_offset(cam["nu"], cam["phi"], P, cam["Z0"])
    assume(0.05 * size < H and size < 1e6)
    fwd = hs.ground_to_image(*_args(cam), (P[0], P[1]))
    assert close(fwd.x, x, cam["c"]) and close(fwd.y, y, cam["c"])
    assert close(fwd.P[2], P[2], size)


@settings(max_examples=300, deadline=None)
@given(cameras(), st.floats(-1000.0, 1000.0), st.floats(-1000.0, 1000.0))
def test_forward_agrees_with_the_orientation_problem(cam: dict[str, float], X: float, Y: float) -> None:
    """Feed the forward (x, y) to the vector solution of §3: it finds the same c, θ and P1."""
    nu, phi = math.radians(cam["nu"]), math.radians(cam["phi"])
    Z = hs.eq9_Z(nu, phi, cam["Z0"], cam["a"], cam["b"], X, Y)
    H, E, size = hs.depth_and_offset(cam["nu"], cam["phi"], (X, Y, Z), cam["Z0"])
    assume(0.05 * size < H and 0.05 * size < E)
    fwd = hs.ground_to_image(*_args(cam), (X, Y))
    sol = hs.solve_vector(cam["nu"], cam["phi"], fwd.P, cam["Z0"], (fwd.x, fwd.y))
    assert close(sol.c, cam["c"], cam["c"])
    assert abs((sol.theta_deg - cam["theta"] + 180) % 360 - 180) <= 1e-7
    for p, q in zip(sol.P1, fwd.P1, strict=True):
        assert close(p, q, max(size, cam["Z0"]))
    assert close(sol.x1, fwd.x1, cam["c"]) and close(sol.y1, fwd.y1, cam["c"])


def test_worked_example_through_the_transform() -> None:
    """With π through N_a and the paper's P, the exact c and θ map P to (x, y) = (8.1, −16.4)."""
    nu, phi = math.radians(60), math.radians(40)
    exact = hs.solve_vector(60, 40, (40, 30, 42.5), 45, (8.1, -16.4))
    Na = hs.nadir_axis_point(nu, phi, 45)
    b = 42.5 / (30 - Na[1])  # a = 0: the plane through N_a and P containing the X direction
    fwd = hs.ground_to_image(60, 40, exact.c, 45, exact.theta_deg, 0.0, b, (40, 30))
    assert abs(fwd.P[2] - 42.5) <= 1e-9
    assert abs(fwd.x - 8.1) <= 1e-9 and abs(fwd.y + 16.4) <= 1e-9
    assert abs(fwd.x1 - exact.x1) <= 1e-9 and abs(fwd.y1 - exact.y1) <= 1e-9


def test_default_run_forward_and_back() -> None:
    values = resolve(transform.SPECS)
    transform.validate(values)
    out = transform.solve(values)
    assert out["given"] == "P"
    assert out["P"][:2] == [40.0, 30.0] and out["P"][2] == 0.0
    back_values = resolve(transform.SPECS, {"xy": f"{out['x']!r},{out['y']!r}"})
    transform.validate(back_values)
    back = transform.solve(back_values)
    assert back["given"] == "xy"
    for p, q in zip(back["P"], out["P"], strict=True):
        assert abs(p - q) <= 1e-9 * 100
    assert "ground → image" in transform.table(out) and "image → ground" in transform.table(back)


def _validate(**overrides: str) -> None:
    transform.validate(resolve(transform.SPECS, overrides))


C, NU = 25.0, 60.0
HORIZON_Y = -C / math.tan(math.radians(NU))  # y1 of the horizon of a horizontal π (θ = 0)


@pytest.mark.parametrize(
    ("overrides", "key", "pieces"),
    [
        ({"P": "40,30", "xy": "1,2"}, "xy", ["either P", "not both"]),
        ({"nu": "30", "phi": "40"}, "phi", ["share no real generator", "ν + φ = 70° < 90°"]),
        ({"c": "0"}, "c", ["c=0", "> 0"]),
        ({"Z0": "-1"}, "Z0", ["Z0=-1", "> 0"]),
        ({"P": "-100,-100"}, "P", ["P=-100,-100", "not in front of the camera"]),
        (
            {"c": "25", "theta": "0", "xy": f"0,{HORIZON_Y!r}"},
            "xy",
            ["parallel to the terrain plane π", "vanishing line"],
        ),
        ({"c": "25", "theta": "0", "xy": "0,-30"}, "xy", ["only behind the camera", "vanishing line"]),
        ({"xy": "1"}, "xy", ["2 comma-separated numbers"]),
        ({"theta": "inf"}, "theta", ["finite"]),
    ],
)
def test_validation_messages(overrides: dict[str, str], key: str, pieces: list[str]) -> None:
    with pytest.raises(ParamError) as info:
        _validate(**overrides)
    assert info.value.key == key
    msg = str(info.value)
    assert "\n" not in msg
    for piece in pieces:
        assert piece in msg


def test_plane_through_O_is_refused() -> None:
    # b cos φ + a √(sin²ν − cos²φ) = −cos ν with a = 0: b = −cos ν / cos φ
    b = -math.cos(math.radians(60)) / math.cos(math.radians(40))
    with pytest.raises(ParamError, match="passes through the centre of projection O") as info:
        _validate(a="0", b=repr(b))
    assert info.value.key == "b"
