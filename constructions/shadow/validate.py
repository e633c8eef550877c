"""Cross-parameter checks of ``shadow``: the segment and the prism in the first dihedral (in
front of V, above H), where the conventional light casts their shadows on H and V. Pure Python."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError


def validate(values: Mapping[str, Any]) -> None:
    """A and B in front of V and above H, A ≠ B; the prism's base (its corner 1, the one nearest
    V for 0° < θ < 90°) in front of V."""
    for key in ("A", "B"):
        X, _, Z = values[key]
        if X < 0 or Z < 0:
            raise ParamError(
                key,
                values[key],
                "must lie in front of V and above H (X ≥ 0, Z ≥ 0) to cast its shadow on them",
            )
    if tuple(values["A"]) == tuple(values["B"]):
        raise ParamError("B", values["B"], "coincides with A: the segment AB needs two distinct ends; move B")
    X, _ = values["K"]
    if X < 0:
        raise ParamError("K", values["K"], "puts the prism behind V (X < 0); give the corner 1 an X ≥ 0")
