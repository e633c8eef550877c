"""The exact intersection of the two cylinders at the auxiliary planes, with numpy.

The vertical cylinder: (X − X₁)² + (Y − Y₁)² = r₁²; the horizontal one (axis ∥ Y): (X − X₂)² +
(Z − Z₂)² = r₂². The frontal plane X = c cuts them in the generators Y = Y₁ ± √(r₁² − (c − X₁)²)
and Z = Z₂ ± √(r₂² − (c − X₂)²): four points of the curve, P_k the one with both signs +."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from constructions.cylinders_intersection.validate import validate


def points(values: Mapping[str, Any], c: float) -> list[list[float]]:
    """The four points of the curve on the plane X = c: (+Y, +Z), (+Y, −Z), (−Y, +Z), (−Y, −Z)."""
    x1, y1 = (float(t) for t in values["O1"])
    x2, z2 = (float(t) for t in values["O2"])
    wy = math.sqrt(float(values["r1"]) ** 2 - (c - x1) ** 2)
    wz = math.sqrt(float(values["r2"]) ** 2 - (c - x2) ** 2)
    out = [np.array([c, y1 + sy * wy, z2 + sz * wz]) for sy in (1, -1) for sz in (1, -1)]
    return [[float(t) for t in p] for p in out]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """``P1`` … ``Pk``: the point (Y > Y₁, Z > Z₂) of the curve on each listed plane; ``points``:
    all four on each; ``X_range``: the depths where the curve lies (both cylinders overlap)."""
    validate(values)
    x1, x2 = float(values["O1"][0]), float(values["O2"][0])
    r1, r2 = float(values["r1"]), float(values["r2"])
    out: dict[str, Any] = {}
    for k, c in enumerate(values["planes"], 1):
        out[f"P{k}"] = points(values, float(c))[0]
    out["points"] = {str(c): points(values, float(c)) for c in values["planes"]}
    out["X_range"] = [max(x1 - r1, x2 - r2), min(x1 + r1, x2 + r2)]
    return out


def table(result: Mapping[str, Any]) -> str:
    """The text table of ``monge solve cylinders-intersection``."""
    lines = [f"{'':<4}{'X':>12}{'Y':>12}{'Z':>12}"]
    k = 1
    while f"P{k}" in result:
        x, y, z = result[f"P{k}"]
        lines.append(f"P{k:<3}{x:>12.6f}{y:>12.6f}{z:>12.6f}")
        k += 1
    lo, hi = result["X_range"]
    lines.append(f"the curve lies between X = {lo:g} and X = {hi:g}")
    return "\n".join(lines)
