"""The measuring instruments of the :class:`~drafting.tools.instruments.Drafter`: the protractor
(an angle laid off, an angle read) and the scale (a length, an offset from a line, a distance
along a line read). A reading is the only way from the sheet back to model numbers: each is
logged with what it measured, so that the protocol can re-measure it."""

from __future__ import annotations

import math
from collections.abc import Callable

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Arc, Line, Point
from drafting.tools.logbook import Angle, Logbook, deg_of, sweep
from drafting.tools.steps import LineClass, Reading

C = LineClass


class Measuring(Logbook):
    """The protractor and the scale; the pencil's noise and the ruler come from the Drafter."""

    _jitter_angle: Callable[[float], float]
    _jitter_length: Callable[[float], float]

    def _rule(self, line: Line, t0: float, t1: float, cls: LineClass, label: str | None) -> Line:
        raise NotImplementedError  # the Drafter's ruler

    # ------------------------------------------------------------------------------------------
    # protractor

    def lay_off_angle(
        self,
        vertex: Point,
        from_point: Point,
        angle_deg: Angle,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        reach: float = 30.0,
    ) -> Line:
        """The line through ``vertex`` at ``angle_deg`` (sheet-counter-clockwise) from ray
        vertex→from: given data (:class:`GivenValue`), or the angle between two drawn lines."""
        a = math.radians(g.heading(vertex, from_point) + self._jitter_angle(deg_of(angle_deg)))
        q = Point(vertex.x + reach * math.cos(a), vertex.y - reach * math.sin(a), vertex.view)
        line = Line(vertex, q)
        if self._logging:
            amount, extra = self._amount(angle_deg)
            ref = self.id_of(Line(vertex, from_point), oriented=True)
            self._book.record(
                "lay_off_angle", line, (self.id_of(vertex), ref, *extra), label, cls, amount=amount
            )
        return self._rule(line, 0.0, line.param(q), cls, label) if self._logging else line

    def _ray(self, vertex: Point, p: Point) -> str:
        try:
            return self.id_of(Line(vertex, p), oriented=True)
        except GeometryError:  # p on the vertex: no ray to set the protractor on
            return self.id_of(p)

    def read_angle(
        self, name: str, vertex: Point, p: Point, q: Point, *, arc_mm: float = 8.0, label: str | None = None
    ) -> float:
        """Read the angle from ray vertex→p to ray vertex→q with the protractor, signed
        (counter-clockwise as seen on the sheet positive), in (−180°, 180°]; ``label`` names the
        drawn angle arc on the sheet (e.g. ``"θ"``)."""
        h1, h2 = g.heading(vertex, p), g.heading(vertex, q)
        turn = sweep(h1, h2)
        self.draw(Arc(vertex, arc_mm, h1, turn), C.DIMENSION, label)
        value = self._jitter_angle(turn)
        of = (self._ray(vertex, p), self._ray(vertex, q)) if self._logging else ()
        self._readings.append(Reading(name, value, "deg", "protractor", self._number, "angle", of))
        return value

    # ------------------------------------------------------------------------------------------
    # scale

    def read_length(self, name: str, a: Point, b: Point, scale: float, unit: str = "") -> float:
        """Read |ab| with the scale: sheet mm × model units per mm."""
        mm = self._jitter_length(g.distance(a, b))
        value = mm * scale
        of = (self.id_of(a), self.id_of(b)) if self._logging else ()
        self._readings.append(Reading(name, value, unit, "scale", self._number, "distance", of))
        return value

    def read_offset(self, name: str, p: Point, line: Line, scale: float, unit: str = "") -> float:
        """Read the signed distance of ``p`` from ``line`` with the scale (left of the line
        positive): the scale set on the perpendicular through ``p``, its zero on the line."""
        mm = self._jitter_length(line.side(p))
        value = mm * scale
        of: tuple[str, ...] = ()
        if self._logging:
            with self.group(f"reading {name}"):
                ux, uy = line.direction
                axis = Line(p, Point(p.x + 10 * uy, p.y - 10 * ux, p.view))  # towards the left
                aid = self._book.line(axis) or ""
                if not aid:
                    aid = self._book.record(
                        "perpendicular", axis, (self.id_of(line), self.id_of(p)), None, C.CONSTRUCTION
                    )
                foot = g.intersect_lines(axis, line)
                fid = self._book.record("intersect", foot, (aid, self.id_of(line)), None, C.CONSTRUCTION)
            of = (self.id_of(p), aid, fid)
        self._readings.append(Reading(name, value, unit, "scale", self._number, "coordinate", of))
        return value

    def read_along(
        self, name: str, origin: Point, p: Point, line: Line, scale: float, unit: str = ""
    ) -> float:
        """Read the signed distance from ``origin`` to the foot of ``p`` along ``line`` (towards q +)."""
        mm = self._jitter_length(line.param(p) - line.param(origin))
        value = mm * scale
        of = (self.id_of(p), self.id_of(line), self.id_of(origin)) if self._logging else ()
        self._readings.append(Reading(name, value, unit, "scale", self._number, "coordinate", of))
        return value
