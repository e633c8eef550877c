"""The scene: model-space line work of one pictorial figure, projected with exact hidden lines.

A :class:`Scene` records points, segments, curves, faces (planar polygons), cylinders and cones
in model space; :meth:`Scene.steps` projects them and classifies the line work exactly:

- each segment is split where its visibility may change against an occluder of the scene
  (:mod:`drafting.pictorial.occluders`: where its image crosses the image of the occluder's
  outline, and where it pierces the occluder in space);
- each piece is visible or hidden as a whole, decided at its midpoint;
- hidden pieces are drawn in :attr:`LineClass.HIDDEN` (ISO 128 dashed), visible ones in their own
  class. Curves (circles, ellipses, arcs) are classified chord by chord on a fine polygon (192
  chords a turn, 0.01 % of the radius from the true curve); a curve that is visible throughout is
  drawn as an exact :class:`~drafting.core.geometry.Ellipse`.

Shaded faces are painted under all line work, back to front (:mod:`drafting.pictorial.paint`).

By convention a centre line (:attr:`LineClass.AXIS`, a chain line) is drawn through everything:
pass ``hide=False`` for it (every drawing call takes ``hide``, default True).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Any, Literal

from drafting.core.errors import GeometryError
from drafting.core.geometry import Point, Polyline, Segment, Shape
from drafting.core.record import record
from drafting.core.vec3 import Vec3, add, dot, lerp, mul, norm, sub, unit, vec3
from drafting.pictorial.conics import Ellipse3, tangent_params
from drafting.pictorial.occluders import Cylinder, Face, Occluder
from drafting.pictorial.paint import paint
from drafting.pictorial.projection import Pictorial
from drafting.tools.steps import Element, LineClass, Step

C = LineClass

#: Chords per full turn used to classify a curve's visibility.
CURVE_CHORDS = 192
#: The fraction of an arrow's length at its tip that carries the arrowhead and the label.
ARROW_TIP = 0.07


@record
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
        fills = [(it.owner, it.fill, it.label) for it in self._items if it.kind == "fill"]
        for pts, fill, label in paint(self.proj, fills):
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
