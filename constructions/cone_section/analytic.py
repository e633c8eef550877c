"""The exact plane section of a right circular cone with a vertical axis, with numpy vectors.

The cone: apex S, base circle of radius r on Z = 0, semi-vertex angle β with tan β = r / Z_S;
its generators make the angle φ = atan(Z_S / r) with the horizontal plane. The plane α (normal n,
through M) makes the angle α with it; α < φ: an ellipse, α = φ: a parabola, α > φ: a hyperbola.

The section is symmetric about the plane through the axis ⊥ h_α; its axis is the line of α in that
plane, Q + t·g (Q on the cone's axis, g of steepest slope, e along h_α). A point Q + t·g + w·e of α
lies on the cone when w² + A t² + B t + C = 0 with
A = |g_xy|² − tan²β g_z², B = −2 tan²β g_z (Z_Q − Z_S), C = −tan²β (Z_Q − Z_S)²: the vertices are the
roots t of A t² + B t + C, the centre is at t₀ = −B / 2A, a = |t₁ − t₂| / 2 and b = a √|A| (ellipse
and hyperbola); for a parabola (A = 0) the vertex is t = −C / B and w² = |B| (t − t_v): p = |B| / 2.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from constructions.cone_section.validate import PARABOLA_TOL, validate


def _vec(p: Any) -> np.ndarray:
    return np.asarray([float(t) for t in p], dtype=float)


def _list(p: np.ndarray) -> list[float]:
    return [float(t) for t in p]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The section's kind, the inclinations α and φ (degrees) and, by kind: ellipse — semi-axes
    ``a``, ``b``, ``centre``; parabola — ``vertex`` and parameter ``p``; hyperbola — ``a``, ``b``,
    ``centre`` and the ``vertex`` on the cone's nappe; with the vertices ``A``, ``B`` (ellipse) or
    ``W`` (the hyperbola's other vertex)."""
    validate(values)
    S = _vec(values["S"])
    r = float(values["r"])
    m = float(values["M"])
    M = np.array([0.0, m, 0.0])
    H = np.array([*map(float, values["H"]), 0.0])
    V = np.array([0.0, *map(float, values["V"])])
    n = np.cross(H - M, V - M)
    n /= np.linalg.norm(n)
    if n[2] < 0:
        n = -n
    e = (H - M) / np.linalg.norm(H - M)
    g = np.cross(n, e)
    g /= np.linalg.norm(g)
    if g[2] < 0:
        g = -g
    Q = np.array([S[0], S[1], -(n[0] * S[0] + n[1] * (S[1] - m)) / n[2]])
    k = (r / S[2]) ** 2
    A = g[0] ** 2 + g[1] ** 2 - k * g[2] ** 2
    B = -2 * k * g[2] * (Q[2] - S[2])
    Cc = -k * (Q[2] - S[2]) ** 2
    alpha = math.atan2(g[2], math.hypot(g[0], g[1]))
    phi = math.atan2(S[2], r)
    out: dict[str, Any] = {"alpha": math.degrees(alpha), "phi": math.degrees(phi)}
    if abs(alpha - phi) <= PARABOLA_TOL:
        t_v = -Cc / B
        out.update(kind="parabola", vertex=_list(Q + t_v * g), p=float(abs(B) / 2))
        return out
    disc = math.sqrt(B * B - 4 * A * Cc)
    t1, t2 = sorted([(-B - disc) / (2 * A), (-B + disc) / (2 * A)])
    P1, P2 = Q + t1 * g, Q + t2 * g
    a = float(abs(t2 - t1) / 2)
    b = float(a * math.sqrt(abs(A)))
    centre = (P1 + P2) / 2
    if A > 0:
        out.update(kind="ellipse", a=a, b=b, centre=_list(centre), A=_list(P1), B=_list(P2))
    else:
        vertex, other = (P1, P2) if P1[2] < S[2] else (P2, P1)
        out.update(kind="hyperbola", a=a, b=b, centre=_list(centre), vertex=_list(vertex), W=_list(other))
    return out


def table(result: Mapping[str, Any]) -> str:
    """The text table of ``monge solve cone-section``."""
    lines = [f"section: {result['kind']} (α = {result['alpha']:.4f}°, generators φ = {result['phi']:.4f}°)"]
    for key in ("a", "b", "p"):
        if key in result:
            lines.append(f"{key:<8}{result[key]:>14.6f}")
    for key in ("centre", "vertex"):
        if key in result:
            x, y, z = result[key]
            lines.append(f"{key:<8}{x:>14.6f}{y:>14.6f}{z:>14.6f}")
    return "\n".join(lines)
