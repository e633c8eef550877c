"""Rectification through the Abdel-Messih nets (issue 25): exact rectification against eqs. 1–4,
the net method's accuracy and convergence, the distortion correction's gain, the drafted transfer
against the vectorised one, photographs rectified, one-line errors with nothing written."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.abdel_messih import analytic as am
from constructions.abdel_messih import distortion as dist
from constructions.abdel_messih import rectify as rc

RADII = [float(r) for r in range(1, 10)]
RAYS = [10.0 * j for j in range(36)]
LAB = "aviogon-infrared-laboratory"


def disk(n: int, r_max: float = 8.99, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    r = r_max * np.sqrt(rng.random(n))
    t = rng.random(n) * 2 * np.pi
    return r * np.sin(t), r * np.cos(t)


# --- exact rectification ------------------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(
    c=st.floats(5.0, 60.0),
    nu=st.floats(5.0, 70.0),
    h=st.floats(1e4, 1e6),
    table=st.sampled_from([None, *dist.SHIPPED]),
    seed=st.integers(0, 10_000),
)
def test_exact_rectification_inverts_the_projection(
    c: float, nu: float, h: float, table: str | None, seed: int
) -> None:
    """Ground points projected by eqs. 1–2 with the distortion added rectify back to 1e-9 relative."""
    cam = rc.Camera(c, h, nu, None if table is None else dist.load(table))
    rng = np.random.default_rng(seed)
    horizon = cam.horizon
    # image points well below the horizon and within the table, then their ground points
    lim = min(9.0, 0.6 * horizon) if table is None else min(9.0, 0.6 * horizon, cam.table.r_max * 0.7)  # type: ignore[union-attr]
    xu = rng.uniform(-lim, lim, 200)
    yu = rng.uniform(-lim, lim, 200)
    gx, gy = rc.Camera(c, h, nu).to_ground(xu, yu)  # distortion-free eqs. 3-4: any ground points will do
    xd, yd = cam.to_image(gx, gy)
    bx, by = cam.to_ground(xd, yd)
    scale = np.hypot(gx, gy - h * math.tan(math.radians(nu))) + h
    assert np.max(np.abs(bx - gx) / scale) < 1e-9
    assert np.max(np.abs(by - gy) / scale) < 1e-9


def test_exact_rectification_is_eqs_3_and_4_after_the_distortion_removed() -> None:
    """Against the analytic module's scalar equations and the table's scalar interpolant."""
    table = dist.load(LAB)
    cam = rc.Camera(20.0, 1e5, 45.0, table)
    x, y = disk(50)
    gx, gy = cam.to_ground(x, y)
    nu = math.radians(45.0)
    for k in range(50):
        r = math.hypot(x[k], y[k])
        s = (r - table(r)) / r
        yy = am.eq3_ground_y(y[k] * s, 20.0, 1e5, nu)
        xx = am.eq4_ground_x(x[k] * s, yy, 20.0, 1e5, nu)
        assert gx[k] == pytest.approx(xx, rel=1e-12, abs=1e-9)
        assert gy[k] == pytest.approx(yy, rel=1e-12)


def test_projection_matches_a_central_projection() -> None:
    """Eqs. 1–2 as used here against the ray O P cut by the picture plane (vector geometry)."""
    cam = rc.Camera(20.0, 1e5, 45.0)
    rng = np.random.default_rng(3)
    gx, gy = rng.uniform(-5e4, 5e4, 30), rng.uniform(2e4, 2e5, 30)
    x, y = cam.to_image(gx, gy)
    for k in range(30):
        ex, ey = am.image_of_ground_point(20.0, 1e5, math.radians(45.0), gx[k], gy[k])
        assert (x[k], y[k]) == pytest.approx((ex, ey), rel=1e-10, abs=1e-10)


def test_points_beyond_the_horizon_are_refused() -> None:
    cam = rc.Camera(20.0, 1e5, 45.0)
    with pytest.raises(rc.RectifyError, match="horizon"):
        cam.to_ground(np.array([0.0]), np.array([20.0]))


# --- the net method --------------------------------------------------------------------------------


def net_rms(
    cam: rc.Camera, radii: list[float], rays: list[float], corrected: bool = True
) -> tuple[float, float]:
    x, y = disk(3000)
    ex, ey = cam.to_ground(x, y)
    gx, gy = rc.net_of(cam, radii, rays, corrected).to_ground(x, y)
    e = np.hypot(gx - ex, gy - ey) / 100.0  # m
    return float(np.sqrt(np.mean(e * e))), float(e.max())


def test_the_default_nets_rectify_within_5_m_at_1_10000() -> None:
    rms, worst = net_rms(rc.Camera(20.0, 1e5, 45.0), RADII, RAYS)
    assert rms <= 5.0, (rms, worst)
    assert rms > 0.5  # a net is an approximation: an exact one would be a bug


def test_doubling_rays_and_circles_divides_the_error_by_at_least_2_5() -> None:
    cam = rc.Camera(20.0, 1e5, 45.0)
    coarse = net_rms(cam, RADII, RAYS)[0]
    fine = net_rms(cam, [0.5 * i for i in range(1, 19)], [5.0 * j for j in range(72)])[0]
    assert coarse / fine >= 2.5, (coarse, fine)


def test_the_net_transfer_is_exact_on_the_nodes() -> None:
    """At a net node (a ray ∩ a circle) the transfer is the exact map of that point."""
    cam = rc.Camera(20.0, 1e5, 45.0)
    net = rc.net_of(cam, RADII, RAYS)
    t = np.radians(np.repeat(RAYS, 9))
    r = np.tile(RADII, 36)
    x, y = r * np.sin(t), r * np.cos(t)
    gx, gy = net.to_ground(x, y)
    ex, ey = cam.to_ground(x, y)
    assert np.max(np.hypot(gx - ex, gy - ey)) < 1e-7  # cm


def test_the_map_to_image_transfer_inverts_the_image_to_map_one() -> None:
    cam = rc.Camera(20.0, 1e5, 45.0, dist.load(LAB))
    net = rc.net_of(cam, RADII, RAYS)
    x, y = disk(2000, 8.999)
    gx, gy = net.to_ground(x, y)
    bx, by, ok = net.to_image(gx, gy)
    assert ok.all()
    assert np.max(np.hypot(bx - x, by - y)) < 1e-11


def test_correcting_the_nets_gains_what_the_table_predicts() -> None:
    """With the laboratory table: the uncorrected transfer errs by the distortion's own ground
    displacement (exact rectification with and without removing it) on top of the net's error,
    and the corrected one does not."""
    table = dist.load(LAB)
    cam = rc.Camera(20.0, 1e5, 45.0, table)
    x, y = disk(3000)
    ex, ey = cam.to_ground(x, y)
    fx, fy = rc.Camera(20.0, 1e5, 45.0).to_ground(x, y)  # the distortion left in
    corr = rc.net_of(cam, RADII, RAYS, True).to_ground(x, y)
    plain = rc.net_of(cam, RADII, RAYS, False).to_ground(x, y)
    # what the table predicts, per point: the ground displacement of the distortion
    pred = np.hypot(fx - ex, fy - ey)
    gain = np.hypot(plain[0] - corr[0], plain[1] - corr[1])
    rms_pred = float(np.sqrt(np.mean(pred**2)))
    rms_gain = float(np.sqrt(np.mean(gain**2)))
    assert rms_gain == pytest.approx(rms_pred, rel=0.05)
    e_corr = float(np.sqrt(np.mean((corr[0] - ex) ** 2 + (corr[1] - ey) ** 2)))
    e_plain = float(np.sqrt(np.mean((plain[0] - ex) ** 2 + (plain[1] - ey) ** 2)))
    assert e_corr < e_plain
    # uncorrected = corrected + the gain (Minkowski): within the net's own error of the prediction
    assert abs(e_plain - rms_pred) <= e_corr * 1.001 + 0.05 * rms_pred


def test_points_outside_the_nets_are_refused() -> None:
    net = rc.net_of(rc.Camera(20.0, 1e5, 45.0), RADII, RAYS)
    with pytest.raises(rc.RectifyError, match="outside the nets"):
        net.to_ground(np.array([9.5]), np.array([0.0]))


@pytest.mark.parametrize("table", list(dist.SHIPPED))
def test_the_rasters_distortion_lookup_matches_newtons_method(table: str) -> None:
    """The raster path's interpolated inverse of the distortion against Newton's: below 1e-7 cm
    (a 10 µm pixel is 1e-3 cm)."""
    cam = rc.Camera(20.0, 1e5, 45.0, dist.load(table))
    x, y = disk(5000, 0.99 * cam.table.r_max)  # type: ignore[union-attr]
    a = cam.distort(x, y)
    b = cam.distort_lookup(x, y)
    assert np.max(np.hypot(a[0] - b[0], a[1] - b[1])) < 1e-7
