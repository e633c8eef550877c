"""Shaded faces painted back to front: faces that cut each other split first, so that the
painter's order is exact.

Of two pieces whose images overlap, the one in front is the one whose plane is nearer the viewer
at a point of the overlap: the depth difference of two planes is affine in the image point and
vanishes only on their line of intersection, so once the faces are split along those lines it has
one sign throughout any overlap. Shapely is imported inside the calls.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

from drafting.core.vec3 import Vec2, Vec3, add, cross, dot, lerp, mul
from drafting.pictorial.occluders import Face
from drafting.pictorial.projection import Pictorial

#: a shaded face as asked for: (face, fill colour, label)
Fill = tuple[Face, str | None, str | None]
#: a painted piece: (its vertices in space, fill colour, label or None)
Painted = tuple[tuple[Vec3, ...], str | None, str | None]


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


def cuts(F: Face, G: Face) -> bool:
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
    return bool(shapely.intersection(cut, G.polygon()).length > 1e-9 * max(cut.length, 1e-12))


def plane_depth(proj: Pictorial, F: Face, p: Vec2) -> float:
    """The depth (towards the viewer, along ŝ) of the point of F's plane whose image is p."""
    m1 = (proj.ex[0], proj.ey[0], proj.ez[0])
    m2 = (proj.ex[1], proj.ey[1], proj.ez[1])
    s = proj.toward
    # X0 with M X0 = p (sheet y up) and ŝ·X0 = 0: the inverse of the matrix of rows m1, m2, ŝ
    # has the columns m2 × ŝ, ŝ × m1, m1 × m2 over its determinant
    det = dot(m1, cross(m2, s))
    X0 = add(mul(p[0] / det, cross(m2, s)), mul(-p[1] / det, cross(s, m1)))
    return (F.offset - dot(F.normal, X0)) / dot(F.normal, s)


def paint(proj: Pictorial, fills: Sequence[Fill]) -> list[Painted]:
    """The shaded faces as polygons in painting order (farthest first), faces that cut each other
    split along their line of intersection; a face's label on its piece that shows most."""
    import shapely

    faces = [F for F, _fill, _label in fills]
    pieces: list[tuple[tuple[Vec3, ...], int]] = []  # (polygon, index of its fill)
    for f, (F, _fill, _label) in enumerate(fills):
        if F.edge_on:
            continue
        polys = [F.vertices]
        for G in faces:
            if G is not F and not G.edge_on and cuts(F, G):
                polys = [q for poly in polys for q in split_polygon(poly, G.normal, G.offset)]
        pieces += [(poly, f) for poly in polys]
    imgs = [shapely.Polygon([proj.xy(p) for p in poly]) for poly, _ in pieces]
    n = len(pieces)
    mean = [sum(proj.depth(p) for p in poly) / len(poly) for poly, _ in pieces]
    behind: list[set[int]] = [set() for _ in range(n)]  # behind[j]: pieces to paint before j
    for i, j in itertools.combinations(range(n), 2):
        if not imgs[i].is_valid or not imgs[j].is_valid:
            continue
        ov = shapely.intersection(imgs[i], imgs[j])
        if ov.area <= 1e-9 * max(imgs[i].area, imgs[j].area):
            continue
        q = ov.representative_point()
        di = plane_depth(proj, fills[pieces[i][1]][0], (q.x, q.y))
        dj = plane_depth(proj, fills[pieces[j][1]][0], (q.x, q.y))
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
    # a face's label goes on its piece with the largest area not painted over
    seen = [imgs[k] for k in order]
    shown = {k: imgs[k].area for k in order}
    for pos, k in enumerate(order):
        later = [g for g in seen[pos + 1 :] if g.is_valid]
        if later and imgs[k].is_valid:
            shown[k] = shapely.difference(imgs[k], shapely.union_all(later)).area
    largest: dict[int, int] = {}
    for k, (_poly, f) in enumerate(pieces):
        m = largest.get(f)
        if m is None or shown[k] > shown[m]:
            largest[f] = k
    labelled = set(largest.values())
    out: list[Painted] = []
    for k in order:
        poly, f = pieces[k]
        _F, fill, label = fills[f]
        out.append((poly, fill, label if k in labelled else None))
    return out
