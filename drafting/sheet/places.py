"""A label's places for the search of :mod:`drafting.sheet.placer`: candidates with their own
costs, produced lazily in preference order with the hard limits applied (:class:`Stream`), the
conflict cost of two labels' places (:func:`pair_cost`), and the last improvement of one label
against all the others (:func:`improve`).

Own cost (:class:`Stream`): the leader's length, the distance from the element, strokes touched,
a leader running along a line, a leader crossing a fixed leader (a step number's). Pair cost: boxes
closer than the labels' gap, leaders that cross, a leader through the other's box.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from drafting.core.boxes import seg_meets_box, seg_near_box
from drafting.core.record import record, replace
from drafting.sheet import Rect
from drafting.sheet.labels import (
    ALONG_FROM,
    BESIDE,
    FAR_RINGS,
    LABEL_GAP,
    LEADER_FROM,
    REACH,
    WORD_GAP,
    LabelRequest,
    Obstacles,
    candidates,
    leader_runs_along,
)

Box4 = tuple[float, float, float, float]
Seg = tuple[tuple[float, float], tuple[float, float]]
#: A leader for a candidate: (anchor x, anchor y, box, ring distance) → the leader or ``None``.
LeaderFn = Callable[[float, float, Box4, float], "Seg | None"]

#: Rings (mm) of the first search, and the longest leader it allows: issue 24's 25 mm less a margin.
RINGS = (
    1.2,
    2.0,
    3.0,
    4.0,
    5.0,
    6.0,
    7.0,
    8.0,
    9.0,
    10.0,
    11.0,
    12.0,
    13.5,
    15.0,
    16.5,
    18.0,
    20.0,
    22.0,
    24.5,
)
MAX_LEADER = 24.0
#: the points of an element the far passes go out from, at most
FAR_ANCHORS = 5
#: candidates touching line work a stream keeps (for a label with no clear one)
KEEP_DIRTY = 8
#: Costs: per mm of leader, per mm of distance, per stroke touched, a leader along a line, a
#: leader crossing a fixed leader; pairs: a contact, a leader crossing, a leader through a label.
PER_LEADER_MM = 1.0
PER_MM = 0.35
LEADER = 3.0
TOUCH = 5000.0
ALONG = 400.0
CONTACT = 20000.0
CROSS = 1000.0
THROUGH = 5000.0
#: a leader longer than MAX_LEADER (found only on the far rings): its cost and per mm beyond
LONG = 300.0
LONG_PER_MM = 5.0
#: the cost of a place by an anchor that is not the element's own (LabelRequest.own): as a
#: leader of about 6 mm
OTHER_ANCHOR = 15.0


@record
class Cand:
    """A candidate: its label box's centre and box, ring distance, anchor, leader, own cost and
    envelope (box and leader's bounding box, grown by the word gap)."""

    cx: float
    cy: float
    box: Box4
    d: float
    ax: float
    ay: float
    leader: Seg | None
    cost: float
    env: Box4
    hits: int = 0  #: strokes the box touches
    check: bool = False  #: its leader may run along a line: :meth:`Stream.cost` asks


def cross(s: Seg, t: Seg) -> bool:
    (ax, ay), (bx, by) = s
    (cx, cy), (dx, dy) = t
    d1 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    d2 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax)
    if d1 * d2 >= 0:
        return False
    d3 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)
    d4 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx)
    return d3 * d4 < 0


def seg_near(s: Seg, b: Box4, r: float) -> bool:
    (x0, y0), (x1, y1) = s
    if min(x0, x1) > b[2] + r or max(x0, x1) < b[0] - r or min(y0, y1) > b[3] + r or max(y0, y1) < b[1] - r:
        return False
    return seg_near_box(x0, y0, x1, y1, b[0], b[1], b[2], b[3], r)


def pair_cost(a: Cand, b: Cand) -> float:
    """The conflict cost of two labels' candidates (0 when they are far apart)."""
    ea, eb = a.env, b.env
    if ea[0] > eb[2] or eb[0] > ea[2] or ea[1] > eb[3] or eb[1] > ea[3]:
        return 0.0
    c = 0.0
    ba, bb = a.box, b.box
    if (
        ba[0] - WORD_GAP < bb[2]
        and bb[0] < ba[2] + WORD_GAP
        and ba[1] - LABEL_GAP < bb[3]
        and bb[1] < ba[3] + LABEL_GAP
    ):
        c += CONTACT
    la, lb = a.leader, b.leader
    if la is not None:
        if lb is not None and cross(la, lb):
            c += CROSS
        if seg_near(la, bb, REACH):
            c += THROUGH
    if lb is not None and seg_near(lb, ba, REACH):
        c += THROUGH
    return c


def envelope(box: Box4, leader: Seg | None) -> Box4:
    g = WORD_GAP + REACH
    x0, y0, x1, y1 = box
    if leader is not None:
        (p, q) = leader
        x0, x1 = min(x0, p[0], q[0]), max(x1, p[0], q[0])
        y0, y1 = min(y0, p[1], q[1]), max(y1, p[1], q[1])
    return (x0 - g, y0 - g, x1 + g, y1 + g)


#: the scan's passes: (rings, from the element's distinct points only, the longest leader)
PASSES: tuple[tuple[tuple[float, ...], bool, float], ...] = (
    (RINGS, False, MAX_LEADER),
    (RINGS[6:], True, MAX_LEADER),
    (FAR_RINGS, True, 1e9),
)


def led(cost: float, length: float) -> float:
    """A place's own cost with its leader of ``length`` mm (and the dear part beyond MAX_LEADER)."""
    cost += LEADER + PER_LEADER_MM * length
    if length > MAX_LEADER:
        cost += LONG + LONG_PER_MM * (length - MAX_LEADER)
    return cost


#: the end of a candidate stream
_END = object()

#: A place of a label's scan before the layout's own limits: (pass, centre x, y, box, ring
#: distance, anchor x, y, its distance's cost, and a list that keeps its leader, the leader's
#: length and the own cost but the fixed leaders' crossings, once a layout has asked for them)
Raw = tuple[int, float, float, Box4, float, float, float, float, list[Any]]


class Places:
    """The places of labels' scans shared by the layouts a plate tries (with details and without,
    :func:`drafting.sheet.detail_plan.with_details`): what does not depend on a layout (the
    candidates in order, inside the frame, their leaders and own costs, whether the shared line
    work touches them, :class:`drafting.sheet.layered.Layered`'s base) is found once per label
    and replayed; each layout applies its own keep-outs, region and strokes
    (:meth:`Stream._replay`), so that its stream is the one it would scan alone."""

    def __init__(self) -> None:
        self._scans: dict[tuple[object, ...], tuple[list[Raw], Iterator[Raw]]] = {}

    def scan(self, key: tuple[object, ...], make: Callable[[], Iterator[Raw]]) -> Iterator[Raw]:
        """The places of the scan ``key``, from the first: those found already, then more
        (made by ``make()`` the first time)."""
        got = self._scans.get(key)
        if got is None:
            got = self._scans[key] = ([], make())
        buf, it = got
        k = 0
        while True:
            if k < len(buf):
                yield buf[k]
                k += 1
                continue
            nxt = next(it, None)
            if nxt is None:
                return
            buf.append(nxt)


class Stream:
    """A label's candidates, produced lazily in preference order (nearest ring first), with the
    hard limits applied (see the module docstring): :meth:`take` finds more clear ones."""

    def __init__(
        self,
        req: LabelRequest,
        w: float,
        h: float,
        obstacles: Obstacles,
        frame: Rect,
        keep: Sequence[Box4],
        fixed_leaders: Sequence[Seg],
        leader_fn: LeaderFn,
        along: bool,
        region: Callable[[Box4], bool] | None,
        places: Places | None = None,
        leader_kind: str = "",
    ) -> None:
        self.req, self.w, self.h = req, w, h
        self.obstacles, self.frame, self.all_keep = obstacles, frame, keep
        self.fixed_leaders, self.leader_fn, self.along, self.region = fixed_leaders, leader_fn, along, region
        self.dirty: list[Cand] = []
        self.done = False
        self.tired = False  #: the repair found nothing more within its budget
        self._along: dict[int, bool] = {}
        base = getattr(obstacles, "base", None)
        if places is not None and base is not None and leader_kind:
            key = (req, w, h, (frame.x, frame.y, frame.right, frame.bottom), id(base), leader_kind)
            self._it = self._replay(places.scan(key, self._raw), obstacles, base)
        elif base is None:
            self._it = self._run()  # one layout on its own line work: the scan in one loop
        else:
            self._it = self._replay(self._raw(), obstacles, base)
        self._clear: list[Cand] = []

    def _next(self) -> object:
        """The next place of the scan: a clear candidate (kept in :attr:`_clear`), ``None`` for
        one touching line work, ``_END`` at the end."""
        c = next(self._it, _END)
        if c is _END:
            self.done = True
        elif c is not None:
            self._clear.append(c)  # type: ignore[arg-type]
        return c

    def every(self) -> Iterator[Cand]:
        """All the label's clear candidates from the start, in order: those the scan found
        already (for :meth:`take` too), then more; each place is looked at once."""
        k = 0
        while True:
            if k < len(self._clear):
                yield self._clear[k]
                k += 1
                continue
            if self.done:
                return
            self._next()

    def take(self, n: int, budget: int) -> list[Cand]:
        """Up to ``n`` more clear candidates, looking at no more than ``budget`` places that pass
        the hard limits (fewer when the stream runs dry)."""
        out: list[Cand] = []
        while len(out) < n and budget > 0 and not self.done:
            c = self._next()
            if c is _END:
                break
            budget -= 1
            if isinstance(c, Cand):
                out.append(c)
        return out

    def _keep_near(self, rings: Sequence[float]) -> list[Box4]:
        """The keep-outs a pass on ``rings`` can meet (its farthest candidate and its leader)."""
        req, w, h = self.req, self.w, self.h
        reach = rings[-1] + w + h + 1.0
        x0 = min(a[0] for a in req.anchors) - reach
        y0 = min(a[1] for a in req.anchors) - reach
        x1 = max(a[0] for a in req.anchors) + reach
        y1 = max(a[1] for a in req.anchors) + reach
        return [k for k in self.all_keep if k[0] < x1 and x0 < k[2] and k[1] < y1 and y0 < k[3]]

    def _run(self) -> Iterator[Cand | None]:
        """Clear candidates, and ``None`` for each place looked at that touches line work: the
        stream of one layout on its own line work in one loop. :meth:`_raw` and :meth:`_replay`
        give the same stream in two halves, so that layouts can share the first
        (tests/test_layouts_tried.py holds the two to the same labels); kept apart because the
        one loop is a fifth cheaper for the plate that weighs no other layout (HS at A3: 53 ms
        layout, as before the sharing, against 64-77 ms through the halves)."""
        req, w, h = self.req, self.w, self.h
        obstacles, region, leader_fn, fixed_leaders = (
            self.obstacles,
            self.region,
            self.leader_fn,
            self.fixed_leaders,
        )
        seen: set[tuple[int, int]] = set()
        own = {(a[0], a[1]) for a in req.anchors[: req.own]} if req.own else None
        f = self.frame
        fx0, fy0, fx1, fy1 = f.x, f.y, f.right, f.bottom
        # the far passes go out in sixteen directions from each distinct point of the element
        # (the two sides of a line share their points)
        # (at most FAR_ANCHORS of them, the first: a line's preferred fractions; a step number's
        # own element's)
        far_at = tuple(dict.fromkeys((a[0], a[1], 0.0, 0.0) for a in req.anchors))
        far_req = replace(req, anchors=far_at[: req.own] if req.circled and req.own else far_at[:FAR_ANCHORS])
        for rings, far, limit in PASSES:
            keep = self._keep_near(rings)
            for cx, cy, d, ax, ay in candidates(far_req if far else req, w, h, rings, far):
                key = (int(cx * 100), int(cy * 100))
                if key in seen:
                    continue
                seen.add(key)
                b = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
                if b[0] < fx0 or b[1] < fy0 or b[2] > fx1 or b[3] > fy1:
                    continue
                if any(b[0] < k[2] and k[0] < b[2] and b[1] < k[3] and k[1] < b[3] for k in keep):
                    continue
                if region is not None and not region(b):
                    continue
                dirty = obstacles.count(b, stop_at=1) > 0
                if dirty and len(self.dirty) >= KEEP_DIRTY:
                    yield None
                    continue
                leader = leader_fn(ax, ay, b, d)
                cost = PER_MM * d if own is None or (ax, ay) in own else PER_MM * d + OTHER_ANCHOR
                if leader is not None:
                    (p, q) = leader
                    length = math.hypot(q[0] - p[0], q[1] - p[1])
                    if length > limit:
                        continue
                    if any(seg_meets_box(p[0], p[1], q[0], q[1], k[0], k[1], k[2], k[3]) for k in keep):
                        continue
                    cost = led(cost, length)
                    cost += CROSS * sum(1 for fl in fixed_leaders if cross(leader, fl))
                if dirty:
                    self.dirty.append(Cand(cx, cy, b, d, ax, ay, leader, cost, envelope(b, leader), 1))
                    yield None
                    continue
                # whether a long leader runs along a line is asked only of the places the search
                # weighs (:meth:`along`): the test is dear, and most places are never weighed
                check = leader is not None and self.along and d >= ALONG_FROM - 1.0
                yield Cand(cx, cy, b, d, ax, ay, leader, cost, envelope(b, leader), 0, check)

    def _raw(self) -> Iterator[Raw]:
        """The scan's places before the layout's own limits (see :class:`Places`), in preference
        order: its candidates inside the frame (nearest ring first; the far passes from the
        element's distinct points, at most :data:`FAR_ANCHORS` of them, a step number's own
        element's); their leaders are found when a layout needs them (:meth:`_replay`)."""
        req, w, h = self.req, self.w, self.h
        seen: set[tuple[int, int]] = set()
        own = {(a[0], a[1]) for a in req.anchors[: req.own]} if req.own else None
        f = self.frame
        fx0, fy0, fx1, fy1 = f.x, f.y, f.right, f.bottom
        far_at = tuple(dict.fromkeys((a[0], a[1], 0.0, 0.0) for a in req.anchors))
        far_req = replace(req, anchors=far_at[: req.own] if req.circled and req.own else far_at[:FAR_ANCHORS])
        for k, (rings, far, _) in enumerate(PASSES):
            for cx, cy, d, ax, ay in candidates(far_req if far else req, w, h, rings, far):
                key = (int(cx * 100), int(cy * 100))
                if key in seen:
                    continue
                seen.add(key)
                b = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
                if b[0] < fx0 or b[1] < fy0 or b[2] > fx1 or b[3] > fy1:
                    continue
                cost = PER_MM * d if own is None or (ax, ay) in own else PER_MM * d + OTHER_ANCHOR
                yield (k, cx, cy, b, d, ax, ay, cost, [])

    def _replay(self, raw: Iterator[Raw], obstacles: Obstacles, base: Obstacles) -> Iterator[Cand | None]:
        """The stream: clear candidates, and ``None`` for each place looked at that touches line
        work, from the scan's places (:meth:`_raw`, shared by layouts through :class:`Places`)
        with this layout's keep-outs, region and strokes applied: ``base``'s (whose answers are
        remembered) and, for :class:`drafting.sheet.layered.Layered` obstacles, their own."""
        region, fixed_leaders = self.region, self.fixed_leaders
        own_clear = getattr(obstacles, "own_clear", None)
        keeps = [self._keep_near(rings) for rings, _, _ in PASSES]
        clear = base.clear
        leader_fn = self.leader_fn
        for k, cx, cy, b, d, ax, ay, cost, lead in raw:
            keep = keeps[k]
            if any(b[0] < q[2] and q[0] < b[2] and b[1] < q[3] and q[1] < b[3] for q in keep):
                continue
            if region is not None and not region(b):
                continue
            dirty = not clear(b) or (own_clear is not None and not own_clear(b))
            if dirty and len(self.dirty) >= KEEP_DIRTY:
                yield None
                continue
            if not lead:  # the leader, found once for every layout that gets this far
                leader = leader_fn(ax, ay, b, d)
                length = 0.0
                if leader is not None:
                    (p, q) = leader
                    length = math.hypot(q[0] - p[0], q[1] - p[1])
                    cost = led(cost, length)
                lead.extend((leader, length, cost))
            leader, length, cost = lead
            if leader is not None:
                if length > PASSES[k][2]:
                    continue
                (p, q2) = leader
                if any(seg_meets_box(p[0], p[1], q2[0], q2[1], q[0], q[1], q[2], q[3]) for q in keep):
                    continue
                if fixed_leaders:
                    cost += CROSS * sum(1 for fl in fixed_leaders if cross(leader, fl))
            if dirty:
                self.dirty.append(Cand(cx, cy, b, d, ax, ay, leader, cost, envelope(b, leader), 1))
                yield None
                continue
            check = leader is not None and self.along and d >= ALONG_FROM - 1.0
            yield Cand(cx, cy, b, d, ax, ay, leader, cost, envelope(b, leader), 0, check)

    def at(self, cx: float, cy: float) -> Cand | None:
        """A clear candidate with its box centred at (cx, cy), led from the nearest of the label's
        points (for a swap of two labels' places); ``None`` when it breaks a hard limit or
        touches line work."""
        req, w, h = self.req, self.w, self.h
        b = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
        f = self.frame
        if b[0] < f.x or b[1] < f.y or b[2] > f.right or b[3] > f.bottom:
            return None
        keep = self.all_keep
        if any(b[0] < k[2] and k[0] < b[2] and b[1] < k[3] and k[1] < b[3] for k in keep):
            return None
        if self.region is not None and not self.region(b):
            return None
        if self.obstacles.count(b, stop_at=1):
            return None
        near = []
        for ax, ay, _, _ in req.anchors:
            if req.circled:  # the circle's distance
                d = math.hypot(cx - ax, cy - ay) - h / 2
            else:  # the box's nearest point's, as the rings measure it
                d = math.hypot(max(b[0] - ax, 0.0, ax - b[2]), max(b[1] - ay, 0.0, ay - b[3]))
            near.append((d, ax, ay))
        d, ax, ay = min(near)
        if d < 0:
            return None
        leader = self.leader_fn(ax, ay, b, d)
        own = req.anchors[: req.own] if req.own else None
        cost = PER_MM * d
        if own is not None and not any(a[0] == ax and a[1] == ay for a in own):
            cost += OTHER_ANCHOR
        if leader is not None:
            (p, q) = leader
            length = math.hypot(q[0] - p[0], q[1] - p[1])
            if length > MAX_LEADER:
                return None
            if any(seg_meets_box(p[0], p[1], q[0], q[1], k[0], k[1], k[2], k[3]) for k in keep):
                return None
            cost = led(cost, length)  # no more than MAX_LEADER here
            cost += CROSS * sum(1 for fl in self.fixed_leaders if cross(leader, fl))
        check = leader is not None and self.along and d >= ALONG_FROM - 1.0
        return Cand(cx, cy, b, d, ax, ay, leader, cost, envelope(b, leader), 0, check)

    def cost(self, c: Cand) -> float:
        """A candidate's own cost, with :data:`ALONG` when its leader runs along a line (asked
        once, when first weighed)."""
        if not c.check:
            return c.cost
        got = self._along.get(id(c))
        if got is None:
            got = leader_runs_along((c.cx, c.cy, c.d, c.ax, c.ay), c.box, self.obstacles)
            self._along[id(c)] = got
        return c.cost + ALONG if got else c.cost

    def dirty_ones(self) -> list[Cand]:
        """The candidates touching line work, with their cost (for a label with no clear one)."""
        out = []
        for c in self.dirty:
            n = self.obstacles.count(c.box, stop_at=4)
            out.append(Cand(c.cx, c.cy, c.box, c.d, c.ax, c.ay, c.leader, c.cost + TOUCH * n, c.env, n))
        return out


def improve(st: Stream, cur: Cand, others: Sequence[Cand]) -> Cand | None:
    """A place for a label cheaper than ``cur`` against ``others`` (its own cost and the
    conflicts), clear of line work and touching no other label, from all its places in order
    (nearest first) until no later one can be cheaper; ``None`` when there is none."""
    total = st.cost(cur) + sum(pair_cost(cur, o) for o in others)
    if cur.leader is None and cur.hits == 0 and total - cur.cost < 1.0:
        return None  # beside its element, in no one's way: nothing to gain but a millimetre
    best: Cand | None = None
    # from where a place has a leader: a step number's beyond BESIDE, a label's beyond LEADER_FROM
    lead_from = BESIDE if st.req.circled else LEADER_FROM
    for c in st.every():
        # a lower bound of every later place's cost: its distance, and beyond LEADER_FROM its leader
        bound = PER_MM * c.d + (LEADER + PER_LEADER_MM * (c.d - 1.5) if c.d >= lead_from else 0.0)
        if bound >= total:
            break
        cost = c.cost  # without ALONG first: the test along the lines is dear, asked last
        if cost >= total:
            continue
        for o in others:
            cost += pair_cost(c, o)
            if cost >= total:
                break
        if cost < total:
            cost += st.cost(c) - c.cost
            if cost < total:
                best, total = c, cost
    return best


def swapped(si: Stream, ci: Cand, sj: Stream, cj: Cand, others: Sequence[Cand]) -> tuple[Cand, Cand] | None:
    """Two labels whose leaders cross, placed again together: each moved to the other's place
    (their boxes centred where the other's was: the uncrossing move of boundary labelling, which
    shortens both leaders), then each settled where it costs least (:func:`improve`); failing
    that, the cheapest pair of their places together (:func:`pair_search`). The pair when it is
    clear and costs less against ``others`` (the rest) than before, else ``None``."""

    def total(a: Cand, b: Cand) -> float:
        return (
            si.cost(a) + sj.cost(b) + pair_cost(a, b) + sum(pair_cost(a, o) + pair_cost(b, o) for o in others)
        )

    old = total(ci, cj)
    ni, nj = si.at(cj.cx, cj.cy), sj.at(ci.cx, ci.cy)
    if ni is not None and nj is not None:
        ni = improve(si, ni, [*others, nj]) or ni
        nj = improve(sj, nj, [*others, ni]) or nj
        if total(ni, nj) < old:
            return ni, nj
    return pair_search(si, sj, others, old)


def _priced(st: Stream, others: Sequence[Cand], limit: float) -> list[tuple[float, Cand]]:
    """A label's clear places costing less than ``limit`` with their conflicts against
    ``others``, cheapest first (its places in order until no later one can)."""
    lead_from = BESIDE if st.req.circled else LEADER_FROM
    out = []
    for c in st.every():
        if PER_MM * c.d + (LEADER + PER_LEADER_MM * (c.d - 1.5) if c.d >= lead_from else 0.0) >= limit:
            break
        u = c.cost  # ALONG last, as in improve
        for o in others:
            if u >= limit:
                break
            u += pair_cost(c, o)
        if u < limit:
            u += st.cost(c) - c.cost
            if u < limit:
                out.append((u, c))
    out.sort(key=lambda t: t[0])  # stable: equal costs keep the places' order
    return out


def pair_search(si: Stream, sj: Stream, others: Sequence[Cand], old: float) -> tuple[Cand, Cand] | None:
    """The cheapest pair of places of two labels together, against ``others``: ``None`` unless
    it costs less than ``old``."""
    a_list = _priced(si, others, old)
    if not a_list:
        return None
    b_list = _priced(sj, others, old - a_list[0][0])
    if not b_list:
        return None
    best, got = old, None
    for ua, a in a_list:
        if ua + b_list[0][0] >= best:
            break
        for ub, b in b_list:
            t = ua + ub
            if t >= best:
                break
            t += pair_cost(a, b)
            if t < best:
                best, got = t, (a, b)
    return got
