"""The kernel of :mod:`drafting.dg.solids` against plain vector geometry, with hypothesis: a convex
solid's inside and what it hides along a ray (against a sampled ray), and the seen generators of
a cone on a circle of the ground (against the tangent plane's normal in numpy)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drafting.dg.monge import MongeFrame, Proj
from drafting.dg.solids import Convex, Standing, generator_seen, sheet_xyz
from drafting.tools.instruments import Drafter

FRAME = MongeFrame(200.0, 150.0, 160.0, 2.0)
xyz = st.tuples(st.floats(5, 80), st.floats(-60, 60), st.floats(5, 80))


def placed(d: Drafter, p: tuple[float, float, float], name: str) -> Proj:
    return FRAME.place(d, p, name)


def tetra_faces(P: list[Proj]) -> list[tuple[Proj, Proj, Proj]]:
    return [(P[0], P[1], P[2]), (P[0], P[1], P[3]), (P[0], P[2], P[3]), (P[1], P[2], P[3])]


def volume(a: np.ndarray, b: np.ndarray, c: np.ndarray, e: np.ndarray) -> float:
    return float(abs(np.linalg.det(np.array([b - a, c - a, e - a]))) / 6)


@settings(max_examples=150, deadline=None)
@given(xyz, xyz, xyz, xyz, xyz)
def test_sheet_positions_and_the_inside_of_a_tetrahedron(
    a: tuple, b: tuple, c: tuple, e: tuple, x: tuple
) -> None:
    pts = [np.array(v) for v in (a, b, c, e)]
    size = max(np.ptp(np.array(pts), axis=0))
    assume(volume(*pts) > 0.02 * size**3)
    d = Drafter()
    P = [placed(d, v, n) for v, n in zip((a, b, c, e), "ABCE", strict=True)]
    X = placed(d, x, "X")
    s = FRAME.scale
    assert np.allclose(np.array(sheet_xyz(FRAME, X)) * s, x, atol=1e-9)
    solid = Convex.of(FRAME, tetra_faces(P))
    # inside ⟺ the four sub-tetrahedra fill the volume exactly
    X_ = np.array(x)
    parts = sum(volume(*[X_ if k == i else pts[k] for k in range(4)]) for i in range(4))
    inside = parts <= volume(*pts) * (1 + 1e-9)
    margin = min(volume(*[X_ if k == i else pts[k] for k in range(4)]) for i in range(4))
    assume(margin > 1e-4 * size**3 or not inside)
    assert solid.contains(sheet_xyz(FRAME, X)) == inside


@settings(max_examples=150, deadline=None)
@given(xyz, xyz, xyz, xyz, xyz, st.sampled_from([(1.0, 0.0, 0.0), (0.0, 0.0, 1.0)]))
def test_blocks_is_a_ray_through_the_inside(
    a: tuple, b: tuple, c: tuple, e: tuple, x: tuple, toward: tuple
) -> None:
    pts = [np.array(v) for v in (a, b, c, e)]
    size = max(np.ptp(np.array(pts), axis=0))
    assume(volume(*pts) > 0.02 * size**3)
    d = Drafter()
    P = [placed(d, v, n) for v, n in zip((a, b, c, e), "ABCE", strict=True)]
    solid = Convex.of(FRAME, tetra_faces(P))
    X = placed(d, x, "X")
    # sampled along the ray, in sheet mm, against the half-spaces by volumes
    start, u = np.array(sheet_xyz(FRAME, X)) * FRAME.scale, np.array(toward)
    samples = start + np.linspace(0.01, 400, 20000)[:, None] * u

    def volumes(q: np.ndarray, b: np.ndarray, c: np.ndarray, e: np.ndarray) -> np.ndarray:
        """The volumes of the tetrahedra (q, b, c, e), one per row q: :func:`volume` at once."""
        return np.abs(np.sum((b - q) * np.cross(c - q, e - q), axis=-1)) / 6

    for i, j, k in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
        n = np.cross(pts[j] - pts[i], pts[k] - pts[i])
        n = n / np.linalg.norm(n)
        # a ray along a face's plane runs on the boundary: inside or not is moot
        assume(abs(n @ u) > 1e-6 or abs(n @ (np.array(x) - pts[i])) > 1e-6 * size)
    parts = sum(volumes(*[samples if k == i else pts[k] for k in range(4)]) for i in range(4))
    hits = list(parts <= volume(*pts) * (1 + 1e-9))
    # keep the cases the sampling resolves: the ray misses, or runs inside over several samples
    assume(not any(hits) or sum(hits) >= 5)
    assert solid.blocks(sheet_xyz(FRAME, X), toward) == any(hits)


@settings(max_examples=200, deadline=None)
@given(
    st.tuples(st.floats(20, 60), st.floats(-40, 40)),
    st.floats(10, 40),
    st.floats(0, 2 * math.pi),
    xyz,
    st.sampled_from(["plan", "elevation"]),
)
def test_a_generator_is_seen_when_its_tangent_plane_faces_the_viewer(
    O: tuple, r: float, angle: float, apex: tuple, view: str
) -> None:
    foot = (O[0] + r * math.cos(angle), O[1] + r * math.sin(angle), 0.0)
    O3, F, A = np.array([*O, 0.0]), np.array(foot), np.array(apex)
    out = F - O3
    tangent = np.array([-out[1], out[0], 0.0])
    n = np.cross(tangent, A - F)
    if n @ out < 0:
        n = -n
    toward = np.array([0, 0, 1.0]) if view == "plan" else np.array([1.0, 0, 0])
    facing = n @ toward / (np.linalg.norm(n) * np.linalg.norm(toward))
    assume(abs(facing) > 1e-6)  # not a contour generator
    d = Drafter()
    got = generator_seen(
        FRAME, placed(d, (O[0], O[1], 0.0), "O"), placed(d, foot, "F"), placed(d, apex, "A"), view
    )
    assert got == (facing > 0)


@settings(max_examples=150, deadline=None)
@given(
    st.tuples(st.floats(20, 60), st.floats(-40, 40)),
    st.floats(10, 40),
    xyz,
    st.booleans(),
    st.tuples(st.floats(-20, 100), st.floats(-80, 80), st.floats(0.5, 80)),
)
def test_a_standing_cone_or_cylinder_inside_and_in_front(
    O: tuple, r: float, far: tuple, is_cone: bool, x: tuple
) -> None:
    """Standing.contains and .hides against the solid's inside in numpy, sampled along +X."""
    O3, F, X = np.array([*O, 0.0]), np.array(far), np.array(x)

    def inside(P: np.ndarray) -> bool:
        if not 0 < P[2] < F[2]:
            return False
        # the foot on the ground: from the apex, or along the generators
        foot = F + (P - F) * (F[2] / (F[2] - P[2])) if is_cone else P - (F - O3) * (P[2] / F[2])
        return float(np.hypot(*(foot[:2] - O3[:2]))) < r

    d = Drafter()
    Op, Fp, Xp = placed(d, (O[0], O[1], 0.0), "O"), placed(d, far, "F"), placed(d, x, "X")
    solid = Standing(Op, r / FRAME.scale, apex=Fp) if is_cone else Standing(Op, r / FRAME.scale, top=Fp)
    ts = np.linspace(0.0, 400.0, 8001)[1:]
    hits = [inside(X + np.array([t, 0, 0])) for t in ts]
    assume(not any(hits) or sum(hits) >= 5)  # what the sampling resolves
    assume(abs(X[2] - F[2]) > 1e-6)
    assert solid.hides(FRAME, Xp) == any(hits)
    margin = 1e-6 * r
    near = [
        inside(X + np.array(v)) for v in ((margin, 0, 0), (-margin, 0, 0), (0, margin, 0), (0, -margin, 0))
    ]
    assume(len(set(near)) == 1)  # not on the surface
    assert solid.contains(FRAME, Xp) == inside(X)
