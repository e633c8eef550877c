"""The parameters of the Abdel-Messih constructions: keys, kinds, defaults (the paper's example),
ranges and units. Light on purpose: the package's ``__init__`` reads them without loading the
analytic or the drafting modules.

The ranges bound the magnitudes (a camera constant from 0.1 mm to 10 m, a flying height from
1 cm to 10,000 km, radii from 10 µm to 10 m …), so that every value the nets and the axis
construction draw stays a finite number a sheet can hold at some scale."""

from __future__ import annotations

import math
from collections.abc import Sequence

from constructions.params import Spec, between, each, limit_text, open_interval

NAME = "abdel-messih"
DESCRIPTION = "Abdel-Messih: projective nets (rays and ellipses) corrected for radial distortion"

#: the smallest and the largest image radius r′ (cm)
MIN_RADIUS, MAX_RADIUS = 1e-3, 1e3


def _radii(values: Sequence[float]) -> str | None:
    bad = [v for v in values if not MIN_RADIUS <= v <= MAX_RADIUS]
    if not bad:
        return None
    if bad[0] <= 0:
        return f"every radius r′ must be > 0 (got {limit_text(bad[0])})"
    lo, hi = limit_text(MIN_RADIUS), limit_text(MAX_RADIUS)
    return f"every radius r′ must be ≥ {lo} cm and ≤ {hi} cm (got {limit_text(bad[0])})"


_radii.allowed = f"each in [{limit_text(MIN_RADIUS)} cm, {limit_text(MAX_RADIUS)} cm]"  # type: ignore[attr-defined]


SPECS: tuple[Spec, ...] = (
    Spec("c", "float", 20.0, "camera constant (principal distance) c", "cm", check=between(0.01, 1e3, " cm")),
    Spec("h", "float", 100000.0, "flying height h = NO", "cm", check=between(1, 1e9, " cm")),
    Spec("nu", "float", 45.0, "nadir distance (tilt) ν", "deg", check=open_interval(0, 90)),
    Spec("n", "float", 0.5, "map scale n·c/h = 1 : h/(n c)", check=between(1e-3, 1e3)),
    Spec(
        "radii",
        "floats",
        tuple(float(i) for i in range(1, 10)),
        "radii r′ of the image circles about H′",
        "cm",
        check=_radii,
    ),
    Spec(
        "rays",
        "floats",
        tuple(float(10 * i) for i in range(36)),
        "map ray angles θ at H from the y axis",
        "deg",
        check=each(360, "°", "angle"),
    ),
    Spec("distortion", "str", None, "radial distortion CSV: a path or a shipped table name"),
    Spec(
        "exaggerate",
        "float",
        1.0,
        "factor applied to Δr′ (state it on the plate)",
        check=between(0, 1e5, lo_open=True),
    ),
)


def map_scale_denominator(c: float, h: float, n: float) -> float:
    """N of the map scale 1 : N = n c / h (§III): the scale the parameters give the map."""
    return h / (n * c)


def map_scale_text(c: float, h: float, n: float) -> str:
    """The map scale as the plates and ``monge solve`` write it: ``1:10000``."""
    N = map_scale_denominator(c, h, n)
    return f"1:{round(N)}" if math.isclose(N, round(N), rel_tol=1e-12) else f"1:{N:.6g}"
