"""3D vectors as plain tuples: small, exact helpers for model-space geometry.

A vector is a ``tuple[float, float, float]`` (:data:`Vec3`); every helper accepts any sequence of
three numbers and returns a new tuple. Pure Python, no numpy: cheap for the few-vector
arithmetic of a pictorial figure, and the results do not depend on numpy's summation order.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core.errors import GeometryError

Vec3 = tuple[float, float, float]
Vec2 = tuple[float, float]

__all__ = [
    "Vec2",
    "Vec3",
    "add",
    "cross",
    "dot",
    "lerp",
    "mul",
    "norm",
    "perpendicular",
    "sub",
    "unit",
    "vec3",
]


def vec3(p: Sequence[float]) -> Vec3:
    """``p`` as a tuple of three floats."""
    return (float(p[0]), float(p[1]), float(p[2]))


def add(p: Sequence[float], q: Sequence[float]) -> Vec3:
    """p + q."""
    return (p[0] + q[0], p[1] + q[1], p[2] + q[2])


def sub(p: Sequence[float], q: Sequence[float]) -> Vec3:
    """p − q."""
    return (p[0] - q[0], p[1] - q[1], p[2] - q[2])


def mul(k: float, p: Sequence[float]) -> Vec3:
    """The scalar multiple k·p."""
    return (k * p[0], k * p[1], k * p[2])


def dot(p: Sequence[float], q: Sequence[float]) -> float:
    """The scalar product p·q."""
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def cross(p: Sequence[float], q: Sequence[float]) -> Vec3:
    """The vector product p × q."""
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def norm(p: Sequence[float]) -> float:
    """The Euclidean length |p|."""
    return math.sqrt(dot(p, p))


def unit(p: Sequence[float]) -> Vec3:
    """p / |p|; raises :class:`~drafting.core.errors.GeometryError` for the zero vector."""
    n = norm(p)
    if n == 0:
        raise GeometryError("a direction needs a non-zero vector, got (0, 0, 0)")
    return (p[0] / n, p[1] / n, p[2] / n)


def lerp(p: Sequence[float], q: Sequence[float], t: float) -> Vec3:
    """The point p + t (q − p); exactly p at t = 0 and exactly q at t = 1."""
    if t == 1.0:
        return vec3(q)
    return (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]))


def perpendicular(n: Sequence[float]) -> Vec3:
    """A unit vector perpendicular to ``n``, chosen deterministically (horizontal when possible)."""
    n = unit(n)
    e = cross((0.0, 0.0, 1.0), n)
    if norm(e) < 1e-9:
        e = cross((1.0, 0.0, 0.0), n)
    return unit(e)
