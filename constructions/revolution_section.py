"""What ``cone-section`` and ``sphere-section`` share: a surface of revolution with a vertical
axis cut by a plane α given by its traces (the keys of
:data:`constructions.cone_section.params.PLANE_SPECS`), drafted on a number of levels.

:class:`Given` holds the given data, :func:`begin` starts the sheet, :func:`edge_words` says how
α is shown edge-on (step 2), :func:`points_on_levels` finds the section's points level by level. Only drafting operations;
no analytic module is imported.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core import geometry as g
from drafting.core.geometry import Point
from drafting.core.record import record
from drafting.dg.conics import divide
from drafting.dg.monge import ELEVATION, MongeFrame, Proj
from drafting.dg.sections import EdgeView, Section
from drafting.tools.instruments import Drafter, Pencil
from drafting.tools.steps import LineClass

C = LineClass


def _floats(v: Any) -> tuple[float, ...]:
    return tuple(float(t) for t in v)


@record
class Given:
    """The given data: ``point`` on the axis (the cone's apex S, the sphere's centre O) and
    ``radius`` (the cone's base radius r, the sphere's radius R); the plane α by M = (0, m, 0)
    where its traces meet the ground line, H = (X, Y) of h_α and V = (Y, Z) of v_α; the number
    of levels."""

    point: tuple[float, float, float]
    radius: float
    m: float
    H: tuple[float, float]
    V: tuple[float, float]
    levels: int

    @classmethod
    def from_values(cls, v: Mapping[str, Any], point: str, radius: str) -> Given:
        """The given data from parameter values, the surface's under the keys ``point`` and ``radius``."""
        P, H, V = _floats(v[point]), _floats(v["H"]), _floats(v["V"])
        return cls(P, float(v[radius]), float(v["M"]), H, V, int(v["levels"]))  # type: ignore[arg-type]


def begin(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil, point: str, radius: str
) -> tuple[Given, Drafter, Point]:
    """The given data read (:meth:`Given.from_values`), a drafter with the radius as its datum,
    the frame drawn across the Y range of the surface and of the plane's given points, and the
    origin (Y = 0) placed on the ground line. Returns the data, the drafter and the origin."""
    G = Given.from_values(values, point, radius)
    d = Drafter(pencil)
    d.datum(radius, G.radius)
    ys = [0.0, G.point[1] - G.radius, G.point[1] + G.radius, G.m, G.H[1], G.V[0]]
    frame.draw(d, min(ys) - 0.2 * G.radius, max(ys) + 0.2 * G.radius)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    return G, d, origin


def edge_words(ev: EdgeView, aux: str) -> str:
    """Step 2's words: α edge-on in the elevation (frontal-projecting), or in an auxiliary
    elevation — then followed by ``aux``, what the surface shows there."""
    if ev.is_elevation:
        return "α is frontal-projecting (h_α ⊥ the ground line): the elevation shows it edge-on as v_α."
    return "An auxiliary elevation with its fold x₁ ⊥ h_α shows α edge-on as α₁" + aux


def points_on_levels(sec: Section, a: Point, b: Point, n: int, side: Point, found: Point) -> list[Proj]:
    """The section's points on the levels through the points dividing the edge-view segment ab into
    ``n`` equal parts (:func:`~drafting.dg.conics.divide`, its ray on the side of ``side``), two on
    each level (:meth:`~drafting.dg.sections.Section.on_level`), but for the level through ``found``
    (a division point whose points are found already)."""
    out: list[Proj] = []
    for p in divide(sec.d, a, b, n, side=side):
        if not g.isclose(p, found, 1e-6):
            out.extend(sec.on_level(p))
    return out
