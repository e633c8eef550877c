"""Cross-parameter checks of ``cone-section`` (and of the cutting plane, shared with
``sphere-section``): each degenerate or out-of-scope case is one named :class:`ParamError`.

Pure Python on purpose (no numpy, no analytic module): ``monge solve`` and ``monge build`` call
it before anything heavy is imported.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core import vec3 as v3
from drafting.core.errors import ParamError
from drafting.core.vec3 import Vec3

#: relative tolerance of the parabola (α = φ) and through-the-apex decisions, as the drawing's
PARABOLA_TOL = 1e-9


def plane_points(values: Mapping[str, Any]) -> tuple[Vec3, Vec3, Vec3]:
    """M, H, V of the plane α as 3D points."""
    m = float(values["M"])
    hx, hy = (float(t) for t in values["H"])
    vy, vz = (float(t) for t in values["V"])
    return (0.0, m, 0.0), (hx, hy, 0.0), (0.0, vy, vz)


def plane_normal(values: Mapping[str, Any]) -> Vec3:
    """The unit normal of α, pointing up."""
    M, H, V = plane_points(values)
    n = v3.unit(v3.cross(v3.sub(H, M), v3.sub(V, M)))
    return n if n[2] > 0 else v3.mul(-1.0, n)


def check_plane(values: Mapping[str, Any]) -> None:
    """α is a plane that can be drafted by its traces and revolved about h_α."""
    hx = values["H"][0]
    vy, vz = values["V"]
    m = values["M"]
    if hx == 0:
        raise ParamError("H", values["H"], "H lies on the ground line (X = 0): h_α must leave it; give X ≠ 0")
    if vz == 0:
        raise ParamError("V", values["V"], "V lies on the ground line (Z = 0): v_α must leave it; give Z ≠ 0")
    if vy == m:
        raise ParamError(
            "V",
            values["V"],
            f"α is vertical (v_α ⊥ the ground line at Y = {m:g}): its plan is the line h_α and its "
            "rabatment about h_α is undefined; give V a Y other than M",
        )


def apex_offset(values: Mapping[str, Any]) -> float:
    """The signed distance of the apex S from α."""
    M, _, _ = plane_points(values)
    return v3.dot(plane_normal(values), v3.sub(tuple(float(t) for t in values["S"]), M))


def section_axis(values: Mapping[str, Any]) -> tuple[Vec3, Vec3, Vec3]:
    """The section's axis: Q, where α meets the cone's axis, and g, α's line of steepest slope
    (upwards, unit), with e the unit direction of h_α; the axis is Q + t·g."""
    S = tuple(float(t) for t in values["S"])
    M, H, _ = plane_points(values)
    n = plane_normal(values)
    e = v3.unit(v3.sub(H, M))
    g = v3.unit(v3.cross(n, e))
    if g[2] < 0:
        g = v3.mul(-1.0, g)
    zq = -(n[0] * S[0] + n[1] * (S[1] - M[1])) / n[2]
    return (S[0], S[1], zq), g, e


def axis_roots(values: Mapping[str, Any]) -> tuple[float, float, float, list[float]]:
    """The cone met by the section's axis Q + t·g (:func:`section_axis`): (A, B, C, roots t) of
    A t² + B t + C = 0; a parabola (α as steep as the generators) has A = 0 and one root."""
    S = tuple(float(t) for t in values["S"])
    r = float(values["r"])
    Q, g, _ = section_axis(values)
    k = (r / S[2]) ** 2
    a = g[0] ** 2 + g[1] ** 2 - k * g[2] ** 2
    b = -2 * k * g[2] * (Q[2] - S[2])
    c = -k * (Q[2] - S[2]) ** 2
    alpha = math.atan2(g[2], math.hypot(g[0], g[1]))
    phi = math.atan2(S[2], r)
    if abs(alpha - phi) <= PARABOLA_TOL:
        return 0.0, b, c, [-c / b]
    disc = math.sqrt(max(0.0, b * b - 4 * a * c))
    return a, b, c, sorted([(-b - disc) / (2 * a), (-b + disc) / (2 * a)])


def kind_of(values: Mapping[str, Any]) -> str:
    """``"ellipse"``, ``"parabola"`` or ``"hyperbola"``: α's inclination against the generators'."""
    a, _, _, roots = axis_roots(values)
    if len(roots) == 1:
        return "parabola"
    return "ellipse" if a > 0 else "hyperbola"


def vertex_heights(values: Mapping[str, Any]) -> list[float]:
    """The heights Z of the section's vertices (on its axis), lowest first."""
    Q, g, _ = section_axis(values)
    return sorted(Q[2] + t * g[2] for t in axis_roots(values)[3])


def validate(values: Mapping[str, Any]) -> None:
    """The cone stands on H in front of V; α cuts it between base and apex, not through S."""
    S = values["S"]
    r = values["r"]
    if not S[2] > 0:
        raise ParamError("S", S, f"the apex must lie above the base plane Z = 0 (Z_S = {S[2]:g})")
    if not S[0] > r:
        raise ParamError(
            "S",
            S,
            f"the base circle must lie in front of the vertical plane: X_S = {S[0]:g} must exceed r = {r:g}",
        )
    check_plane(values)
    off = apex_offset(values)
    if abs(off) <= PARABOLA_TOL * max(1.0, *(abs(t) for t in S)):
        raise ParamError(
            "V",
            values["V"],
            "α passes through the apex S: the section degenerates into a point or two generators; move a trace",
        )
    kind = kind_of(values)
    zs = vertex_heights(values)
    top = S[2]
    if kind == "ellipse":
        lo, hi = zs
        if hi >= top:
            raise ParamError(
                "V",
                values["V"],
                f"α cuts the cone in an ellipse above the apex (Z from {lo:.4g} to {hi:.4g} > Z_S = {top:g}): move α below S",
            )
        if lo <= 0:
            raise ParamError(
                "V",
                values["V"],
                f"the ellipse runs below the base (its lowest point at Z = {lo:.4g}): α cuts the base circle; "
                "make α meet both contour generators above the base",
            )
        return
    z_vertex = zs[0] if kind == "parabola" else min(z for z in zs if z < top)
    if not 0 < z_vertex < top:
        raise ParamError(
            "V",
            values["V"],
            f"the {kind} misses the cone between its base and its apex (vertex at Z = {z_vertex:.4g}); move α",
        )
