"""Parallel projections of model space onto the sheet: the axonometric and oblique ones.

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
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core.errors import GeometryError
from drafting.core.geometry import Point
from drafting.core.record import field, record
from drafting.core.vec3 import Vec2, Vec3, cross, dot, norm, unit

#: The view tag of every sheet value a pictorial projection makes.
VIEW = "pictorial"


@record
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
        """The image of model point ``X`` as a sheet :class:`~drafting.core.geometry.Point` (y down)."""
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
