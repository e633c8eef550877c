"""The parameters of the Abdel-Messih constructions: keys, kinds, defaults (the paper's example),
ranges and units. Light on purpose: the package's ``__init__`` reads them without loading the
analytic or the drafting modules."""

from __future__ import annotations

from drafting.params import Spec, open_interval, positive

NAME = "abdel-messih"
DESCRIPTION = "Abdel-Messih: projective nets (rays and ellipses) corrected for radial distortion"


def _positive_radii(values: tuple[float, ...]) -> str | None:
    bad = [v for v in values if v <= 0]
    return None if not bad else f"every radius r′ must be > 0 (got {bad[0]:g})"


SPECS: tuple[Spec, ...] = (
    Spec("c", "float", 20.0, "camera constant (principal distance) c", "cm", check=positive),
    Spec("h", "float", 100000.0, "flying height h = NO", "cm", check=positive),
    Spec("nu", "float", 45.0, "nadir distance (tilt) ν", "deg", check=open_interval(0, 90)),
    Spec("n", "float", 0.5, "map scale n·c/h = 1 : h/(n c)", check=positive),
    Spec(
        "radii",
        "floats",
        tuple(float(i) for i in range(1, 10)),
        "radii r′ of the image circles about H′",
        "cm",
        check=_positive_radii,
    ),
    Spec(
        "rays",
        "floats",
        tuple(float(10 * i) for i in range(36)),
        "map ray angles θ at H from the y axis",
        "deg",
    ),
    Spec("distortion", "str", None, "radial distortion CSV: a path or a shipped table name"),
    Spec("exaggerate", "float", 1.0, "factor applied to Δr′ (state it on the plate)", check=positive),
)
