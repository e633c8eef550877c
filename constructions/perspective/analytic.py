"""The exact perspective of the box: each corner P's image is where the visual ray SP meets the
frontal picture plane π: X = p, at t = (p − X_S)/(X_P − X_S) along S → P. Image coordinates
about the principal point H (S's foot on π): x = Y − Y_S (to the right as S sees it, looking
towards −X), y = Z − Z_S (above the horizon). The vanishing point of a horizontal direction
(u_X, u_Y, 0) lies on the horizon at x = (p − X_S)·u_Y/u_X. Never imported by :mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.perspective.geometry import NAMES, corners


def image(S: tuple[float, float, float], P: tuple[float, float, float], p: float) -> tuple[float, float]:
    """The image coordinates (x, y) of P seen from S on the plane X = p."""
    t = (p - S[0]) / (P[0] - S[0])
    return t * (P[1] - S[1]), t * (P[2] - S[2])


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The image coordinates of the eight corners (``a.x``, ``a.y`` … ``d1.y``), the vanishing
    points' x of the edges AB and AD (``V1.x``, ``V2.x``) and the distance of S from π."""
    S = tuple(float(v) for v in values["S"])
    p = float(values["p"])
    P = corners(values)
    out: dict[str, Any] = {}
    for k in NAMES:
        x, y = image(S, P[k], p)  # type: ignore[arg-type]
        out[f"{k.lower()}.x"], out[f"{k.lower()}.y"] = x, y
    for name, (a, b) in (("V1", ("A", "B")), ("V2", ("A", "D"))):
        ux, uy = P[b][0] - P[a][0], P[b][1] - P[a][1]
        out[f"{name}.x"] = (p - S[0]) * uy / ux
    out["distance"] = S[0] - p
    return out
