"""Abdel-Messih, "Projective nets corrected for radial distortion …": the analytic solution.

Frame (the paper's Fig. 1, §II): the nadir N is the origin of the ground coordinates, the z axis
is the vertical through the centre of projection O = (0, 0, h), the camera axis lies in the
vertical z–y plane at nadir distance (tilt) ν, so it runs from O in the direction
(0, sin ν, −cos ν) and meets the ground at H = (0, h tan ν, 0). The picture plane is normal to
the axis at distance c from O on the terrain side (a positive), with the principal point
H′ = O + c·(0, sin ν, −cos ν); its y′ axis is the image of the ground y axis, (0, cos ν, sin ν),
and its x′ axis is parallel to the ground x axis. With these, the paper's eqs. (1)–(5) hold with
the signs printed.

Units (§III): lengths in cm; the image is at scale 1:1, the map at scale n·c/h = 1 : h/(n c), so
map coordinates are ground coordinates times n c / h ("map cm"). The steps i)–v) that construct
the axes of the ellipse k (the map of a circle k′ of radius r′ about H′) exist in two forms: with
h (:func:`axes_ground`, ground cm) and free of h (:func:`axes_map`, map cm).

The closed forms use ``math`` only; the brute-force check (:func:`project_circle_to_map`,
:func:`fit_conic`) imports numpy when called, so that ``monge solve`` starts fast.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Literal

from constructions.abdel_messih.params import map_scale_denominator as map_scale_denominator
from drafting.core.record import record

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

Conic = Literal["ellipse", "parabola", "hyperbola"]

# Relative tolerance of the parabola case c − r′ tan ν = 0 (rounding of cot ν, of user input).
PARABOLA_TOL = 1e-9


# --- §II, equations of representation -----------------------------------------------------------


def eq1_image_y(y: float, c: float, h: float, nu: float) -> float:
    """Eq. (1): y′ = c (y − h tan ν) / (h + y tan ν), the image ordinate of a ground point."""
    t = math.tan(nu)
    return c * (y - h * t) / (h + y * t)


def eq2_image_x(x: float, y: float, c: float, h: float, nu: float) -> float:
    """Eq. (2): x′ = c x / (h cos ν + y sin ν)."""
    return c * x / (h * math.cos(nu) + y * math.sin(nu))


def eq3_ground_y(y_image: float, c: float, h: float, nu: float) -> float:
    """Eq. (3): y = h (c tan ν + y′) / (c − y′ tan ν), the inverse of eq. (1)."""
    t = math.tan(nu)
    return h * (c * t + y_image) / (c - y_image * t)


def eq4_ground_x(x_image: float, y: float, c: float, h: float, nu: float) -> float:
    """Eq. (4): x = (x′ / c)(h cos ν + y sin ν), with y from eq. (3)."""
    return x_image / c * (h * math.cos(nu) + y * math.sin(nu))


def eq5_image_angle(theta: float, nu: float) -> float:
    """Eq. (5): tan θ′ = sec ν tan θ, θ at H from the map's y axis, θ′ at H′ from the y′ axis.

    Radians. The quadrant follows the ray: x′ has the sign of x − 0 and y′ that of y − y_H, so
    θ′ = atan2(sin θ, cos θ cos ν), shifted by whole turns to stay within 90° of θ (the map is
    monotonic and fixes multiples of 90°).
    """
    tp = math.atan2(math.sin(theta), math.cos(theta) * math.cos(nu))
    return tp + 2 * math.pi * round((theta - tp) / (2 * math.pi))


# --- §III, steps i)-v): the axes of the ellipse k ------------------------------------------------


def conic_type(c: float, nu: float, r: float, rel_tol: float = PARABOLA_TOL) -> Conic:
    """The kind of conic the circle k′ of radius r′ maps to.

    The cone from O over k′ meets the ground in an ellipse while every generator points
    downwards, i.e. c − r′ tan ν > 0 (r′ < c cot ν); at equality the generator through A2′ is
    horizontal (a parabola), beyond it two generators are (a hyperbola).
    """
    d = c - r * math.tan(nu)
    if abs(d) <= rel_tol * c:
        return "parabola"
    return "ellipse" if d > 0 else "hyperbola"


@record
class EllipseAxes:
    """The results of steps i)–v) for a circle k′ of radius ``r`` (cm).

    ``yA1``, ``yA2``, ``yM``, ``xB``: ground (h form) or map (n form) ordinates of A1, A2, the
    centre M and the minor-axis end B; ``yM_image``, ``xB_image``: y′ of M′ and x′ of B′ in the
    image. ``a`` is the semi-axis along y, ``b`` the one along x (= xB). For a parabola or a
    hyperbola only A1 (the vertex of the branch that is a picture of k′) exists; the rest is None.
    """

    r: float
    conic: Conic
    yA1: float
    yA2: float | None = None
    yM: float | None = None
    yM_image: float | None = None
    xB_image: float | None = None
    xB: float | None = None
    a: float | None = None
    b: float | None = None


def axes_ground(c: float, h: float, nu: float, r: float) -> EllipseAxes:
    """Steps i)–v) with h (§III, first form); ground lengths in cm, ν in radians.

    i) y_A1 = h (c tan ν − r′)/(c + r′ tan ν), y_A2 = h (c tan ν + r′)/(c − r′ tan ν);
    ii) y_M = (y_A1 + y_A2)/2; iii) y′_M′ = c (y_M − h tan ν)/(h + y_M tan ν);
    iv) x′_B′ = √(r′² − y′_M′²); v) x_B = x′_B′ (h cos ν + y_M sin ν)/c.
    """
    t = math.tan(nu)
    kind = conic_type(c, nu, r)
    yA1 = h * (c * t - r) / (c + r * t)
    if kind != "ellipse":
        return EllipseAxes(r, kind, yA1)
    yA2 = h * (c * t + r) / (c - r * t)
    yM = (yA1 + yA2) / 2
    yMi = c * (yM - h * t) / (h + yM * t)
    xBi = math.sqrt(r * r - yMi * yMi)
    xB = xBi * (h * math.cos(nu) + yM * math.sin(nu)) / c
    return EllipseAxes(r, kind, yA1, yA2, yM, yMi, xBi, xB, (yA2 - yA1) / 2, xB)


def axes_map(c: float, nu: float, n: float, r: float) -> EllipseAxes:
    """Steps i)–v) in the map-scale form (§III, free of h); map lengths in cm, ν in radians.

    i) y_A1 = n c (c tan ν − r′)/(c + r′ tan ν), y_A2 = n c (c tan ν + r′)/(c − r′ tan ν);
    ii) y_M = (y_A1 + y_A2)/2; iii) y′_M′ = c (y_M − n c tan ν)/(n c + y_M tan ν);
    iv) x′_B′ = √(r′² − y′_M′²); v) x_B = x′_B′ (n cos ν + y_M sin ν / c).
    """
    t = math.tan(nu)
    kind = conic_type(c, nu, r)
    nc = n * c
    yA1 = nc * (c * t - r) / (c + r * t)
    if kind != "ellipse":
        return EllipseAxes(r, kind, yA1)
    yA2 = nc * (c * t + r) / (c - r * t)
    yM = (yA1 + yA2) / 2
    yMi = c * (yM - nc * t) / (nc + yM * t)
    xBi = math.sqrt(r * r - yMi * yMi)
    xB = xBi * (n * math.cos(nu) + yM * math.sin(nu) / c)
    return EllipseAxes(r, kind, yA1, yA2, yM, yMi, xBi, xB, (yA2 - yA1) / 2, xB)


# --- vector geometry, independent of the equations ---------------------------------------------

Vec3 = tuple[float, float, float]


@record
class PictureFrame:
    """O, the principal point H′, the unit camera axis and the image axes x̂′, ŷ′ (3D, ground cm)."""

    O: Vec3
    H_image: Vec3
    axis: Vec3
    x_image: Vec3
    y_image: Vec3

    @staticmethod
    def of(c: float, h: float, nu: float) -> PictureFrame:
        axis = (0.0, math.sin(nu), -math.cos(nu))
        return PictureFrame(
            O=(0.0, 0.0, h),
            H_image=(0.0, c * axis[1], h + c * axis[2]),
            axis=axis,
            x_image=(1.0, 0.0, 0.0),
            y_image=(0.0, math.cos(nu), math.sin(nu)),
        )


def _dot(p: Sequence[float], q: Sequence[float]) -> float:
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def image_of_ground_point(c: float, h: float, nu: float, x: float, y: float) -> tuple[float, float]:
    """(x′, y′) of the ground point (x, y, 0): the ray O P cut by the picture plane.

    Raises ValueError for a point on or behind the camera's vanishing plane (no central image).
    """
    f = PictureFrame.of(c, h, nu)
    d = (x - f.O[0], y - f.O[1], -f.O[2])
    depth = _dot(d, f.axis)
    if depth <= 0:
        raise ValueError(f"ground point ({x:g}, {y:g}) is not in front of the camera")
    s = c / depth
    q = (f.O[0] + s * d[0] - f.H_image[0], f.O[1] + s * d[1] - f.H_image[1], f.O[2] + s * d[2] - f.H_image[2])
    return _dot(q, f.x_image), _dot(q, f.y_image)


def project_circle_to_map(
    c: float, h: float, nu: float, n: float, r: float, samples: int = 3600, min_depth: float = 0.0
) -> npt.NDArray[np.float64]:
    """Brute force: ``samples`` points of the circle k′ (radius r′ about H′ in the tilted picture
    plane) projected through O onto the ground z = 0, in map cm (scale n c / h).

    Returns an array of shape (m, 2) of map (x, y); for a parabola or hyperbola only the points
    whose ray from O actually descends to the ground by more than ``min_depth`` (in units of
    h per unit ray length) are kept, m < samples.
    """
    import numpy as np

    f = PictureFrame.of(c, h, nu)
    t = np.arange(samples) * (2 * np.pi / samples)
    O = np.array(f.O)
    pts = (
        np.array(f.H_image)[None, :]
        + r * np.cos(t)[:, None] * np.array(f.x_image)[None, :]
        + r * np.sin(t)[:, None] * np.array(f.y_image)[None, :]
    )
    ray = pts - O[None, :]
    down = -ray[:, 2]  # the ray's descent per unit parameter: > 0 when it reaches the ground
    keep = down > min_depth * np.linalg.norm(ray, axis=1)
    s = h / down[keep]
    ground = O[None, :2] + s[:, None] * ray[keep, :2]
    return ground * (n * c / h)


@record
class FittedConic:
    """A conic A x² + B xy + C y² + D x + E y + F = 0 fitted to points, and its centre and axes.

    ``kind`` from the discriminant B² − 4AC (relative to A² + B² + C², with ``tol``). For an
    ellipse, ``semi_axis_y`` is the semi-axis nearest to the y direction and ``semi_axis_x`` the
    other; ``angle_deg`` the angle of the first from the y axis. For other kinds those are None.
    """

    coefficients: tuple[float, float, float, float, float, float]
    kind: Conic
    discriminant: float
    centre: tuple[float, float] | None
    semi_axis_y: float | None
    semi_axis_x: float | None
    angle_deg: float | None


def fit_conic(points: npt.NDArray[np.float64], tol: float = 1e-9) -> FittedConic:
    """Least-squares conic through ``points`` (shape (m, 2), m ≥ 5): the right singular vector
    of the design matrix [x², xy, y², x, y, 1] with the smallest singular value.

    The points are first centred and scaled to unit spread, which keeps the design matrix well
    conditioned; centre and semi-axes are scaled back afterwards.
    """
    import numpy as np

    pts = np.asarray(points, dtype=float)
    mean = pts.mean(axis=0)
    scale = float(np.abs(pts - mean).max()) or 1.0
    u = (pts - mean) / scale
    x, y = u[:, 0], u[:, 1]
    design = np.column_stack([x * x, x * y, y * y, x, y, np.ones_like(x)])
    _, _, vt = np.linalg.svd(design, full_matrices=False)
    A, B, C, D, E, F = (float(v) for v in vt[-1])
    disc = (B * B - 4 * A * C) / (A * A + B * B + C * C)
    # Coefficients back in map units: substitute u = (p − mean)/scale.
    mx, my = float(mean[0]), float(mean[1])
    s = scale
    coeff = (
        A / s**2,
        B / s**2,
        C / s**2,
        (-2 * A * mx - B * my) / s**2 + D / s,
        (-2 * C * my - B * mx) / s**2 + E / s,
        (A * mx * mx + B * mx * my + C * my * my) / s**2 - (D * mx + E * my) / s + F,
    )
    if abs(disc) <= tol:
        return FittedConic(coeff, "parabola", disc, None, None, None, None)
    if disc > 0:
        return FittedConic(coeff, "hyperbola", disc, None, None, None, None)
    M = np.array([[A, B / 2], [B / 2, C]])
    cx, cy = np.linalg.solve(2 * M, [-D, -E])
    Fc = F + (D * cx + E * cy) / 2
    lam, vec = np.linalg.eigh(M)
    semi = np.sqrt(-Fc / lam) * scale
    iy = int(np.argmax(np.abs(vec[1, :])))  # the eigenvector closest to the y direction
    ix = 1 - iy
    angle = math.degrees(math.atan2(float(vec[0, iy]), float(vec[1, iy])))
    angle = (angle + 90) % 180 - 90
    return FittedConic(
        coeff,
        "ellipse",
        disc,
        (mx + scale * float(cx), my + scale * float(cy)),
        float(semi[iy]),
        float(semi[ix]),
        angle,
    )
