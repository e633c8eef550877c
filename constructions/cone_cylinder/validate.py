"""The degenerate cases of ``cone-cylinder-intersection``, each a one-line
:class:`~drafting.core.errors.ParamError`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.cone_cylinder.analytic import points, trace_T
from drafting.core.errors import ParamError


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
