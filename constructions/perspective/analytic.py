"""The exact perspective of the house: each corner P's image is where the visual ray SP meets
the frontal picture plane π: X = p, at t = (p − X_S)/(X_P − X_S) along S → P. Image coordinates
about the principal point H (S's foot on π): x = Y − Y_S (to the right as S sees it, looking
towards −X), y = Z − Z_S (above the horizon). The vanishing point of a direction u (u_X ≠ 0) is
the image of the ray through S along u: x = (p − X_S)·u_Y/u_X, y = (p − X_S)·u_Z/u_X; a
horizontal direction's lies on the horizon (y = 0). The roof's sloping edges A₁E ∥ B₁F and
D₁E ∥ C₁F lie in the gable walls' vertical planes, whose horizontal direction is AD's: their
vanishing points V₃, V₄ lie on the vertical through V₂. Never imported by :mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.perspective.geometry import NAMES, Vec3, corners


def image(S: tuple[float, float, float], P: tuple[float, float, float], p: float) -> tuple[float, float]:
    """The image coordinates (x, y) of P seen from S on the plane X = p."""
    t = (p - S[0]) / (P[0] - S[0])
    return t * (P[1] - S[1]), t * (P[2] - S[2])


def vanishing(S: tuple[float, float, float], a: Vec3, b: Vec3, p: float) -> tuple[float, float]:
    """The image coordinates of the vanishing point of the direction a → b."""
    ux, uy, uz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    return (p - S[0]) * uy / ux, (p - S[0]) * uz / ux


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The image coordinates of the ten corners (``a.x``, ``a.y`` … ``f.y``; of the eaves'
    corners only y: the vertical edges are parallel to π, so a₁ is straight above a), the vanishing
    points' x of the edges AB and AD (``V1.x``, ``V2.x``), the heights above the horizon of
    those of the sloping edges A₁E and D₁E (``V3.y``, ``V4.y``, both at x = ``V2.x``) and the
    distance of S from π."""
    S = tuple(float(v) for v in values["S"])
    p = float(values["p"])
    P = corners(values)
    out: dict[str, Any] = {}
    for k in NAMES:
        x, y = image(S, P[k], p)  # type: ignore[arg-type]
        if not k.endswith("1"):  # an eave's corner is straight above its base corner's image
            out[f"{k.lower()}.x"] = x
        out[f"{k.lower()}.y"] = y
    out["V1.x"] = vanishing(S, P["A"], P["B"], p)[0]  # type: ignore[arg-type]
    out["V2.x"] = vanishing(S, P["A"], P["D"], p)[0]  # type: ignore[arg-type]
    out["V3.y"] = vanishing(S, P["A1"], P["E"], p)[1]  # type: ignore[arg-type]
    out["V4.y"] = vanishing(S, P["D1"], P["E"], p)[1]  # type: ignore[arg-type]
    out["distance"] = S[0] - p
    return out
