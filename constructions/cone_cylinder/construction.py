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
5. the contour generators of both views cut where they enter and leave the other solid (by
   the planes through l and them) and where they cross the other's outline, each piece left
   out inside the other solid, else seen or dashed; the curve through the points with a French
   curve, plane after plane, a point seen where neither solid lies in front of it: both decided
   on the sheet with recall lines (:mod:`.seen`).

The curve's points are only those of the division's planes: where a run of planes stops cutting
the cone, the curve turns between two of them (not at the tangent plane itself). This module
never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.cone_cylinder.seen import Body, covered, pieces
from drafting.core import geometry as g
from drafting.core.geometry import Circle, Line, Point
from drafting.dg.conics import divide_circle, french_curve
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.dg.perspective import thales_circle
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
    5: "The contours, cut where they enter and leave the other solid, and the curve through its points, "
    "plane after plane; a part seen where no solid lies in front of it, else dashed.",
}


def _sin(a: Line, b: Line) -> float:
    (ax, ay), (bx, by) = a.direction, b.direction
    return abs(ax * by - ay * bx)


def _outline_cone(d: Drafter, frame: MongeFrame, S: Proj, O1: Proj, r1: GivenValue) -> Any:
    """The cone's base circle and, in the plan, the feet of its outline's tangents from S′ (none
    when S′ lies over the base); returns the circle, the ends of the base in the elevation and
    those feet (the contour generators are drawn in step 5, with their visibility)."""
    c1 = d.compass(O1.plan, r1, C.GIVEN)
    gl = frame.ground_elev
    b1, b2 = d.lay_off(gl, O1.elev, r1, sign=-1.0), d.lay_off(gl, O1.elev, r1)
    d.segment(b1, b2, C.GIVEN)
    feet: list[Point] = []
    if g.distance(S.plan, O1.plan) > c1.radius:  # the apex's plan outside the base: the tangents
        thales, _ = thales_circle(d, S.plan, O1.plan)
        for sign in (1.0, -1.0):
            feet.append(
                d.intersect(thales, c1, side_of=(Line(S.plan, O1.plan), _beside(S.plan, O1.plan, sign)))
            )
    return c1, (b1, b2), feet


def _beside(p: Point, q: Point, sign: float) -> Point:
    """A point to the left (sign > 0) or right of p→q: for picking a root."""
    ux, uy = Line(p, q).direction
    return p.moved(sign * uy * 10.0, -sign * ux * 10.0)


def _outline_cylinder(d: Drafter, frame: MongeFrame, O2: Proj, G: Proj, r2: GivenValue) -> Any:
    """The cylinder's circles, its base and top in the elevation; returns the base and top circles,
    the ends of the base and the top in the elevation and the plan's contour generators (their feet
    and tops; drawn in step 5, with their visibility)."""
    c2 = d.compass(O2.plan, r2, C.GIVEN)
    c3 = d.compass(G.plan, r2, C.GIVEN)
    axis = d.line_through(O2.plan, G.plan)
    ends = {}
    for P in (O2.plan, G.plan):
        perp = d.perpendicular(axis, P, C.CONSTRUCTION, draw=False)
        ends[P] = (d.lay_off(perp, P, r2), d.lay_off(perp, P, r2, sign=-1.0))
    gl = frame.ground_elev
    top = d.parallel(gl, G.elev, C.CONSTRUCTION, draw=False)
    b = (d.lay_off(gl, O2.elev, r2, sign=-1.0), d.lay_off(gl, O2.elev, r2))
    t = (d.lay_off(top, G.elev, r2, sign=-1.0), d.lay_off(top, G.elev, r2))
    d.segment(*b, C.GIVEN)
    d.segment(*t, C.GIVEN)
    return c2, c3, b, t, [(ends[O2.plan][k], ends[G.plan][k]) for k in range(2)]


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
    c1, cone_ends, cone_feet = _outline_cone(d, frame, S, O1, r1)
    c2, top_circle, cyl_base, cyl_top, cyl_lines = _outline_cylinder(d, frame, O2, G, r2)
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

    # the contour generators, plan and elevation, cut where they enter and leave the other solid
    # (by the planes through l and them): the cone's from their feet on its base circle to S,
    # the cylinder's from their feet on its base circle to the top
    level1 = d.parallel(frame.ground_plan, O1.plan, C.CONSTRUCTION, draw=False)
    ctx = (T1, axis_plan, axis_elev, top)
    cone_gens: dict[str, list[tuple[Proj, Proj, list[Proj]]]] = {PLAN: [], ELEVATION: []}
    for end, sign in zip(cone_ends, (-1.0, 1.0), strict=True):
        f1 = d.intersect(level1, c1, nearest_to=O1.plan.moved(sign * 10.0 * r1_ / s, 0.0))
        Bc = Proj(f1, end)
        cone_gens[ELEVATION].append((Bc, S, _cone_cuts(d, frame, S, Bc, c2, ctx)))
    for f1 in cone_feet:
        Bc = Proj(f1, frame.to_elev(d, f1, frame.ground_elev))
        cone_gens[PLAN].append((Bc, S, _cone_cuts(d, frame, S, Bc, c2, ctx)))
    top_line = d.parallel(frame.ground_elev, G.elev, C.CONSTRUCTION, draw=False)
    cyl_gens: dict[str, list[tuple[Proj, Proj, list[Proj]]]] = {PLAN: [], ELEVATION: []}
    for i, k in enumerate((0, n // 2)):
        bottom = Proj(K[k], cyl_base[i])
        # the top of that generator in the plan: its top's recall line on the parallel to the axis
        up = Proj(
            frame.to_plan(d, cyl_top[i], d.parallel(axis_plan, K[k], C.CONSTRUCTION, draw=False)), cyl_top[i]
        )
        cyl_gens[ELEVATION].append((bottom, up, [pts[f"{k}{tag}"] for tag in "ab" if f"{k}{tag}" in pts]))
    for f1, f2 in cyl_lines:
        bottom = Proj(f1, frame.to_elev(d, f1, frame.ground_elev))
        up = Proj(f2, frame.to_elev(d, f2, top_line))
        cyl_gens[PLAN].append((bottom, up, _cyl_cuts(d, frame, S, bottom, c1, ctx)))
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the contours and the curve with their visibility ---------------------------------------------
    cone_body = Body(O1, c1, apex=S)
    cyl_body = Body(O2, c2, top=G)
    outlines = {  # each solid's outline in each view: what another line may pass behind
        (PLAN, "cone"): [c1, *((S.plan, f) for f in cone_feet)],
        (PLAN, "cyl"): [c2, top_circle, *cyl_lines],
        (ELEVATION, "cone"): [(S.elev, e) for e in cone_ends],
        (ELEVATION, "cyl"): [*zip(cyl_base, cyl_top, strict=True), cyl_top],
    }
    for view in (PLAN, ELEVATION):
        for low, high, cuts in cone_gens[view]:
            pieces(d, frame, view, low, high, cuts, outlines[(view, "cyl")], cyl_body, cone_body)
        for low, high, cuts in cyl_gens[view]:
            pieces(d, frame, view, low, high, cuts, outlines[(view, "cone")], cone_body, cyl_body)
    for view in (PLAN, ELEVATION):
        # a point of the curve is seen where neither solid lies in front of it (drafted)
        seen = {
            key: not (covered(d, frame, view, P, cone_body) or covered(d, frame, view, P, cyl_body))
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


def _cone_cuts(
    d: Drafter, frame: MongeFrame, S: Proj, foot: Proj, c2: Circle, ctx: tuple[Point, Line, Line, float]
) -> list[Proj]:
    """Where the cone's generator from ``foot`` to S meets the cylinder (:func:`_cuts`)."""
    return _cuts(d, frame, S, foot, c2, ctx, cone_from_foot=True)


def _cyl_cuts(
    d: Drafter, frame: MongeFrame, S: Proj, foot: Proj, c1: Circle, ctx: tuple[Point, Line, Line, float]
) -> list[Proj]:
    """Where the cylinder's generator from ``foot`` meets the cone (:func:`_cuts`)."""
    return _cuts(d, frame, S, foot, c1, ctx, cone_from_foot=False)


def _cuts(
    d: Drafter,
    frame: MongeFrame,
    S: Proj,
    foot: Proj,
    other_base: Circle,
    ctx: tuple[Point, Line, Line, float],
    *,
    cone_from_foot: bool,
) -> list[Proj]:
    """Where the generator from ``foot`` (the cone's, to S, or the cylinder's, along its axis)
    meets the other solid: the plane through l and it (trace T′foot′) cuts the other's base circle
    in two points, whose generators meet it within both solids' heights."""
    T1, axis_plan, axis_elev, top = ctx

    def cone_through(P: Proj) -> tuple[Line, Line]:
        return (
            d.line_through(S.plan, P.plan, C.CONSTRUCTION, draw=False),
            d.line_through(S.elev, P.elev, draw=False),
        )

    def cyl_through(P: Proj) -> tuple[Line, Line]:
        return (
            d.parallel(axis_plan, P.plan, C.CONSTRUCTION, draw=False),
            d.parallel(axis_elev, P.elev, C.CONSTRUCTION, draw=False),
        )

    own = cone_through(foot) if cone_from_foot else cyl_through(foot)
    cuts: list[Proj] = []
    trace = d.line_through(T1, foot.plan, C.AUXILIARY)
    if abs(trace.side(other_base.center)) < other_base.radius:  # a look: the plane cuts the other
        far = 4.0 * (g.distance(T1, other_base.center) + other_base.radius)
        for at in (trace.at(-far), trace.at(far)):
            root = d.intersect(trace, other_base, nearest_to=at, cls=C.CONSTRUCTION)
            R = Proj(root, frame.to_elev(d, root, frame.ground_elev))
            Pc = (
                _meet(d, frame, own, cyl_through(R))
                if cone_from_foot
                else _meet(d, frame, cone_through(R), own)
            )
            z = frame.ground_elev.side(Pc.elev)
            if -1e-9 <= z <= min(top, frame.ground_elev.side(S.elev)) + 1e-9:
                d.mark(Pc.plan, None, C.CONSTRUCTION)
                d.mark(Pc.elev, None, C.CONSTRUCTION)
                cuts.append(Pc)
    return cuts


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
