"""``cone-cylinder-intersection``: the analytic points on both surfaces, the drafted points
against them (at the defaults and over sampled solids, on the plate's frame), the curve's
pieces, the named degenerate cases, the CLI and the protocol."""

from __future__ import annotations

import math
import random
from typing import Any

import numpy as np
import pytest
from classic_support import assert_one_line_error, run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.cone_cylinder.analytic import division, points, solve, trace_T
from constructions.cone_cylinder.construction import curve_runs
from constructions.protocol import flat
from constructions.registry import get

NAME = "cone-cylinder-intersection"
C = get(NAME)


def on_cone(values: dict[str, Any], P: np.ndarray) -> float:
    """How far P is off the cone: the generator from S through P meets the ground on the base circle."""
    S = np.array(values["S"], dtype=float)
    foot = S + (P - S) * (S[2] / (S[2] - P[2]))
    return abs(math.dist(foot[:2], values["O1"]) - float(values["r1"]))


def on_cylinder(values: dict[str, Any], P: np.ndarray) -> float:
    O2 = np.array([*values["O2"], 0.0])
    gv = np.array(values["G"], dtype=float) - O2
    foot = P - gv * (P[2] / gv[2])
    return abs(math.dist(foot[:2], values["O2"]) - float(values["r2"]))


@pytest.mark.parametrize("seed", range(5))
def test_analytic_points_lie_on_both_surfaces_and_in_their_plane(seed: int) -> None:
    values = C.defaults if seed == 0 else C.sample(random.Random(seed))  # type: ignore[misc]
    T = np.array(trace_T(values))
    S = np.array(values["S"], dtype=float)
    g = np.array(values["G"], dtype=float) - np.array([*values["O2"], 0.0])
    assert np.cross(T - S, g) == pytest.approx(np.zeros(3), abs=1e-9)  # T on the line l ∥ g
    for key, P in points(values).items():
        P_ = np.array(P)
        assert on_cone(values, P_) < 1e-9 and on_cylinder(values, P_) < 1e-9, key
        # the plane through l and the generator through K_k holds P
        K = np.array(division(values, int(key[:-1])))
        n = np.cross(K - T, g)
        assert abs(n @ (P_ - T)) < 1e-9 * np.linalg.norm(n) * max(1.0, np.linalg.norm(P_ - T))


def test_the_division_starts_at_the_smallest_y_and_turns_as_the_plan_shows() -> None:
    v = C.defaults
    K0, K1 = division(v, 0), division(v, 1)
    assert K0[:2] == pytest.approx((44.0, 108.0 - 8.0))
    # counter-clockwise as seen on the plan (Y right, X down): from the left towards the bottom
    assert K1[0] > 44.0 and K1[1] < 108.0


def compare(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got, want = flat(placed.result), flat(solve(values), [k for k in solve(values) if k.startswith("P")])  # type: ignore[arg-type]
    assert sorted(got) == sorted(want)
    for k in want:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k


def test_graphical_equals_analytic_at_the_defaults() -> None:
    compare(C.defaults)
    assert C.place(C.defaults).scale.text == "1:1"
    assert solve(C.defaults)["count"] == 24


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_solids(seed: int) -> None:
    assert C.sample is not None
    compare(C.sample(random.Random(seed)))


def test_a_bite_is_drawn_as_one_loop_out_and_back() -> None:
    """Planes 2–5 cut the cone: one loop, out along the a-points and back along the b-points."""
    roots = {k: None for k in (2, 3, 4, 5)}
    pts = {f"{k}{t}": None for k in roots for t in "ab"}
    assert curve_runs(12, roots, pts) == [(["2a", "3a", "4a", "5a", "5b", "4b", "3b", "2b"], True)]  # type: ignore[arg-type]
    full = {k: None for k in range(8)}
    runs = curve_runs(8, full, {f"{k}{t}": None for k in range(8) for t in "ab"})  # type: ignore[arg-type]
    assert [closed for _, closed in runs] == [True, True] and runs[0][0][0] == "0a"
    del pts["4a"]  # beyond a solid: the loop opens there
    assert curve_runs(12, roots, pts) == [(["5a", "5b", "4b", "3b", "2b", "2a", "3a"], False)]


@pytest.mark.parametrize("seed", range(2))
def test_the_readings_do_not_depend_on_the_freely_chosen_points(seed: int) -> None:
    from drafting.tools.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    moved = flat(C.run(C.defaults, frame, Pencil(free_mm=5.0, seed=seed))[1])
    assert moved == pytest.approx(exact, abs=1e-9)


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["S=40,60,0"], "above the ground"),
        (["n=7"], "even"),
        (["read=0,13"], "division points"),
        (["O2=40,80"], "overlap"),
        (["O2=40,180", "G=40,170,60"], "misses the cone"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


def test_check_and_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0 and "P6b.Z" in out
    code, _, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0


def test_the_protocol_log_is_checkable() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert unchecked_operations(steps) == []
    assert len(steps) == 5


# -- the contours of the elevation, cut and hidden -------------------------------------------------


def inside_cone(values: dict[str, Any], P: np.ndarray) -> bool:
    S = np.array(values["S"], dtype=float)
    if not 0 < P[2] < S[2]:
        return False
    foot = S + (P - S) * (S[2] / (S[2] - P[2]))
    return math.dist(foot[:2], values["O1"]) < float(values["r1"]) * (1 - 1e-9)


def inside_cylinder(values: dict[str, Any], P: np.ndarray) -> bool:
    O2 = np.array([*values["O2"], 0.0])
    gv = np.array(values["G"], dtype=float) - O2
    if not 0 < P[2] < gv[2]:
        return False
    foot = P - gv * (P[2] / gv[2])
    return math.dist(foot[:2], values["O2"]) < float(values["r2"]) * (1 - 1e-9)


def check_contours(values: dict[str, Any]) -> int:
    """Every straight part drawn in step 5 of the elevation is a part of a contour generator
    outside the other solid, dashed exactly when the other solid lies in front of it (sampled
    along the ray to the viewer); returns the number of dashed parts."""
    __tracebackhide__ = True
    from drafting.core.geometry import Segment
    from drafting.tools.steps import LineClass

    placed = C.place(values)
    frame, s = placed.frame, placed.frame.scale
    S = np.array(values["S"], dtype=float)
    O1, O2 = np.array([*values["O1"], 0.0]), np.array([*values["O2"], 0.0])
    gv = np.array(values["G"], dtype=float) - O2
    r1, r2 = float(values["r1"]), float(values["r2"])
    e1, e2 = np.array([0, r1, 0]), np.array([0, r2, 0])
    gens = [  # (start, end, the other solid's inside)
        (S, O1 - e1, inside_cylinder),
        (S, O1 + e1, inside_cylinder),
        (O2 - e2, O2 - e2 + gv, inside_cone),
        (O2 + e2, O2 + e2 + gv, inside_cone),
    ]
    hidden = 0
    for el in placed.steps[4].elements:
        if not isinstance(el.shape, Segment) or el.shape.p.view != "elevation":
            continue
        if el.cls not in (LineClass.GIVEN, LineClass.HIDDEN):
            continue  # a construction line carried on for a look at what lies in front
        p, q = el.shape.p, el.shape.q
        m = np.array([((p.x + q.x) / 2 - frame.x0) * s, (frame.y_elev - (p.y + q.y) / 2) * s])
        found = []
        for a, b, inside in gens:
            d2 = b[[1, 2]] - a[[1, 2]]
            t = (m - a[[1, 2]]) @ d2 / (d2 @ d2)
            if -1e-9 <= t <= 1 + 1e-9 and np.linalg.norm(a[[1, 2]] + t * d2 - m) < 1e-6:
                found.append((a + t * (b - a), inside))
        assert len(found) == 1, f"the part at {m} is on {len(found)} contour generators"
        X, inside = found[0]
        assert not inside(values, X), f"a contour part at {X} inside the other solid"
        behind = any(inside(values, X + np.array([t, 0, 0])) for t in np.linspace(1e-3, 300, 6000))
        assert (el.cls is LineClass.HIDDEN) == behind, (el.cls, X)
        hidden += el.cls is LineClass.HIDDEN
    return hidden


@pytest.mark.parametrize("seed", range(4))
def test_the_contours_are_cut_and_hidden(seed: int) -> None:
    values = C.defaults if seed == 0 else C.sample(random.Random(seed))  # type: ignore[misc]
    check_contours(values)


#: the cylinder leans past the cone: only the planes 11, 0 … 4 cut it, the curve is one loop
BITE = {**C.defaults, "G": (10.0, 37.0, 71.0)}


def test_a_bite_drafted() -> None:
    from constructions.cone_cylinder.construction import curve_runs as runs

    assert solve(BITE)["count"] == 12
    compare(BITE)
    steps, _ = C.run(BITE, C.frame(BITE))
    curves = [el for el in steps[4].elements if type(el.shape).__name__ == "Polyline"]
    assert curves, "the curve is drawn"
    assert runs(
        12,
        {k: None for k in (11, 0, 1, 2, 3, 4)},
        {f"{k}{t}": None for k in (11, 0, 1, 2, 3, 4) for t in "ab"},
    ) == [  # type: ignore[arg-type]
        (["11a", "0a", "1a", "2a", "3a", "4a", "4b", "3b", "2b", "1b", "0b", "11b"], True)
    ]
    check_contours(BITE)


def plan_generators(values: dict[str, Any]) -> list[tuple[np.ndarray, np.ndarray]]:
    """The contour generators of the plan in space: the cylinder's through the points of its base
    circle where the tangent runs along the axis's plan, the cone's tangents from S′ (when S′ lies
    outside its base)."""
    S = np.array(values["S"], dtype=float)
    O1, O2 = np.array([*values["O1"], 0.0]), np.array([*values["O2"], 0.0])
    gv = np.array(values["G"], dtype=float) - O2
    r1, r2 = float(values["r1"]), float(values["r2"])
    u = gv[:2] / np.linalg.norm(gv[:2])
    nrm = np.array([-u[1], u[0], 0.0])
    out = [(O2 + r2 * nrm, O2 + r2 * nrm + gv), (O2 - r2 * nrm, O2 - r2 * nrm + gv)]
    d = math.dist(S[:2], O1[:2])
    if d > r1:
        w = (S[:2] - O1[:2]) / d
        a = math.acos(r1 / d)
        for sgn in (1, -1):
            c, s_ = math.cos(sgn * a), math.sin(sgn * a)
            t = O1[:2] + r1 * np.array([c * w[0] - s_ * w[1], s_ * w[0] + c * w[1]])
            out.append((np.array([*t, 0.0]), S))
    return out


def check_plan(values: dict[str, Any]) -> int:
    """Every straight seen or hidden part drawn in step 5 of the plan lies on a contour generator
    of the plan, outside the other solid, dashed exactly when a solid lies above it (sampled
    along the ray up); returns the number of dashed parts."""
    __tracebackhide__ = True
    from drafting.core.geometry import Segment
    from drafting.tools.steps import LineClass

    placed = C.place(values)
    frame, s = placed.frame, placed.frame.scale
    gens = plan_generators(values)
    hidden = 0
    for el in placed.steps[4].elements:
        if not isinstance(el.shape, Segment) or el.shape.p.view != "plan":
            continue
        if el.cls not in (LineClass.GIVEN, LineClass.HIDDEN):
            continue
        p, q = el.shape.p, el.shape.q
        m = np.array([((p.y + q.y) / 2 - frame.y_plan) * s, ((p.x + q.x) / 2 - frame.x0) * s])  # (X, Y)
        found = []
        for a, b in gens:
            d2 = b[:2] - a[:2]
            t = (m - a[:2]) @ d2 / (d2 @ d2)
            if -1e-9 <= t <= 1 + 1e-9 and np.linalg.norm(a[:2] + t * d2 - m) < 1e-6:
                found.append(a + t * (b - a))
        assert len(found) == 1, f"the part at {m} is on {len(found)} contour generators of the plan"
        X = found[0]
        assert not inside_cone(values, X) and not inside_cylinder(values, X), X
        up = [X + np.array([0, 0, t]) for t in np.linspace(1e-3, 200, 4000)]
        behind = any(inside_cone(values, Y) or inside_cylinder(values, Y) for Y in up)
        assert (el.cls is LineClass.HIDDEN) == behind, (el.cls, X)
        hidden += el.cls is LineClass.HIDDEN
    return hidden


@pytest.mark.parametrize("seed", range(4))
def test_the_plans_contours_are_cut_and_hide_each_other(seed: int) -> None:
    """The cylinder's (and a cone's with S′ off its base) plan contours, cut where they enter and
    leave the other solid, dashed where the other lies above: decided on the sheet."""
    values = C.defaults if seed == 0 else C.sample(random.Random(seed))  # type: ignore[misc]
    check_plan(values)
    check_plan(
        {**values, "S": (values["S"][0] + 45.0, values["S"][1], values["S"][2])} if seed == 0 else values
    )


def test_the_curves_points_are_seen_where_no_solid_lies_in_front() -> None:
    """A point of the curve is seen in a view exactly when the ray to the viewer meets neither
    solid (numpy); the drawing decides it with recall lines."""
    from constructions.cone_cylinder.seen import Body, covered
    from drafting.tools.instruments import Drafter

    for values in (C.defaults, C.sample(random.Random(1)), BITE):  # type: ignore[misc]
        placed = C.place(values)
        frame, s = placed.frame, placed.frame.scale
        pts = points(values)
        d = Drafter()
        S = frame.place(d, tuple(values["S"]), "S")
        O1 = frame.place(d, (*values["O1"], 0.0), "O1")
        O2 = frame.place(d, (*values["O2"], 0.0), "O2")
        G = frame.place(d, tuple(values["G"]), "G")
        from drafting.core.geometry import Circle

        cone = Body(O1, Circle(O1.plan, float(values["r1"]) / s), apex=S)
        cyl = Body(O2, Circle(O2.plan, float(values["r2"]) / s), top=G)
        for key, P in pts.items():
            X = frame.place(d, P, key)
            for view, toward in (("plan", np.array([0, 0, 1.0])), ("elevation", np.array([1.0, 0, 0]))):
                ray = [np.array(P) + t * toward for t in np.linspace(1e-3, 300, 6000)]
                behind = any(inside_cone(values, Y) or inside_cylinder(values, Y) for Y in ray)
                got = covered(d, frame, view, X, cone) or covered(d, frame, view, X, cyl)
                assert got == behind, (key, view)
