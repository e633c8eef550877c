"""Pictorial projections: model space (3D) onto the sheet (2D), with exact hidden lines.

The package, by concern:

- :mod:`~drafting.pictorial.projection` — :class:`Pictorial`, a parallel projection: the
  orthogonal axonometries (isometric, dimetric, trimetric, from axis angles or ratios) and the
  oblique ones (cavalier, cabinet) of ISO 5456-3, with the depth towards the viewer;
- :mod:`~drafting.pictorial.conics` — :class:`Ellipse3`, a circle or ellipse in space, and the
  closed forms on its image (tangents, crossings);
- :mod:`~drafting.pictorial.occluders` — :class:`Face` and :class:`Cylinder`, what hides: where a
  segment's visibility may change against them and whether a point is hidden;
- :mod:`~drafting.pictorial.paint` — shaded faces split where they cut each other and painted back
  to front;
- :mod:`~drafting.pictorial.scene` — :class:`Scene`, the figure's line work in model space,
  projected into steps of sheet elements with hidden lines dashed (ISO 128);
- :mod:`~drafting.pictorial.transform` — finished drawings scaled and moved on the sheet.

The 3D vector helpers are :mod:`drafting.core.vec3` (re-exported here). Only the face visibility and
the painting import shapely, inside the calls: importing this package costs nothing.
"""

from __future__ import annotations

from drafting.core.vec3 import Vec2, Vec3, add, cross, dot, lerp, mul, norm, perpendicular, sub, unit, vec3
from drafting.pictorial.conics import (
    Ellipse3,
    parallel_tangent_params,
    segment_ellipse_params,
    segment_segment_param,
    tangent_params,
)
from drafting.pictorial.occluders import Cylinder, Face, Occluder
from drafting.pictorial.paint import split_polygon
from drafting.pictorial.projection import VIEW, Pictorial
from drafting.pictorial.scene import ARROW_TIP, CURVE_CHORDS, C, Scene
from drafting.pictorial.transform import extent, transform_shape, transform_steps, translate_label

__all__ = [
    "ARROW_TIP",
    "CURVE_CHORDS",
    "VIEW",
    "C",
    "Cylinder",
    "Ellipse3",
    "Face",
    "Occluder",
    "Pictorial",
    "Scene",
    "Vec2",
    "Vec3",
    "add",
    "cross",
    "dot",
    "extent",
    "lerp",
    "mul",
    "norm",
    "parallel_tangent_params",
    "perpendicular",
    "segment_ellipse_params",
    "segment_segment_param",
    "split_polygon",
    "sub",
    "tangent_params",
    "transform_shape",
    "transform_steps",
    "translate_label",
    "unit",
    "vec3",
]
