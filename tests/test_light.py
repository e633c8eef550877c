"""Shadows under the conventional light (:mod:`drafting.dg.light`) against numpy 3D geometry.

A point P in the first dihedral (X ≥ 0 in front of V, Z ≥ 0 above H) casts its shadow along
L = (−1, 1, −1): on H at P + Z·L = (X − Z, Y + Z, 0) if Z ≤ X, else on V at P + X·L =
(0, Y + X, Z − X). The kernel drafts with the 45° set square; the sheet points are read back
with the frame's conventions and compared.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.dg.light import LIGHT, lying_on, shadow, shadow_segment, virtual
from drafting.dg.monge import MongeFrame, Proj
from drafting.tools.instruments import Drafter

REL = 1e-9
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])

first_dihedral = st.tuples(st.floats(0, 80), st.floats(-80, 80), st.floats(0, 80)).map(np.array)
frames = st.builds(
    MongeFrame,
    st.floats(100, 300),
    st.floats(100, 200),
    st.floats(100, 250),
    st.sampled_from([0.5, 1.0, 2.0]),
)


def xyz(p: np.ndarray) -> tuple[float, float, float]:
    return (float(p[0]), float(p[1]), float(p[2]))


def model(frame: MongeFrame, P: Proj) -> np.ndarray:
    s = frame.scale
    return np.array([(P.plan.y - frame.y_plan) * s, (P.elev.x - frame.x0) * s, (frame.y_elev - P.elev.y) * s])


def cast(p: np.ndarray, on: str) -> np.ndarray:
    """Where the ray from p along L meets H (on = "H") or V."""
    t = p[2] if on == "H" else p[0]
    return p + t * np.array(LIGHT)


def test_the_conventional_light_comes_from_the_upper_left_front() -> None:
    X, Y, Z = LIGHT
    assert X < 0 and Y > 0 and Z < 0  # towards the back, to the right, downwards
    assert abs(X) == abs(Y) == abs(Z)  # 45° in both views


@SETTINGS
@given(frames, first_dihedral)
def test_the_shadow_of_a_point_is_where_its_ray_first_meets_h_or_v(frame: MongeFrame, p: np.ndarray) -> None:
    assume(abs(p[0] - p[2]) >= 1e-6)  # off the bisector plane, where both are met at once
    d = Drafter()
    P = frame.place(d, xyz(p), "P")
    s = shadow(d, frame, P, "P")
    on = "H" if p[2] <= p[0] else "V"
    assert s.on == on
    assert model(frame, s.point) == pytest.approx(cast(p, on), abs=REL * 200)
    other = "V" if on == "H" else "H"
    assert model(frame, virtual(d, frame, s, other)) == pytest.approx(cast(p, other), abs=REL * 200)
    assert virtual(d, frame, s, on) == s.point
    # drawn once, however often it is used
    again = virtual(d, frame, s, other)
    assert again == virtual(d, frame, s, other)
    labels = [e.label for e in d.step(1, "t").elements if e.label]
    assert f"Pₛ{'′' if on == 'H' else '″'}" in labels
    assert labels.count(f"(Pₛ){'″' if on == 'H' else '′'}") == 1


def test_a_point_lying_on_h_casts_no_virtual_shadow() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    P = frame.place(d, (20, 10, 0), "P")
    s = lying_on(P, "H", "P")
    assert s.point == P and s.on == "H"
    assert virtual(d, frame, s, "H") == P
    with pytest.raises(GeometryError, match="P lies on H: it casts no virtual shadow"):
        virtual(d, frame, s, "V")


@SETTINGS
@given(frames, first_dihedral)
def test_a_point_on_h_is_its_own_shadow(frame: MongeFrame, p: np.ndarray) -> None:
    p = np.array([p[0], p[1], 0.0])
    d = Drafter()
    P = frame.place(d, xyz(p), "P")
    s = shadow(d, frame, P, "P")
    assert s.on == "H"
    assert g.distance(s.point.plan, P.plan) <= REL * 1000


@SETTINGS
@given(frames, first_dihedral, first_dihedral)
def test_the_shadow_of_a_segment_breaks_at_the_ground_line_where_it_passes_from_h_to_v(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray
) -> None:
    da, db = a[0] - a[2], b[0] - b[2]  # > 0: the shadow falls on H
    assume(abs(da) >= 1.0 and abs(db) >= 1.0)
    d = Drafter()
    A, B = frame.place(d, xyz(a), "A"), frame.place(d, xyz(b), "B")
    sa, sb = shadow(d, frame, A, "A"), shadow(d, frame, B, "B")
    seg = shadow_segment(d, frame, sa, sb)
    if (da > 0) == (db > 0):
        assert seg.brk is None
        assert (seg.on_h is None) == (da < 0)
        assert (seg.on_v is None) == (da > 0)
        return
    # the point of AB on the bisector plane X = Z casts its shadow on the ground line
    t = da / (da - db)
    m = a + t * (b - a)
    k = cast(m, "H")
    assert seg.brk is not None
    assert model(frame, seg.brk) == pytest.approx(k, abs=1e-8 * 200)
    assert seg.on_h is not None and seg.on_v is not None
    h_end = sa.point.plan if da > 0 else sb.point.plan
    v_end = sb.point.elev if da > 0 else sa.point.elev
    assert seg.on_h == (h_end, seg.brk.plan)
    assert seg.on_v == (seg.brk.elev, v_end)
    labels = {e.label for e in d.step(1, "t").elements if e.label}
    assert "K" in labels
