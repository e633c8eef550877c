"""Construction ``demo``: the kernel's classical operations on a given point, line and plane.

A line AB and a plane α given by its traces h_α, v_α (through the ground-line point M):
1. the given data in plan and elevation;
2. the true length of AB by the right triangle on its plan;
3. the point I where AB pierces α, by the vertical projecting plane through AB;
4. α revolved about h_α into the horizontal plane: (V) and (I), and the revolved trace (v_α);
5. a given point Q, and its distance |QI| read off as a true length.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Traces, line_plane, rabat
from drafting.dg.surfaces import height_span, true_length
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass


def _xyz(v: Any) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def steps(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, float]]:
    A, B, Q = _xyz(values["A"]), _xyz(values["B"]), _xyz(values["Q"])
    M_Y = float(values["M"])  # where α's traces meet the ground line
    H = (float(values["H"][0]), float(values["H"][1]), 0.0)  # a point of h_α
    V = (0.0, float(values["V"][0]), float(values["V"][1]))  # a point of v_α
    d = Drafter(pencil)
    s = frame.scale
    ys = (A[1], B[1], Q[1], M_Y, H[1], V[1])
    frame.draw(d, min(ys) - 10, max(ys) + 15)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE)
    pa = frame.place(d, A, "A")
    pb = frame.place(d, B, "B")
    d.ruler(pa.plan, pb.plan, C.GIVEN)
    d.ruler(pa.elev, pb.elev, C.GIVEN)
    # the plane α: the meeting point M of its traces and a point of each
    d.datum("M", (0.0, M_Y, 0.0), provenance.point("0", "M", "0"))
    d.datum("H", H, provenance.point("H[0]", "H[1]", "0"))
    d.datum("V", V, provenance.point("0", "V[0]", "V[1]"))
    m2 = d.place(frame.x0 + M_Y / s, frame.y_elev, ELEVATION, "M″")
    m1 = d.place(frame.x0 + M_Y / s, frame.y_plan, PLAN, "M′")
    h1 = d.place(frame.x0 + H[1] / s, frame.y_plan + H[0] / s, PLAN)
    v2 = d.place(frame.x0 + V[1] / s, frame.y_elev - V[2] / s, ELEVATION)
    h = d.ruler(m1, h1, C.GIVEN, "h_α")
    v = d.ruler(m2, v2, C.GIVEN, "v_α")
    alpha = Traces(h, v)
    yield_ = [d.step(1, "Given: the line AB by its projections, the plane α by its traces h_α and v_α.")]

    true_length(d, frame, pa, pb, "AB", label="[AB]")
    yield_.append(
        d.step(2, "True length of AB: the right triangle on A′B′ with the height difference of A″, B″.")
    )

    pi = line_plane(d, frame, alpha, pa, pb, label="I")
    yield_.append(d.step(3, "AB ∩ α by the vertical projecting plane through AB: the point I."))

    v1 = d.intersect(frame.recall(d, v2), frame.ground_plan, label="V′", cls=C.CONSTRUCTION)
    d.mark(v2, "V″", C.GIVEN)
    rv = rabat(d, h, v1, height_span(d, origin, v2), "(V)")
    d.ruler(m1, rv, C.RESULT, "(v_α)")
    ri = rabat(d, h, pi.plan, height_span(d, origin, pi.elev), "(I)")
    d.read_length("(M)(I)", m1, ri, s)
    yield_.append(
        d.step(4, "α revolved about h_α into the horizontal plane: (V), the revolved trace (v_α) and (I).")
    )

    pq = frame.place(d, Q, "Q")
    true_length(d, frame, pq, pi, "QI")
    yield_.append(d.step(5, "A given point Q; its distance to I as the true length of QI."))
    done = tuple(yield_)
    return done, {k: r.value for k, r in readings(done).items()}


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, float]]:
    """The construction protocol's ``draft``."""
    return steps(values, frame, pencil)
