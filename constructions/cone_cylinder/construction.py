"""Construction ``cone-cylinder-intersection``: the curve of intersection of an oblique cone and
an oblique cylinder, both standing on circles of the ground, by auxiliary planes through the
apex parallel to the cylinder's generators.

Monge, *Géométrie descriptive* (1799), III; every textbook since:

1. the cone (apex S, base circle about O₁) and the cylinder (base circle about O₂, top circle
   about G, generators ∥ O₂G) by plan and elevation;
2. the line l through S parallel to the generators, and its horizontal trace T: every plane
   through l cuts the cone in generators (through S) and the cylinder in generators (∥ l), so
   its four crossings are points of the curve;
3. the cylinder's base circle divided into n equal parts K₀ … Kₙ₋₁; the plane through l and the
   generator through Kₖ has the trace TKₖ, which cuts the cone's base circle in Aₖ and Bₖ;
4. the cone's generators SAₖ, SBₖ meet the cylinder's generator through Kₖ in the points Pₖa,
   Pₖb of the curve (crossed in the view where they cross better, recalled into the other);
   the listed ones read with the scale;
5. the curve through the points with a French curve, plane after plane: a part is seen where
   both generators through its points are seen (the tangent plane's normal towards the viewer).

The curve's points are only those of the division's planes: where a run of planes stops cutting
the cone, the curve turns between two of them (not at the tangent plane itself). The solids'
outlines are drawn without their mutual hiding. This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import pairwise
from typing import Any

from drafting.core import geometry as g
from drafting.core.geometry import Line, Point
from drafting.dg.conics import divide_circle, french_curve
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.dg.perspective import thales_circle
from drafting.dg.solids import Standing, generator_seen
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step

C = LineClass

TEXTS = {
    1: "The cone (apex S, base circle about O₁) and the cylinder (circles about O₂ and G, generators "
    "∥ O₂G), both on the ground, by plan and elevation.",
    2: "The line l through S parallel to the cylinder's generators, and its horizontal trace T: every "
    "plane through l cuts both solids in generators.",
    3: "The cylinder's base circle divided into equal parts Kₖ; the trace TKₖ of the plane through l and "
    "the generator through Kₖ cuts the cone's base circle in Aₖ and Bₖ.",
    4: "The cone's generators SAₖ, SBₖ meet the cylinder's generator through Kₖ in the points of the curve; "
    "the listed ones read with the scale.",
    5: "The curve through its points, plane after plane; seen where the generators through its points "
    "are both seen.",
}


def _sin(a: Line, b: Line) -> float:
    (ax, ay), (bx, by) = a.direction, b.direction
    return abs(ax * by - ay * bx)


def _outline_cone(d: Drafter, frame: MongeFrame, S: Proj, O1: Proj, r1: GivenValue) -> Any:
    """The cone's base circle and, in the plan, its outline; returns the circle and the ends of
    the base in the elevation (the contour generators from S″ are drawn in step 5)."""
    c1 = d.compass(O1.plan, r1, C.GIVEN)
    gl = frame.ground_elev
    b1, b2 = d.lay_off(gl, O1.elev, r1, sign=-1.0), d.lay_off(gl, O1.elev, r1)
    d.segment(b1, b2, C.GIVEN)
    if g.distance(S.plan, O1.plan) > c1.radius:  # the apex's plan outside the base: the tangents
        thales, _ = thales_circle(d, S.plan, O1.plan)
        for sign in (1.0, -1.0):
            t = d.intersect(thales, c1, side_of=(Line(S.plan, O1.plan), _beside(S.plan, O1.plan, sign)))
            d.segment(S.plan, t, C.GIVEN)
    return c1, (b1, b2)


def _beside(p: Point, q: Point, sign: float) -> Point:
    """A point to the left (sign > 0) or right of p→q: for picking a root."""
    ux, uy = Line(p, q).direction
    return p.moved(sign * uy * 10.0, -sign * ux * 10.0)


def _outline_cylinder(d: Drafter, frame: MongeFrame, O2: Proj, G: Proj, r2: GivenValue) -> Any:
    """The cylinder's circles and plan outline, its base and top in the elevation; returns the base
    circle and the ends of the base and the top in the elevation (the contours: step 5)."""
    c2 = d.compass(O2.plan, r2, C.GIVEN)
    d.compass(G.plan, r2, C.GIVEN)
    axis = d.line_through(O2.plan, G.plan)
    ends = {}
    for P in (O2.plan, G.plan):
        perp = d.perpendicular(axis, P, C.CONSTRUCTION, draw=False)
        ends[P] = (d.lay_off(perp, P, r2), d.lay_off(perp, P, r2, sign=-1.0))
    for k in range(2):
        d.segment(ends[O2.plan][k], ends[G.plan][k], C.GIVEN)
    gl = frame.ground_elev
    top = d.parallel(gl, G.elev, C.CONSTRUCTION, draw=False)
    b = (d.lay_off(gl, O2.elev, r2, sign=-1.0), d.lay_off(gl, O2.elev, r2))
    t = (d.lay_off(top, G.elev, r2, sign=-1.0), d.lay_off(top, G.elev, r2))
    d.segment(*b, C.GIVEN)
    d.segment(*t, C.GIVEN)
    return c2, b, t


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the listed points read off."""
    d = Drafter(pencil)
    s = frame.scale
    r1_, r2_, n = float(values["r1"]), float(values["r2"]), int(values["n"])
    read = sorted({int(x) for x in values["read"]})
    for name, value in (("r1", r1_), ("r2", r2_)):
        d.datum(name, value)
    S_ = tuple(map(float, values["S"]))
    G_ = tuple(map(float, values["G"]))
    O1_, O2_ = (tuple(map(float, values[k])) for k in ("O1", "O2"))
    ys = [S_[1], G_[1], O1_[1] - r1_, O1_[1] + r1_, O2_[1] - r2_, O2_[1] + r2_, 0.0]
    frame.draw(d, min(ys) - 10.0, max(ys) + 10.0)
    steps: list[Step] = []

    # -- 1: the given solids ------------------------------------------------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    S = frame.place(d, S_, "S")  # type: ignore[arg-type]
    O1 = frame.place(d, (O1_[0], O1_[1], 0.0), "O₁", source=provenance.point("O1[0]", "O1[1]", "0"))
    O2 = frame.place(d, (O2_[0], O2_[1], 0.0), "O₂", source=provenance.point("O2[0]", "O2[1]", "0"))
    G = frame.place(d, G_, "G")  # type: ignore[arg-type]
    r1, r2 = GivenValue(r1_ / s, "r1"), GivenValue(r2_ / s, "r2")
    c1, cone_ends = _outline_cone(d, frame, S, O1, r1)
    c2, cyl_base, cyl_top = _outline_cylinder(d, frame, O2, G, r2)
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the line l through S parallel to the generators, and its trace T --------------------------
    axis_plan = d.line_through(O2.plan, G.plan)
    axis_elev = d.line_through(O2.elev, G.elev)
    l1 = d.parallel(axis_plan, S.plan, C.AUXILIARY, "l′", draw=False)
    l2 = d.parallel(axis_elev, S.elev, C.AUXILIARY, "l″", draw=False)
    d.line_through(S.plan, l1.q, C.AUXILIARY, "l′")
    d.line_through(S.elev, l2.q, C.AUXILIARY, "l″")
    T2 = d.intersect(l2, frame.ground_elev, label="T″", cls=C.CONSTRUCTION)
    T1 = frame.to_plan(d, T2, l1, label="T′", cls=C.CONSTRUCTION)
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the planes through l by the division of the cylinder's base circle ------------------------
    level = d.parallel(frame.ground_plan, O2.plan, C.CONSTRUCTION, draw=False)
    start = d.intersect(level, c2, nearest_to=O2.plan.moved(-10.0 * r2_ / s, 0.0))
    K = divide_circle(d, c2, start, n)
    roots: dict[int, tuple[Point, Point]] = {}
    for k, Kk in enumerate(K):
        trace = d.line_through(T1, Kk, C.AUXILIARY)
        if abs(trace.side(O1.plan)) >= c1.radius:  # a look: the plane misses the cone
            continue
        far = 4.0 * (g.distance(T1, O1.plan) + c1.radius)
        A = d.intersect(trace, c1, nearest_to=trace.at(-far), cls=C.CONSTRUCTION)
        B = d.intersect(trace, c1, nearest_to=trace.at(far), cls=C.CONSTRUCTION)
        d.extend(trace, Kk)
        roots[k] = (A, B)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the points of the curve ------------------------------------------------------------------
    pts: dict[str, Proj] = {}
    feet: dict[str, tuple[Proj, Proj]] = {}  # the cone's and the cylinder's feet of each point
    top = min(frame.ground_elev.side(S.elev), frame.ground_elev.side(G.elev))
    Kps: dict[int, Proj] = {}
    for k, (A, B) in roots.items():
        Kp = Kps[k] = Proj(K[k], frame.to_elev(d, K[k], frame.ground_elev))
        cyl = (
            d.parallel(axis_plan, Kp.plan, C.CONSTRUCTION, draw=False),
            d.parallel(axis_elev, Kp.elev, C.CONSTRUCTION, draw=False),
        )
        for tag, foot in zip("ab", (A, B), strict=True):
            Ap = Proj(foot, frame.to_elev(d, foot, frame.ground_elev))
            cone = (
                d.line_through(S.plan, Ap.plan, C.CONSTRUCTION),
                d.line_through(S.elev, Ap.elev, C.CONSTRUCTION),
            )
            P = _meet(d, frame, cone, cyl)
            z = frame.ground_elev.side(P.elev)
            if not -1e-9 <= z <= top + 1e-9:  # a look: beyond the apex or the top circle
                continue
            d.extend(cyl[0], P.plan)
            d.extend(cyl[1], P.elev)
            pts[f"{k}{tag}"] = P
            feet[f"{k}{tag}"] = (Ap, Kp)
    results: dict[str, Any] = {}
    for k in read:
        for tag in "ab":
            key = f"{k}{tag}"
            if key in pts:
                d.mark(pts[key].plan, f"{key}′", C.CONSTRUCTION)
                d.mark(pts[key].elev, f"{key}″", C.CONSTRUCTION)
                results[f"P{key}"] = list(frame.read_xyz(d, f"P{key}", pts[key], origin))

    # the cone's contour generators in the elevation (through its base's ends in Y) meet the
    # cylinder where the planes through l and them cut it
    level1 = d.parallel(frame.ground_plan, O1.plan, C.CONSTRUCTION, draw=False)
    cone_contours: list[tuple[Proj, Proj, list[Proj]]] = []
    for end, sign in zip(cone_ends, (-1.0, 1.0), strict=True):
        foot = d.intersect(level1, c1, nearest_to=O1.plan.moved(sign * 10.0 * r1_ / s, 0.0))
        Bc = Proj(foot, end)
        cone = (
            d.line_through(S.plan, Bc.plan, C.CONSTRUCTION, draw=False),
            d.line_through(S.elev, Bc.elev, draw=False),
        )
        cuts: list[Proj] = []
        trace = d.line_through(T1, Bc.plan, C.AUXILIARY)
        if abs(trace.side(O2.plan)) < c2.radius:  # a look: the plane cuts the cylinder
            far = 4.0 * (g.distance(T1, O2.plan) + c2.radius)
            for at in (trace.at(-far), trace.at(far)):
                root = d.intersect(trace, c2, nearest_to=at, cls=C.CONSTRUCTION)
                Rp = Proj(root, frame.to_elev(d, root, frame.ground_elev))
                cyl = (
                    d.parallel(axis_plan, Rp.plan, C.CONSTRUCTION, draw=False),
                    d.parallel(axis_elev, Rp.elev, C.CONSTRUCTION, draw=False),
                )
                Pc = _meet(d, frame, cone, cyl)
                if -1e-9 <= frame.ground_elev.side(Pc.elev) <= top + 1e-9:
                    d.mark(Pc.elev, None, C.CONSTRUCTION)
                    cuts.append(Pc)
        cone_contours.append((Bc, S, cuts))
    cyl_contours: list[tuple[Proj, Proj, list[Proj]]] = []
    for i, k in enumerate((0, n // 2)):
        bottom = Proj(K[k], cyl_base[i])
        # the top of that generator in the plan, for the look only: K′ moved as O₂′ to G′
        up = Proj(K[k].moved(G.plan.x - O2.plan.x, G.plan.y - O2.plan.y), cyl_top[i])
        cyl_contours.append((bottom, up, [pts[f"{k}{tag}"] for tag in "ab" if f"{k}{tag}" in pts]))
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the contours and the curve with their visibility ---------------------------------------------
    cone_solid = Standing(O1, c1.radius, apex=S)
    cyl_solid = Standing(O2, c2.radius, top=G)
    for contours, other in ((cone_contours, cyl_solid), (cyl_contours, cone_solid)):
        for bottom, up, cuts in contours:
            _contour(d, frame, bottom, up, cuts, other)
    for view in (PLAN, ELEVATION):
        seen = {
            key: generator_seen(frame, O1, feet[key][0], S, view)
            and generator_seen(frame, O2, feet[key][1], P, view)
            for key, P in pts.items()
        }
        for run, closed in curve_runs(n, roots, pts):
            drawn = [pts[key].plan if view == PLAN else pts[key].elev for key in run]
            spans = len(run) if closed else len(run) - 1
            if len(run) < 2:
                continue
            classes = [
                C.RESULT if seen[run[i]] and seen[run[(i + 1) % len(run)]] else C.HIDDEN for i in range(spans)
            ]
            french_curve(d, drawn, closed=closed, classes=classes)
    steps.append(d.step(5, TEXTS[5]))
    return tuple(steps), results


def _contour(
    d: Drafter, frame: MongeFrame, bottom: Proj, up: Proj, cuts: list[Proj], other: Standing
) -> None:
    """A contour generator of the elevation from ``bottom`` to ``up``, cut at its points of the
    curve: the parts inside the other solid left out, those it hides dashed (a look)."""
    h0, h1 = (frame.ground_elev.side(P.elev) for P in (bottom, up))
    ends = [bottom, *sorted(cuts, key=lambda P: frame.ground_elev.side(P.elev)), up]
    for u, w in pairwise(ends):
        f = ((frame.ground_elev.side(u.elev) + frame.ground_elev.side(w.elev)) / 2 - h0) / (h1 - h0)
        mid = Proj(
            Point(
                bottom.plan.x + f * (up.plan.x - bottom.plan.x),
                bottom.plan.y + f * (up.plan.y - bottom.plan.y),
                PLAN,
            ),
            Point(
                bottom.elev.x + f * (up.elev.x - bottom.elev.x),
                bottom.elev.y + f * (up.elev.y - bottom.elev.y),
                ELEVATION,
            ),
        )
        if g.distance(u.elev, w.elev) <= 1e-9 * max(1.0, g.distance(bottom.elev, up.elev)) or other.contains(
            frame, mid
        ):
            continue
        d.segment(u.elev, w.elev, C.HIDDEN if other.hides(frame, mid) else C.GIVEN)


def _meet(d: Drafter, frame: MongeFrame, cone: tuple[Line, Line], cyl: tuple[Line, Line]) -> Proj:
    """The common point of a cone's and a cylinder's generator in one plane: crossed in the view
    where they cross at the larger angle, recalled into the other onto whichever of the two the
    recall line crosses better."""
    views = ((PLAN, 0), (ELEVATION, 1))
    view, i = max(views, key=lambda v: _sin(cone[v[1]], cyl[v[1]]))
    p = d.intersect(cone[i], cyl[i], cls=C.CONSTRUCTION)
    j = 1 - i
    onto = max((cone[j], cyl[j]), key=lambda ln: abs(ln.direction[0]))
    q = (
        frame.to_elev(d, p, onto, cls=C.CONSTRUCTION)
        if view == PLAN
        else frame.to_plan(d, p, onto, cls=C.CONSTRUCTION)
    )
    return Proj(p, q) if view == PLAN else Proj(q, p)


def curve_runs(n: int, roots: Mapping[int, object], pts: Mapping[str, Proj]) -> list[tuple[list[str], bool]]:
    """The curve's pieces as point keys in order, and whether each is closed. Planes that cut the
    cone come in runs of consecutive divisions; over a run the curve goes out along the a-points
    and back along the b-points (one loop; two loops, a and b, when every plane cuts the cone).
    A point outside the solids breaks its loop into open pieces."""
    if len(roots) == n:
        loops = [[f"{k}a" for k in range(n)], [f"{k}b" for k in range(n)]]
    else:
        first = next(k for k in range(n) if k in roots and (k - 1) % n not in roots)
        loops, run = [], []
        for step in range(n):
            k = (first + step) % n
            if k in roots:
                run.append(k)
            if run and (k not in roots or step == n - 1):
                loops.append([f"{i}a" for i in run] + [f"{i}b" for i in reversed(run)])
                run = []
    out: list[tuple[list[str], bool]] = []
    for loop in loops:
        if all(key in pts for key in loop):
            out.append((loop, True))
            continue
        cut = next(i for i, key in enumerate(loop) if key not in pts)
        turned = loop[cut:] + loop[:cut]
        piece: list[str] = []
        for key in turned:
            if key in pts:
                piece.append(key)
            elif piece:
                out.append((piece, False))
                piece = []
        if piece:
            out.append((piece, False))
    return out


__all__ = ["curve_runs", "draft"]
