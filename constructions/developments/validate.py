"""Cross-parameter checks of the developments: each case that cannot be developed as drawn is one
named :class:`ParamError`. Pure Python (no numpy, no analytic module): ``monge solve`` and
``monge build`` call it before anything heavy is imported.

α is the plane through M = (0, M, 0), P = (X, Y, 0) and V = (0, Y, Z), its normal n = (P − M) ×
(V − M) turned up. A vertical edge over (X, Y) is cut at the height z = −(n_X X + n_Y (Y − M)) /
n_Z; an edge from a base point B to the apex S at the parameter t = n·(M − B) / n·(S − B) (0 at
the base, 1 at the apex).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core import vec3 as v3
from drafting.core.errors import ParamError
from drafting.core.vec3 import Vec3


def points(values: Mapping[str, Any]) -> tuple[Vec3, Vec3, Vec3]:
    """Q, R, U of ``plane=points``."""
    q, r, u = (tuple(float(t) for t in values[k]) for k in "QRU")
    return q, r, u  # type: ignore[return-value]


def by_points(values: Mapping[str, Any]) -> bool:
    return values.get("plane", "traces") == "points"


def plane(values: Mapping[str, Any]) -> tuple[Vec3, Vec3]:
    """α as (a point of it, its unit normal pointing up): M by the traces, or Q of Q, R, U."""
    if by_points(values):
        q, r, u = points(values)
        n = v3.unit(v3.cross(v3.sub(r, q), v3.sub(u, q)))
        return q, (n if n[2] > 0 else v3.mul(-1.0, n))
    m = float(values["M"])
    px, py = (float(t) for t in values["P"])
    vy, vz = (float(t) for t in values["V"])
    M = (0.0, m, 0.0)
    n = v3.unit(v3.cross(v3.sub((px, py, 0.0), M), v3.sub((0.0, vy, vz), M)))
    return M, (n if n[2] > 0 else v3.mul(-1.0, n))


def base_points(values: Mapping[str, Any], curved: bool) -> list[Vec3]:
    """The base points to be cut: the n vertices (or parts) from the −Y end of the frontal line
    through O counter-clockwise as seen in the plan (whose X runs down the sheet); for a curved
    solid also the ends of its diameter along α's line of steepest slope, where the section
    reaches highest and lowest."""
    r, n = float(values["r"]), int(values["n"])
    ox, oy = (float(t) for t in values["O"])
    out = []
    for i in range(n):
        a = math.pi + 2 * math.pi * i / n
        out.append((ox - r * math.sin(a), oy + r * math.cos(a), 0.0))
    if curved:
        _, nrm = plane(values)
        gx, gy = nrm[0], nrm[1]
        k = math.hypot(gx, gy)
        if k > 0:
            out += [(ox + s * r * gx / k, oy + s * r * gy / k, 0.0) for s in (1.0, -1.0)]
    return out


def check_points(values: Mapping[str, Any]) -> None:
    """α by three points: they span a plane, which is neither vertical nor parallel to the ground
    line (its traces meet it in M)."""
    q, r, u = points(values)
    n = v3.cross(v3.sub(r, q), v3.sub(u, q))
    size = max(1.0, *(abs(t) for p in (q, r, u) for t in p))
    if v3.norm(n) <= 1e-9 * size * size:
        raise ParamError("U", values["U"], "Q, R and U lie on one line: they give no plane; move U off QR")
    n = v3.unit(n)
    if abs(n[2]) <= 1e-9:
        raise ParamError(
            "U", values["U"], "the plane of Q, R, U is vertical: it cuts no edge at a slant; move U"
        )
    if abs(n[1]) <= 1e-9:
        raise ParamError(
            "U",
            values["U"],
            "the plane of Q, R, U is parallel to the ground line: its traces never meet it; give it a slope along Y",
        )


def check_plane(values: Mapping[str, Any]) -> None:
    """α by its traces: h_α and v_α leave the ground line, and α is not vertical."""
    if by_points(values):
        check_points(values)
        return
    px, _ = values["P"]
    vy, vz = values["V"]
    m = values["M"]
    if px == 0:
        raise ParamError("P", values["P"], "P lies on the ground line (X = 0): h_α must leave it; give X ≠ 0")
    if vz == 0:
        raise ParamError("V", values["V"], "V lies on the ground line (Z = 0): v_α must leave it; give Z ≠ 0")
    if vy == m:
        raise ParamError(
            "V",
            values["V"],
            f"α is vertical (v_α ⊥ the ground line at Y = {m:g}): it cuts no edge at a slant; give V a Y other than M",
        )


def cut(values: Mapping[str, Any], b: Vec3, apex: bool) -> float:
    """The height Z at which α cuts the edge (generator) from base point ``b``."""
    M, n = plane(values)
    ox, oy = (float(t) for t in values["O"])
    h = float(values["H"])
    top = (ox, oy, h) if apex else (b[0], b[1], h)
    den = v3.dot(n, v3.sub(top, b))
    t = v3.dot(n, v3.sub(M, b)) / den if den != 0 else math.inf
    return t * h


def validate(values: Mapping[str, Any], solid: str) -> None:
    """The solid stands on H in front of V, and α cuts every edge (generator) between its base and
    its top (apex), so that the part below the cut is one piece with the whole section on it."""
    ox, _ = (float(t) for t in values["O"])
    r, h = float(values["r"]), float(values["H"])
    if not ox > r:
        raise ParamError(
            "O",
            values["O"],
            f"the base must lie in front of the vertical plane: X_O = {ox:g} must exceed r = {r:g}",
        )
    check_plane(values)
    apex = solid in ("pyramid", "cone")
    curved = solid in ("cylinder", "cone")
    what = "generator" if curved else "edge"
    key, moved = ("U", "Q, R or U") if by_points(values) else ("V", "M, P or V")
    for b in base_points(values, curved):
        z = cut(values, b, apex)
        if not 0 < z < h:
            raise ParamError(
                key,
                values[key],
                f"α cuts the {what} at (X {b[0]:.4g}, Y {b[1]:.4g}) at Z = {z:.4g}, not between the base "
                f"(Z = 0) and {'the apex' if apex else 'the top'} (Z = {h:g}): move α ({moved}) so that "
                f"it crosses every {what} above the base",
            )
