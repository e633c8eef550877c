"""The degenerate cases of ``perspective``, each a one-line :class:`~drafting.core.errors.ParamError`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.perspective.geometry import NAMES, corners
from drafting.core.errors import ParamError

#: the smallest angle (degrees) of an edge with the picture plane or its normal: an edge nearly
#: parallel to π vanishes off the sheet, one nearly perpendicular to it at the principal point
MIN_ANGLE_DEG = 8.0
#: how far (model units) a corner must be off the profile plane of S: the visual ray's plan would
#: run along the recall lines
MIN_PROFILE = 1.0


def validate(values: Mapping[str, Any]) -> None:
    """The station point in front of π, the box behind it, AB a true edge turned against π,
    and no corner in the profile plane of S."""
    A, B, S = values["A"], values["B"], values["S"]
    xa, ya = float(A[0]), float(A[1])
    xb, yb = float(B[0]), float(B[1])
    p = float(values["p"])
    if math.hypot(xb - xa, yb - ya) < 1.0:
        raise ParamError("B", B, "lies within 1 of A: the edge AB needs two distinct corners; move B")
    angle = math.degrees(math.atan2(abs(xb - xa), abs(yb - ya)))  # AB's angle with π (with Y)
    if angle < MIN_ANGLE_DEG or angle > 90.0 - MIN_ANGLE_DEG:
        raise ParamError(
            "B",
            B,
            f"AB makes {angle:.1f}° with the picture plane (allowed {MIN_ANGLE_DEG:g}°–{90 - MIN_ANGLE_DEG:g}°): "
            "an edge (nearly) parallel to π has its vanishing point at infinity; turn the box",
        )
    if not float(S[0]) > p:
        raise ParamError(
            "S", S, f"X_S = {float(S[0]):g} ≤ p = {p:g}: the station point must stand in front of π"
        )
    if float(S[2]) <= 0:
        raise ParamError("S", S, "Z_S ≤ 0: the eye must be above the ground")
    P = corners(values)
    for k in NAMES:
        if P[k][0] >= p:
            raise ParamError(
                "p",
                p,
                f"corner {k} of the box (X = {P[k][0]:.4g}) is not behind the picture plane X = {p:g}: "
                "move π in front of the box (p larger) or the box back",
            )
        if abs(P[k][1] - float(S[1])) < MIN_PROFILE:
            raise ParamError(
                "S",
                S,
                f"corner {k} (Y = {P[k][1]:.4g}) lies in the profile plane of S: its visual ray's plan runs "
                "along the recall lines; move S in Y",
            )
