"""Hashish & Shebl (1989): the equations as printed, where they are wrong.

Each ``printed_eqNN_...`` is the paper's form as the seed text reads it, beside the corrected
``eqNN_...`` of :mod:`constructions.hashish_shebl.analytic`; ``ERRATA.md`` gives each entry's
evidence, and ``tests/test_hs_analytic.py`` shows each printed form failing on the worked example
where the corrected one holds. Conventions (angles in radians, the frame, the signs resolved) as
in :mod:`.analytic`. Nothing here is used to solve or draw.
"""

from __future__ import annotations

import math

from constructions.hashish_shebl.analytic import axis_x_ratio, eq15_H, eq24_E, eq24_P1
from drafting.core.vec3 import Vec2, Vec3


def printed_eq4_gamma(a: float, b: float) -> float:
    """Eq. (4) as printed: γ = cos⁻¹[a / √((1 + b²)(1 + a²))]. Wrong unless a² = 1."""
    return math.acos(a / math.sqrt((1 + b * b) * (1 + a * a)))


def printed_eq6_VNa_squared(nu: float, phi: float, Z0: float, k: float, b: float, gamma: float) -> float:
    """Eq. (6) as printed, with cos γ in the middle term where cos ν belongs."""
    return k * k / (b * b) - 2 * k * Z0 * math.cos(phi) / (b * math.cos(gamma)) + Z0 * Z0 * math.tan(nu) ** 2


def printed_eq21_x1(nu: float, phi: float, P: Vec3, Z0: float, c: float) -> float:
    """Eq. (21) as the text reads: the root is √(sin ν − cos φ), without the squares."""
    H = eq15_H(nu, phi, P, Z0)
    return c * (P[0] * math.cos(phi) - P[1] * math.sqrt(math.sin(nu) - math.cos(phi))) / (math.sin(nu) * H)


def printed_eq22_xy(nu: float, phi: float, P: Vec3, Z0: float, c: float, theta: float) -> Vec2:
    """Eq. (22) as printed in its first line: cos θ where cos φ belongs (X_P csc ν cos θ).

    Signs as in :func:`eq22_xy`, so that only that misprint differs; y is printed with cos φ.
    """
    H = eq15_H(nu, phi, P, Z0)
    s = axis_x_ratio(nu, phi)
    csc = 1 / math.sin(nu)
    w = 1 / math.tan(nu) - (Z0 - P[2]) * csc / H
    qx = P[0] * csc * math.cos(theta) - P[1] * csc * s
    qy = P[0] * csc * math.cos(phi) - P[1] * csc * s
    return (
        (c * math.cos(theta) / H) * qx - c * math.sin(theta) * w,
        -c * math.cos(theta) * w - (c * math.sin(theta) / H) * qy,
    )


def printed_eq24_E(nu: float, phi: float, P: Vec3, Z0: float) -> float:
    """Eq. (24) as the text reads: (Z0 − Z_P) cos φ inside the bracket, where cos ν belongs."""
    Hp = P[0] * axis_x_ratio(nu, phi) + P[1] * math.cos(phi) + (Z0 - P[2]) * math.cos(phi)
    return math.sqrt(P[0] ** 2 + P[1] ** 2 + (Z0 - P[2]) ** 2 - Hp * Hp)


def printed_eq24_P1(nu: float, phi: float, P: Vec3, Z0: float, r: float) -> Vec3:
    """Eq. (24) as the text reads: X_P1 = +r X_P / E, … — the rejected root, with Z_P1 < Z0."""
    return eq24_P1(nu, phi, P, Z0, r, root="rejected")


def printed_eq26_y1(nu: float, phi: float, P: Vec3, Z0: float, r: float) -> float:
    """Eq. (26) as printed: X_P (sin²ν − cos²φ) without the root, and tan φ in the last term."""
    bracket = (
        P[1] * math.cos(phi)
        + P[0] * (math.sin(nu) ** 2 - math.cos(phi) ** 2)
        - (Z0 - P[2]) * math.sin(nu) * math.tan(phi)
    )
    return r / math.tan(nu) * bracket / eq24_E(nu, phi, P, Z0)


def printed_eq27_theta(x: float, y: float, x1: float, y1: float) -> float:
    """Eq. (27) as printed: sin⁻¹[(x y1 − y x1)/r²], always in [−90°, 90°]."""
    return math.asin((x * y1 - y * x1) / (x * x + y * y))
