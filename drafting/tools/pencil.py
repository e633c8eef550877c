"""The pencil: the draughtsman's noise model, and the hand that draws with it.

A :class:`Pencil` (a value) says how unsteady the draughtsman is; a :class:`Hand` (one per
:class:`~drafting.tools.instruments.Drafter`) moves it, drawing seeded Gaussian noise for every hand
movement:

- a point marked (placed, chosen freely, pricked off after a lay-off, taken at an intersection)
  lands σ mm off in x and in y;
- a ruler laid through two points misses each by σ mm across the edge; a set-square line
  (parallel, perpendicular, recall line) is σ_angle off in direction;
- every compass opening and divider transfer is σ mm off in length;
- an angle laid off with the protractor is σ_angle off, a reading σ mm (scale) or σ_angle
  (protractor) off.

``σ = σ_angle = 0`` is exact: the drawing is then the same, bit for bit, as with no pencil.
:data:`CAREFUL_SIGMA_MM` is the careful draughtsman's σ; σ_angle follows from it by
:func:`angle_sigma` (the same 0.1 mm on a protractor of :data:`PROTRACTOR_RADIUS_MM`).
"""

from __future__ import annotations

import math
import random
from typing import Any

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Line, Point
from drafting.core.record import record

#: The careful draughtsman's σ (mm): a point, a compass needle, a divider point or the scale's
#: edge set within 0.1 mm — about half the width of an ISO 128 thin line (0.25 mm), and what
#: the eye resolves at reading distance (one minute of arc at 350 mm is 0.10 mm).
CAREFUL_SIGMA_MM = 0.1
#: The radius (mm) on which angles are set and read: a protractor's scale, or a set square's
#: edge aligned along its length.
PROTRACTOR_RADIUS_MM = 50.0

_RAD = math.pi / 180.0


def angle_sigma(sigma_mm: float) -> float:
    """σ_angle (degrees) for a pencil of σ mm: the same σ on the arc of the protractor."""
    return math.degrees(sigma_mm / PROTRACTOR_RADIUS_MM)


@record
class Pencil:
    """Seeded drawing noise: σ in sheet mm for points and lengths, in degrees for angles.

    ``steps``: noise only while these steps are drawn (``None``: in all), so that a step's share
    of a result's spread can be found. ``free_mm``: every freely chosen point (:meth:`Drafter.free`)
    moved by up to this much (along its line, if it is taken on one), the rest exact unless σ > 0:
    the readings must not change. ``log``: keep the drawing and the protocol log (off for Monte
    Carlo re-drawings, which need only the readings).
    """

    sigma_mm: float = 0.0
    sigma_deg: float = 0.0
    seed: int = 0
    steps: frozenset[int] | None = None
    free_mm: float = 0.0
    log: bool = True

    @property
    def exact(self) -> bool:
        return self.sigma_mm == 0 and self.sigma_deg == 0 and self.free_mm == 0

    @classmethod
    def careful(cls, seed: int = 0, sigma_mm: float = CAREFUL_SIGMA_MM, **kw: Any) -> Pencil:
        """A careful draughtsman's pencil (:data:`CAREFUL_SIGMA_MM`, σ_angle by :func:`angle_sigma`)."""
        return cls(sigma_mm, angle_sigma(sigma_mm), seed, **kw)


EXACT = Pencil()
#: The exact drawing when only its readings count (a scratch sheet, a Monte Carlo's reference):
#: the same readings, without the drawing and the protocol log
READINGS = Pencil(log=False)


class Hand:
    """The hand that moves a :class:`Pencil`: one seeded generator for all its movements, in the
    order they are made (the same drawing, the same noise), and silent in the steps the pencil
    leaves exact (:meth:`begin`)."""

    __slots__ = ("_lines", "_noise", "_pool", "_rng", "noisy", "pencil")

    def __init__(self, pencil: Pencil) -> None:
        self.pencil = pencil
        self._rng = random.Random(pencil.seed)
        self._noise = pencil.sigma_mm != 0 or pencil.sigma_deg != 0
        self._pool: list[float] = []
        # each ruled line as drawn, by its two points: the same line is drawn once
        self._lines: dict[tuple[float, ...], Line] = {}
        self.noisy = False  #: whether the step being drawn is drawn with noise
        self.begin(1)

    def begin(self, number: int) -> None:
        """Step ``number`` is drawn next: with noise if the pencil's ``steps`` take it in."""
        steps = self.pencil.steps
        self.noisy = self._noise and (steps is None or number in steps)

    def _refill(self) -> list[float]:
        """32 more standard normal deviates (Box–Muller on the seeded generator)."""
        rnd, log, sqrt, cos, sin, tau = self._rng.random, math.log, math.sqrt, math.cos, math.sin, math.tau
        pool = self._pool
        for _ in range(16):
            a, r = tau * rnd(), sqrt(-2.0 * log(1.0 - rnd()))
            pool.append(r * cos(a))
            pool.append(r * sin(a))
        return pool

    def _normal(self) -> float:
        """A standard normal deviate."""
        return (self._pool or self._refill()).pop()

    def point(self, p: Point) -> Point:
        """``p`` as marked: σ mm off in x and in y."""
        s = self.pencil.sigma_mm
        if not self.noisy or s == 0:
            return p
        pool = self._pool if len(self._pool) > 1 else self._refill()
        return Point(p.x + s * pool.pop(), p.y + s * pool.pop(), p.view)

    def angle(self, deg: float) -> float:
        """An angle (degrees) as set or read with the protractor: σ_angle off."""
        if not self.noisy or self.pencil.sigma_deg == 0:
            return deg
        return deg + self.pencil.sigma_deg * self._normal()

    def length(self, mm: float) -> float:
        """A length (mm) as opened on the compass or divider, or read on the scale: σ mm off."""
        if not self.noisy or self.pencil.sigma_mm == 0:
            return mm
        return mm + self.pencil.sigma_mm * self._normal()

    def free(self, p: Point, on: Line | None) -> Point:
        """A point chosen freely near ``p`` (on ``on``, if given): moved by up to the pencil's
        ``free_mm`` (along ``on``), then marked."""
        f = self.pencil.free_mm
        if f:
            u = self._rng.uniform(-f, f)
            p = on.at(on.param(p) + u) if on is not None else p.moved(u, self._rng.uniform(-f, f))
        return self.point(p)

    def ruler_line(self, p: Point, q: Point) -> Line:
        """The ruler's edge through p and q: each point missed by σ across the edge."""
        s = self.pencil.sigma_mm
        if not self.noisy or s == 0:
            return Line(p, q)
        key = (p.x, p.y, q.x, q.y)
        noisy = self._lines.get(key)
        if noisy is not None:
            return noisy
        back = self._lines.get((q.x, q.y, p.x, p.y))
        if back is not None:  # the same line, drawn once: used in the other direction
            noisy = Line(back.q, back.p)
        else:
            g.same_view(p, q)
            dx, dy = q.x - p.x, q.y - p.y
            n = math.hypot(dx, dy)
            if n == 0:
                raise GeometryError(f"a line needs two distinct points, got {p} twice")
            nx, ny = dy / n, -dx / n
            e1, e2 = s * self._normal(), s * self._normal()
            view = p.view
            noisy = Line(Point(p.x + nx * e1, p.y + ny * e1, view), Point(q.x + nx * e2, q.y + ny * e2, view))
        self._lines[key] = noisy
        return noisy

    def set_square(self, through: Point, dx: float, dy: float) -> Line:
        """The set square's line through ``through`` along (dx, dy), σ_angle off in direction (a
        rotation to first order: σ_angle ≪ 1 rad)."""
        sd = self.pencil.sigma_deg
        if self.noisy and sd:
            a = _RAD * sd * self._normal()
            dx, dy = dx - a * dy, dy + a * dx
        return Line(through, Point(through.x + dx, through.y + dy, through.view))
