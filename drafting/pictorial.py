"""Pictorial projections: model space (3D) onto the sheet (2D), with exact hidden lines.

A :class:`Pictorial` is a parallel projection, given by the images on the sheet of the three unit
model vectors X̂, Ŷ, Ẑ (sheet mm per model unit; in its constructor the image vectors are in the
mathematical orientation, *y up*; :meth:`Pictorial.project` returns sheet points with y down as
the rest of :mod:`drafting`). By Pohlke's theorem any three such vectors (not all on one line)
are a parallel projection; the constructors make the classical ones (ISO 5456-3):

- :meth:`Pictorial.orthographic` — an orthogonal axonometry from a viewing direction (trimetric
  in general; :meth:`Pictorial.trimetric` is the same), model Z drawn vertical;
- :meth:`Pictorial.axonometric` — the orthogonal axonometry whose X and Y axes are drawn at given
  angles below the horizontal; the foreshortenings follow (Weisbach: M·Mᵀ = I);
- :meth:`Pictorial.from_ratios`, :meth:`Pictorial.isometric` (1 : 1 : 1), :meth:`Pictorial.dimetric`
  (ISO 5456-3: ½ : 1 : 1, axes at about 42° and 7°);
- :meth:`Pictorial.oblique`, :meth:`Pictorial.cavalier` (receding ratio 1) and
  :meth:`Pictorial.cabinet` (½): a frontal plane in true shape, the receding direction drawn at
  an angle.

:meth:`Pictorial.normalised` scales a projection so that its largest axis factor is 1 (the
conventional axonometric *drawing*, e.g. the isometric drawing instead of the isometric
projection, whose factors are √(2/3)).

Viewer side and depth
---------------------
With M the 2 × 3 matrix of the projection (sheet y up), the projecting direction towards the
viewer is s = m₁ × m₂ (its rows): M s = 0, and the viewer sees the sheet's x, y and s as a
right-handed frame. Two points with one image, X and X + t·ŝ, are ordered by t: the one with the
larger t is nearer the viewer. For an orthographic projection ŝ is the viewing direction; for an
oblique one it is the (slanted) projecting direction.

Hidden lines
------------
A :class:`Scene` records points, segments, curves, faces (planar polygons), cylinders and cones
in model space; :meth:`Scene.steps` projects them and classifies the line work exactly:

- each segment is split where its image crosses the image of an occluder's outline — a face's
  polygon (with shapely), a cylinder's outline generators and end ellipses (in closed form) — and
  where it pierces the occluder in space;
- each piece is visible or hidden as a whole, decided at its midpoint: a face hides it when the
  midpoint's image lies inside the face's image and the face lies in front of it along ŝ; a
  cylinder when the ray from the midpoint towards the viewer meets its surface;
- hidden pieces are drawn in :attr:`LineClass.HIDDEN` (ISO 128 dashed), visible ones in their own
  class. Curves (circles, ellipses, arcs) are classified chord by chord on a fine polygon (192
  chords a turn, 0.01 % of the radius from the true curve); a curve that is visible throughout is
  drawn as an exact :class:`~drafting.geometry.Ellipse`.

Shaded faces are painted under all line work, back to front; faces that cut each other are
split along their line of intersection first, so that the painter's order is exact.

By convention a centre line (:attr:`LineClass.AXIS`, a chain line) is drawn through everything:
pass ``hide=False`` for it (every drawing call takes ``hide``, default True).

Only the face visibility and the painting import shapely, inside the calls: importing this
module costs nothing.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Literal

from drafting.errors import GeometryError
from drafting.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment, Shape
from drafting.steps import Element, LineClass, Step

if TYPE_CHECKING:
    from drafting.labels import PlacedLabel

C = LineClass
Vec3 = tuple[float, float, float]
Vec2 = tuple[float, float]

#: Chords per full turn used to classify a curve's visibility.
CURVE_CHORDS = 192
#: The fraction of an arrow's length at its tip that carries the arrowhead and the label.
ARROW_TIP = 0.07
#: The view tag of every sheet value a pictorial projection makes.
VIEW = "pictorial"


# --- small vector helpers (tuples: cheap, exact, no numpy) ---------------------------------------


def add(p: Sequence[float], q: Sequence[float]) -> Vec3:
    return (p[0] + q[0], p[1] + q[1], p[2] + q[2])


def sub(p: Sequence[float], q: Sequence[float]) -> Vec3:
    return (p[0] - q[0], p[1] - q[1], p[2] - q[2])


def mul(k: float, p: Sequence[float]) -> Vec3:
    return (k * p[0], k * p[1], k * p[2])


def dot(p: Sequence[float], q: Sequence[float]) -> float:
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def cross(p: Sequence[float], q: Sequence[float]) -> Vec3:
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def norm(p: Sequence[float]) -> float:
    return math.sqrt(dot(p, p))


def unit(p: Sequence[float]) -> Vec3:
    n = norm(p)
    if n == 0:
        raise GeometryError("a direction needs a non-zero vector, got (0, 0, 0)")
    return (p[0] / n, p[1] / n, p[2] / n)


def lerp(p: Sequence[float], q: Sequence[float], t: float) -> Vec3:
    """The point p + t (q − p); exactly p at t = 0 and exactly q at t = 1."""
    if t == 1.0:
        return vec3(q)
    return (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]))


def vec3(p: Sequence[float]) -> Vec3:
    return (float(p[0]), float(p[1]), float(p[2]))


def perpendicular(n: Sequence[float]) -> Vec3:
    """A unit vector perpendicular to ``n``, chosen deterministically (horizontal when possible)."""
    n = unit(n)
    e = cross((0.0, 0.0, 1.0), n)
    if norm(e) < 1e-9:
        e = cross((1.0, 0.0, 0.0), n)
    return unit(e)


# ==============================================================================================
# projections


@dataclass(frozen=True, slots=True)
class Pictorial:
    """A parallel projection: ``ex``, ``ey``, ``ez`` are the images of X̂, Ŷ, Ẑ (sheet units per
    model unit, sheet y **up**). ``name`` describes it (for the figure's metadata)."""

    ex: Vec2
    ey: Vec2
    ez: Vec2
    name: str = "parallel projection"
    #: unit projecting direction towards the viewer (computed)
    toward: Vec3 = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        m1 = (self.ex[0], self.ey[0], self.ez[0])
        m2 = (self.ex[1], self.ey[1], self.ez[1])
        s = cross(m1, m2)
        if norm(s) <= 1e-12 * max(1.0, norm(m1) * norm(m2)):
            raise GeometryError(
                f"the axis images {self.ex}, {self.ey}, {self.ez} lie on one line: no parallel projection"
            )
        object.__setattr__(self, "toward", unit(s))

    # --- use ---------------------------------------------------------------------------------

    def xy(self, X: Sequence[float]) -> Vec2:
        """The image of model point ``X`` as sheet (x, y), y down."""
        ex, ey, ez = self.ex, self.ey, self.ez
        return (
            X[0] * ex[0] + X[1] * ey[0] + X[2] * ez[0],
            -(X[0] * ex[1] + X[1] * ey[1] + X[2] * ez[1]),
        )

    def project(self, X: Sequence[float], view: str = VIEW) -> Point:
        """The image of model point ``X`` as a sheet :class:`~drafting.geometry.Point` (y down)."""
        x, y = self.xy(X)
        return Point(x, y, view)

    def image(self, v: Sequence[float]) -> Vec2:
        """The image of a model *vector* (a direction or a displacement), sheet y down."""
        return self.xy(v)

    def depth(self, X: Sequence[float]) -> float:
        """Distance of ``X`` towards the viewer along ŝ: of two points with one image, the one
        with the larger depth is in front."""
        return dot(X, self.toward)

    @property
    def factors(self) -> Vec3:
        """The axis scale factors (foreshortenings) of X, Y, Z: the lengths of their images."""
        return (math.hypot(*self.ex), math.hypot(*self.ey), math.hypot(*self.ez))

    @property
    def orthogonal(self) -> bool:
        """Whether the projection is orthogonal up to scale (rows of M orthogonal, equal length)."""
        m1 = (self.ex[0], self.ey[0], self.ez[0])
        m2 = (self.ex[1], self.ey[1], self.ez[1])
        a, b = norm(m1), norm(m2)
        return abs(dot(m1, m2)) <= 1e-9 * a * b and abs(a - b) <= 1e-9 * max(a, b)

    def scaled(self, k: float) -> Pictorial:
        """The same projection, every image k times larger."""
        if not k > 0:
            raise GeometryError(f"a projection's scale factor must be > 0, got {k!r}")
        f = lambda v: (k * v[0], k * v[1])  # noqa: E731
        return Pictorial(f(self.ex), f(self.ey), f(self.ez), self.name)

    def normalised(self) -> Pictorial:
        """Scaled so that the largest axis factor is 1: the axonometric *drawing*."""
        return self.scaled(1.0 / max(self.factors))

    def named(self, name: str) -> Pictorial:
        return Pictorial(self.ex, self.ey, self.ez, name)

    def describe(self) -> str:
        """The name and the axis factors, e.g. ``dimetric (ISO 5456-3); X : Y : Z = 0.5 : 1 : 1``."""
        k = self.factors
        return f"{self.name}; X : Y : Z = " + " : ".join(f"{v:.3g}" for v in k)

    # --- constructors --------------------------------------------------------------------------

    @staticmethod
    def orthographic(
        direction: Sequence[float], up: Sequence[float] = (0.0, 0.0, 1.0), name: str = ""
    ) -> Pictorial:
        """The orthogonal projection seen from ``direction`` (from the scene towards the viewer),
        ``up`` drawn vertical: picture right r = up × d, picture up u = d × r."""
        d = unit(direction)
        r = cross(up, d)
        if norm(r) <= 1e-12 * norm(up):
            raise GeometryError(
                f"the viewing direction {tuple(direction)} is parallel to the up direction {tuple(up)}:"
                " choose another up"
            )
        r = unit(r)
        u = cross(d, r)
        nm = name or "orthogonal axonometry from ({:.4g}, {:.4g}, {:.4g})".format(*d)
        return Pictorial((r[0], u[0]), (r[1], u[1]), (r[2], u[2]), nm)

    @staticmethod
    def trimetric(direction: Sequence[float], up: Sequence[float] = (0.0, 0.0, 1.0)) -> Pictorial:
        """The trimetric (orthogonal) projection from a viewing direction: :meth:`orthographic`."""
        d = unit(direction)
        return Pictorial.orthographic(d, up, "trimetric from ({:.4g}, {:.4g}, {:.4g})".format(*d))

    @staticmethod
    def axonometric(angle_x_deg: float, angle_y_deg: float, name: str = "") -> Pictorial:
        """The orthogonal axonometry with Z vertical, X drawn to the lower left at ``angle_x_deg``
        below the horizontal and Y to the lower right at ``angle_y_deg``.

        The factors follow from M·Mᵀ = I (Weisbach): kx² sin 2αx = ky² sin 2αy,
        kx² cos²αx + ky² cos²αy = 1, kz² = 1 − kx² sin²αx − ky² sin²αy. Real only for
        αx, αy > 0 and αx + αy < 90°.
        """
        ax, ay = math.radians(angle_x_deg), math.radians(angle_y_deg)
        if not (ax > 0 and ay > 0 and ax + ay < math.pi / 2):
            raise GeometryError(
                f"axis angles {angle_x_deg:g}° and {angle_y_deg:g}° give no orthogonal axonometry: "
                "both must be > 0° with a sum < 90°"
            )
        kx2 = 1.0 / (math.cos(ax) ** 2 + math.cos(ay) ** 2 * math.sin(2 * ax) / math.sin(2 * ay))
        ky2 = kx2 * math.sin(2 * ax) / math.sin(2 * ay)
        kz2 = 1.0 - kx2 * math.sin(ax) ** 2 - ky2 * math.sin(ay) ** 2
        kx, ky, kz = math.sqrt(kx2), math.sqrt(ky2), math.sqrt(kz2)
        nm = name or f"orthogonal axonometry, X at {angle_x_deg:g}°, Y at {angle_y_deg:g}°"
        return Pictorial(
            (-kx * math.cos(ax), -kx * math.sin(ax)), (ky * math.cos(ay), -ky * math.sin(ay)), (0.0, kz), nm
        )

    @staticmethod
    def from_ratios(
        rx: float, ry: float, rz: float, signs: Sequence[float] = (1, 1, 1), name: str = ""
    ) -> Pictorial:
        """The orthogonal axonometry whose axis factors are in the ratio rx : ry : rz.

        The factors are k = λ·r with λ² = 2 / Σr² (Σk² = 2 for an orthogonal projection), the
        viewing direction d_i = ±√(1 − k_i²) with the ``signs`` (the octant the viewer is in).
        """
        r = (float(rx), float(ry), float(rz))
        if min(r) <= 0:
            raise GeometryError(f"axis ratios {r} must be > 0")
        lam2 = 2.0 / dot(r, r)
        k2 = [lam2 * v * v for v in r]
        if max(k2) > 1 + 1e-12:
            raise GeometryError(
                f"axis ratios {rx:g} : {ry:g} : {rz:g} admit no orthogonal axonometry: each factor "
                "k_i = r_i·√(2 / Σr²) must be ≤ 1"
            )
        d = tuple(math.copysign(math.sqrt(max(0.0, 1.0 - v)), s) for s, v in zip(signs, k2, strict=True))
        return Pictorial.orthographic(d, name=name or f"orthogonal axonometry {rx:g} : {ry:g} : {rz:g}")

    @staticmethod
    def isometric(signs: Sequence[float] = (1, 1, 1)) -> Pictorial:
        """The isometric projection (factors √(2/3)), viewed from the octant ``signs``."""
        return Pictorial.from_ratios(1, 1, 1, signs, "isometric")

    @staticmethod
    def dimetric(ratio: float = 0.5, signs: Sequence[float] = (1, 1, 1)) -> Pictorial:
        """The dimetric projection with X foreshortened ``ratio`` against Y and Z (ISO 5456-3: ½)."""
        name = "dimetric (ISO 5456-3)" if ratio == 0.5 else f"dimetric {ratio:g} : 1 : 1"
        return Pictorial.from_ratios(ratio, 1, 1, signs, name)

    @staticmethod
    def oblique(
        frontal: tuple[Sequence[float], Sequence[float]] = ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
        angle_deg: float = 45.0,
        ratio: float = 1.0,
        name: str = "",
    ) -> Pictorial:
        """An oblique projection: the plane of the orthonormal ``frontal`` pair in true shape (its
        first vector drawn to the right, the second up), the receding direction b₂ × b₁ (away from
        the viewer) drawn at ``angle_deg`` (counter-clockwise from the right) foreshortened ``ratio``.
        """
        b1, b2 = unit(frontal[0]), unit(frontal[1])
        if abs(dot(b1, b2)) > 1e-9:
            raise GeometryError(
                f"the frontal directions {tuple(frontal[0])}, {tuple(frontal[1])} must be perpendicular"
            )
        if not ratio > 0:
            raise GeometryError(f"the receding ratio must be > 0, got {ratio!r}")
        b3 = cross(b2, b1)
        a = math.radians(angle_deg)
        g3 = (ratio * math.cos(a), ratio * math.sin(a))
        # M = Σ g_i b_iᵀ (the b_i orthonormal), so the image of model axis j is Σ g_i (b_i)_j
        imgs = [(b1[j] + g3[0] * b3[j], b2[j] + g3[1] * b3[j]) for j in range(3)]
        nm = name or f"oblique, receding at {angle_deg:g}°, ratio {ratio:g}"
        return Pictorial(imgs[0], imgs[1], imgs[2], nm)

    @staticmethod
    def cavalier(
        frontal: tuple[Sequence[float], Sequence[float]] = ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
        angle_deg: float = 45.0,
    ) -> Pictorial:
        """The cavalier oblique projection: receding lines at true length."""
        return Pictorial.oblique(frontal, angle_deg, 1.0, f"cavalier oblique, receding at {angle_deg:g}°")

    @staticmethod
    def cabinet(
        frontal: tuple[Sequence[float], Sequence[float]] = ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
        angle_deg: float = 45.0,
    ) -> Pictorial:
        """The cabinet oblique projection: receding lines at half length."""
        return Pictorial.oblique(frontal, angle_deg, 0.5, f"cabinet oblique, receding at {angle_deg:g}°")


# ==============================================================================================
# model-space objects


@dataclass(frozen=True, slots=True)
class Ellipse3:
    """A planar ellipse in space, ``center + cos t·u + sin t·v``; a circle when u ⊥ v, |u| = |v|.

    Under a parallel projection it maps to the ellipse with the conjugate semi-diameters
    image(u), image(v) (:meth:`projected`).
    """

    center: Vec3
    u: Vec3
    v: Vec3

    @staticmethod
    def circle(
        center: Sequence[float], normal: Sequence[float], radius: float, first: Sequence[float] | None = None
    ) -> Ellipse3:
        """The circle about ``center`` of ``radius`` in the plane normal to ``normal``; t = 0 lies
        towards ``first`` (projected into the plane), else a horizontal direction if there is one."""
        if not radius > 0:
            raise GeometryError(f"a circle needs a radius > 0, got {radius!r}")
        n = unit(normal)
        if first is not None:
            f = sub(first, mul(dot(first, n), n))
            e1 = unit(f) if norm(f) > 1e-12 else perpendicular(n)
        else:
            e1 = perpendicular(n)
        e2 = cross(n, e1)
        return Ellipse3(vec3(center), mul(radius, e1), mul(radius, e2))

    @property
    def normal(self) -> Vec3:
        return unit(cross(self.u, self.v))

    def at(self, t: float) -> Vec3:
        c, s = math.cos(t), math.sin(t)
        return add(self.center, add(mul(c, self.u), mul(s, self.v)))

    def projected(self, proj: Pictorial) -> Ellipse:
        """Its image: :class:`~drafting.geometry.Ellipse` by conjugate semi-diameters.

        Raises :class:`~drafting.errors.GeometryError` when its plane is seen edge-on.
        """
        return Ellipse(proj.project(self.center), proj.image(self.u), proj.image(self.v))


def _ellipse2_at(e: Ellipse, t: float) -> Vec2:
    c, s = math.cos(t), math.sin(t)
    return (e.center.x + c * e.u[0] + s * e.v[0], e.center.y + c * e.u[1] + s * e.v[1])


def _affine(e: Ellipse, p: Vec2) -> Vec2:
    """(α, β) with p − centre = α u + β v: the ellipse's affine frame, where it is the unit circle."""
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    px, py = p[0] - e.center.x, p[1] - e.center.y
    return ((px * vy - py * vx) / det, (ux * py - uy * px) / det)


def tangent_params(e: Ellipse, p: Vec2) -> tuple[float, float] | None:
    """Parameters t of the two points of ellipse ``e`` whose tangents pass through ``p``, or None
    when p is not outside it. In the affine frame the ellipse is the unit circle and the tangent
    points from (α, β) lie at φ ± arccos(1/ρ), φ = atan2(β, α), ρ = |(α, β)|."""
    a, b = _affine(e, p)
    rho = math.hypot(a, b)
    if rho <= 1.0 + 1e-12:
        return None
    phi = math.atan2(b, a)
    d = math.acos(1.0 / rho)
    return (phi + d, phi - d)


def parallel_tangent_params(e: Ellipse, w: Vec2) -> tuple[float, float] | None:
    """Parameters t of the two points of ``e`` whose tangent is parallel to the vector ``w``."""
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    a, b = (w[0] * vy - w[1] * vx) / det, (ux * w[1] - uy * w[0]) / det
    if math.hypot(a, b) <= 1e-15:
        return None
    t = math.atan2(-a, b)
    return (t, t + math.pi)


def segment_ellipse_params(a2: Vec2, b2: Vec2, e: Ellipse) -> list[float]:
    """Parameters t in [0, 1] where the segment a2 → b2 crosses the ellipse ``e`` (closed form)."""
    p, q = _affine(e, a2), _affine(e, b2)
    dx, dy = q[0] - p[0], q[1] - p[1]
    A = dx * dx + dy * dy
    if A == 0:
        return []
    B = 2 * (p[0] * dx + p[1] * dy)
    Cc = p[0] * p[0] + p[1] * p[1] - 1.0
    disc = B * B - 4 * A * Cc
    if disc < 0:
        return []
    r = math.sqrt(disc)
    return [t for t in ((-B - r) / (2 * A), (-B + r) / (2 * A)) if 0.0 <= t <= 1.0]


def segment_segment_param(a2: Vec2, b2: Vec2, c2: Vec2, d2: Vec2) -> float | None:
    """The parameter t on a2 → b2 where it crosses the segment c2–d2, or None (parallel: None)."""
    rx, ry = b2[0] - a2[0], b2[1] - a2[1]
    sx, sy = d2[0] - c2[0], d2[1] - c2[1]
    den = rx * sy - ry * sx
    if abs(den) <= 1e-15 * (abs(rx) + abs(ry)) * (abs(sx) + abs(sy)):
        return None
    qx, qy = c2[0] - a2[0], c2[1] - a2[1]
    t = (qx * sy - qy * sx) / den
    u = (qx * ry - qy * rx) / den
    if -1e-12 <= t <= 1 + 1e-12 and -1e-12 <= u <= 1 + 1e-12:
        return min(1.0, max(0.0, t))
    return None


class Face:
    """A planar polygon in space (its vertices in order): an occluder and, shaded, a tint.

    ``occludes``: whether it hides what lies behind it. Its image polygon is built on first use
    (shapely, imported then).
    """

    def __init__(self, vertices: Sequence[Sequence[float]], proj: Pictorial, occludes: bool = True) -> None:
        vs = tuple(vec3(v) for v in vertices)
        if len(vs) < 3:
            raise GeometryError("a face needs at least three vertices")
        # Newell's normal: robust for any simple polygon
        n = [0.0, 0.0, 0.0]
        for p, q in zip(vs, vs[1:] + vs[:1], strict=True):
            n[0] += (p[1] - q[1]) * (p[2] + q[2])
            n[1] += (p[2] - q[2]) * (p[0] + q[0])
            n[2] += (p[0] - q[0]) * (p[1] + q[1])
        if norm(n) == 0:
            raise GeometryError(f"the face {vs} has no area")
        self.vertices = vs
        self.normal = unit(n)
        self.offset = dot(self.normal, vs[0])
        size = max(norm(sub(p, vs[0])) for p in vs)
        off = max(abs(dot(self.normal, p) - self.offset) for p in vs)
        if off > 1e-9 * max(size, 1.0):
            raise GeometryError(f"the face's vertices are not coplanar (off by {off:.3g})")
        self.proj = proj
        self.occludes = occludes
        self.image = tuple(proj.xy(v) for v in vs)
        xs, ys = [p[0] for p in self.image], [p[1] for p in self.image]
        self.bbox = (min(xs), min(ys), max(xs), max(ys))
        self._poly: Any = None

    @property
    def edge_on(self) -> bool:
        return abs(dot(self.normal, self.proj.toward)) <= 1e-9

    def _polygon(self) -> Any:
        if self._poly is None:
            import shapely

            poly = shapely.Polygon(self.image)
            if not poly.is_valid:
                poly = shapely.make_valid(poly)
            shapely.prepare(poly)
            self._poly = poly
        return self._poly

    def crossings(self, A: Vec3, B: Vec3, a2: Vec2, b2: Vec2) -> list[float]:
        """Where the segment's visibility against this face may change: its image crossing the
        face's outline, and its piercing point of the face's plane."""
        import shapely

        out: list[float] = []
        dx, dy = b2[0] - a2[0], b2[1] - a2[1]
        L2 = dx * dx + dy * dy
        if L2 > 0:
            hit = shapely.intersection(shapely.LineString([a2, b2]), self._polygon().boundary)
            for g in getattr(hit, "geoms", [hit]):
                if g.is_empty:
                    continue
                for x, y in g.coords:
                    out.append(((x - a2[0]) * dx + (y - a2[1]) * dy) / L2)
        den = dot(self.normal, sub(B, A))
        if abs(den) > 1e-15:
            t = (self.offset - dot(self.normal, A)) / den
            if 0.0 < t < 1.0:
                out.append(t)
        return out

    def hides(self, X: Vec3, tol: float) -> bool:
        """Whether the face lies in front of ``X`` along the viewer's projecting line."""
        if not self.occludes or self.edge_on:
            return False
        x, y = self.proj.xy(X)
        b = self.bbox
        if not (b[0] < x < b[2] and b[1] < y < b[3]):
            return False
        import shapely

        if not shapely.contains_xy(self._polygon(), x, y):
            return False
        t = (self.offset - dot(self.normal, X)) / dot(self.normal, self.proj.toward)
        return t > tol


class Cylinder:
    """A right circular cylinder from the centre ``base`` to the centre ``top``, of ``radius``.

    ``capped``: closed by its two end disks (an opaque solid) or an open tube. Its outline in a
    projection: the two end ellipses and the two generators tangent to both (their tangents
    parallel to the axis's image).
    """

    def __init__(
        self,
        base: Sequence[float],
        top: Sequence[float],
        radius: float,
        proj: Pictorial,
        capped: bool = True,
        occludes: bool = True,
    ) -> None:
        if not radius > 0:
            raise GeometryError(f"a cylinder needs a radius > 0, got {radius!r}")
        self.base, self.top = vec3(base), vec3(top)
        axis = sub(self.top, self.base)
        self.length = norm(axis)
        if self.length == 0:
            raise GeometryError("a cylinder needs two distinct end centres")
        self.w = unit(axis)
        self.radius = float(radius)
        self.proj = proj
        self.capped = capped
        self.occludes = occludes
        self.rim0 = Ellipse3.circle(self.base, self.w, radius)
        self.rim1 = Ellipse3(self.top, self.rim0.u, self.rim0.v)
        self.images: list[Ellipse] = []
        try:
            self.images = [self.rim0.projected(proj), self.rim1.projected(proj)]
        except GeometryError:  # seen side-on: the end circles are segments
            self.images = []
        # the outline generators: where the surface's normal cos t·û + sin t·v̂ is ⊥ ŝ
        s = proj.toward
        a, b = dot(self.rim0.u, s), dot(self.rim0.v, s)
        self.tangents: tuple[float, float] | None = None
        if math.hypot(a, b) > 1e-12 * self.radius:
            t = math.atan2(-a, b)
            self.tangents = (t, t + math.pi)
        self.generators: list[tuple[Vec3, Vec3]] = []
        if self.tangents is not None:
            self.generators = [(self.rim0.at(t), self.rim1.at(t)) for t in self.tangents]
        pts = [proj.xy(self.rim0.at(2 * math.pi * i / 64)) for i in range(64)]
        pts += [proj.xy(self.rim1.at(2 * math.pi * i / 64)) for i in range(64)]
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        pad = 1e-6 * (self.length + radius)
        self.bbox = (min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad)

    def _surface_params(self, P: Vec3, d: Vec3) -> list[float]:
        """Parameters t of P + t·d on the cylinder's surface (lateral within its length, caps)."""
        w, R = self.w, self.radius
        p = sub(P, self.base)
        pp = sub(p, mul(dot(p, w), w))
        dp = sub(d, mul(dot(d, w), w))
        out: list[float] = []
        a = dot(dp, dp)
        if a > 0:
            b = 2 * dot(pp, dp)
            c = dot(pp, pp) - R * R
            disc = b * b - 4 * a * c
            if disc >= 0:
                r = math.sqrt(disc)
                for t in ((-b - r) / (2 * a), (-b + r) / (2 * a)):
                    h = dot(p, w) + t * dot(d, w)
                    if -1e-12 * self.length <= h <= self.length * (1 + 1e-12):
                        out.append(t)
        if self.capped:
            dw = dot(d, w)
            if abs(dw) > 1e-15:
                for h in (0.0, self.length):
                    t = (h - dot(p, w)) / dw
                    q = add(pp, mul(t, dp))
                    if dot(q, q) <= R * R * (1 + 1e-12):
                        out.append(t)
        return out

    def crossings(self, A: Vec3, B: Vec3, a2: Vec2, b2: Vec2) -> list[float]:
        out: list[float] = []
        for e in self.images:
            out += segment_ellipse_params(a2, b2, e)
        if not self.images and self.tangents is not None:  # end circles seen edge-on: segments
            for rim in (self.rim0, self.rim1):
                p, q = (self.proj.xy(rim.at(t)) for t in self.tangents)
                t = segment_segment_param(a2, b2, p, q)
                if t is not None:
                    out.append(t)
        for g0, g1 in self.generators:
            t = segment_segment_param(a2, b2, self.proj.xy(g0), self.proj.xy(g1))
            if t is not None:
                out.append(t)
        out += [t for t in self._surface_params(A, sub(B, A)) if 0.0 < t < 1.0]
        return out

    def snap(self, X: Vec3) -> Vec3:
        """``X`` moved radially onto the lateral surface: a chord's midpoint of an end circle, which
        lies inside the solid, back onto the circle."""
        p = sub(X, self.base)
        h = dot(p, self.w)
        radial = sub(p, mul(h, self.w))
        n = norm(radial)
        if n == 0:
            return X
        return add(add(self.base, mul(h, self.w)), mul(self.radius / n, radial))

    def hides(self, X: Vec3, tol: float) -> bool:
        """Whether the ray from ``X`` towards the viewer meets the cylinder's surface."""
        if not self.occludes:
            return False
        return any(t > tol for t in self._surface_params(X, self.proj.toward))


Occluder = Face | Cylinder


# ==============================================================================================
# the scene


@dataclass(frozen=True, slots=True)
class _Item:
    kind: Literal["point", "chain", "arrow", "curve", "fill"]
    points: tuple[Vec3, ...]
    cls: LineClass
    label: str | None
    hide: bool
    step: int
    closed: bool = False
    conic: Ellipse3 | None = None  #: a curve that is an ellipse: drawn exactly when fully visible
    owner: Any = None  #: the occluder the item belongs to (not hidden by itself)
    self_occluding: bool = False  #: hidden by its owner too (a cylinder's own rims)
    fill: str | None = None
    center: Vec3 | None = None  #: an angle mark's vertex: its label is tried on the far side first


class Scene:
    """Model-space line work for one pictorial figure; :meth:`steps` projects it and classifies
    hidden lines against every occluder of the scene (also those added later).

    Group the drawing with :meth:`step` (each group becomes a step, i.e. an SVG layer). Faces'
    shading, when asked for, is drawn first, under all line work, in the first step.
    """

    def __init__(self, proj: Pictorial) -> None:
        self.proj = proj
        self._items: list[_Item] = []
        self._texts: list[str] = []
        self._occluders: list[Occluder] = []
        self._face_labels: list[tuple[int, str]] = []

    @property
    def number(self) -> int:
        """The number of the step being drawn."""
        return len(self._texts) + 1

    def step(self, text: str) -> int:
        """Close the current group as a step with ``text``; returns its number."""
        self._texts.append(text)
        return len(self._texts)

    def _add(self, item: _Item) -> None:
        self._items.append(item)

    # --- drawing -----------------------------------------------------------------------------

    def point(self, X: Sequence[float], label: str | None = None, cls: LineClass = C.GIVEN) -> Vec3:
        """A point (a small cross) with its label."""
        X = vec3(X)
        self._add(_Item("point", (X,), cls, label, False, self.number))
        return X

    def segment(
        self,
        A: Sequence[float],
        B: Sequence[float],
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        hide: bool = True,
    ) -> tuple[Vec3, Vec3]:
        """The segment AB; its hidden parts dashed (unless ``hide=False``)."""
        A, B = vec3(A), vec3(B)
        self._add(_Item("chain", (A, B), cls, label, hide, self.number))
        return A, B

    def polyline(
        self,
        points: Sequence[Sequence[float]],
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        closed: bool = False,
        hide: bool = True,
    ) -> None:
        pts = tuple(vec3(p) for p in points)
        if len(pts) < 2:
            raise GeometryError("a polyline needs at least two points")
        self._add(_Item("chain", pts, cls, label, hide, self.number, closed=closed))

    def arrow(
        self,
        A: Sequence[float],
        B: Sequence[float],
        label: str | None = None,
        cls: LineClass = C.DIMENSION,
        hide: bool = True,
    ) -> None:
        """An axis from A with an arrowhead at B (the renderer's leader: an open DIMENSION
        polyline gets an arrowhead at its last point); its hidden parts dashed."""
        self._add(_Item("arrow", (vec3(A), vec3(B)), cls, label, hide, self.number))

    def axes(
        self,
        origin: Sequence[float],
        lengths: Sequence[float] | float,
        labels: Sequence[str] = ("X", "Y", "Z"),
        negative: Sequence[float] | float = 0.0,
        hide: bool = True,
    ) -> None:
        """The frame's axes through ``origin``: X, Y, Z with arrowheads, from −negative to +length."""
        o = vec3(origin)
        ls = [float(lengths)] * 3 if isinstance(lengths, (int, float)) else [float(v) for v in lengths]
        ns = [float(negative)] * 3 if isinstance(negative, (int, float)) else [float(v) for v in negative]
        for i, (L, n, lab) in enumerate(zip(ls, ns, labels, strict=True)):
            e = [0.0, 0.0, 0.0]
            e[i] = 1.0
            self.arrow(add(o, mul(-n, e)), add(o, mul(L, e)), lab, hide=hide)

    def ellipse(
        self, e: Ellipse3, cls: LineClass = C.GIVEN, label: str | None = None, hide: bool = True
    ) -> Ellipse3:
        """A circle or ellipse in space: its image an exact ellipse where it is visible throughout."""
        self._add(_Item("curve", (), cls, label, hide, self.number, closed=True, conic=e))
        return e

    def circle(
        self,
        center: Sequence[float],
        normal: Sequence[float],
        radius: float,
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        hide: bool = True,
    ) -> Ellipse3:
        return self.ellipse(Ellipse3.circle(center, normal, radius), cls, label, hide)

    def arc(
        self,
        center: Sequence[float],
        a: Sequence[float],
        b: Sequence[float],
        radius: float,
        cls: LineClass = C.CONSTRUCTION,
        label: str | None = None,
        hide: bool = True,
    ) -> None:
        """The (shorter) arc about ``center`` from direction ``a`` to direction ``b``: an angle mark."""
        ua = unit(a)
        bp = sub(b, mul(dot(b, ua), ua))
        if norm(bp) <= 1e-12 * norm(b):
            raise GeometryError(f"the directions {tuple(a)} and {tuple(b)} are parallel: no angle to mark")
        ub = unit(bp)
        ang = math.atan2(dot(b, ub), dot(b, ua))
        n = max(8, math.ceil(abs(ang) / (2 * math.pi) * CURVE_CHORDS))
        pts = tuple(
            add(center, mul(radius, add(mul(math.cos(ang * i / n), ua), mul(math.sin(ang * i / n), ub))))
            for i in range(n + 1)
        )
        self._add(_Item("chain", pts, cls, label, hide, self.number, center=vec3(center)))

    def face(
        self,
        vertices: Sequence[Sequence[float]],
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        shade: str | None = None,
        occludes: bool = True,
        edges: bool = True,
    ) -> Face:
        """A plane shown as a polygon: its edges (hidden parts dashed), optionally shaded
        (``shade``: a fill colour such as ``"#ececec"``), hiding what lies behind it."""
        f = Face(vertices, self.proj, occludes)
        self._occluders.append(f)
        vs = f.vertices
        if shade is not None:
            self._add(
                _Item("fill", vs, C.REFERENCE, label, False, self.number, closed=True, owner=f, fill=shade)
            )
            label = None
        if edges:
            for k, (p, q) in enumerate(zip(vs, vs[1:] + vs[:1], strict=True)):
                self._add(_Item("chain", (p, q), cls, label if k == 0 else None, True, self.number, owner=f))
        return f

    def parallelogram(
        self,
        center: Sequence[float],
        e1: Sequence[float],
        e2: Sequence[float],
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        shade: str | None = None,
        occludes: bool = True,
    ) -> Face:
        """The parallelogram centre ± e1 ± e2 of a plane, as a :meth:`face`."""
        c = vec3(center)
        vs = [add(c, add(mul(s1, e1), mul(s2, e2))) for s1, s2 in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        return self.face(vs, cls, label, shade, occludes)

    def cylinder(
        self,
        base: Sequence[float],
        top: Sequence[float],
        radius: float,
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        capped: bool = True,
        occludes: bool = True,
    ) -> Cylinder:
        """A right circular cylinder: its end circles and its two outline generators; the far
        halves of the end circles it hides itself are dashed, as is what it hides."""
        cyl = Cylinder(base, top, radius, self.proj, capped, occludes)
        self._occluders.append(cyl)
        for rim in (cyl.rim0, cyl.rim1):
            self._add(_Item("curve", (), cls, None, True, self.number, True, rim, cyl, True))
        for k, (g0, g1) in enumerate(cyl.generators):
            self._add(_Item("chain", (g0, g1), cls, label if k == 0 else None, True, self.number, owner=cyl))
        return cyl

    def cone(
        self,
        apex: Sequence[float],
        base: Ellipse3,
        cls: LineClass = C.GIVEN,
        label: str | None = None,
        hide: bool = True,
        draw_base: bool = True,
    ) -> list[tuple[Vec3, Vec3]]:
        """A cone from ``apex`` over a base circle or ellipse (drawn as a transparent surface): the
        base and the two outline generators, the tangents from the apex's image to the base's
        image. Returns the generators (none when the apex's image lies inside the base's)."""
        V = vec3(apex)
        gens = self.outline(V, base)
        if draw_base:
            self.ellipse(base, cls, None, hide)
        for k, (p, q) in enumerate(gens):
            self.segment(p, q, cls, label if k == 0 else None, hide)
        return gens

    def outline(self, apex: Sequence[float], base: Ellipse3) -> list[tuple[Vec3, Vec3]]:
        """The outline generators of the cone from ``apex`` over ``base`` (drawing nothing): the
        tangents from the apex's image to the base's image, as (apex, point of the base)."""
        V = vec3(apex)
        try:
            ts = tangent_params(base.projected(self.proj), self.proj.xy(V))
        except GeometryError:  # the base seen edge-on
            return []
        return [] if ts is None else [(V, base.at(t)) for t in ts]

    # --- projection and hidden lines ----------------------------------------------------------

    def _tol(self) -> float:
        size = 1.0
        for it in self._items:
            for p in it.points:
                size = max(size, abs(p[0]), abs(p[1]), abs(p[2]))
            if it.conic is not None:
                size = max(size, norm(it.conic.center) + norm(it.conic.u) + norm(it.conic.v))
        return 1e-9 * size

    def pieces(
        self, A: Vec3, B: Vec3, owner: Any = None, self_occluding: bool = False
    ) -> list[tuple[float, float, bool]]:
        """The segment AB split into (t0, t1, hidden) pieces, neighbours of equal visibility merged."""
        return self._pieces(A, B, owner, self_occluding, self._tol())

    def _pieces(
        self, A: Vec3, B: Vec3, owner: Any, self_occluding: bool, tol: float
    ) -> list[tuple[float, float, bool]]:
        proj = self.proj
        a2, b2 = proj.xy(A), proj.xy(B)
        lo = (min(a2[0], b2[0]), min(a2[1], b2[1]))
        hi = (max(a2[0], b2[0]), max(a2[1], b2[1]))
        occs = [
            o
            for o in self._occluders
            if o.occludes
            and (o is not owner or self_occluding)
            and o.bbox[0] <= hi[0]
            and lo[0] <= o.bbox[2]
            and o.bbox[1] <= hi[1]
            and lo[1] <= o.bbox[3]
        ]
        if not occs:
            return [(0.0, 1.0, False)]
        ts = {0.0, 1.0}
        for o in occs:
            if o is owner:
                continue  # its own curves are classified chord by chord, not split
            ts.update(t for t in o.crossings(A, B, a2, b2) if 0.0 < t < 1.0)
        cuts = sorted(ts)
        out: list[tuple[float, float, bool]] = []
        for t0, t1 in itertools.pairwise(cuts):
            if t1 - t0 <= 1e-12:
                continue
            m = lerp(A, B, (t0 + t1) / 2)
            hidden = any(
                o.hides(o.snap(m) if o is owner and isinstance(o, Cylinder) else m, tol) for o in occs
            )
            if out and out[-1][2] == hidden:
                out[-1] = (out[-1][0], t1, hidden)
            else:
                out.append((t0, t1, hidden))
        return out or [(0.0, 1.0, False)]

    def _chain_runs(self, pts: Sequence[Vec3], it: _Item, tol: float) -> list[tuple[bool, list[Vec3]]]:
        """Runs of equal visibility along a chain of 3D points: (hidden, points)."""
        runs: list[tuple[bool, list[Vec3]]] = []
        for A, B in itertools.pairwise(pts):
            pcs = self._pieces(A, B, it.owner, it.self_occluding, tol) if it.hide else [(0.0, 1.0, False)]
            for t0, t1, hidden in pcs:
                p0, p1 = lerp(A, B, t0), lerp(A, B, t1)
                if runs and runs[-1][0] == hidden and runs[-1][1][-1] == p0:
                    runs[-1][1].append(p1)
                else:
                    runs.append((hidden, [p0, p1]))
        return runs

    def _curve_points(self, it: _Item) -> list[Vec3]:
        e = it.conic
        assert e is not None
        ts = [2 * math.pi * i / CURVE_CHORDS for i in range(CURVE_CHORDS)]
        if isinstance(it.owner, Cylinder) and it.owner.tangents is not None:
            # the outline generators touch the rims there: the rims' visibility changes there
            ts += [t % (2 * math.pi) for t in it.owner.tangents]
        ts = sorted(set(ts))
        return [e.at(t) for t in ts]

    def steps(self) -> tuple[Step, ...]:
        """The figure as steps of sheet elements (view ``"pictorial"``), hidden lines dashed."""
        tol = self._tol()
        n = max([len(self._texts)] + [it.step for it in self._items])
        texts = [*self._texts, *[""] * (n - len(self._texts))]
        per_step: dict[int, list[tuple[Shape, LineClass, str | None, str | None]]] = {
            k: [] for k in range(1, n + 1)
        }
        # shading under all line work, in the first step, painted back to front
        for pts, fill, label in self._paint([it for it in self._items if it.kind == "fill"]):
            poly = Polyline(_counter_clockwise([self.proj.project(p) for p in pts]), closed=True)
            per_step[1].append((poly, C.REFERENCE, label, fill))
        for it in self._items:
            if it.kind == "fill":
                continue
            out = per_step[it.step]
            if it.kind == "point":
                out.append((self.proj.project(it.points[0]), it.cls, it.label, None))
            elif it.kind == "curve":
                out.extend(self._curve_elements(it, tol))
            else:
                out.extend(self._chain_elements(it, tol))
        steps = []
        for k in range(1, n + 1):
            els = tuple(
                Element(shape, cls, k, f"s{k}-e{i + 1}", label, fill)
                for i, (shape, cls, label, fill) in enumerate(per_step[k])
            )
            steps.append(Step(k, texts[k - 1], els))
        return tuple(steps)

    def _paint(self, fills: list[_Item]) -> list[tuple[tuple[Vec3, ...], str | None, str | None]]:
        """The shaded faces as polygons in painting order (farthest first): faces that cut each
        other are split along their line of intersection, so that of any two pieces whose images
        overlap one is in front of the other throughout the overlap (the depth difference of two
        planes is affine in the image point and vanishes only on their line of intersection)."""
        import shapely

        faces = [it.owner for it in fills]
        pieces: list[tuple[tuple[Vec3, ...], _Item]] = []
        for it in fills:
            F: Face = it.owner
            if F.edge_on:
                continue
            polys = [F.vertices]
            for G in faces:
                if G is not F and not G.edge_on and _cuts(F, G):
                    polys = [q for poly in polys for q in split_polygon(poly, G.normal, G.offset)]
            pieces += [(poly, it) for poly in polys]
        imgs = [shapely.Polygon([self.proj.xy(p) for p in poly]) for poly, _ in pieces]
        n = len(pieces)
        mean = [sum(self.proj.depth(p) for p in poly) / len(poly) for poly, _ in pieces]
        behind: list[set[int]] = [set() for _ in range(n)]  # behind[j]: pieces to paint before j
        for i, j in itertools.combinations(range(n), 2):
            if not imgs[i].is_valid or not imgs[j].is_valid:
                continue
            ov = shapely.intersection(imgs[i], imgs[j])
            if ov.area <= 1e-9 * max(imgs[i].area, imgs[j].area):
                continue
            q = ov.representative_point()
            di = self._plane_depth(pieces[i][1].owner, (q.x, q.y))
            dj = self._plane_depth(pieces[j][1].owner, (q.x, q.y))
            if di < dj:
                behind[j].add(i)
            elif dj < di:
                behind[i].add(j)
        order: list[int] = []
        left = sorted(range(n), key=lambda k: (mean[k], k))
        while left:
            # the farthest piece with nothing left behind it (on a cycle: the farthest one)
            pick = next((k for k in left if not (behind[k] & set(left))), left[0])
            order.append(pick)
            left.remove(pick)
        out: list[tuple[tuple[Vec3, ...], str | None, str | None]] = []
        # a face's label goes on its piece with the largest area not painted over
        seen = [imgs[k] for k in order]
        shown = {k: imgs[k].area for k in order}
        for pos, k in enumerate(order):
            later = [g for g in seen[pos + 1 :] if g.is_valid]
            if later and imgs[k].is_valid:
                shown[k] = shapely.difference(imgs[k], shapely.union_all(later)).area
        largest: dict[int, int] = {}
        for k, (_poly, it) in enumerate(pieces):
            m = largest.get(id(it))
            if m is None or shown[k] > shown[m]:
                largest[id(it)] = k
        labelled = set(largest.values())
        for k in order:
            poly, it = pieces[k]
            out.append((poly, it.fill, it.label if k in labelled else None))
        return out

    def _plane_depth(self, F: Face, p: Vec2) -> float:
        """The depth (towards the viewer, along ŝ) of the point of F's plane whose image is p."""
        proj = self.proj
        m1 = (proj.ex[0], proj.ey[0], proj.ez[0])
        m2 = (proj.ex[1], proj.ey[1], proj.ez[1])
        s = proj.toward
        # X0 with M X0 = p (sheet y up) and ŝ·X0 = 0: the inverse of the matrix of rows m1, m2, ŝ
        # has the columns m2 × ŝ, ŝ × m1, m1 × m2 over its determinant
        det = dot(m1, cross(m2, s))
        X0 = add(mul(p[0] / det, cross(m2, s)), mul(-p[1] / det, cross(s, m1)))
        return (F.offset - dot(F.normal, X0)) / dot(F.normal, s)

    def _curve_elements(self, it: _Item, tol: float) -> list[tuple[Shape, LineClass, str | None, str | None]]:
        e = it.conic
        assert e is not None
        pts = self._curve_points(it)
        closed = [*pts, pts[0]]
        runs = self._chain_runs(closed, it, tol) if it.hide else [(False, closed)]
        if len(runs) == 1 and not runs[0][0]:
            try:
                return [(e.projected(self.proj), it.cls, it.label, None)]
            except GeometryError:  # edge-on: a segment
                pass
        if len(runs) > 1 and runs[0][0] == runs[-1][0]:
            # the run across the seam t = 0 is one run
            hidden, first = runs.pop(0)
            runs[-1] = (hidden, runs[-1][1] + first[1:])
        return self._runs_to_elements(runs, it)

    def _chain_elements(self, it: _Item, tol: float) -> list[tuple[Shape, LineClass, str | None, str | None]]:
        pts = list(it.points)
        if it.closed:
            pts.append(pts[0])
        runs = self._chain_runs(pts, it, tol)
        if it.kind == "arrow":
            return self._arrow_elements(runs, it)
        return self._runs_to_elements(runs, it)

    def _runs_to_elements(
        self, runs: list[tuple[bool, list[Vec3]]], it: _Item
    ) -> list[tuple[Shape, LineClass, str | None, str | None]]:
        proj = self.proj
        shapes: list[tuple[Shape, LineClass, bool]] = []
        for hidden, pts3 in runs:
            pts = _dedupe([proj.project(p) for p in pts3])
            if len(pts) < 2:
                continue
            if it.center is not None and not _faces_away(pts, proj.project(it.center)):
                pts.reverse()
            shape: Shape = Segment(pts[0], pts[1]) if len(pts) == 2 else Polyline(tuple(pts))
            shapes.append((shape, C.HIDDEN if hidden else it.cls, hidden))
        return _labelled(shapes, it.label)

    def _arrow_elements(
        self, runs: list[tuple[bool, list[Vec3]]], it: _Item
    ) -> list[tuple[Shape, LineClass, str | None, str | None]]:
        proj = self.proj
        out: list[tuple[Shape, LineClass, str | None, str | None]] = []
        for k, (hidden, pts3) in enumerate(runs):
            a, b = proj.project(pts3[0]), proj.project(pts3[-1])
            if (a.x, a.y) == (b.x, b.y):
                continue
            last = k == len(runs) - 1
            if hidden:
                out.append((Segment(a, b), C.HIDDEN, it.label if last else None, None))
            elif last:
                # the arrowhead's piece carries the label, so that it is lettered at the tip
                A, B = it.points
                tip = lerp(A, B, 1.0 - ARROW_TIP)
                if norm(sub(pts3[-1], pts3[0])) > ARROW_TIP * norm(sub(B, A)) * (1 + 1e-9):
                    m = proj.project(tip)
                    out.append((Segment(a, m), C.REFERENCE, None, None))
                    a = m
                out.append((Polyline((a, b)), it.cls, it.label, None))
            else:
                # a visible part before the tip: thin continuous, without arrowheads
                out.append((Segment(a, b), C.REFERENCE, None, None))
        return out


def split_polygon(poly: Sequence[Vec3], n: Vec3, offset: float) -> list[tuple[Vec3, ...]]:
    """A planar polygon cut by the plane n·X = offset: its parts on either side (one part when the
    plane misses it), each with at least three vertices (Sutherland–Hodgman, both sides)."""
    side = [dot(n, p) - offset for p in poly]
    scale = max(abs(v) for v in side) or 1.0
    if all(v >= -1e-12 * scale for v in side) or all(v <= 1e-12 * scale for v in side):
        return [tuple(poly)]
    neg: list[Vec3] = []
    pos: list[Vec3] = []
    m = len(poly)
    for i in range(m):
        p, q = poly[i], poly[(i + 1) % m]
        sp, sq = side[i], side[(i + 1) % m]
        (neg if sp < 0 else pos).append(p)
        if (sp < 0) != (sq < 0) and sp != sq:
            x = lerp(p, q, sp / (sp - sq))
            neg.append(x)
            pos.append(x)
    return [tuple(part) for part in (neg, pos) if len(part) >= 3]


def _cuts(F: Face, G: Face) -> bool:
    """Whether face G cuts face F: F's line of intersection with G's plane meets G itself."""
    side = [dot(G.normal, p) - G.offset for p in F.vertices]
    if all(v >= 0 for v in side) or all(v <= 0 for v in side):
        return False
    pts = []
    m = len(F.vertices)
    for i in range(m):
        sp, sq = side[i], side[(i + 1) % m]
        if (sp < 0) != (sq < 0) and sp != sq:
            pts.append(lerp(F.vertices[i], F.vertices[(i + 1) % m], sp / (sp - sq)))
    if len(pts) < 2:
        return False
    import shapely

    cut = shapely.LineString([F.proj.xy(p) for p in pts])
    return bool(shapely.intersection(cut, G._polygon()).length > 1e-9 * max(cut.length, 1e-12))


def _counter_clockwise(pts: list[Point]) -> tuple[Point, ...]:
    """The polygon's vertices counter-clockwise as seen (y down): a label is then tried on the
    left of its outline first, which is inside it."""
    area = sum(p.x * q.y - q.x * p.y for p, q in zip(pts, pts[1:] + pts[:1], strict=True))
    return tuple(reversed(pts)) if area > 0 else tuple(pts)


def _faces_away(pts: list[Point], vertex: Point) -> bool:
    """Whether the left side (as seen) of the chain at its middle faces away from ``vertex``:
    where an angle mark's label is tried first."""
    i = max(0, len(pts) // 2 - 1)
    p, q = pts[i], pts[i + 1]
    dx, dy = q.x - p.x, q.y - p.y
    mx, my = (p.x + q.x) / 2 - vertex.x, (p.y + q.y) / 2 - vertex.y
    return dy * mx - dx * my > 0


def _dedupe(pts: list[Point]) -> list[Point]:
    out: list[Point] = []
    for p in pts:
        if not out or (p.x, p.y) != (out[-1].x, out[-1].y):
            out.append(p)
    return out


def _length(shape: Shape) -> float:
    if isinstance(shape, Segment):
        return shape.length
    if isinstance(shape, Polyline):
        return sum(math.hypot(q.x - p.x, q.y - p.y) for p, q in itertools.pairwise(shape.points))
    return 0.0


def _labelled(
    shapes: list[tuple[Shape, LineClass, bool]], label: str | None
) -> list[tuple[Shape, LineClass, str | None, str | None]]:
    """The label goes on the longest visible piece (the longest hidden one if none is visible)."""
    if not shapes:
        return []
    best = -1
    if label:
        vis = [i for i, s in enumerate(shapes) if not s[2]]
        pool = vis or list(range(len(shapes)))
        best = max(pool, key=lambda i: (_length(shapes[i][0]), -i))
    return [(s, cls, label if i == best else None, None) for i, (s, cls, _h) in enumerate(shapes)]


# ==============================================================================================
# moving finished drawings: scale and translate sheet elements (a similarity, no rotation)


def transform_shape(shape: Shape, k: float, dx: float, dy: float) -> Shape:
    """``shape`` scaled by k about the sheet origin, then moved by (dx, dy) mm."""

    def P(p: Point) -> Point:
        return Point(k * p.x + dx, k * p.y + dy, p.view)

    if isinstance(shape, Point):
        return P(shape)
    if isinstance(shape, Segment):
        return Segment(P(shape.p), P(shape.q))
    if isinstance(shape, Line):
        return Line(P(shape.p), P(shape.q))
    if isinstance(shape, Ray):
        return Ray(P(shape.origin), P(shape.through))
    if isinstance(shape, Polyline):
        return Polyline(tuple(P(p) for p in shape.points), shape.closed)
    if isinstance(shape, Ellipse):
        return Ellipse(P(shape.center), (k * shape.u[0], k * shape.u[1]), (k * shape.v[0], k * shape.v[1]))
    if isinstance(shape, Circle):
        return Circle(P(shape.center), k * shape.radius)
    if isinstance(shape, Arc):
        return Arc(P(shape.center), k * shape.radius, shape.start_deg, shape.sweep_deg)
    raise TypeError(f"cannot transform a {type(shape).__name__}")


def transform_steps(steps: Iterable[Step], k: float, dx: float = 0.0, dy: float = 0.0) -> tuple[Step, ...]:
    """Every element of ``steps`` scaled by k about the sheet origin and moved by (dx, dy)."""
    return tuple(
        replace(s, elements=tuple(replace(e, shape=transform_shape(e.shape, k, dx, dy)) for e in s.elements))
        for s in steps
    )


def translate_label(lab: PlacedLabel, dx: float, dy: float) -> PlacedLabel:
    """A placed label moved by (dx, dy) mm (coordinates kept to 0.001 mm)."""
    x, y, w, h = lab.bbox
    leader = None
    if lab.leader is not None:
        (x1, y1), (x2, y2) = lab.leader
        leader = ((round(x1 + dx, 3), round(y1 + dy, 3)), (round(x2 + dx, 3), round(y2 + dy, 3)))
    return replace(
        lab,
        x=round(lab.x + dx, 3),
        y=round(lab.y + dy, 3),
        bbox=(round(x + dx, 3), round(y + dy, 3), w, h),
        leader=leader,
    )


def extent(steps: Iterable[Step]) -> tuple[float, float, float, float]:
    """The bounding box (x0, y0, x1, y1) of the line work of ``steps`` (sheet mm)."""
    from drafting.labels import shape_coords
    from drafting.sheet import Rect

    big = Rect(-1e6, -1e6, 2e6, 2e6)
    xs: list[float] = []
    ys: list[float] = []
    for s in steps:
        for e in s.elements:
            for pl in shape_coords(e.shape, big):
                xs += [p[0] for p in pl]
                ys += [p[1] for p in pl]
    if not xs:
        return (0.0, 0.0, 0.0, 0.0)
    return (min(xs), min(ys), max(xs), max(ys))
