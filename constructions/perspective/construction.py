"""Construction ``perspective``: the perspective of a house (a box with a gable roof) from its
plan and elevation, by visual rays through the station point S onto a frontal picture plane π
(X = p), with the principal point, the horizon and the vanishing points of the house's edges.

The textbook's plan method (the "common method"; Hohenberg §§ 56–58):

1. the house by its plan (A′B′ given, A′D′ and B′C′ of the width w at right angles with the set
   square, on the side away from S′; the ridge E′F′ through the midpoints of A′D′ and B′C′) and
   its elevation (the height h of the eaves laid off on the recall lines, the ridge ``roof``
   above them); the station point S; π, edge-on in the plan as its trace t, parallel to the
   ground line at the depth p;
2. the principal point: S's perpendicular to π, in the plan along the recall line of S′, meets t
   in h′; the horizon is the level of the eye (the horizontal through S″). The vanishing points:
   the parallels through S′ to A′B′ and A′D′ meet t in v₁′, v₂′; the sloping edges A₁E and D₁E
   lie in the gable's vertical plane, whose plan is A′D′: the ray through S parallel to D₁E has
   the plan S′v₂′, and its elevation, the parallel through S″ to D₁″E″, meets the recall line of
   v₂′ in v₄″ (the vertical edges are parallel to π: no vanishing point);
3. the picture, drawn as a frontal view below the plan: its ground line g (π ∩ H) parallel to the
   ground line, each point of π on the recall line of its plan, at its height above g (taken
   with the divider from the elevation): H, the horizon h through it, V₁ and V₂ on it, V₄ on the
   vertical through V₂ (the recall line of v₂′); the two roof faces are equally steep, so V₃, the
   vanishing point of A₁E, lies on that vertical as far above the horizon as V₄ below it (the
   divider); the images of A₁E and B₁F, found independently in step 4, run through it;
4. each corner P's image: the visual ray's plan S′P′ meets t in p′, its recall line meets the
   ray's elevation S″P″ in p″; p′ and p″ give p in the picture; its coordinates read with the
   scale about H (x along the horizon, y above it; an eave's corner only y: the vertical edges
   are parallel to π and stay vertical, a₁ straight above a);
5. the perspective drawn: the edges between the images, those behind the house dashed (a face is
   seen when S lies on its outer side, a look at the plan and the elevation), every edge but the
   verticals produced thin to its vanishing point: the eaves and the ridge to V₁, the base edges
   AD, BC to V₂, the gables' sloping edges to V₃ and V₄.

Every result is read on the sheet with the scale. This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.perspective.topology import EDGES, FACES, NAMES
from drafting.core.geometry import Line, Point
from drafting.dg.conics import midpoint
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, View, project
from drafting.dg.perspective import image_of
from drafting.dg.solids import sheet_xyz
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: the gap (sheet mm) between S′ and the top of the picture drawn below the plan
PICTURE_GAP_MM = 12.0
PICTURE = "perspective"

BASE = ("A", "B", "C", "D")
#: the edges that run to each vanishing point: along AB (V₁), along AD (V₂), the gables' sloping
#: edges rising from A₁ and B₁ (V₃) and those rising from D₁ and C₁ (V₄)
TO_V = {
    "V1": (("A", "B"), ("D", "C"), ("A1", "B1"), ("D1", "C1"), ("E", "F")),
    "V2": (("A", "D"), ("B", "C")),
    "V3": (("A1", "E"), ("B1", "F")),
    "V4": (("D1", "E"), ("C1", "F")),
}
_V_LABEL = {"V1": "V₁", "V2": "V₂", "V3": "V₃", "V4": "V₄"}


def sub1(name: str) -> str:
    """``A1`` → ``A₁``."""
    return name[0] + ("₁" if name.endswith("1") else "")


TEXTS = {
    1: "The house by plan and elevation (A′D′, B′C′ ⊥ A′B′ of the width w, the ridge E′F′ through their "
    "midpoints; the eaves h and the ridge roof above them); the station point S; the picture plane π, "
    "edge-on in the plan as its trace t.",
    2: "The recall line of S′ meets t in h′; the horizon h″ through S″. The parallels to A′B′, A′D′ "
    "through S′ meet t in v₁′, v₂′; the parallel to D₁″E″ through S″ meets v₂′'s recall line in v₄″.",
    3: "The picture on its ground line g: H, the horizon h, V₁, V₂ on it; V₄ below V₂ at v₄″'s height, "
    "V₃ as far above (equal roof pitches).",
    4: "Each corner P: the ray S′P′ meets t in p′, whose recall line meets S″P″ in p″; p′, p″ give p; "
    "its coordinates read about H.",
    5: "The edges between the images, hidden ones dashed; each but the verticals runs to its vanishing "
    "point.",
}


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the images' coordinates read."""
    d = Drafter(pencil)
    s = frame.scale
    (xa, ya), (xb, yb) = (tuple(map(float, values[k])) for k in ("A", "B"))
    S_ = tuple(map(float, values["S"]))
    w, h, roof, p = (float(values[k]) for k in ("w", "h", "roof", "p"))
    for name, value in (("w", w), ("h", h), ("roof", roof), ("p", p)):
        d.datum(name, value)
    frame.draw(d, min(0.0, ya, yb, S_[1]) - 15.0, max(ya, yb, S_[1]) + 15.0)
    steps: list[Step] = []

    # -- 1: the given house, the station point, the picture plane --------------------------------
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    A = frame.place(d, (xa, ya, 0.0), "A", source=provenance.point("A[0]", "A[1]", "0"))
    B = frame.place(d, (xb, yb, 0.0), "B", source=provenance.point("B[0]", "B[1]", "0"))
    S = frame.place(d, S_, "S")  # type: ignore[arg-type]
    ab = d.ruler(A.plan, B.plan, C.GIVEN)
    plan: dict[str, Point] = {"A": A.plan, "B": B.plan}
    for name, at in (("D", A.plan), ("C", B.plan)):
        perp = d.perpendicular(ab, at, C.CONSTRUCTION, draw=False)
        probe = perp.at(perp.param(at) + 1.0)
        away = -1.0 if ab.side(probe) * ab.side(S.plan) > 0 else 1.0  # on the side away from S′
        plan[name] = d.lay_off(perp, at, GivenValue(w / s, "w"), f"{name}′", C.GIVEN, sign=away)
    for i in range(4):
        d.segment(plan[BASE[i]], plan[BASE[(i + 1) % 4]], C.GIVEN)
    # the ridge over the middle of the width: E′, F′ the midpoints of A′D′ and B′C′
    plan["E"] = midpoint(d, plan["A"], plan["D"], "E′", C.GIVEN)
    plan["F"] = midpoint(d, plan["B"], plan["C"], "F′", C.GIVEN)
    d.segment(plan["E"], plan["F"], C.GIVEN)
    for k in BASE:  # the plans of the eaves' corners are those of the base's
        plan[k + "1"] = plan[k]
    elev: dict[str, Point] = {"A": A.elev, "B": B.elev}
    for k in ("C", "D"):
        elev[k] = frame.to_elev(d, plan[k], frame.ground_elev)
    for k in BASE:
        recall = frame.recall(d, plan[k])
        up = -1.0 if recall.direction[1] > 0 else 1.0
        elev[k + "1"] = d.lay_off(recall, elev[k], GivenValue(h / s, "h"), sign=up)
    eaves = d.line_through(elev["A1"], elev["B1"], draw=False)
    for k in ("E", "F"):
        recall = frame.recall(d, plan[k])
        up = -1.0 if recall.direction[1] > 0 else 1.0
        at_eaves = d.intersect(recall, eaves)
        elev[k] = d.lay_off(recall, at_eaves, GivenValue(roof / s, "roof"), f"{k}″", C.GIVEN, sign=up)
    corner = {k: Proj(plan[k], elev[k]) for k in NAMES}
    _house_elevation(d, frame, corner)
    # π: its trace t in the plan, parallel to the ground line at the depth p
    recall0 = frame.recall(d, origin)
    o1 = d.intersect(recall0, frame.ground_plan)
    down = 1.0 if recall0.direction[1] > 0 else -1.0
    t0 = d.lay_off(recall0, o1, GivenValue(p / s, "p"), sign=down)
    t = d.parallel(frame.ground_plan, t0, C.GIVEN, "t")
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the principal point, the horizon, the vanishing points in plan and elevation ----------
    h1 = frame.to_plan(d, S.elev, t, label="h′", cls=C.CONSTRUCTION)
    horizon_e = d.parallel(frame.ground_elev, S.elev, C.CONSTRUCTION, "h″")
    v: dict[str, Proj] = {}
    for name, (a, b) in (("V1", ("A", "B")), ("V2", ("A", "D"))):
        par = d.parallel(d.line_through(plan[a], plan[b], draw=False), S.plan, C.CONSTRUCTION)
        v1 = d.intersect(par, t, label=f"v{name[1]}′", cls=C.CONSTRUCTION)
        v[name] = Proj(v1, frame.to_elev(d, v1, horizon_e))
    # the ray through S ∥ the sloping edge D₁E: its plan is S′v₂′ (the edge's plan runs along
    # A′D′), its elevation the parallel through S″ to D₁″E″
    par = d.parallel(d.line_through(elev["D1"], elev["E"], draw=False), S.elev, C.CONSTRUCTION)
    v["V4"] = Proj(v["V2"].plan, frame.to_elev(d, v["V2"].plan, par, label="v4″"))
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the picture's view: H, the horizon, the vanishing points ----------------------------------
    # g anywhere below S′: low enough that the picture (no higher than the eye, the ridge or a
    # vanishing point) stays clear of the plan: a look at the elevation
    # (V₃ will stand as far above the horizon as V₄ below it)
    eye = frame.ground_elev.side(S.elev)
    tallest = max(eye, frame.ground_elev.side(elev["E"]), 2 * eye - frame.ground_elev.side(v["V4"].elev))
    f0 = d.free(S.plan.moved(0.0, PICTURE_GAP_MM + max(tallest, 0.0)))
    g_plan = d.line_through(f0, f0.moved(10.0, 0.0), C.REFERENCE, "g", parallel_to=frame.ground_plan)
    g_pic = Line(g_plan.p.in_view(PICTURE), g_plan.q.in_view(PICTURE))
    # a frontal view: seen from the front like the elevation, heights up (to the left of g)
    pic = View(PICTURE, g_pic, PLAN, g_plan, s)
    H = project(d, pic, frame.plan, h1, S.elev, "H", C.RESULT)
    horizon = d.parallel(g_pic, H, C.CONSTRUCTION, "h")
    V: dict[str, Point] = {}
    for name in ("V1", "V2", "V4"):
        V[name] = project(d, pic, frame.plan, v[name].plan, v[name].elev, _V_LABEL[name], C.RESULT)
    for name in ("V1", "V2"):
        d.read_along(f"{name}.x", H, V[name], horizon, s)
        d.extend(horizon, V[name])
    # the roof's two faces are equally steep (the ridge over the middle of the width): V₃ on the
    # vertical through V₂ (the recall line of v₂′) as far above the horizon as V₄ below it
    vertical = d.line_through(V["V2"], V["V4"], C.AUXILIARY)
    V["V3"] = d.lay_off(vertical, V["V2"], (V["V2"], V["V4"]), _V_LABEL["V3"], C.RESULT, sign=-1.0)
    for name in ("V3", "V4"):
        d.read_offset(f"{name}.y", V[name], horizon, s)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the images of the corners ------------------------------------------------------------------
    img: dict[str, Point] = {}
    for name in NAMES:
        q = image_of(d, frame, S, corner[name], t)
        img[name] = project(d, pic, frame.plan, q.plan, q.elev, sub1(name).lower(), C.RESULT)
        if not name.endswith("1"):  # an eave's corner is straight above its base corner's image
            d.read_along(f"{name.lower()}.x", H, img[name], horizon, s)
        d.read_offset(f"{name.lower()}.y", img[name], horizon, s)
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the perspective with its visibility -------------------------------------------------------
    seen = faces_seen(frame, corner, sheet_xyz(frame, S))
    for a, b, faces in EDGES:
        hidden = not (seen[faces[0]] or seen[faces[1]])
        d.segment(img[a], img[b], C.HIDDEN if hidden else C.RESULT)
    for name, pairs in TO_V.items():
        for a, b in pairs:
            # from the end nearer the vanishing point on to it (the edge itself is drawn above)
            near = min((img[a], img[b]), key=lambda q: _dist(q, V[name]))
            d.segment(near, V[name], C.AUXILIARY)
    steps.append(d.step(5, TEXTS[5]))

    read = readings(d.steps)
    keys = [f"{n.lower()}.{c}" for n in NAMES for c in "xy" if c == "y" or not n.endswith("1")]
    keys += ["V1.x", "V2.x", "V3.y", "V4.y"]
    return tuple(steps), {k: read[k].value for k in keys}


def _dist(a: Point, b: Point) -> float:
    return ((a.x - b.x) ** 2 + (a.y - b.y) ** 2) ** 0.5


Vec = tuple[float, float, float]


def _sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _outer_normals(frame: MongeFrame, corner: Mapping[str, Proj]) -> dict[str, tuple[Vec, Vec]]:
    """Each face's outward normal and a point of it, as the plan and the elevation show them
    (sheet mm: :func:`~drafting.dg.solids.sheet_xyz`): a look at the sheet."""
    xyz = {k: sheet_xyz(frame, P) for k, P in corner.items()}
    centre = tuple(sum(p[i] for p in xyz.values()) / len(xyz) for i in range(3))
    out: dict[str, tuple[Vec, Vec]] = {}
    for face, names in FACES.items():
        a, b, c = (xyz[k] for k in names[:3])
        u, w = _sub(b, a), _sub(c, a)
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        inward = _sub(centre, a)  # type: ignore[arg-type]
        if sum(n[i] * inward[i] for i in range(3)) > 0:
            n = (-n[0], -n[1], -n[2])
        out[face] = (n, a)
    return out


def faces_seen(frame: MongeFrame, corner: Mapping[str, Proj], eye: Vec) -> dict[str, bool]:
    """Which faces the eye (a point, sheet mm) sees: those whose plane it lies outside of."""
    return {
        face: sum(n[i] * (eye[i] - a[i]) for i in range(3)) > 0
        for face, (n, a) in _outer_normals(frame, corner).items()
    }


def _house_elevation(d: Drafter, frame: MongeFrame, corner: Mapping[str, Proj]) -> None:
    """The house in the elevation, seen from the front (+X): an edge is hidden when both its
    faces turn away from the viewer (their outward normals point backwards, a look); the base
    lies on the ground line, seen. Hidden edges are drawn first, so that a seen edge over one
    covers it."""
    toward = {face: n[0] > 0 for face, (n, _) in _outer_normals(frame, corner).items()}
    drawn = []
    for a, b, faces in EDGES:
        on_ground = "bottom" in faces
        hidden = not on_ground and not (toward[faces[0]] or toward[faces[1]])
        drawn.append((hidden, a, b))
    for hidden, a, b in sorted(drawn, key=lambda e: not e[0]):
        d.segment(corner[a].elev, corner[b].elev, C.HIDDEN if hidden else C.GIVEN)


__all__ = ["EDGES", "draft", "faces_seen"]
