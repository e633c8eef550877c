"""Conics in space and the closed forms for their images: tangents and crossings on the sheet.

An :class:`Ellipse3` (a circle in general) maps under a parallel projection to the ellipse with
the images of its conjugate semi-diameters. The functions here work on those images: the
tangents from a point, the tangents parallel to a direction, a segment's crossings with an
ellipse and with another segment, all in closed form.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from drafting.core.errors import GeometryError
from drafting.core.geometry import Ellipse
from drafting.core.record import record
from drafting.core.vec3 import Vec2, Vec3, add, cross, dot, mul, norm, perpendicular, sub, unit, vec3

if TYPE_CHECKING:
    from drafting.pictorial.projection import Pictorial


@record
class Ellipse3:
    """A planar ellipse in space, ``center + cos t·u + sin t·v``; a circle when u ⊥ v, |u| = |v|.

    Under a parallel projection it maps to the ellipse with the conjugate semi-diameters
    image(u), image(v) (:meth:`projected`).
    """

    center: Vec3
    u: Vec3
    v: Vec3

    @staticmethod
    def circle(
        center: Sequence[float], normal: Sequence[float], radius: float, first: Sequence[float] | None = None
    ) -> Ellipse3:
        """The circle about ``center`` of ``radius`` in the plane normal to ``normal``; t = 0 lies
        towards ``first`` (projected into the plane), else a horizontal direction if there is one."""
        if not radius > 0:
            raise GeometryError(f"a circle needs a radius > 0, got {radius!r}")
        n = unit(normal)
        if first is not None:
            f = sub(first, mul(dot(first, n), n))
            e1 = unit(f) if norm(f) > 1e-12 else perpendicular(n)
        else:
            e1 = perpendicular(n)
        e2 = cross(n, e1)
        return Ellipse3(vec3(center), mul(radius, e1), mul(radius, e2))

    @property
    def normal(self) -> Vec3:
        return unit(cross(self.u, self.v))

    def at(self, t: float) -> Vec3:
        c, s = math.cos(t), math.sin(t)
        return add(self.center, add(mul(c, self.u), mul(s, self.v)))

    def projected(self, proj: Pictorial) -> Ellipse:
        """Its image: :class:`~drafting.core.geometry.Ellipse` by conjugate semi-diameters.

        Raises :class:`~drafting.core.errors.GeometryError` when its plane is seen edge-on.
        """
        return Ellipse(proj.project(self.center), proj.image(self.u), proj.image(self.v))


def _affine(e: Ellipse, p: Vec2) -> Vec2:
    """(α, β) with p − centre = α u + β v: the ellipse's affine frame, where it is the unit circle."""
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    px, py = p[0] - e.center.x, p[1] - e.center.y
    return ((px * vy - py * vx) / det, (ux * py - uy * px) / det)


def tangent_params(e: Ellipse, p: Vec2) -> tuple[float, float] | None:
    """Parameters t of the two points of ellipse ``e`` whose tangents pass through ``p``, or None
    when p is not outside it. In the affine frame the ellipse is the unit circle and the tangent
    points from (α, β) lie at φ ± arccos(1/ρ), φ = atan2(β, α), ρ = |(α, β)|."""
    a, b = _affine(e, p)
    rho = math.hypot(a, b)
    if rho <= 1.0 + 1e-12:
        return None
    phi = math.atan2(b, a)
    d = math.acos(1.0 / rho)
    return (phi + d, phi - d)


def parallel_tangent_params(e: Ellipse, w: Vec2) -> tuple[float, float] | None:
    """Parameters t of the two points of ``e`` whose tangent is parallel to the vector ``w``."""
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    a, b = (w[0] * vy - w[1] * vx) / det, (ux * w[1] - uy * w[0]) / det
    if math.hypot(a, b) <= 1e-15:
        return None
    t = math.atan2(-a, b)
    return (t, t + math.pi)


def segment_ellipse_params(a2: Vec2, b2: Vec2, e: Ellipse) -> list[float]:
    """Parameters t in [0, 1] where the segment a2 → b2 crosses the ellipse ``e`` (closed form)."""
    p, q = _affine(e, a2), _affine(e, b2)
    dx, dy = q[0] - p[0], q[1] - p[1]
    A = dx * dx + dy * dy
    if A == 0:
        return []
    B = 2 * (p[0] * dx + p[1] * dy)
    Cc = p[0] * p[0] + p[1] * p[1] - 1.0
    disc = B * B - 4 * A * Cc
    if disc < 0:
        return []
    r = math.sqrt(disc)
    return [t for t in ((-B - r) / (2 * A), (-B + r) / (2 * A)) if 0.0 <= t <= 1.0]


def segment_segment_param(a2: Vec2, b2: Vec2, c2: Vec2, d2: Vec2) -> float | None:
    """The parameter t on a2 → b2 where it crosses the segment c2–d2, or None (parallel: None)."""
    rx, ry = b2[0] - a2[0], b2[1] - a2[1]
    sx, sy = d2[0] - c2[0], d2[1] - c2[1]
    den = rx * sy - ry * sx
    if abs(den) <= 1e-15 * (abs(rx) + abs(ry)) * (abs(sx) + abs(sy)):
        return None
    qx, qy = c2[0] - a2[0], c2[1] - a2[1]
    t = (qx * sy - qy * sx) / den
    u = (qx * ry - qy * rx) / den
    if -1e-12 <= t <= 1 + 1e-12 and -1e-12 <= u <= 1 + 1e-12:
        return min(1.0, max(0.0, t))
    return None
