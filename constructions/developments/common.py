"""What the four developments draw alike: the given solid and plane, the true shape of the section
in an auxiliary view, and where the development goes on the sheet. Only drafting operations; this module
never imports :mod:`constructions.developments.analytic`.

Labels: a base point A′ (plan), A″ (elevation); the cut point of its edge 1′, 1″; the revolved
cut point 1₀″; in the true shape 1₁; in the development A, 1. The curved solids number their base's
parts 1 … n and leave the elevation's points unlabelled.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from drafting.conics import divide_circle
from drafting.geometry import Circle, Line, Point
from drafting.instruments import Drafter, GivenValue, Pencil
from drafting.monge import ELEVATION, MongeFrame, Proj, aux_view, project
from drafting.record import record
from drafting.steps import LineClass

C = LineClass

#: sheet mm between the drawing so far and the development
GAP_MM = 15.0
#: sheet mm between v_α and the fold of the true shape's auxiliary view
FOLD_GAP_MM = 10.0

LETTERS = "ABCDEFGHIJKL"


def base_name(i: int, curved: bool) -> str:
    """The name of base point i: a letter for a polygon's vertex, a number for a circle's part."""
    return str(i + 1) if curved else LETTERS[i]


@record
class Given:
    """The given data: base centre (X, Y), r, H, n, and α by M and V = (Y, Z)."""

    O: tuple[float, float]
    r: float
    H: float
    n: int
    m: float
    V: tuple[float, float]

    @classmethod
    def from_values(cls, v: Mapping[str, Any]) -> Given:
        ox, oy = (float(t) for t in v["O"])
        vy, vz = (float(t) for t in v["V"])
        return cls((ox, oy), float(v["r"]), float(v["H"]), int(v["n"]), float(v["M"]), (vy, vz))


@record
class Solid:
    """The solid's base as drawn: O (plan and elevation), the base circle in the plan, the
    frontal line through O′, the base points in the plan (counter-clockwise as seen from the −Y
    end of the frontal line) and in the elevation, the axis in the elevation and its top T″ (the
    apex S″ of a pyramid or cone)."""

    O: Proj
    circle: Circle
    frontal: Line
    plan: tuple[Point, ...]
    elev: tuple[Point, ...]
    axis: Line
    top: Point


@record
class Plane:
    """α as drawn: M and V, the traces v_α (elevation) and h_α (plan)."""

    M: Proj
    V: Proj
    v: Line
    h: Line


def begin(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil) -> tuple[Given, Drafter]:
    """The given data read, a drafter with r and H as its data, the ground line drawn across the
    solid and α's given points."""
    G = Given.from_values(values)
    d = Drafter(pencil)
    d.datum("r", G.r)
    d.datum("H", G.H)
    ys = [G.O[1] - G.r, G.O[1] + G.r, G.m, G.V[0]]
    frame.draw(d, min(ys) - 0.3 * G.r, max(ys) + 0.3 * G.r)
    return G, d


def place_solid(d: Drafter, frame: MongeFrame, G: Given, curved: bool, top: str) -> Solid:
    """The base: O placed, the circle of radius r about O′, the base points by dividing it into n
    equal parts from its −Y end on the frontal line through O′, recalled to the ground line; the
    axis and its top at the height H (``top`` names it: T or S)."""
    s = frame.scale
    r = GivenValue(G.r / s, "r")
    O = frame.place(d, (G.O[0], G.O[1], 0.0), "O")
    circle = d.compass(O.plan, r, C.GIVEN if curved else C.CONSTRUCTION)
    frontal = d.parallel(frame.ground_plan, O.plan, C.AXIS, draw=False)  # directed −Y
    first = d.lay_off(frontal, O.plan, r)
    plan = divide_circle(d, circle, first, G.n)
    for i, p in enumerate(plan):
        d.mark(p, f"{base_name(i, curved)}′", C.GIVEN)
    elev = tuple(frame.to_elev(d, p, frame.ground_elev) for p in plan)
    axis = d.perpendicular(frame.ground_elev, O.elev, C.AXIS)  # directed down the sheet
    T = d.lay_off(axis, O.elev, GivenValue(G.H / s, "H"), f"{top}″", C.GIVEN, sign=-1.0)
    d.extend(axis, T)
    d.extend(frontal, first)
    return Solid(O, circle, frontal, tuple(plan), elev, axis, T)


def place_alpha(d: Drafter, frame: MongeFrame, G: Given) -> Plane:
    """α by its traces: M and V placed, v_α = M″V″, h_α ⊥ the ground line at M′."""
    M = frame.place(d, (0.0, G.m, 0.0), "M")
    V = frame.place(d, (0.0, G.V[0], G.V[1]), "V")
    v = d.ruler(M.elev, V.elev, C.GIVEN, "v_α")
    h = d.perpendicular(frame.ground_plan, M.plan, C.GIVEN, "h_α")
    return Plane(M, V, v, h)


def hidden_in_elevation(sol: Solid, i: int) -> bool:
    """Whether the edge over base point i is behind the solid in the elevation (seen from +X): a
    point behind the frontal line through O′ (above it on the sheet) that is not on the contour."""
    p = sol.plan[i]
    xs = [q.x for q in sol.plan]
    tol = 1e-9 * max(1.0, abs(p.x), abs(p.y))
    on_contour = abs(p.x - min(xs)) <= tol or abs(p.x - max(xs)) <= tol
    return p.y < sol.O.plan.y - tol and not on_contour


def true_shape(
    d: Drafter,
    frame: MongeFrame,
    alpha: Plane,
    cuts: Sequence[Proj],
    away: Point,
    labels: Sequence[str | None],
) -> list[Point]:
    """The section's points in an auxiliary view with its fold V/1 parallel to v_α, on the side
    away from ``away`` (the solid), ``FOLD_GAP`` from v_α: each on the recall line ⊥ the fold
    through its elevation, at its depth X (from the plan) beyond the fold — the true shape."""
    K0 = cuts[0].elev
    normal = d.perpendicular(alpha.v, K0, draw=False)
    ahead = 1.0 if alpha.v.side(normal.at(normal.param(K0) + 1.0)) > 0 else -1.0
    side = -1.0 if alpha.v.side(away) > 0 else 1.0
    F = d.lay_off(normal, K0, side * ahead * FOLD_GAP_MM, free=True)
    fold = d.parallel(alpha.v, F, C.REFERENCE, draw=False)
    new = aux_view("aux", frame.elevation, fold.p, fold.q, away_from=away)
    out = [
        project(d, new, frame.elevation, K.elev, K.plan, label, C.RESULT if label else C.CONSTRUCTION)
        for K, label in zip(cuts, labels, strict=True)
    ]
    ts = sorted(fold.param(K.elev) for K in cuts)
    a = d.free(fold.at(ts[0] - 8.0), on=fold)
    b = d.free(fold.at(ts[-1] + 8.0), on=fold)
    d.segment(a, b, C.REFERENCE, "V/1")
    return out


def right_of(points: Sequence[Point]) -> float:
    """The sheet x beyond which the development is drawn: GAP_MM right of ``points``."""
    return max(p.x for p in points) + GAP_MM


def elevation_point(x: float, y: float) -> Point:
    """A sheet point of the elevation (for a free point's position)."""
    return Point(x, y, ELEVATION)
