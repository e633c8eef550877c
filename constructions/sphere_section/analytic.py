"""The exact plane section of a sphere, with numpy vectors: the foot K of the perpendicular from
the centre O to α is the circle's centre, and its radius is ρ = √(R² − d²), d = |OK|. The
circle's diameter in the plane of symmetry (through O ⊥ h_α) has its ends A, B on α's line of
steepest slope through K; its horizontal diameter CD is parallel to h_α."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from constructions.sphere_section.validate import validate


def _list(p: np.ndarray) -> list[float]:
    return [float(t) for t in p]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The circle's ``centre`` K and ``radius``; its diameters ``A``–``B`` (steepest, A the lower end)
    and ``C``–``D`` (horizontal), and the distance ``d`` of O from α."""
    validate(values)
    O = np.asarray([float(t) for t in values["O"]])
    R = float(values["R"])
    m = float(values["M"])
    M = np.array([0.0, m, 0.0])
    H = np.array([*map(float, values["H"]), 0.0])
    V = np.array([0.0, *map(float, values["V"])])
    n = np.cross(H - M, V - M)
    n /= np.linalg.norm(n)
    dist = float(np.dot(n, O - M))
    K = O - dist * n
    rho = math.sqrt(R * R - dist * dist)
    e = (H - M) / np.linalg.norm(H - M)
    g = np.cross(n, e)
    g /= np.linalg.norm(g)
    if g[2] < 0:
        g = -g
    return {
        "centre": _list(K),
        "radius": rho,
        "d": abs(dist),
        "A": _list(K - rho * g),
        "B": _list(K + rho * g),
        "C": _list(K + rho * e),
        "D": _list(K - rho * e),
    }


def table(result: Mapping[str, Any]) -> str:
    """The text table of ``monge solve sphere-section``."""
    x, y, z = result["centre"]
    return "\n".join(
        [
            f"centre  {x:>14.6f}{y:>14.6f}{z:>14.6f}",
            f"radius  {result['radius']:>14.6f}",
            f"d(O, α) {result['d']:>14.6f}",
        ]
    )
