"""Construction ``vanishing-points``: the interior orientation and the tilt of a photograph from
the vanishing points V₁, V₂, V₃ of three mutually perpendicular directions (V₃ the vertical's).

The rays from the centre of projection O to V₁, V₂, V₃ are mutually perpendicular, so:

1. the given vanishing points, by their image coordinates, and the image axes x, y;
2. the principal point H, O's foot on the image, is the orthocentre of V₁V₂V₃: the altitude from
   V₃ on V₁V₂ (the principal line, meeting the horizon V₁V₂ in F) and the altitude from V₁ on
   V₂V₃ cross in H;
3. O sees V₁V₂ under a right angle: revolved about the horizon into the image it lies on the
   circle on V₁V₂ (Thales) and on the principal line: (O), and F(O) is the true distance FO;
4. the principal plane (through O, H, F, V₃) revolved about the principal line: O₀ on the
   perpendicular to the principal line at H, at the distance F(O) from F; HO₀ is the principal
   distance c;
5. in that revolved plane, the angle at O₀ between O₀H (the camera axis) and O₀V₃ (the vertical)
   is the tilt; the swing is the angle at H from the image's −y direction to the nadir V₃.

Every result is read on the sheet: c, H with the scale, the tilt and the swing with the
protractor. This module never imports :mod:`.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, MongeFrame
from drafting.dg.perspective import orthocentre, right_triangle_leg, thales_circle
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass
KEYS = ("V1", "V2", "V3")
LABELS = {"V1": "V₁", "V2": "V₂", "V3": "V₃"}

TEXTS = {
    1: "The vanishing points V₁, V₂ of two horizontal directions at right angles and V₃ of the vertical, "
    "by their image coordinates; V₁V₂ is the horizon h.",
    2: "The principal point H is the orthocentre of V₁V₂V₃: the altitude from V₃ (the principal line, "
    "meeting h in F) and the altitude from V₁ cross in H.",
    3: "O sees V₁V₂ under a right angle: revolved about h it lies on the circle on V₁V₂ and on the "
    "principal line, in (O); F(O) is the true length of FO.",
    4: "The principal plane revolved about the principal line: O₀ on the perpendicular at H, at F(O) "
    "from F. HO₀ is the principal distance c.",
    5: "The tilt t is the angle at O₀ between the axis O₀H and the vertical O₀V₃; the swing κ is the angle "
    "at H from the image's −y direction to the nadir V₃.",
}


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the readings. The image plane is
    drawn as the elevation: the image x axis on the ground line, y up."""
    d = Drafter(pencil)
    s = frame.scale
    xy = {k: (float(values[k][0]), float(values[k][1])) for k in KEYS}
    xs = [p[0] for p in xy.values()] + [0.0]
    frame.draw(d, min(xs) - 10.0, max(xs) + 10.0, label="x")
    steps: list[Step] = []

    # -- 1: the given vanishing points and the image axes ---------------------------------------
    # the fiducial centre: the frame's origin
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")
    gl = frame.ground_elev
    V: dict[str, Point] = {}
    for k in KEYS:
        x, y = xy[k]
        d.datum(k, (0.0, x, y), provenance.point("0", f"{k}[0]", f"{k}[1]"))  # the image plane X = 0
        V[k] = d.place(frame.x0 + x / s, frame.y_elev - y / s, ELEVATION, LABELS[k], C.GIVEN, given=k)
    ys = [p[1] for p in xy.values()]
    y_axis = d.perpendicular(gl, origin, C.AXIS, draw=False)
    top = d.free(Point(frame.x0, frame.y_elev - (max(ys) + 10.0) / s, ELEVATION), on=y_axis)
    bottom = d.free(Point(frame.x0, frame.y_elev - (min(ys) - 10.0) / s, ELEVATION), on=y_axis)
    d.segment(bottom, top, C.AXIS, "y")
    V1, V2, V3 = V["V1"], V["V2"], V["V3"]
    horizon = d.ruler(V1, V2, C.GIVEN, "h")
    d.segment(V2, V3, C.GIVEN)
    d.segment(V3, V1, C.GIVEN)
    steps.append(d.step(1, TEXTS[1]))

    # -- 2: the principal point -----------------------------------------------------------------
    H, principal, _ = orthocentre(d, V1, V2, V3, label="H")
    F = d.intersect(principal, horizon, label="F", cls=C.CONSTRUCTION)
    d.read_along("H.x", origin, H, gl, s)
    d.read_offset("H.y", H, gl, s)
    steps.append(d.step(2, TEXTS[2]))

    # -- 3: the centre of projection revolved about the horizon ----------------------------------
    circle, _ = thales_circle(d, V1, V2, C.CONSTRUCTION)
    # of the circle's two points on the principal line, the one on H's side of the horizon
    O_h = d.intersect(principal, circle, side_of=(horizon, H), label="(O)", cls=C.CONSTRUCTION)
    d.segment(O_h, V1, C.CONSTRUCTION)
    d.segment(O_h, V2, C.CONSTRUCTION)
    steps.append(d.step(3, TEXTS[3]))

    # -- 4: the principal plane revolved about the principal line: c -----------------------------
    # O₀ on the side of the principal line away from V₁ (either side gives c)
    side = 1.0 if principal.side(V1) < 0 else -1.0
    ux, uy = principal.direction
    near = H.moved(side * -uy * 50.0, side * ux * 50.0)
    O0 = right_triangle_leg(d, H, F, (F, O_h), near=near, label="O₀")
    d.segment(H, O0, C.RESULT, "c")
    d.read_length("c", H, O0, s)
    steps.append(d.step(4, TEXTS[4]))

    # -- 5: the tilt and the swing --------------------------------------------------------------
    d.segment(O0, V3, C.CONSTRUCTION)
    # the protractor turns counter-clockwise from the first ray: from the axis if V₃ lies to its left
    if Line(O0, H).side(V3) > 0:
        d.read_angle("tilt_deg", O0, H, V3, arc_mm=10.0, label="t")
    else:
        d.read_angle("tilt_deg", O0, V3, H, arc_mm=10.0, label="t")
    down = d.perpendicular(gl, H, C.AXIS, draw=False)  # the set square on the x axis: H's −y direction
    q = d.lay_off(down, H, 15.0, free=True)
    d.segment(H, q, C.AXIS)
    d.read_angle("swing_deg", H, q, V3, arc_mm=8.0, label="κ")
    steps.append(d.step(5, TEXTS[5]))

    read = readings(d.steps)
    return tuple(steps), {k: read[k].value for k in ("c", "H.x", "H.y", "tilt_deg", "swing_deg")}


__all__ = ["draft"]
