"""Occluders: the faces and solids of a scene that hide what lies behind them.

Each occluder answers two questions about a segment of model space (and its image):

- :meth:`crossings` — the parameters along it where its visibility against the occluder may
  change: where its image crosses the image of the occluder's outline (a face's polygon with
  shapely; a cylinder's end ellipses and outline generators in closed form) and where it pierces
  the occluder in space;
- :meth:`hides` — whether a point is hidden: a face hides it when the point's image lies inside
  the face's image and the face lies in front of it along ŝ; a cylinder when the ray from the
  point towards the viewer meets its surface.

Between two consecutive crossings the visibility is constant, so a piece is classified exactly
at its midpoint (:meth:`drafting.pictorial.scene.Scene.pieces`). Shapely is imported on first
use, inside the calls.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from drafting.core.errors import GeometryError
from drafting.core.geometry import Ellipse
from drafting.core.vec3 import Vec2, Vec3, add, dot, mul, norm, sub, unit, vec3
from drafting.pictorial.conics import Ellipse3, segment_ellipse_params, segment_segment_param
from drafting.pictorial.projection import Pictorial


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

    def polygon(self) -> Any:
        """Its image as a valid, prepared shapely polygon (built on first use)."""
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
            hit = shapely.intersection(shapely.LineString([a2, b2]), self.polygon().boundary)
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

        if not shapely.contains_xy(self.polygon(), x, y):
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
