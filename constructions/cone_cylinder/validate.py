"""The degenerate cases of ``cone-cylinder-intersection``, each a one-line
:class:`~drafting.core.errors.ParamError`, and the plain vector algebra they need (the trace T,
the division points, where a plane through l cuts the cone's base, the curve's points), which
:mod:`.analytic` shares: ``validate`` runs before drawing and under the guard, so it lives apart
from the analytic module (:mod:`constructions.guard`). Never imported by :mod:`.construction`.

The auxiliary planes contain the line l through the apex S parallel to the cylinder's
generators (direction g = G − O₂); l meets the ground in T = S − (Z_S/g_Z)·g. The plane through
l and the cylinder's generator through the division point Kₖ of its base circle has the trace
TKₖ on the ground: it cuts the cone's base circle in Aₖ (nearer T along T→Kₖ, the smaller
parameter) and Bₖ, and the curve's points Pₖa, Pₖb are where the cone's generators SAₖ, SBₖ meet
the cylinder's generator through Kₖ. The division starts at the point of the base circle on
the parallel to the ground line through O₂ with the smaller Y, and runs counter-clockwise as the
plan shows it (X down the sheet): Kₖ = O₂ + r₂·(−sin θₖ, cos θₖ), θₖ = 180° + 360°·k/n.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError

Vec3 = tuple[float, float, float]


def _v(values: Mapping[str, Any], key: str) -> Vec3:
    v = values[key]
    return (float(v[0]), float(v[1]), float(v[2]) if len(v) > 2 else 0.0)


def trace_T(values: Mapping[str, Any]) -> Vec3:
    S, O2, G = _v(values, "S"), _v(values, "O2"), _v(values, "G")
    g = (G[0] - O2[0], G[1] - O2[1], G[2])
    k = S[2] / g[2]
    return (S[0] - k * g[0], S[1] - k * g[1], 0.0)


def division(values: Mapping[str, Any], k: int) -> Vec3:
    O2, r2, n = _v(values, "O2"), float(values["r2"]), int(values["n"])
    th = math.radians(180.0 + 360.0 * k / n)
    return (O2[0] - r2 * math.sin(th), O2[1] + r2 * math.cos(th), 0.0)


def cone_roots(values: Mapping[str, Any], k: int) -> tuple[Vec3, Vec3] | None:
    """Where the trace TKₖ cuts the cone's base circle: (Aₖ, Bₖ) by the parameter along T→Kₖ."""
    T, K, O1, r1 = trace_T(values), division(values, k), _v(values, "O1"), float(values["r1"])
    ux, uy = K[0] - T[0], K[1] - T[1]
    L = math.hypot(ux, uy)
    ux, uy = ux / L, uy / L
    wx, wy = T[0] - O1[0], T[1] - O1[1]
    b = wx * ux + wy * uy
    c = wx * wx + wy * wy - r1 * r1
    disc = b * b - c
    if disc <= 0:
        return None
    s1, s2 = -b - math.sqrt(disc), -b + math.sqrt(disc)
    return (T[0] + s1 * ux, T[1] + s1 * uy, 0.0), (T[0] + s2 * ux, T[1] + s2 * uy, 0.0)


def meet(S: Vec3, A: Vec3, K: Vec3, g: Vec3) -> tuple[Vec3, float, float]:
    """The common point of the lines S + λ(A − S) and K + t·g (coplanar), with λ and t."""
    a = (A[0] - S[0], A[1] - S[1], A[2] - S[2])
    w = (K[0] - S[0], K[1] - S[1], K[2] - S[2])
    # λ a − t g = w: least squares on the 3×2 system (exact for coplanar lines)
    aa = sum(x * x for x in a)
    gg = sum(x * x for x in g)
    ag = sum(x * y for x, y in zip(a, g, strict=True))
    aw = sum(x * y for x, y in zip(a, w, strict=True))
    gw = sum(x * y for x, y in zip(g, w, strict=True))
    det = aa * gg - ag * ag
    lam = (aw * gg - ag * gw) / det
    t = (aw * ag - aa * gw) / det
    return (S[0] + lam * a[0], S[1] + lam * a[1], S[2] + lam * a[2]), lam, t


def points(values: Mapping[str, Any]) -> dict[str, Vec3]:
    """Every point of the curve the division gives: ``"3a"`` → P₃a, within both solids (the cone
    between its apex and base, the cylinder between its circles)."""
    S, O2, G = _v(values, "S"), _v(values, "O2"), _v(values, "G")
    g = (G[0] - O2[0], G[1] - O2[1], G[2])
    out: dict[str, Vec3] = {}
    for k in range(int(values["n"])):
        roots = cone_roots(values, k)
        if roots is None:
            continue
        K = division(values, k)
        for tag, A in zip("ab", roots, strict=True):
            P, lam, t = meet(S, A, K, g)
            if 0 <= lam <= 1 and 0 <= t <= 1:
                out[f"{k}{tag}"] = P
    return out


def validate(values: Mapping[str, Any]) -> None:
    """The apex and the top above the ground, the bases apart, an even division of 8–24 parts,
    listed points among them, T off the cylinder's base circle, and a curve."""
    S, G = values["S"], values["G"]
    if not float(S[2]) > 0:
        raise ParamError("S", S, "the apex must stand above the ground (Z_S > 0)")
    if not float(G[2]) > 0:
        raise ParamError("G", G, "the cylinder's top must stand above the ground (Z_G > 0)")
    n = int(values["n"])
    if n % 2 or not 8 <= n <= 24:
        raise ParamError("n", n, "the division must be even, 8 to 24 parts")
    read = values["read"]
    if not read or len(read) > 6 or any(float(x) != int(x) or not 0 <= int(x) < n for x in read):
        raise ParamError("read", read, f"list 1 to 6 division points 0 … {n - 1} whose points to read")
    O1, O2 = values["O1"], values["O2"]
    r1, r2 = float(values["r1"]), float(values["r2"])
    if math.dist(O1, O2) <= r1 + r2:
        raise ParamError("O2", O2, "the bases overlap on the ground: stand the cylinder beside the cone")
    T = trace_T(values)
    if abs(math.dist(T[:2], O2) - r2) < 1.0:
        raise ParamError(
            "G",
            G,
            "the trace T of the line through S ∥ the generators lies on the cylinder's base circle: tilt the cylinder",
        )
    if not points(values):
        raise ParamError(
            "O2", O2, "no auxiliary plane gives a point of both solids: the cylinder misses the cone"
        )
