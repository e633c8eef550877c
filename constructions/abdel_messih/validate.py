"""The cross-parameter check of the Abdel-Messih constructions, apart from the analytic module
and the solver (validating a drawing's parameters imports nothing that knows its answer)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.abdel_messih import distortion
from drafting.core.errors import ParamError


def _table(values: Mapping[str, Any]) -> distortion.DistortionTable | None:
    name = values["distortion"]
    return None if name is None else distortion.load(name)


def _corrected(
    values: Mapping[str, Any], table: distortion.DistortionTable | None
) -> list[tuple[float, float]]:
    """(r′, r′ − exaggerate·Δr′(r′)) per radius; ParamError if a radius is off the table."""
    out = []
    for r in values["radii"]:
        dr = 0.0 if table is None else table(r)
        out.append((r, r - values["exaggerate"] * dr))
    return out


def validate(values: Mapping[str, Any]) -> None:
    """The distortion table loads, covers every radius, and leaves every corrected radius > 0."""
    for r, rc in _corrected(values, _table(values)):
        if rc <= 0:
            raise ParamError(
                "exaggerate",
                values["exaggerate"],
                f"makes the corrected radius r′ − exaggerate·Δr′ = {rc:g} cm ≤ 0 for r′ = {r:g} cm; "
                "choose a smaller factor",
            )
