"""Abdel-Messih, §I: rectification, the nets' purpose, computed (numpy, vectorised).

Transferring a point of an oblique photograph over a plane terrain onto the map, three ways:

- **exact** (:meth:`Camera.to_ground`): the lens's radial distortion removed first, radially,
  by the calibration table's interpolant (r′ → r′ − K·Δr′(r′), Δr′ taken at the measured
  radius as §IV builds the ellipse of the displaced circle k′ for r′ − Δr′), then eqs. (3)–(4);
  its inverse, the **forward projection** (:meth:`Camera.to_image`, eqs. (1)–(2) with the
  distortion added back: r′ solved from r′ − K·Δr′(r′) = r_u), is what the tests and the raster
  path use;
- **by the nets** (:class:`Net`), the paper's graphical method as a computation: the point's
  cell in the image net (between two rays θ′ⱼ, θ′ⱼ₊₁ about H′ and two circles rᵢ, rᵢ₊₁; H′
  itself counts as the circle of radius 0), its fractions across the cell (the angle from ray
  j over the angle between the rays, the distance from circle i along the ray through H′ over
  the distance between the circles), and the same fractions laid off in the matching map cell:
  the map ray at θⱼ + f_θ·(θⱼ₊₁ − θⱼ) through H, and on it the point at f_r of the way from
  the ellipse of circle i to that of circle i + 1. The ellipses are those of rᵢ − K·Δr′(rᵢ)
  (*corrected*) or of rᵢ (*uncorrected*). :meth:`Net.to_image` runs the same transfer from a map
  cell back to the image cell (exactly its inverse), for rasters.

The construction ``abdel-messih-transfer`` (:mod:`.transfer_point`) drafts :class:`Net`'s transfer
of one point with the instruments from the given data; the two agree to 1e-9 with exact drafting
(a test), and this module is its analytic solution (:func:`solve_transfer`). Ground coordinates are in cm here (the paper's
unit: origin the nadir N, y along the principal direction); image coordinates in cm about H′,
x′ to the right, y′ up (the positive as the camera sees it). Angles of rays are degrees from the
y (y′) axis towards x (x′), in [0°, 360°).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from constructions.abdel_messih import analytic as am
from constructions.abdel_messih import distortion as dist
from drafting.core.errors import UserError
from drafting.core.record import record

Array = npt.NDArray[np.float64]
Index = npt.NDArray[np.intp]

#: a point this close to the horizon (relative, in y′/(c·cot ν)) is refused: its map runs off to infinity
HORIZON_MARGIN = 1e-9


class RectifyError(UserError):
    """A point or a net that cannot be rectified (outside the nets, beyond the horizon)."""


def pchip_values(curve: dist.Pchip, x: Array) -> Array:
    """The interpolant ``curve`` at every x (vectorised :meth:`~.distortion.Pchip.__call__`);
    x must lie within the knots."""
    xs, ys, ds = (np.asarray(v, dtype=float) for v in (curve.xs, curve.ys, curve.ds))
    i = np.clip(np.searchsorted(xs, x, side="right") - 1, 0, len(xs) - 2)
    h = xs[i + 1] - xs[i]
    t = (x - xs[i]) / h
    t2 = t * t
    t3 = t2 * t
    return (
        (2 * t3 - 3 * t2 + 1) * ys[i]
        + (t3 - 2 * t2 + t) * h * ds[i]
        + (-2 * t3 + 3 * t2) * ys[i + 1]
        + (t3 - t2) * h * ds[i + 1]
    )


def pchip_slopes(curve: dist.Pchip, x: Array) -> Array:
    """The derivative of the interpolant at every x."""
    xs, ys, ds = (np.asarray(v, dtype=float) for v in (curve.xs, curve.ys, curve.ds))
    i = np.clip(np.searchsorted(xs, x, side="right") - 1, 0, len(xs) - 2)
    h = xs[i + 1] - xs[i]
    t = (x - xs[i]) / h
    t2 = t * t
    return (
        (6 * t2 - 6 * t) / h * ys[i]
        + (3 * t2 - 4 * t + 1) * ds[i]
        + (-6 * t2 + 6 * t) / h * ys[i + 1]
        + (3 * t2 - 2 * t) * ds[i + 1]
    )


@record
class Camera:
    """The camera of eqs. (1)–(4): camera constant ``c`` and flying height ``h`` (cm), the nadir
    distance ``nu`` (degrees), and the lens's distortion table (None: distortion-free) times
    ``k`` (the exaggeration factor of the nets; 1 for a real photograph)."""

    c: float
    h: float
    nu: float
    table: dist.DistortionTable | None = None
    k: float = 1.0

    @property
    def horizon(self) -> float:
        """y′ of the picture's horizon, c·cot ν (cm): only points below it see the ground."""
        return self.c / math.tan(math.radians(self.nu))

    # -- distortion ----------------------------------------------------------------------------

    def _check_table(self, r: Array, what: str) -> None:
        if self.table is not None and r.size and float(r.max()) > self.table.r_max:
            raise RectifyError(
                f"{what} r′ = {float(r.max()):.4g} cm lies beyond the distortion table "
                f"{self.table.source} (0 to {self.table.r_max:g} cm): keep points within it"
            )

    def undistort(self, x: Array, y: Array) -> tuple[Array, Array]:
        """The image point freed of the radial distortion: r′ → r′ − K·Δr′(r′) along its ray."""
        if self.table is None:
            return x, y
        r = np.hypot(x, y)
        self._check_table(r, "an image point at")
        ru = r - self.k * pchip_values(self.table.curve, r)
        s = np.divide(ru, r, out=np.ones_like(r), where=r > 0)
        return x * s, y * s

    def distort(self, xu: Array, yu: Array) -> tuple[Array, Array]:
        """The inverse of :meth:`undistort`: r′ with r′ − K·Δr′(r′) = r_u, by Newton's method
        from r′ = r_u (the table's slopes are far below 1: it converges in a few steps)."""
        if self.table is None:
            return xu, yu
        ru = np.hypot(xu, yu)
        r = ru.copy()
        curve = self.table.curve
        hi = self.table.r_max
        for _ in range(50):
            rc = np.clip(r, 0.0, hi)
            f = rc - self.k * pchip_values(curve, rc) - ru
            step = f / (1.0 - self.k * pchip_slopes(curve, rc))
            r = r - step
            if not np.any(np.abs(step) > 1e-15 * (1.0 + np.abs(r))):
                break
        self._check_table(r, "a ground point images at")
        s = np.divide(r, ru, out=np.ones_like(r), where=ru > 0)
        return xu * s, yu * s

    # -- eqs. (1)–(4) ----------------------------------------------------------------------------

    def below_horizon(self, y: Array) -> npt.NDArray[np.bool_]:
        """Whether undistorted image ordinates y′ see the ground in front of the camera."""
        return y < self.horizon * (1.0 - HORIZON_MARGIN)

    def to_ground(self, x: Array, y: Array, check: bool = True) -> tuple[Array, Array]:
        """Exact rectification of measured image points (cm about H′) to ground (cm from N):
        distortion removed (:meth:`undistort`), then eqs. (3)–(4). With ``check`` a point on or
        beyond the horizon is a :class:`RectifyError`; without, its ground point is NaN."""
        xu, yu = self.undistort(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        ok = self.below_horizon(yu)
        if check and not np.all(ok):
            i = int(np.argmin(ok))
            raise RectifyError(
                f"image point ({float(x[i]):.4g}, {float(y[i]):.4g}) cm lies on or beyond the horizon "
                f"y′ = c·cot ν = {self.horizon:.4g} cm: it does not see the ground"
            )
        c, h, nu = self.c, self.h, math.radians(self.nu)
        t = math.tan(nu)
        with np.errstate(divide="ignore", invalid="ignore"):
            gy = h * (c * t + yu) / (c - yu * t)  # eq. (3)
            gx = xu / c * (h * math.cos(nu) + gy * math.sin(nu))  # eq. (4)
        return np.where(ok, gx, np.nan), np.where(ok, gy, np.nan)

    def distort_lookup(self, xu: Array, yu: Array, nodes: int = 4097) -> tuple[Array, Array]:
        """:meth:`distort` for rasters: r′ of r_u interpolated linearly in a table of ``nodes``
        exact pairs (r′, r′ − K·Δr′(r′)) over the calibration's range, with no iteration. The
        inverse is smooth (its curvature is that of K·Δr′), so the interpolation's error is
        about h²/8·K·|Δr′″| ≈ 1e-8 cm for the shipped tables (a test bounds it against Newton's);
        beyond the table the point is NaN."""
        if self.table is None:
            return xu, yu
        rd = np.linspace(0.0, self.table.r_max, nodes)
        ru_nodes = rd - self.k * pchip_values(self.table.curve, rd)
        ru = np.hypot(xu, yu)
        r = np.interp(ru, ru_nodes, rd, right=np.nan)
        s = np.divide(r, ru, out=np.ones_like(r), where=ru > 0)
        return xu * s, yu * s

    def to_image(self, gx: Array, gy: Array, lookup: bool = False) -> tuple[Array, Array]:
        """Forward projection of ground points (cm from N) to measured image points (cm about
        H′): eqs. (1)–(2), then the distortion added (:meth:`distort`; with ``lookup``,
        :meth:`distort_lookup`, for rasters). A ground point behind the camera's vanishing plane
        (h + y tan ν ≤ 0), or imaged beyond the distortion table, gives NaN."""
        c, h, nu = self.c, self.h, math.radians(self.nu)
        t = math.tan(nu)
        gx, gy = np.asarray(gx, dtype=float), np.asarray(gy, dtype=float)
        den = h + gy * t
        ok = den > 0
        with np.errstate(divide="ignore", invalid="ignore"):
            y = np.where(ok, c * (gy - h * t) / den, np.nan)  # eq. (1)
            x = np.where(ok, c * gx / (h * math.cos(nu) + gy * math.sin(nu)), np.nan)  # eq. (2)
        if self.table is None:
            return x, y
        if lookup:
            return self.distort_lookup(x, y)
        good = ok & (np.hypot(x, y) <= self.table.r_max)
        xd, yd = np.full_like(x, np.nan), np.full_like(y, np.nan)
        xd[good], yd[good] = self.distort(x[good], y[good])
        return xd, yd


# --- the nets' cell transfer ------------------------------------------------------------------


def _cyclic(angles: Sequence[float]) -> Array:
    """Angles in [0, 360), as floats."""
    return np.mod(np.asarray(angles, dtype=float), 360.0)


@record
class Net:
    """A pair of projective nets: ``radii`` (image circles r′ about H′, cm, increasing),
    ``image_rays`` θ′ and ``map_rays`` θ (degrees, pairwise: ray j of the image maps to ray j of
    the map, both increasing), and for each circle its map ellipse: centre at ground y ``yM``,
    semi-axes ``a`` (along y) and ``b`` (along x), ground cm; ``yH`` the ground y of H.

    Build one with :func:`net_of` (analytic ellipses, eq. (5) rays).
    """

    radii: Array
    image_rays: Array
    map_rays: Array
    yM: Array
    a: Array
    b: Array
    yH: float

    # -- helpers ----------------------------------------------------------------------------------

    def _knots(self) -> tuple[Array, Array, Array, Array]:
        """radii, yM, a, b with H′ (radius 0, the ellipse shrunk to H) prepended."""
        return (
            np.concatenate(([0.0], self.radii)),
            np.concatenate(([self.yH], self.yM)),
            np.concatenate(([0.0], self.a)),
            np.concatenate(([0.0], self.b)),
        )

    @staticmethod
    def _across(rays: Array, other: Array, theta: Array) -> tuple[Array, npt.NDArray[np.bool_]]:
        """The angle fraction carried over: for each θ (degrees, [0, 360)) of the pencil ``rays``,
        its cell's fraction (θ − θⱼ)/(θⱼ₊₁ − θⱼ) laid off between the paired rays of ``other``;
        and whether the cell is narrower than 180°. Both pencils are extended by a turn at each
        end, so that the cell of any θ is found by one search, with no wrapping."""
        ext = np.concatenate(([rays[-1] - 360.0], rays, [rays[0] + 360.0]))
        paired = np.concatenate(([other[-1] - 360.0], other, [other[0] + 360.0]))
        k = np.searchsorted(ext, theta, side="right") - 1
        start, width = ext[k], ext[k + 1] - ext[k]
        p0 = paired[k]
        return p0 + (theta - start) / width * (paired[k + 1] - p0), width < 180.0

    def _ellipse_distance(self, i: Index, ux: Array, uy: Array) -> Array:
        """Distance from H along the unit direction (ux, uy) (ground x, y) to the ellipse of knot i
        (0 for knot 0, H itself): the positive root of the ray–ellipse quadratic
        A t² + B t + C = 0, C < 0 (H inside every ellipse), taken without cancellation as the
        larger of q/A and C/q, q = −(B + sign(B)·√(B² − 4AC))/2."""
        _, yM, a, b = self._knots()
        first = a == 0  # knot 0: a unit circle about H stands in, its distance multiplied by 0
        ia2 = 1.0 / np.where(first, 1.0, a) ** 2
        ib2 = 1.0 / np.where(first, 1.0, b) ** 2
        e = np.where(first, 0.0, self.yH - yM)
        A = ux * ux * ib2[i] + uy * uy * ia2[i]
        ei = e[i]
        B = 2.0 * ei * uy * ia2[i]
        C = ei * ei * ia2[i] - 1.0
        q = -0.5 * (B + np.copysign(np.sqrt(B * B - 4.0 * A * C), B))
        t = np.maximum(q / A, C / q)
        return t * (i > 0)

    # -- image → map --------------------------------------------------------------------------------

    def to_ground(self, x: Array, y: Array) -> tuple[Array, Array]:
        """The net transfer of image points (cm about H′, as measured) to ground cm; a point
        outside the outermost circle, or in a cell wider than 180°, is a :class:`RectifyError`."""
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        gx, gy, ok = self.transfer(x, y)
        if not np.all(ok):
            i = int(np.argmin(ok))
            raise RectifyError(
                f"image point ({float(x[i]):.4g}, {float(y[i]):.4g}) cm lies outside the nets "
                f"(circles up to r′ = {float(self.radii[-1]):g} cm, rays {self._ray_text()}): "
                "give points inside the outermost circle, or add circles (--param radii=…)"
            )
        return gx, gy

    def _ray_text(self) -> str:
        return f"{len(self.image_rays)} rays θ′ from {float(self.image_rays[0]):g}°"

    def transfer(self, x: Array, y: Array) -> tuple[Array, Array, npt.NDArray[np.bool_]]:
        """The transfer of :meth:`to_ground` without the check: (ground x, y, inside the nets)."""
        r = np.hypot(x, y)
        tp = np.mod(np.degrees(np.arctan2(x, y)), 360.0)
        theta_deg, narrow = self._across(self.image_rays, self.map_rays, tp)
        theta = np.radians(theta_deg)
        knots_r = self._knots()[0]
        i: Index = np.clip(np.searchsorted(knots_r, r, side="right") - 1, 0, len(knots_r) - 2).astype(np.intp)
        f_r = (r - knots_r[i]) / (knots_r[i + 1] - knots_r[i])
        ux, uy = np.sin(theta), np.cos(theta)
        d0 = self._ellipse_distance(i, ux, uy)
        d1 = self._ellipse_distance(i + 1, ux, uy)
        dd = d0 + f_r * (d1 - d0)
        ok = (r <= knots_r[-1] * (1 + 1e-12)) & narrow  # on the outermost circle: inside
        return dd * ux, self.yH + dd * uy, ok

    # -- map → image --------------------------------------------------------------------------------

    def to_image(self, gx: Array, gy: Array) -> tuple[Array, Array, npt.NDArray[np.bool_]]:
        """The same cell transfer from the map to the image (the exact inverse of :meth:`transfer`):
        the map cell between two map rays and two ellipses, its fractions laid off between the
        image rays and circles. Returns (x′, y′, inside the nets); outside, x′ and y′ are NaN."""
        gx, gy = np.asarray(gx, dtype=float), np.asarray(gy, dtype=float)
        ey = gy - self.yH
        d = np.hypot(gx, ey)
        th = np.mod(np.degrees(np.arctan2(gx, ey)), 360.0)
        tp_deg, narrow = self._across(self.map_rays, self.image_rays, th)
        tp = np.radians(tp_deg)
        safe = np.where(d > 0, d, 1.0)
        ux, uy = np.where(d > 0, gx / safe, 0.0), np.where(d > 0, ey / safe, 1.0)
        knots_r = self._knots()[0]
        n = len(knots_r)
        # the cell: the ellipses are nested about H, so the number of them holding the point
        # names its inner knot (all n − 1 of them: the cell about H; none: outside the nets)
        # (in single precision: the transfer is continuous across a cell's boundary, so a point a
        # rounding off it gives the same result from the cell next door)
        held = np.zeros(d.shape, dtype=np.intp)
        gx2 = (gx * gx).astype(np.float32)
        gy32 = gy.astype(np.float32)
        for yM, a, b in zip(self.yM.tolist(), self.a.tolist(), self.b.tolist(), strict=True):
            q = gy32 - np.float32(yM)
            q *= q
            q *= np.float32(1.0 / (a * a))
            q += gx2 * np.float32(1.0 / (b * b))
            held += q <= np.float32(1.0 + 1e-6)
        inside = held > 0
        lo = np.minimum((n - 1) - held, n - 2).astype(np.intp)
        hi = lo + 1
        d0 = self._ellipse_distance(lo, ux, uy)
        d1 = self._ellipse_distance(hi, ux, uy)
        f_r = (d - d0) / (d1 - d0)
        r = knots_r[lo] + f_r * (knots_r[hi] - knots_r[lo])
        ok = inside & narrow
        x, y = r * np.sin(tp), r * np.cos(tp)
        return np.where(ok, x, np.nan), np.where(ok, y, np.nan), ok


def ellipse_radii(camera: Camera, radii: Sequence[float], corrected: bool) -> list[float]:
    """The radius each map ellipse is built for: rᵢ − K·Δr′(rᵢ) corrected (§IV), else rᵢ."""
    if not corrected or camera.table is None:
        return [float(r) for r in radii]
    for r in radii:
        if r > camera.table.r_max:
            raise RectifyError(
                f"circle r′ = {r:g} cm lies beyond the distortion table {camera.table.source} "
                f"(0 to {camera.table.r_max:g} cm): choose radii within it"
            )
    return [float(r) - camera.k * camera.table.curve(float(r)) for r in radii]


def net_of(
    camera: Camera, radii: Sequence[float], image_rays: Sequence[float], corrected: bool = True
) -> Net:
    """The nets for ``radii`` (cm) and the image rays θ′ (degrees), their map rays by eq. (5) and
    the ellipses by steps i)–v) (:func:`.analytic.axes_ground`), of rᵢ − K·Δr′(rᵢ) when
    ``corrected`` (and a table is given), else of rᵢ. Radii whose map is not an ellipse (r′ ≥
    c·cot ν) end the net: the cells beyond them lie partly beyond the horizon."""
    rs = sorted({float(r) for r in radii})
    nu = math.radians(camera.nu)
    eff = ellipse_radii(camera, rs, corrected)
    keep: list[tuple[float, float]] = []
    for r, e in zip(rs, eff, strict=True):
        if am.conic_type(camera.c, nu, e) != "ellipse":
            break
        keep.append((r, e))
    if not keep:
        raise RectifyError(
            f"no circle of the net maps to an ellipse (r′ < c·cot ν = {camera.horizon:.4g} cm): add smaller radii"
        )
    axes = [am.axes_ground(camera.c, camera.h, nu, e) for _, e in keep]
    tps = np.unique(_cyclic(image_rays))
    if len(tps) < 3:
        raise RectifyError(f"the nets need at least 3 distinct rays (got {len(tps)})")
    thetas = np.array([_map_angle(float(t), nu) for t in tps])
    return Net(
        radii=np.array([r for r, _ in keep]),
        image_rays=tps,
        map_rays=thetas,
        yM=np.array([float(e.yM) for e in axes]),  # type: ignore[arg-type]
        a=np.array([float(e.a) for e in axes]),  # type: ignore[arg-type]
        b=np.array([float(e.b) for e in axes]),  # type: ignore[arg-type]
        yH=camera.h * math.tan(nu),
    )


def _map_angle(theta_image: float, nu: float) -> float:
    """θ in [0, 360) of the map ray of the image ray θ′ (eq. 5 inverted: tan θ = cos ν tan θ′)."""
    t = math.radians(theta_image)
    return math.degrees(math.atan2(math.sin(t), math.cos(t) / math.cos(nu))) % 360.0


def map_angles_of(image_rays: Sequence[float], nu: float) -> list[float]:
    """θ (degrees) of the map ray of each image ray θ′ (eq. 5), ν in degrees."""
    return [_map_angle(float(t), math.radians(nu)) for t in image_rays]


def image_angles_of(map_rays: Sequence[float], nu: float) -> list[float]:
    """θ′ (degrees, in [0, 360)) of the image ray of each map ray θ (eq. 5), ν in degrees."""
    return [
        math.degrees(am.eq5_image_angle(math.radians(float(t)), math.radians(nu))) % 360.0 for t in map_rays
    ]


# --- the construction abdel-messih-transfer: its analytic solution -------------------------------


def solve_transfer(values: Mapping[str, Any]) -> dict[str, Any]:
    """The net transfer of ``point`` (image cm) by :class:`Net` (analytic ellipses, eq. 5 rays):
    ``x_map``, ``y_map`` (map cm), ``x_m``, ``y_m`` (ground m); and the exact ``x_exact_m``,
    ``y_exact_m`` for comparison."""
    c, h, nu, n = (float(values[k]) for k in ("c", "h", "nu", "n"))
    name = values.get("distortion")
    cam = Camera(c, h, nu, None if name is None else dist.load(name), float(values.get("exaggerate", 1.0)))
    net = net_of(cam, values["radii"], values["image_rays"], bool(values.get("corrected", True)))
    x, y = (np.array([float(v)]) for v in values["point"])
    gx, gy = net.to_ground(x, y)
    ex, ey = cam.to_ground(x, y)
    to_map = n * c / h
    return {
        "x_map": float(gx[0]) * to_map,
        "y_map": float(gy[0]) * to_map,
        "x_m": float(gx[0]) / 100.0,
        "y_m": float(gy[0]) / 100.0,
        "x_exact_m": float(ex[0]) / 100.0,
        "y_exact_m": float(ey[0]) / 100.0,
    }
