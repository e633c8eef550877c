"""What turns a development into a net to cut out and fold into a closed model: the base and the
cut face attached in true shape, and glue tabs on every edge that is glued when folding.

Only drafting operations; this module never imports :mod:`constructions.developments.analytic`.

- :func:`copy_on_edge`: a polygon copied onto an edge of the net by triangles (its side is a
  hinge: the base on a side of the base line, the cut face on a side of the cut line). Each
  other vertex is where two arcs cross: about the hinge's ends, with the vertex's distances from
  the source edge's ends taken with the compass; of the two crossings, the one beyond the hinge,
  on the side away from the lateral surface (folding the face about the hinge then lays it on
  the solid, the right way round, since the hinge's ends keep their names).
- :func:`copy_at_point`: a curve's points copied so that one of them sits at a point of the net
  with the curve's chord through its neighbours parallel to the net's (the two curves touch
  there, as the cut face of a cylinder or cone touches the developed cut curve): a second anchor
  laid off with the divider along those chords, then triangles as above.
- :func:`glue`: the tabs round the net's outline: on each edge to be glued, on the outside,
  their chamfers sharpened where the outline turns in sharply, left out where a tab would lie
  on another part of the net, or be too narrow to glue (near the point where a circle or curve
  touches it). The edges
  with tabs are folded: they are drawn as fold lines.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from constructions.developments.net_layout import choose, circle_at, placed_copy
from drafting.core import geometry as g
from drafting.core.geometry import Line, Point
from drafting.core.record import record
from drafting.dg.conics import curve_spans, french_curve
from drafting.dg.developments import glue_tab, tab_outline
from drafting.dg.visibility import has_area, inside, inside_many
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass

__all__ = ["NetLines", "beyond", "close_net", "copy_at_point", "copy_on_edge", "curve_outline", "glue"]

#: the tabs' width (sheet mm): what a student's fingers and a glue stick need
TAB_MM = 6.0


def beyond(a: Point, b: Point, inner: Point) -> Point:
    """A point on the side of the line ab away from ``inner``: for choosing a root (a look)."""
    line = Line(a, b)
    ux, uy = line.direction
    p = Point(a.x - uy, a.y + ux, a.view)
    return p if line.side(p) * line.side(inner) < 0 else Point(a.x + uy, a.y - ux, a.view)


def _triangle(d: Drafter, p: Point, q: Point, src_p: Point, src_q: Point, v: Point, far: Point) -> Point:
    """The point whose distances from p and q are those of v from src_p and src_q, on the side of
    pq where ``far`` lies: two arcs of the compass."""
    about_p = d.compass(p, (src_p, v), draw=False)
    about_q = d.compass(q, (src_q, v), draw=False)
    x = d.intersect(about_p, about_q, side_of=(Line(p, q), far))
    d.arc_mark(about_p, x)
    d.arc_mark(about_q, x)
    return x


def copy_on_edge(
    d: Drafter, hinge: tuple[Point, Point], src: Sequence[Point], i: int, inner: Point
) -> list[Point]:
    """The polygon ``src`` (its vertices in order) copied with its side src[i]src[i + 1] on the
    ``hinge`` (src[i] on hinge[0]), beyond the hinge from ``inner``; returns the copied vertices
    in the order of ``src`` (those of the hinge are the hinge's ends)."""
    n = len(src)
    p, q = hinge
    far = beyond(p, q, inner)
    sp, sq = src[i % n], src[(i + 1) % n]
    out: list[Point] = []
    for j, v in enumerate(src):
        if j == i % n:
            out.append(p)
        elif j == (i + 1) % n:
            out.append(q)
        else:
            out.append(_triangle(d, p, q, sp, sq, v, far))
    return out


def copy_at_point(
    d: Drafter,
    at: Point,
    chord: tuple[Point, Point],
    src: Sequence[Point],
    i: int,
    inner: Point,
) -> list[Point]:
    """The closed curve through ``src`` copied with its point src[i] on ``at``, the chord of its
    neighbours src[i − 1]src[i + 1] parallel to ``chord`` (the net's chord through at's
    neighbours, in the same sense), the copy on the side of the chord's parallel through ``at``
    away from ``inner``. Returns the copied points in the order of ``src``."""
    n = len(src)
    s_at, s_prev, s_next = src[i % n], src[(i - 1) % n], src[(i + 1) % n]
    # the second anchor: along the neighbours' chord through src[i], a free length, carried with
    # the divider along the net's chord through ``at``
    s_line = d.parallel(d.line_through(s_prev, s_next, draw=False), s_at, C.CONSTRUCTION, draw=False)
    s_w = d.lay_off(s_line, s_at, 0.5 * g.distance(s_prev, s_next), free=True)
    d.segment(s_at, s_w, C.CONSTRUCTION)
    n_line = d.parallel(d.line_through(*chord, draw=False), at, C.CONSTRUCTION, draw=False)
    w = d.lay_off(n_line, at, (s_at, s_w))
    d.segment(at, w, C.CONSTRUCTION)
    far = beyond(at, w, inner)
    out: list[Point] = []
    for j, v in enumerate(src):
        out.append(at if j == i % n else _triangle(d, at, w, s_at, s_w, v, far))
    return out


def curve_outline(points: Sequence[Point], closed: bool) -> list[Point]:
    """The French curve through ``points`` as a polygon (its samples, without repeats): for the
    looks at the net's outline."""
    out: list[Point] = []
    for span in curve_spans(points, closed):
        out.extend(span if not out else span[1:])
    if closed and len(out) > 1 and g.isclose(out[0], out[-1]):
        out.pop()
    return out


def _turn(a: Point, v: Point, b: Point) -> float:
    """The angle (degrees, 0–360) at v from the ray v→a round to v→b, counter-clockwise as seen."""
    return (g.heading(v, b) - g.heading(v, a)) % 360.0


def glue(
    d: Drafter,
    outline: Sequence[Point],
    tabbed: Sequence[bool],
    *,
    width_mm: float = TAB_MM,
) -> list[bool]:
    """Glue tabs on the outside of the closed ``outline`` (the whole net's boundary, vertices in
    order) on every edge i (outline[i] to outline[i + 1]) with ``tabbed[i]``: 45° chamfers, or
    sharper where the outline's outside angle at an end is small (shared with the neighbour's
    tab if that edge has one too); a tab that would lie on the net itself is left out (a look).
    Returns which edges got a tab."""
    n = len(outline)
    area = has_area(outline)
    # the outside angle at each vertex, between its two edges, on the side away from the net:
    # the angle from the next edge round to the previous one is inside if its bisector is (a look)
    turns, probes = [], []
    for i in range(n):
        prev, v, nxt = outline[i - 1], outline[i], outline[(i + 1) % n]
        turn = _turn(nxt, v, prev)
        h = math.radians(g.heading(v, nxt) + turn / 2)
        turns.append(turn)
        probes.append(Point(v.x + 0.05 * math.cos(h), v.y - 0.05 * math.sin(h), v.view))
    outside = [
        360.0 - turn if held else turn
        for turn, held in zip(turns, inside_many(probes, outline, area), strict=True)
    ]
    got: list[bool] = []
    for i in range(n):
        a, b = outline[i], outline[(i + 1) % n]
        if not tabbed[i] or g.distance(a, b) <= 1.0:
            got.append(False)
            continue
        ends = []
        for at, other in ((i, i - 1), ((i + 1) % n, (i + 1) % n)):  # each end's vertex, its other edge
            share = 0.45 if tabbed[other % n] else 0.9
            ends.append(max(5.0, min(45.0, share * outside[at])))
        mid = Point((a.x + b.x) / 2, (a.y + b.y) / 2, a.view)
        ux, uy = Line(a, b).direction
        probe = Point(mid.x - uy * 0.1, mid.y + ux * 0.1, a.view)
        inner_pt = (
            probe if inside(probe, outline, area) else Point(mid.x + uy * 0.1, mid.y - ux * 0.1, a.view)
        )
        corners = tab_outline(a, b, inner_pt, width_mm, ends[0], ends[1])
        narrow = abs(Line(a, b).side(corners[1])) < 0.3 * width_mm  # too narrow to glue: left out
        if narrow or any(inside_many(_samples(corners), outline, area)):
            got.append(False)
            continue
        glue_tab(d, a, b, inner_pt, width_mm, ends[0], ends[1])
        got.append(True)
    return got


def _samples(corners: tuple[Point, Point, Point, Point]) -> list[Point]:
    """Points of a tab's outline and inside, off its seam: where it would cover the net."""
    a, a2, b2, b = corners
    mid = lambda p, q, t: Point(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.view)  # noqa: E731
    out = [a2, b2]
    for t in (0.25, 0.5, 0.75):
        out += [mid(a2, b2, t), mid(mid(a, b, t), mid(a2, b2, t), 0.5)]
    out += [mid(a, a2, 0.5), mid(b, b2, 0.5)]
    return out


@record
class NetLines:
    """How close_net wants the lateral surface's boundary drawn: each span of the base line
    D[i]D[i + 1] and of the cut line E[i]E[i + 1] a cut (``RESULT``) or a fold (``FOLD``: a hinge
    of an attached face, or an edge with a tab)."""

    bottom: tuple[LineClass, ...]
    top: tuple[LineClass, ...]
    #: where the base and the cut face went: the side (point) k of the base line and m of the cut
    #: line, the copies' points (a circle: its centre and point of contact), the tabs' edges
    k: int = 0
    m: int = 0
    base: tuple[Point, ...] = ()
    face: tuple[Point, ...] = ()
    tabs: tuple[tuple[Point, Point], ...] = ()


#: the points of a circle's outline for the looks at the net
CIRCLE_SAMPLES = 72
#: the gap (sheet mm) between the net and a face drawn apart from it
APART_MM = 12.0


def close_net(
    d: Drafter,
    D: Sequence[Point],
    E: Sequence[Point],
    base: Sequence[Point] | tuple[Point, Point],
    shape: Sequence[Point],
    curved: bool,
    apex: Point | None,
    drawn: Sequence[Point] = (),
    x_left: float = -math.inf,
) -> NetLines:
    """The net closed: the lateral surface's development (base line D[0] … D[n], cut line E[0] …
    E[n], the seam D[n]E[n]) gets the base and the cut face in true shape, and glue tabs.

    A polygon (prism, pyramid) is copied onto a side of the development (:func:`copy_on_edge`):
    the base (``base``: its vertices in the plan) onto a side of the base line, beyond it, the
    cut face (``shape``: the section's true shape) onto a side of the cut line, beyond it (for
    the pyramid towards the apex, where the part cut off was), the hinges drawn as fold lines.
    A circle (cylinder, cone; ``base``: its centre and a point of it in the plan) is drawn
    touching the base line at a division point (the radius with the divider, on the
    perpendicular there, or on the cone's radius produced); the cut face's curve
    (:func:`copy_at_point`) touching the cut line at a division point. Which side or point: the
    look of :mod:`.net_layout` (clear of the lateral surface, of the other face and of the views
    left of ``x_left``, the net kept compact with the points ``drawn`` so far).
    Tabs (:func:`glue`): on the seam, on the free sides of the attached polygons, and, for the
    curved solids, on the spans of the base line and the cut line (where they clear the circle
    and the curve)."""
    n = len(D) - 1
    k, m = _places(D, E, base, shape, curved, apex, drawn, x_left)
    loop: list[Point] = []
    flags: list[bool] = []
    where: dict[str, int] = {}

    def add(p: Point, tab: bool, name: str | None = None) -> None:  # the edge from p to the next
        if name:
            where[name] = len(loop)
        loop.append(p)
        flags.append(tab)

    base_net: list[Point] = []
    top_net: list[Point] = []
    ring: list[Point] = []
    rim: list[Point] = []
    # a face with no room beside its edge is drawn apart, right of the net (a free place)
    right = max(p.x for p in (*drawn, *D, *E)) + APART_MM
    mid_y = 0.5 * (min(p.y for p in (*D, *E)) + max(p.y for p in (*D, *E)))
    # -- the base ----------------------------------------------------------------------------------
    if curved:
        centre_src, on_src = base
        if k is not None:
            toward = d.line_through(D[k], E[k] if apex is None else apex, draw=False)
            centre = d.lay_off(toward, D[k], (centre_src, on_src), sign=-1.0)
        else:
            r = g.distance(centre_src, on_src)
            centre = d.free(Point(right + r, mid_y, D[0].view))
            right += 2 * r + APART_MM
        circle = d.compass(centre, (centre_src, on_src), C.RESULT)
        touch = D[k] if k is not None else Point(centre.x, centre.y - circle.radius, centre.view)
        base_net = [centre, touch]
        h0 = g.heading(centre, touch)
        ring = [
            Point(
                centre.x + circle.radius * math.cos(math.radians(h0 + 360.0 * j / CIRCLE_SAMPLES)),
                centre.y - circle.radius * math.sin(math.radians(h0 + 360.0 * j / CIRCLE_SAMPLES)),
                centre.view,
            )
            for j in range(1, CIRCLE_SAMPLES)
        ]
    else:
        if k is not None:
            base_net = copy_on_edge(d, (D[k], D[k + 1]), base, k, E[k] if apex is None else apex)
        else:
            base_net, right = _apart(d, base, right, mid_y, D[0].view)
        for i, p in enumerate(base_net):
            if k is None or i not in (k % n, (k + 1) % n):
                d.mark(p, None, C.RESULT)
    for i in range(n):
        add(D[i], curved or k is None, f"D{i}")
        if i == k:
            if curved:  # round the circle from its point of contact and back
                flags[-1] = False
                for p in ring:
                    add(p, False)
                add(D[k], True, f"D{k}")
            else:
                flags[-1] = True
                for j in range(1, n - 1):
                    add(base_net[(k - j) % n], True, f"B{(k - j) % n}")
    # the seam's tab: on the strip's last edge (prism, cylinder: right of it the sheet is free), or
    # on a sector's first radius (straight below the apex, beside the gap to the views: the last
    # radius may point up to the sheet's edge)
    seam_last = apex is None
    add(D[n], seam_last, "seam")
    # -- the cut face ------------------------------------------------------------------------------
    if curved:
        if m is not None:
            top_net = copy_at_point(d, E[m], (E[m - 1], E[m + 1]), shape, m, D[m])
            rim = curve_outline([top_net[(m + j) % n] for j in range(n)], closed=True)
        else:
            top_net, right = _apart(d, shape, right, mid_y, D[0].view, curve=True)
        for i, p in enumerate(top_net):
            if i != m:
                d.mark(p, None, C.RESULT)
        french_curve(d, top_net, C.RESULT, closed=True)
    else:
        if m is not None:
            top_net = copy_on_edge(d, (E[m], E[m + 1]), shape, m, D[m])
        else:
            top_net, right = _apart(d, shape, right, mid_y, D[0].view)
        for i, p in enumerate(top_net):
            if m is None or i not in (m % n, (m + 1) % n):
                d.mark(p, None, C.RESULT)
    for i in range(n, 0, -1):
        add(E[i], curved or m is None, f"E{i}")  # the edge E[i] → E[i − 1]
        if m is not None and i == m + 1:
            if curved:  # round the copy from E[m] and back (the next point is E[m] again)
                for p in rim:
                    add(p, False)
            else:
                flags[-1] = True
                for j in range(2, n):
                    add(top_net[(m + j) % n], True, f"T{(m + j) % n}")
    add(E[0], not seam_last, "E0")
    got = glue(d, loop, flags)
    fold = lambda name: C.FOLD if got[where[name]] else C.RESULT  # noqa: E731
    d.segment(D[n], E[n], fold("seam"))
    d.segment(D[0], E[0], fold("E0"))
    if curved:
        bottom = tuple(fold(f"D{i}") for i in range(n))
        top = tuple(fold(f"E{i + 1}") for i in range(n))
    else:  # the attached polygons' free sides: folds where a tab was drawn; one apart: cut out
        if k is None:
            for j in range(n):
                d.segment(base_net[j], base_net[(j + 1) % n], C.RESULT)
            bottom = tuple(fold(f"D{i}") for i in range(n))
        else:
            for j in range(1, n - 1):
                a, b = base_net[(k - j) % n], base_net[(k - j - 1) % n]
                d.segment(a, b, fold(f"B{(k - j) % n}"))
            d.segment(D[k], base_net[(k - 1) % n], fold(f"D{k}"))
            bottom = tuple(C.FOLD if i == k else C.RESULT for i in range(n))
        if m is None:
            for j in range(n):
                d.segment(top_net[j], top_net[(j + 1) % n], C.RESULT)
            top = tuple(fold(f"E{i + 1}") for i in range(n))
        else:
            for j in range(2, n):
                a, b = top_net[(m + j) % n], top_net[(m + j + 1) % n]
                d.segment(a, b, fold(f"T{(m + j) % n}"))
            d.segment(E[m + 1], top_net[(m + 2) % n], fold(f"E{m + 1}"))
            top = tuple(C.FOLD if i == m else C.RESULT for i in range(n))
    tabs = tuple((loop[i], loop[(i + 1) % len(loop)]) for i, t in enumerate(got) if t)
    return NetLines(
        bottom, top, -1 if k is None else k, -1 if m is None else m, tuple(base_net), tuple(top_net), tabs
    )


def _apart(
    d: Drafter, src: Sequence[Point], right: float, mid_y: float, view: str, curve: bool = False
) -> tuple[list[Point], float]:
    """A face drawn apart from the net, its leftmost point at the sheet x ``right``, about the
    height ``mid_y``: a polygon by triangles on its first side laid off from a free point along a
    free line, a curve by :func:`copy_at_point` at a free point with a free chord. Returns its
    points and the x beyond it."""
    if curve:
        sa, sb = src[-1], src[1]
        e = (sb.x - sa.x, sb.y - sa.y)
        look = placed_copy(Point(0.0, 0.0, view), e, src[0], e, src, Point(0.0, -1.0, view))
    else:
        e = (src[1].x - src[0].x, src[1].y - src[0].y)
        look = placed_copy(Point(0.0, 0.0, view), e, src[0], e, src, Point(0.0, -1.0, view))
    x0 = right - min(p.x for p in look)
    y0 = mid_y - 0.5 * (min(p.y for p in look) + max(p.y for p in look))
    at = d.free(Point(x0, y0, view))
    ahead = d.free(Point(x0 + e[0], y0 + e[1], view))
    above = Point(x0, y0 - 1.0, view)  # the copy goes below the line through at and ahead (a look)
    if curve:
        out = copy_at_point(d, at, (at, ahead), src, 0, above)
    else:
        q = d.lay_off(d.line_through(at, ahead, draw=False), at, (src[0], src[1]))
        out = copy_on_edge(d, (at, q), src, 0, above)
    return out, max(p.x for p in out) + APART_MM


def _places(
    D: Sequence[Point],
    E: Sequence[Point],
    base: Sequence[Point] | tuple[Point, Point],
    shape: Sequence[Point],
    curved: bool,
    apex: Point | None,
    drawn: Sequence[Point],
    x_left: float,
) -> tuple[int | None, int | None]:
    """Where the base (the side or point k of the base line) and the cut face (the side or point
    m of the cut line) go: a look (:func:`.net_layout.choose`); ``None`` where no place clears
    (the face is then drawn apart)."""
    n = len(D) - 1
    strip = [*D, *reversed(E)]
    ref = [*drawn, *D, *E, *((apex,) if apex is not None else ())]
    ends = range(1, n) if curved else range(n)

    def base_piece(i: int) -> tuple[list[Point], tuple[int, ...]]:
        if curved:
            centre, on = base
            ring = circle_at(D[i], E[i] if apex is None else apex, g.distance(centre, on))
            return ring, (0,)  # the ring starts at its point of contact (see circle_at)
        p, q = D[i], D[i + 1]
        sp, sq = base[i % n], base[(i + 1) % n]
        inner = E[i] if apex is None else apex
        pts = placed_copy(p, (q.x - p.x, q.y - p.y), sp, (sq.x - sp.x, sq.y - sp.y), base, inner)
        return pts, (i % n, (i + 1) % n)

    def top_piece(i: int) -> tuple[list[Point], tuple[int, ...]]:
        if curved:
            a, b = E[i - 1], E[i + 1]
            sa, sb = shape[(i - 1) % n], shape[(i + 1) % n]
            chord = (b.x - a.x, b.y - a.y)
            return placed_copy(E[i], chord, shape[i % n], (sb.x - sa.x, sb.y - sa.y), shape, D[i]), (i % n,)
        p, q = E[i], E[i + 1]
        sp, sq = shape[i % n], shape[(i + 1) % n]
        pts = placed_copy(p, (q.x - p.x, q.y - p.y), sp, (sq.x - sp.x, sq.y - sp.y), shape, D[i])
        return pts, (i % n, (i + 1) % n)

    room = 0.0 if curved else TAB_MM
    k = choose(ends, base_piece, [strip], ref, x_left, n / 2 - (0 if curved else 0.5), room)
    placed_base = base_piece(k)[0] if k is not None else []
    obstacles = [strip, placed_base] if placed_base else [strip]
    m = choose(ends, top_piece, obstacles, [*ref, *placed_base], x_left, n / 2, room)
    return k, m
