"""``cylinders-intersection``: the analytic points against a hand-worked case, the drafted points
against the analytic ones (at the defaults and over sampled cylinders), every point the auxiliary
planes gave on both cylinders, the loops of the curve, visibility, the named degenerate cases, and
the plate and protocol."""

from __future__ import annotations

import json
import math
import random
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.cylinders_intersection import CYLINDERS_INTERSECTION as C
from constructions.cylinders_intersection.analytic import points, solve
from constructions.cylinders_intersection.construction import Plane, loops
from constructions.protocol import flat
from drafting.core.geometry import Line, Point, Polyline, Segment
from drafting.dg.monge import ELEVATION, MongeFrame
from drafting.tools.steps import LineClass, Step, readings
from plates.cli import main

HAND = {
    "O1": (30.0, 40.0),
    "r1": 25.0,
    "h1": 70.0,
    "O2": (42.0, 40.0),
    "r2": 13.0,
    "Y2": (5.0, 75.0),
    "planes": (37.0,),
    "divisions": 12,
}


def test_by_hand() -> None:
    """X = 37 is 7 from ①'s axis (√(25² − 7²) = 24) and 5 from ②'s (√(13² − 5²) = 12)."""
    r = solve(HAND)
    assert r["P1"] == pytest.approx([37.0, 64.0, 52.0], abs=1e-12)
    assert sorted(map(tuple, points(HAND, 37.0))) == sorted(
        [(37.0, 64.0, 52.0), (37.0, 64.0, 28.0), (37.0, 16.0, 52.0), (37.0, 16.0, 28.0)]
    )
    assert r["X_range"] == [29.0, 55.0]


def _model(frame: MongeFrame, p_elev: Point) -> tuple[float, float]:
    return (p_elev.x - frame.x0) * frame.scale, (frame.y_elev - p_elev.y) * frame.scale


def _on_curve(values: dict[str, Any], Y: float, Z: float, tol: float) -> float | None:
    """The depth X of the curve's point seen at (Y, Z) in the elevation, or None if none is there."""
    (x1, y1), (x2, z2), r1, r2 = values["O1"], values["O2"], values["r1"], values["r2"]
    w = r1 * r1 - (Y - y1) ** 2
    if w < -tol:
        return None
    for X in (x1 + math.sqrt(max(0.0, w)), x1 - math.sqrt(max(0.0, w))):
        if abs((X - x2) ** 2 + (Z - z2) ** 2 - r2 * r2) <= tol:
            return X
    return None


def _agree(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    frame = C.frame(values)
    steps, gr = C.run(values, frame)
    an, g = flat(solve(values)), flat(gr)
    assert set(g) == {f"P{k}.{a}" for k in range(1, len(values["planes"]) + 1) for a in "XYZ"}
    size = max(100.0, *(abs(t) for t in values["O1"]))
    for k in g:
        assert g[k] == pytest.approx(an[k], abs=1e-9 * size), k
    # every point the auxiliary planes gave lies on both cylinders
    found = [
        e.shape
        for s in steps[2:4]
        for e in s.elements
        if isinstance(e.shape, Point) and e.shape.view == ELEVATION
    ]
    assert len(found) >= 8
    for p in found:
        Y, Z = _model(frame, p)
        assert _on_curve(values, Y, Z, 1e-8 * size * size) is not None, (Y, Z)


def test_graphical_equals_analytic_at_the_defaults_and_by_hand() -> None:
    _agree(dict(C.defaults))
    _agree(dict(HAND))


@given(st.integers(0, 2**32 - 1))
@settings(max_examples=200, deadline=None)
def test_graphical_equals_analytic_over_samples(seed: int) -> None:
    _agree(C.sample(random.Random(seed)))  # type: ignore[misc]


def _plane(ny: int, nz: int) -> Plane:
    a = Line(Point(0.0, 0.0), Point(1.0, 0.0))
    pts = {1: Point(1.0, 1.0), -1: Point(1.0, -1.0)}
    return Plane(
        0.0, a, a, ys={0: pts[1]} if ny == 1 else dict(pts), zs={0: pts[1]} if nz == 1 else dict(pts)
    )


def test_the_loops_of_the_curve() -> None:
    """Penetration (② touched at both ends): two loops, one each side of ①'s axis; ② cutting ①'s
    side (② touched at one end, ① at the other): one loop through all four branches; a double
    point (both touched at one end): one loop crossing itself there (a figure of eight); double
    points at both ends (equal radii, meeting axes): two loops, the two plane curves."""
    inner = [_plane(2, 2) for _ in range(3)]
    through = loops([_plane(2, 1), *inner, _plane(2, 1)])
    assert len(through) == 2 and {len(lp) for lp in through} == {2 * 3 + 2}
    assert {key[1] for key in through[0]} == {1} and {key[1] for key in through[1]} == {-1}
    side = loops([_plane(2, 1), *inner, _plane(1, 2)])
    assert len(side) == 1 and len(side[0]) == 4 * 3 + 2 + 2
    eight = loops([_plane(1, 1), *inner, _plane(2, 1)])
    assert len(eight) == 1 and [k[0] for k in eight[0]].count(0) == 2
    ellipses = loops([_plane(1, 1), *inner, _plane(1, 1)])
    assert len(ellipses) == 2 and all(len(lp) == 2 * 3 + 2 for lp in ellipses)
    assert {(k[1], k[2]) for k in ellipses[0] if k[0] == 1} == {(1, 1), (-1, -1)}


def _curve_runs(steps: tuple[Step, ...]) -> list[tuple[LineClass, Polyline]]:
    return [
        (e.cls, e.shape)
        for e in steps[4].elements
        if isinstance(e.shape, Polyline) and e.shape.view == ELEVATION
    ]


def test_visibility_of_the_curve_and_the_contours() -> None:
    """At the defaults (② in front of ①'s axis, X₂ > X₁) the curve is visible only in front of
    X = X₂; ①'s contour generators are broken inside ② and dashed where they pass behind it."""
    values = dict(C.defaults)
    frame = C.frame(values)
    steps, _ = C.run(values, frame)
    runs = _curve_runs(steps)
    assert {cls for cls, _ in runs} == {LineClass.RESULT, LineClass.HIDDEN}
    front = max(values["O1"][0], values["O2"][0])
    for cls, run in runs:
        if cls is LineClass.RESULT:
            for p in (run.points[0], run.points[-1]):
                X = _on_curve(values, *_model(frame, p), 1e-6)
                assert X is not None and front - 1e-6 <= X
    # ①'s contour at Y = Y₁ + r₁: nothing drawn between the curve's points at X = X₁
    x_sheet = frame.x0 + (values["O1"][1] + values["r1"]) / frame.scale
    z2, r2 = values["O2"][1], values["r2"]
    on_contour = [
        e
        for e in steps[4].elements
        if isinstance(e.shape, Segment)
        and abs(e.shape.p.x - x_sheet) < 1e-9
        and abs(e.shape.q.x - x_sheet) < 1e-9
    ]
    assert {e.cls for e in on_contour} == {LineClass.GIVEN, LineClass.HIDDEN}
    for e in on_contour:
        zs = sorted(_model(frame, p)[1] for p in (e.shape.p, e.shape.q))  # type: ignore[union-attr]
        assert not (zs[0] < z2 < zs[1]), "the contour runs through ②"
        if e.cls is LineClass.HIDDEN:  # behind ②: within its outline's band
            assert z2 - r2 - 1e-9 <= zs[0] and zs[1] <= z2 + r2 + 1e-9


def test_results_are_readings() -> None:
    steps, gr = C.run(C.defaults, C.frame(C.defaults))
    r = readings(steps)
    assert gr["P2"] == [r["X_P2"].value, r["Y_P2"].value, r["Z_P2"].value]
    assert {x.instrument for x in r.values()} == {"scale"}


def test_protocol_and_check_run(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", "cylinders-intersection"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given") and "read: X_P1 = " in out
    side = ["--param", "O2=60,36", "--param", "planes=50,60"]  # ② across ①'s side: one loop
    assert main(["check", "cylinders-intersection", *side, "--format", "json"]) == 0
    diffs = json.loads(capsys.readouterr().out)["graphical_minus_reference"]
    assert set(diffs) == {f"P{k}.{a}" for k in (1, 2) for a in "XYZ"}
    assert max(abs(v) for v in diffs.values()) < 1e-9
