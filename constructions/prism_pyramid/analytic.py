"""The exact penetration line of the prism and the pyramid (plain vector algebra): every edge of
one solid against every face of the other (:func:`.validate.piercings`, which the degenerate
cases are checked with before drawing, and so lives apart from this module), then the points
joined in the order of :func:`.topology.chains`. Never imported by :mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.prism_pyramid.topology import chains
from constructions.prism_pyramid.validate import crossing, piercings, points3

__all__ = ["crossing", "piercings", "points3", "solve"]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The points I1, I2 … of the penetration line in its order, each [X, Y, Z]; ``keys``: which
    edge pierces which face at each; ``count``: how many."""
    pts = piercings(values)
    order = [k for chain in chains(list(pts)) for k in chain]
    out: dict[str, Any] = {f"I{i + 1}": list(pts[k]) for i, k in enumerate(order)}
    out["keys"] = ["×".join(k) for k in order]
    out["count"] = len(order)
    return out
