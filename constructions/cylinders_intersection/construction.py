"""Construction ``cylinders-intersection``: a vertical and a horizontal frontal cylinder of
revolution, their curve of intersection by auxiliary planes, with visibility.

Cylinder ① stands on the horizontal plane: base centre O, top centre T, radius r₁; its plan is
the circle about O′. Cylinder ② has its axis EF parallel to the ground line, radius r₂; it shows
as a circle in a profile view (a third projection, derived from the elevation, its fold ⊥ the
ground line). The auxiliary planes parallel to both axes are the frontal planes X = c: each cuts
① in two vertical generators — in the plan the points where its trace meets ①'s circle — and ②
in two horizontal generators — in the profile view where its edge meets ②'s circle. Their four
crossings are points of the curve; in the elevation a point is where the recall line from the
plan meets the horizontal from the profile view.

Steps: 1 the given cylinders; 2 the profile view; 3 the auxiliary planes through the points
dividing ②'s circle into equal parts, the frontal planes through ①'s axis and ①'s limiting
planes, and their points; 4 the listed planes and their points P₁, P₂ …, read off the views;
5 the curve in the elevation (a French curve through the points, loop by loop), hidden where it
lies behind either cylinder's frontal contour, and the contours interrupted where they enter
the other cylinder or pass behind it.

Only drafting operations on the sheet; the results are read. This module never imports
:mod:`constructions.cylinders_intersection.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core import geometry as g
from drafting.core.errors import NoIntersection, Tangent
from drafting.core.geometry import Line, Point
from drafting.core.record import field, record
from drafting.dg.conics import divide_circle, french_curve
from drafting.dg.monge import ELEVATION, MongeFrame, Proj, View, aux_view, back, project
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil, Span
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: gap (sheet mm) between the elevation's drawing and the profile view's fold
FOLD_GAP_MM = 10.0
#: relative tolerance for two planes being one (e.g. a listed plane through a division point)
SAME_PLANE = 1e-7


@record
class Given:
    O1: tuple[float, float]
    r1: float
    h1: float
    O2: tuple[float, float]
    r2: float
    Y2: tuple[float, float]
    planes: tuple[float, ...]
    divisions: int

    @classmethod
    def from_values(cls, v: Mapping[str, Any]) -> Given:
        def pair(key: str) -> tuple[float, float]:
            a, b = (float(t) for t in v[key])
            return a, b

        return cls(
            pair("O1"),
            float(v["r1"]),
            float(v["h1"]),
            pair("O2"),
            float(v["r2"]),
            pair("Y2"),
            tuple(float(t) for t in v["planes"]),
            int(v["divisions"]),
        )


@record
class Plane:
    """An auxiliary frontal plane: its depth (sheet mm, taken with the divider), its trace in the
    plan and its edge in the profile view, and the roots it gave: the plan points on ①'s circle
    (by the sign of Y − Y₁; one when the plane touches ①) and the profile points on ②'s circle
    (by the sign of Z − Z₂)."""

    depth: float
    plan: Line
    profile: Line
    ys: dict[int, Point] = field(default_factory=dict)
    zs: dict[int, Point] = field(default_factory=dict)
    name: str | None = None  #: a listed plane: its points are P_k (and unlabelled companions)


class Drawing:
    """The drafting state: the drafter, the frame, the profile view and the cylinders as drawn."""

    def __init__(self, d: Drafter, frame: MongeFrame, G: Given) -> None:
        self.d, self.frame, self.G = d, frame, G
        self.points: dict[tuple[int, int, int], Proj] = {}

    # -- the views --------------------------------------------------------------------------

    def given(self) -> None:
        d, frame, G = self.d, self.frame, self.G
        s = frame.scale
        r1, r2 = GivenValue(G.r1 / s, "r1"), GivenValue(G.r2 / s, "r2")
        (x1, y1), (x2, z2) = G.O1, G.O2  # the given data, placed
        self.O = frame.place(d, (x1, y1, 0.0), "O", source=provenance.point("O1[0]", "O1[1]", "0"))
        self.T = frame.place(d, (x1, y1, G.h1), "T", source=provenance.point("O1[0]", "O1[1]", "h1"))
        self.E = frame.place(d, (x2, G.Y2[0], z2), "E", source=provenance.point("O2[0]", "Y2[0]", "O2[1]"))
        self.F = frame.place(d, (x2, G.Y2[1], z2), "F", source=provenance.point("O2[0]", "Y2[1]", "O2[1]"))
        # ①: its circle in the plan; in the elevation its base, top and contour generators
        self.c1 = d.compass(self.O.plan, r1, C.GIVEN)
        d.ruler(self.O.elev, self.T.elev, C.AXIS)
        gl = frame.ground_elev
        self.G1 = d.lay_off(gl, self.O.elev, r1, sign=-1.0)
        self.G2 = d.lay_off(gl, self.O.elev, r1)
        top = d.parallel(gl, self.T.elev)
        self.T1 = d.lay_off(top, self.T.elev, r1, sign=-1.0)
        self.T2 = d.lay_off(top, self.T.elev, r1)
        d.segment(self.G1, self.G2, C.GIVEN)
        d.segment(self.T1, self.T2, C.GIVEN)
        # the contours are drawn in pieces at the end (step 5): here only the ruler's position
        self.gen1 = (Line(self.G1, self.T1), Line(self.G2, self.T2))
        # ②: its axis, its end circles edge-on and its contour generators in both views
        self.gen2: dict[str, list[Contour]] = {}
        for view, E, F in (("plan", self.E.plan, self.F.plan), (ELEVATION, self.E.elev, self.F.elev)):
            axis = d.ruler(E, F, C.AXIS)
            pe = d.perpendicular(axis, E)
            pf = d.perpendicular(axis, F)  # directed as pe: both ⊥ the one axis
            self.gen2[view] = []
            for sign in (1.0, -1.0):
                a = d.lay_off(pe, E, r2, sign=sign)
                b = d.lay_off(pf, F, r2, sign=sign)
                self.gen2[view].append(Contour(Line(a, b), a, b, 1 if a.y < E.y else -1))
            for P, perp in ((E, pe), (F, pf)):
                d.segment(d.lay_off(perp, P, r2), d.lay_off(perp, P, r2, sign=-1.0), C.GIVEN)

    def profile_view(self) -> None:
        """The profile view: its fold ⊥ the ground line beyond the elevation, depths X off the plan."""
        d, frame, G = self.d, self.frame, self.G
        s = frame.scale
        gl = frame.ground_elev
        right = max(self.F.elev, self.G2, key=lambda p: gl.param(p))
        foot = d.intersect(frame.recall(d, self.F.plan), gl) if right is self.F.elev else right
        f0 = d.lay_off(gl, foot, FOLD_GAP_MM, free=True)  # anywhere clear of the elevation
        fold = d.perpendicular(gl, f0, C.REFERENCE)
        up = d.free(fold.at(fold.param(f0) + 10.0), on=fold)
        self.prof: View = aux_view("profile", frame.elevation, f0, up, self.O.elev)
        self.fold_drawn = d.line_through(f0.in_view("profile"), up.in_view("profile"), C.REFERENCE, "x₃")
        d.extend(self.fold_drawn, f0.in_view("profile"))
        p = self.prof
        self.E3 = project(d, p, frame.elevation, self.E.elev, self.E.plan, "E‴", C.GIVEN)
        self.c2 = d.compass(self.E3, GivenValue(G.r2 / s, "r2"), C.GIVEN)
        self.axis3 = d.perpendicular(p.fold, self.E3, C.AXIS)  # the profile's horizontal through ②'s axis
        O3 = project(d, p, frame.elevation, self.O.elev, self.O.plan)
        T3 = project(d, p, frame.elevation, self.T.elev, self.T.plan)
        base3 = d.perpendicular(p.fold, O3, C.REFERENCE)
        for sign in (1.0, -1.0):
            a = d.lay_off(base3, O3, GivenValue(G.r1 / s, "r1"), sign=sign)
            b = d.intersect(d.parallel(p.fold, a, C.AUXILIARY), d.perpendicular(p.fold, T3, C.AUXILIARY))
            d.segment(a, b, C.AUXILIARY)
        d.extend(self.fold_drawn, self.E3)
        d.extend(self.fold_drawn, T3)

    # -- the planes ------------------------------------------------------------------------------

    def plane_at(self, depth: GivenValue | Span, name: str | None = None) -> Plane:
        """The frontal plane at ``depth`` in front of V (given data, or a divider's opening taken
        in a view): its trace in the plan, ∥ the ground line, and its edge in the profile view,
        ∥ the fold, the depth laid off in each."""
        d, frame = self.d, self.frame
        recall = frame.recall(d, self.O.elev)  # the plan's recall of ①'s axis
        gfoot = d.intersect(recall, frame.ground_plan)
        down = 1.0 if recall.direction[1] > 0 else -1.0  # X runs down the plan
        p1 = d.lay_off(recall, gfoot, depth, sign=down)
        trace = d.parallel(frame.ground_plan, p1, C.AUXILIARY)
        f3 = d.intersect(self.axis3, self.prof.fold)
        towards = 1.0 if self.axis3.param(self.E3) > self.axis3.param(f3) else -1.0
        p3 = d.lay_off(self.axis3, f3, depth, sign=towards)
        edge = d.parallel(self.prof.fold, p3, C.AUXILIARY)
        return Plane(frame.ground_plan.side(p1), trace, edge, name=name)

    def plane_through_profile(self, p3: Point) -> Plane:
        """The frontal plane through a point of the profile view: its edge ∥ the fold, its depth
        taken with the divider and laid off in the plan."""
        return self.plane_at(self.d.offset(p3, self.prof.fold))

    def cut(self, plane: Plane) -> bool:
        """The plane's roots on both circles (a single one where it touches, at the foot of the
        centre); ``False`` when it misses a cylinder."""
        d, frame = self.d, self.frame
        axis1 = frame.recall(d, self.O.elev)  # Y = Y₁ in the plan
        cuts = (
            (self.c1, plane.plan, axis1, _right_of(self.O.plan)),
            (self.c2, plane.profile, self.axis3, _above(self.E3)),
        )
        kinds = []
        for circle, line, _, _ in cuts:
            try:
                g.intersect_line_circle(line, circle)
                kinds.append(2)
            except Tangent:
                kinds.append(1)
            except NoIntersection:
                return False
        for (circle, line, axis, ref), n, out in zip(cuts, kinds, (plane.ys, plane.zs), strict=True):
            if n == 1:
                out[0] = d.foot(circle.center, line, cls=C.CONSTRUCTION)
                continue
            out[1] = d.intersect(line, circle, side_of=(axis, ref), cls=C.CONSTRUCTION)
            out[-1] = d.intersect(line, circle, side_of=(axis, _mirror(ref, axis)), cls=C.CONSTRUCTION)
        return True

    def point(
        self, i: int, plane: Plane, sy: int, sz: int, labels: tuple[str, str, str] | None = None
    ) -> Proj:
        """The curve's point of ``plane`` on the generators (sy, sz): plan on ①'s circle, elevation
        where the recall from the plan meets the horizontal from the profile view."""
        sy = sy if sy in plane.ys else 0
        sz = sz if sz in plane.zs else 0
        key = (i, sy, sz)
        if key in self.points and labels is None:
            return self.points[key]
        d, frame = self.d, self.frame
        p1 = plane.ys[sy]
        p3 = plane.zs[sz]
        recall = frame.recall(d, p1)
        cls = C.RESULT if labels else C.CONSTRUCTION
        p2 = back(d, self.prof, p3, recall, label=labels[1] if labels else None, cls=cls)
        if labels:
            d.mark(p1, labels[0], C.RESULT)
            d.mark(p3, labels[2], C.RESULT)
        P = Proj(p1, p2)
        self.points[key] = P
        return P


@record
class Contour:
    """A contour generator of ② as drawn: its line, its ends over E and F, and the sign of its
    side of the axis (in the elevation: +1 above, Z > Z₂)."""

    line: Line
    a: Point
    b: Point
    sign: int


def _right_of(p: Point) -> Point:
    """A point to the right of ``p`` on the sheet (Y > Y_p): to tell the roots by side."""
    return p.moved(1.0, 0.0)


def _above(p: Point) -> Point:
    """A point above ``p`` on the sheet (Z > Z_p in the profile view)."""
    return p.moved(0.0, -1.0)


def _mirror(ref: Point, axis: Line) -> Point:
    f = g.foot(ref, axis)
    return Point(2 * f.x - ref.x, 2 * f.y - ref.y, ref.view)


def loops(planes: list[Plane]) -> list[list[tuple[int, int, int]]]:
    """The curve's closed loops as sequences of (plane index, sy, sz), the planes in depth order.

    A branch keeps its signs (sy, sz) from plane to plane; at the first and last planes — the
    limiting planes, tangent to one cylinder (or both) — the branch turns back on the one whose
    sign there is single: ① (flip sy) or ② (flip sz)."""
    last = len(planes) - 1
    flips = [(len(p.ys) == 1, len(p.zs) == 1) for p in planes]
    seen: set[tuple[int, int]] = set()
    out = []
    for start in ((1, 1), (-1, 1), (1, -1), (-1, -1)):
        if start in seen:
            continue
        loop: list[tuple[int, int, int]] = []
        branch, up = start, True
        while True:
            seen.add(branch)
            order = range(0, last + 1) if up else range(last, -1, -1)
            for i in order:
                key = (i, branch[0], branch[1])
                if not loop or _norm(planes, loop[-1]) != _norm(planes, key):
                    loop.append(key)
            end = last if up else 0
            fy, fz = flips[end]
            branch = (-branch[0] if fy else branch[0], -branch[1] if fz else branch[1])
            up = not up
            if branch == start and up:
                break
        if len(loop) > 1 and _norm(planes, loop[0]) == _norm(planes, loop[-1]):
            loop.pop()
        out.append(loop)
    return out


def _norm(planes: list[Plane], key: tuple[int, int, int]) -> tuple[int, int, int]:
    i, sy, sz = key
    p = planes[i]
    return (i, sy if sy in p.ys else 0, sz if sz in p.zs else 0)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps for parameter values."""
    G = Given.from_values(values)
    d = Drafter(pencil)
    for name, value in (("r1", G.r1), ("r2", G.r2), ("planes", G.planes)):
        d.datum(name, value)
    s = frame.scale
    ys = [0.0, G.Y2[0], G.Y2[1], G.O1[1] - G.r1, G.O1[1] + G.r1]
    frame.draw(d, min(ys) - 5 * s, max(ys) + 5 * s)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    done: list[Step] = []
    w = Drawing(d, frame, G)

    # -- 1 ----------------------------------------------------------------------------------------
    w.given()
    done.append(
        d.step(
            1,
            "Given: cylinder ① (axis the vertical OT, radius r₁) by its circle in the plan and its outline in "
            "the elevation; cylinder ② (axis EF ∥ the ground line, radius r₂) by its outlines.",
        )
    )

    # -- 2 ----------------------------------------------------------------------------------------
    w.profile_view()
    done.append(
        d.step(
            2,
            "A profile view, its fold x₃ ⊥ the ground line, shows ② as a circle about E‴ and ① by its contour "
            "generators; depths X are carried from the plan with the divider.",
        )
    )

    # -- 3: the auxiliary planes ----------------------------------------------------------------
    top = d.intersect(d.parallel(w.prof.fold, w.E3), w.c2, side_of=(w.axis3, _above(w.E3)))
    n = G.divisions
    planes: list[Plane] = []
    for k, p3 in enumerate(divide_circle(d, w.c2, top, n)):
        if k <= n // 4 or k >= 3 * n // 4:  # one point of each edge ∥ the fold
            planes.append(w.plane_through_profile(p3))
    x1_mm = frame.ground_plan.side(w.O.plan)
    x2_mm = frame.ground_plan.side(w.E.plan)
    planes.append(w.plane_at(d.offset(w.O.plan, frame.ground_plan)))  # through ①'s axis: its frontal contour
    recall1 = frame.recall(d, w.O.elev)
    diameter = d.parallel(frame.ground_plan, w.O.plan, C.AXIS)
    for sign in (1.0, -1.0):  # ①'s limiting planes, tangent to its circle
        t = d.intersect(recall1, w.c1, side_of=(diameter, w.O.plan.moved(0.0, sign)))
        planes.append(w.plane_at(d.offset(t, frame.ground_plan)))
    listed = [
        w.plane_at(GivenValue(c / s, f"planes[{k - 1}]"), name=f"P{k}") for k, c in enumerate(G.planes, 1)
    ]
    kept: list[Plane] = []
    for p in sorted(planes + listed, key=lambda q: q.depth):
        if kept and abs(p.depth - kept[-1].depth) <= SAME_PLANE * max(1.0, p.depth):
            if p.name and w.cut(p):  # a listed plane through a plane already taken: it stands for both
                kept[-1] = p
            continue
        if w.cut(p):
            kept.append(p)
    for i, p in enumerate(kept):
        for sy in p.ys:
            for sz in p.zs:
                if not p.name:
                    w.point(i, p, sy, sz)
    done.append(
        d.step(
            3,
            "Auxiliary planes parallel to both axes, the frontal planes: through the points dividing ②'s circle "
            "into equal parts, through ①'s axis and tangent to ①. Each cuts ① in two vertical generators (its "
            "trace meets ①'s circle in the plan) and ② in two horizontal ones (its edge meets ②'s circle in the "
            "profile view): four points of the curve, in the elevation on the recall lines and the horizontals.",
        )
    )

    # -- 4: the listed planes ----------------------------------------------------------------------
    result: dict[str, Any] = {}
    for i, p in enumerate(kept):
        if not p.name:
            continue
        sub = _sub(p.name[1:])
        for sy in p.ys:
            for sz in p.zs:
                labels = (f"P{sub}′", f"P{sub}″", f"P{sub}‴") if (sy, sz) == (1, 1) else None
                P = w.point(i, p, sy, sz, labels)
                if labels:
                    frame.read_xyz(d, p.name, P, origin)
    done.append(
        d.step(
            4,
            "The listed planes X = c: their points; P₁, P₂ … (Y > Y_O, Z > Z_E) read off the views with the scale.",
        )
    )

    # -- 5: the curve and the outlines, with visibility ---------------------------------------------
    front = max(x1_mm, x2_mm)
    tol = 1e-9 * max(1.0, front)
    for loop in loops(kept):
        pts = [w.points[_norm(kept, key)] for key in loop]
        depths = [kept[key[0]].depth for key in loop]
        classes = []
        for j in range(len(pts)):
            a, b = depths[j], depths[(j + 1) % len(pts)]
            classes.append(C.RESULT if min(a, b) >= front - tol else C.HIDDEN)
        french_curve(d, [P.elev for P in pts], closed=True, classes=classes)
    _outlines(w, kept, x1_mm, x2_mm)
    done.append(
        d.step(
            5,
            "The curve in the elevation through its points, loop by loop: visible where it lies in front of both "
            "cylinders' frontal contours, dashed behind either; the contours stop where they enter the other "
            "cylinder and are dashed where they pass behind it.",
        )
    )
    r = readings(done)
    for p in kept:
        if p.name:
            result[p.name] = [r[f"{axis}_{p.name}"].value for axis in "XYZ"]
    return tuple(done), result


def _sub(k: str) -> str:
    return k.translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


def _outlines(w: Drawing, planes: list[Plane], x1_mm: float, x2_mm: float) -> None:
    """The contours in the elevation and the plan, cut where they enter the other cylinder and
    dashed where they pass behind it."""
    d, frame = w.d, w.frame
    tol = 1e-9 * max(1.0, x1_mm, x2_mm)
    on1 = _plane_at(planes, x1_mm)
    on2 = _plane_at(planes, x2_mm)
    # ①'s contour generators: from the base to ②'s outline band, through it (dashed if ①'s frontal
    # plane lies behind ②'s axis, broken where the curve enters ②), on to the top
    mid = C.HIDDEN if x1_mm < x2_mm - tol else C.GIVEN
    for gen, base, top, sy in ((w.gen1[0], w.G1, w.T1, -1), (w.gen1[1], w.G2, w.T2, 1)):
        lo, hi = sorted((d.intersect(c.line, gen) for c in w.gen2[ELEVATION]), key=lambda p: -p.y)
        inner: list[Point] = []
        if on1 is not None and len(planes[on1].zs) == 2:
            i = on1
            inner = [w.points[_norm(planes, (i, sy, -1))].elev, w.points[_norm(planes, (i, sy, 1))].elev]
        _pieces(d, [base, lo, *inner, hi, top], [C.GIVEN, *([mid, None, mid] if inner else [mid]), C.GIVEN])
    # ②'s contour generators in the elevation, along Y likewise
    mid = C.HIDDEN if x2_mm < x1_mm - tol else C.GIVEN
    for c in w.gen2[ELEVATION]:
        left, right = sorted((d.intersect(c.line, g1) for g1 in w.gen1), key=lambda p: p.x)
        a, b = sorted((c.a, c.b), key=lambda p: p.x)
        inner = []
        if on2 is not None and len(planes[on2].ys) == 2:
            i = on2
            inner = [
                w.points[_norm(planes, (i, -1, c.sign))].elev,
                w.points[_norm(planes, (i, 1, c.sign))].elev,
            ]
        _pieces(d, [a, left, *inner, right, b], [C.GIVEN, *([mid, None, mid] if inner else [mid]), C.GIVEN])
    # ②'s contour generators in the plan: broken inside ①'s circle (under ①'s top)
    axis1 = frame.recall(d, w.O.elev)
    for c in w.gen2["plan"]:
        a, b = sorted((c.a, c.b), key=lambda p: p.x)
        try:
            g.intersect_line_circle(c.line, w.c1)
        except (NoIntersection, Tangent):
            d.segment(a, b, C.GIVEN)
            continue
        left = d.intersect(c.line, w.c1, side_of=(axis1, _left_of(w.O.plan)))
        right = d.intersect(c.line, w.c1, side_of=(axis1, _right_of(w.O.plan)))
        _pieces(d, [a, left, right, b], [C.GIVEN, None, C.GIVEN])


def _plane_at(planes: list[Plane], depth: float) -> int | None:
    return next(
        (i for i, p in enumerate(planes) if abs(p.depth - depth) <= SAME_PLANE * max(1.0, depth)), None
    )


def _pieces(d: Drafter, points: list[Point], classes: list[LineClass | None]) -> None:
    """Segments between consecutive points, each in its class (``None``: not drawn)."""
    for p, q, cls in zip(points, points[1:], classes, strict=False):
        if cls is not None and g.distance(p, q) > 0:
            d.segment(p, q, cls)


def _left_of(p: Point) -> Point:
    return p.moved(-1.0, 0.0)
