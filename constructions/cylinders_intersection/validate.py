"""Cross-parameter checks of ``cylinders-intersection``: both cylinders in the first dihedral,
the horizontal one passing through the vertical one between its base and top, the two meeting,
and every listed plane cutting both — each failure one named :class:`ParamError`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError


def validate(values: Mapping[str, Any]) -> None:
    x1, y1 = values["O1"]
    r1, h1 = values["r1"], values["h1"]
    x2, z2 = values["O2"]
    r2 = values["r2"]
    ya, yb = values["Y2"]
    if not x1 > r1:
        raise ParamError(
            "O1",
            values["O1"],
            f"the vertical cylinder must lie in front of the vertical plane: X = {x1:g} must exceed r1 = {r1:g}",
        )
    if not x2 > r2:
        raise ParamError(
            "O2",
            values["O2"],
            f"the horizontal cylinder must lie in front of the vertical plane: X = {x2:g} must exceed r2 = {r2:g}",
        )
    if not (z2 - r2 > 0 and z2 + r2 < h1):
        raise ParamError(
            "O2",
            values["O2"],
            f"the horizontal cylinder (Z from {z2 - r2:g} to {z2 + r2:g}) must pass through the vertical one between its "
            f"base and its top (Z from 0 to {h1:g})",
        )
    if not (ya < y1 - r1 and y1 + r1 < yb):
        raise ParamError(
            "Y2",
            values["Y2"],
            f"the horizontal cylinder must run through the vertical one: its ends must lie beyond Y = {y1 - r1:g} and "
            f"Y = {y1 + r1:g}",
        )
    gap = abs(x1 - x2)
    if gap >= r1 + r2:
        verb = "touch in a point" if gap == r1 + r2 else "do not meet"
        raise ParamError(
            "O2", values["O2"], f"the cylinders {verb}: their axes are {gap:g} apart, r1 + r2 = {r1 + r2:g}"
        )
    for c in values["planes"]:
        for name, x, r in (("vertical", x1, r1), ("horizontal", x2, r2)):
            if not abs(c - x) < r:
                raise ParamError(
                    "planes",
                    values["planes"],
                    f"the plane X = {c:g} misses or touches the {name} cylinder (|X − {x:g}| = {abs(c - x):g} ≥ its radius "
                    f"{r:g}); take depths inside both",
                )
