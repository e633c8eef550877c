"""``perspective``: the analytic images of the house against hand-worked corners and vanishing
points and a numpy central projection, the drafted readings against them (at the defaults and
over sampled houses, on the plate's frame), the vanishing points of the roof's sloping edges on
the vertical through V₂ and on the images of those edges, the perspective's hidden edges against
a ray cast through the house, the named degenerate cases, the CLI and the protocol."""

from __future__ import annotations

import random
from typing import Any

import numpy as np
import pytest
from classic_support import assert_one_line_error, run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.perspective.analytic import solve
from constructions.perspective.geometry import EDGES, FACES, NAMES, corners
from constructions.protocol import flat
from constructions.registry import get
from drafting.core.geometry import Segment
from drafting.tools.steps import LineClass

NAME = "perspective"
C = get(NAME)
KEYS = [r.key for r in C.results]


def test_analytic_by_hand_at_the_defaults() -> None:
    r = solve(C.defaults)
    # B = (25, 65, 0) from S = (90, 45, 40) onto X = 55: t = 35/65 = 7/13
    assert (r["b.x"], r["b.y"]) == pytest.approx((7 / 13 * 20, 7 / 13 * -40))
    assert r["b1.y"] == pytest.approx(7 / 13 * -10) and "b1.x" not in r  # b₁ straight above b
    # AB runs (−20, 35), AD along (−35, −20) (away from S): the vanishing points at x = −35·u_Y/u_X
    assert r["V1.x"] == pytest.approx(61.25) and r["V2.x"] == pytest.approx(-20.0)
    # A₁E rises 7 over half the width 12.5 along AD: u_X = −12.5·35/√(35² + 20²)
    u_x = -12.5 * 35 / (35**2 + 20**2) ** 0.5
    assert r["V3.y"] == pytest.approx(-35 * 7 / u_x) and r["V4.y"] == pytest.approx(35 * 7 / u_x)
    # E = the midpoint of A₁D₁ raised by roof: (45 − 12.5·35/40.31, 30 − 12.5·20/40.31, 37)
    k = 12.5 / (35**2 + 20**2) ** 0.5
    E = (45 - 35 * k, 30 - 20 * k, 37.0)
    t = (55 - 90) / (E[0] - 90)
    assert (r["e.x"], r["e.y"]) == pytest.approx((t * (E[1] - 45), t * (E[2] - 40)))


def numpy_images(values: dict[str, Any]) -> dict[str, tuple[float, float]]:
    """Central projection by a line–plane intersection in numpy: π through (p, 0, 0), normal X."""
    S = np.array(values["S"], dtype=float)
    n, q = np.array([1.0, 0, 0]), np.array([float(values["p"]), 0, 0])
    out = {}
    for k, P in corners(values).items():
        P_ = np.array(P)
        t = (q - S) @ n / ((P_ - S) @ n)
        X = S + t * (P_ - S)
        out[k] = (float(X[1] - S[1]), float(X[2] - S[2]))
    return out


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_analytic_equals_a_numpy_central_projection(seed: int) -> None:
    values = C.sample(random.Random(seed))  # type: ignore[misc]
    r, want = solve(values), numpy_images(values)
    for k in NAMES:
        x = r[f"{k[0].lower()}.x"]  # an eave's corner straight above its base corner's image
        assert (x, r[f"{k.lower()}.y"]) == pytest.approx(want[k], abs=1e-9)


def hidden_by_ray(values: dict[str, Any], a: str, b: str) -> bool:
    """Whether the midpoint of edge ab is hidden from S: the segment from S to it passes through
    the inside of the house (clipped by the half-spaces of its faces: it is convex), the
    endpoint excluded."""
    P = {k: np.array(v) for k, v in corners(values).items()}
    centre = sum(P.values()) / len(P)
    S = np.array(values["S"], dtype=float)
    m = (P[a] + P[b]) / 2
    lo, hi = 0.0, 1.0 - 1e-6
    for names in FACES.values():
        p0, p1, p2 = (P[k] for k in names[:3])
        n = np.cross(p1 - p0, p2 - p0)
        if n @ (centre - p0) > 0:
            n = -n
        # inside: n·(x − p0) < 0 along x = S + u (m − S)
        c0, c1 = n @ (S - p0), n @ (m - S)
        if abs(c1) < 1e-12:
            if c0 >= 0:
                return False
            continue
        u = -c0 / c1
        if c1 > 0:
            hi = min(hi, u)
        else:
            lo = max(lo, u)
    return lo < hi - 1e-9


def check_visibility(values: dict[str, Any], steps: Any) -> int:
    __tracebackhide__ = True
    drawn = [
        el
        for el in steps[4].elements
        if isinstance(el.shape, Segment) and el.cls in (LineClass.RESULT, LineClass.HIDDEN)
    ]
    assert len(drawn) == len(EDGES)
    hidden = 0
    for el, (a, b, _) in zip(drawn, EDGES, strict=True):
        assert (el.cls is LineClass.HIDDEN) == hidden_by_ray(values, a, b), (a, b)
        hidden += el.cls is LineClass.HIDDEN
    return hidden


def compare(values: dict[str, Any]) -> int:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got, want = flat(placed.result), flat(solve(values))  # type: ignore[arg-type]
    for k in KEYS:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k
    return check_visibility(values, placed.steps)


def test_graphical_equals_analytic_at_the_defaults_at_1_to_1() -> None:
    # the back corner C: its vertical and two base edges; the back eave D₁C₁ and the sloping C₁F
    # (the eye, 3 above the ridge, sees the front roof face only)
    assert compare(C.defaults) == 5
    assert C.place(C.defaults).scale.text == "1:1"


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_boxes(seed: int) -> None:
    assert C.sample is not None
    compare(C.sample(random.Random(seed)))


def test_an_eye_below_the_front_roof_plane_hides_the_ridge() -> None:
    """An eye 2.5 above the ground is below the front roof face's plane: it sees no roof face, so
    the ridge EF and the sloping edge B₁F are hidden too (7 edges); at 4 above the ground it still
    sees the front face (5)."""
    assert compare({**C.defaults, "S": (90.0, 45.0, 4.0)}) == 5
    assert compare({**C.defaults, "S": (90.0, 45.0, 2.5)}) == 7


def test_the_roofs_vanishing_points_lie_on_the_images_of_its_sloping_edges() -> None:
    """V₃ and V₄ are drafted from the elevation and by symmetry, the images of A₁E, B₁F, D₁E,
    C₁F each from its own two corners: the lines through the images pass through them, and both
    stand on the vertical through V₂."""
    for values in (C.defaults, C.sample(random.Random(3)), C.sample(random.Random(4))):  # type: ignore[misc]
        r = flat(C.place(values).result)
        for name, edges in (("V3", (("a1", "e"), ("b1", "f"))), ("V4", (("d1", "e"), ("c1", "f")))):
            vx, vy = r["V2.x"], r[f"{name}.y"]
            for p, q in edges:
                (px, py), (qx, qy) = (r[f"{p[0]}.x"], r[f"{p}.y"]), (r[f"{q[0]}.x"], r[f"{q}.y"])
                cross = (qx - px) * (vy - py) - (qy - py) * (vx - px)
                assert abs(cross) <= 1e-9 * max(1.0, abs(vx), abs(vy)) ** 2, (name, p, q)


@pytest.mark.parametrize("seed", range(3))
def test_the_readings_do_not_depend_on_the_freely_chosen_points(seed: int) -> None:
    from drafting.tools.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    moved = flat(C.run(C.defaults, frame, Pencil(free_mm=5.0, seed=seed))[1])
    for k in KEYS:
        assert moved[k] == pytest.approx(exact[k], abs=1e-9), k


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["B=45,70"], "with the picture plane"),
        (["B=25,30.5"], "with the picture plane"),
        (["S=50,45,40"], "in front of π"),
        (["S=100,45,0"], "above the ground"),
        (["p=40"], "not behind the picture plane"),
        (["S=100,65.5,40"], "profile plane of S"),
        (["B=45,30.5"], "within 1 of A"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


def test_check_and_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0 and "V1.x" in out
    code, _, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0


def test_the_protocol_log_is_checkable() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert unchecked_operations(steps) == []
    assert len(steps) == 5
