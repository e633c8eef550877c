"""The nets' scratch draftings: rays carried between image and map, and image points mapped,
each drafted on a scratch sheet and read with the protractor or the scale (by default exactly
and without the drawing: only the readings count). The nets (:mod:`.nets`) and the check use
them; the construction of one circle's ellipse is :mod:`.construction`."""

from __future__ import annotations

from collections.abc import Sequence

from constructions.abdel_messih.construction import (
    SCRATCH,
    Floats,
    Given,
    meets_ground,
    plus_x,
    ray_image,
    ray_map,
    setup,
    to_map,
)
from drafting.core.geometry import Line
from drafting.dg.monge import MongeFrame
from drafting.tools.instruments import READINGS, Drafter, Pencil


def image_angles(
    c: float, nu: float, n: float, thetas: Floats, pencil: Pencil = READINGS, frame: MongeFrame = SCRATCH
) -> list[float]:
    """θ′ (degrees) for each map ray θ, each drafted and read on one scratch sheet (:func:`ray_image`)."""
    d = Drafter(pencil)
    su = setup(d, Given(c, nu, n, 1.0), frame)
    return [ray_image(d, su, t, f"theta_image[{i}]") for i, t in enumerate(thetas)]


def map_angles(
    c: float,
    nu: float,
    n: float,
    thetas_image: Floats,
    pencil: Pencil = READINGS,
    frame: MongeFrame = SCRATCH,
) -> list[float]:
    """θ (degrees) for each image ray θ′, each drafted and read on one scratch sheet (:func:`ray_map`)."""
    d = Drafter(pencil)
    su = setup(d, Given(c, nu, n, 1.0), frame)
    return [ray_map(d, su, t, f"theta_map[{i}]") for i, t in enumerate(thetas_image)]


def map_points(
    c: float, nu: float, n: float, points: Sequence[tuple[float, float]], pencil: Pencil = READINGS
) -> list[tuple[float, float] | None]:
    """Map (x, y) in map cm of image points (x′, y′) in cm, each drafted on a scratch sheet
    (:func:`to_map`) and read with the scale; ``None`` for a point whose ray from O does not
    reach the ground in front of O (on or beyond the horizon of the picture)."""
    d = Drafter(pencil)
    su = setup(d, Given(c, nu, n, 1.0), SCRATCH)
    down = Line(su.yaxis.q, su.yaxis.p)  # read x as the offset to the left of −y: +x downwards
    out: list[tuple[float, float] | None] = []
    for i, (xi, yi) in enumerate(points):
        on_y = d.lay_off(su.trace, su.H1, yi / su.cm)
        if meets_ground(su, on_y) != "ellipse":
            out.append(None)
            continue
        Pr = d.lay_off(plus_x(su, on_y), on_y, xi / su.cm) if xi else on_y
        P = to_map(d, su, Pr)
        x = d.read_offset(f"x[{i}]", P, down, su.cm, "cm")
        y = d.read_along(f"y[{i}]", su.N, P, su.yaxis, su.cm, "cm")
        out.append((x, y))
    return out
