"""The cell of ``abdel-messih-transfer`` (:mod:`.transfer_point`): which two circles and which two
image rays of the nets hold the image point P′, as indices into the parameters ``radii`` and
``image_rays``. Choosing the cell is choosing which given data to draw (as the axes plate
chooses its circle): every number the construction places is then an element of a parameter,
or a value of the distortion table at one, and the verifier recomputes it from that.

Pure arithmetic of the parameters, apart from the analytic module, the vectorised transfer and
the drafting: :func:`.validate.validate_transfer` uses it too (validating a drawing's parameters
imports nothing that knows its answer).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError
from drafting.core.record import record


@record
class Cell:
    """The point's cell, by index into the parameters: ``inner`` and ``outer`` into ``radii``
    (``inner`` None for the cell about H′, the circle of radius 0), ``ray`` and ``next_ray`` into
    ``image_rays`` (θ′ⱼ and θ′ⱼ₊₁, the next ray counter-clockwise in θ′ mod 360°, the first one
    again after the last); ``width`` the cell's angle θ′ⱼ₊₁ − θ′ⱼ in (0°, 360°] (degrees)."""

    inner: int | None
    outer: int
    ray: int
    next_ray: int
    width: float


def radii_of(values: Mapping[str, Any]) -> list[float]:
    """The distinct radii r′ of the image circles, increasing (cm)."""
    return sorted({float(r) for r in values["radii"]})


def rays_of(values: Mapping[str, Any]) -> list[float]:
    """The distinct image ray angles θ′ mod 360°, increasing (degrees)."""
    return sorted({float(t) % 360.0 for t in values["image_rays"]})


def cell(values: Mapping[str, Any]) -> Cell:
    """The cell of ``values["point"]``: its outer circle the first of the distinct radii beyond
    r′ (the last one for a point on it), the inner one the radius before (none: H′); its ray the
    last of the distinct image rays at or before its angle θ′ (the last ray for θ′ before the
    first), the next one closing the cell. Each by its first index in the parameter. ParamError
    outside the outermost circle."""
    x, y = (float(v) for v in values["point"])
    radii = [float(r) for r in values["radii"]]
    rs = radii_of(values)
    r = math.hypot(x, y)
    if r > rs[-1] * (1 + 1e-12):
        raise ParamError(
            "point",
            values["point"],
            f"lies outside the nets (r′ = {r:.4g} cm > {rs[-1]:g} cm); give a point within them",
        )
    i = min(sum(1 for rr in rs if rr <= r), len(rs) - 1)
    rays = [float(t) % 360.0 for t in values["image_rays"]]
    ts = rays_of(values)
    tp = math.degrees(math.atan2(x, y)) % 360.0
    j = max((k for k, t in enumerate(ts) if t <= tp), default=len(ts) - 1)
    t0, t1 = ts[j], ts[(j + 1) % len(ts)]
    width = t1 - t0 if t1 > t0 else t1 + 360.0 - t0
    return Cell(
        None if i == 0 else radii.index(rs[i - 1]),
        radii.index(rs[i]),
        rays.index(t0),
        rays.index(t1),
        width,
    )
