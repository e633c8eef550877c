"""Random well-conditioned given data for ``line-traces`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any


def sample(rng: random.Random) -> dict[str, Any]:
    """A and B with X −20…60, Y 0…100, Z −20…70; AB leaves H, V and the profile planes at 12° or
    more, its traces lie 12 or more apart along it and within Y −40…140, X and Z under 75, and the
    points and traces spread over at most 125 along Y and 165 in X and Z together: the drawing
    fits A3 at 1:1."""
    while True:
        A = (round(rng.uniform(-20, 60), 1), round(rng.uniform(0, 100), 1), round(rng.uniform(-20, 70), 1))
        B = (round(rng.uniform(-20, 60), 1), round(rng.uniform(0, 100), 1), round(rng.uniform(-20, 70), 1))
        dX, dY, dZ = (b - a for a, b in zip(A, B, strict=True))
        length = math.sqrt(dX * dX + dY * dY + dZ * dZ)
        sin12 = math.sin(math.radians(12))
        if length < 30 or min(abs(dX), abs(dY), abs(dZ)) < sin12 * length:
            continue
        tH, tV = -A[2] / dZ, -A[0] / dX
        H = [A[k] + tH * d for k, d in enumerate((dX, dY, dZ))]
        V = [A[k] + tV * d for k, d in enumerate((dX, dY, dZ))]
        if abs(tH - tV) * length < 12:
            continue
        if not (-40 <= H[1] <= 140 and -40 <= V[1] <= 140 and abs(H[0]) <= 75 and abs(V[2]) <= 75):
            continue
        pts = (A, B, H, V)
        spread = [max(p[k] for p in pts) - min(p[k] for p in pts) for k in range(3)]
        # elevation above plan (each with its ground line), and the parts drawn beyond the traces
        if spread[1] > 125 or spread[0] + spread[2] > 165:
            continue
        return {"A": A, "B": B}
