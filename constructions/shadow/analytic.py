"""The exact solution of ``shadow`` with numpy vectors: where the light ray L = (−1, 1, −1)
through each point first meets H (Z = 0) or V (X = 0). Never imported by the drafting."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from constructions.shadow.params import POINTS

LIGHT = np.array([-1.0, 1.0, -1.0])


def prism(values: Mapping[str, Any]) -> dict[str, np.ndarray]:
    """The corners 1–8 of the prism: the base 1234 on H, the top 5678 at height h."""
    X, Y = (float(t) for t in values["K"])
    a, h = float(values["a"]), float(values["h"])
    t = math.radians(float(values["theta"]))
    e = np.array([math.sin(t), math.cos(t), 0.0])  # edge 1–2: from +Y turned towards +X
    f = np.array([math.cos(t), -math.sin(t), 0.0])  # edge 1–4: towards the viewer
    one = np.array([X, Y, 0.0])
    base = {"1": one, "2": one + a * e, "3": one + a * (e + f), "4": one + a * f}
    top = {str(int(k) + 4): p + np.array([0.0, 0.0, h]) for k, p in base.items()}
    return {**base, **top}


def cast(p: np.ndarray) -> tuple[np.ndarray, str]:
    """The shadow of p in the first dihedral and the plane it falls on ("H" or "V")."""
    if p[2] <= p[0]:  # the ray reaches Z = 0 (after Z steps) before X = 0 (after X steps)
        return p + p[2] * LIGHT, "H"
    return p + p[0] * LIGHT, "V"


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The shadows ``A_s`` … ``8_s`` as [X, Y, Z], the plane each falls on, the prism's corners,
    and the break point of AB's shadow on the ground line (if it falls on both planes)."""
    pts = {
        "A": np.asarray(values["A"], dtype=float),
        "B": np.asarray(values["B"], dtype=float),
        **prism(values),
    }
    out: dict[str, Any] = {}
    on: dict[str, str] = {}
    for k in POINTS:
        s, plane = cast(pts[k])
        out[f"{k}_s"] = [float(x) for x in s]
        on[k] = plane
    out["on"] = on
    out["corners"] = {k: [float(x) for x in p] for k, p in pts.items() if k.isdigit()}
    A, B = pts["A"], pts["B"]
    dA, dB = A[0] - A[2], B[0] - B[2]
    if (dA > 0) != (dB > 0) and dA != dB:
        m = A + dA / (dA - dB) * (B - A)  # the point of AB whose ray runs into the ground line
        out["break"] = [float(x) for x in m + m[2] * LIGHT]
    else:
        out["break"] = None
    return out
