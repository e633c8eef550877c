"""Label placement as an optimisation: candidates, a conflict graph, a deterministic search.

After QGIS's PAL engine and Christensen, Marks & Shieber (1995): every label (a step number too)
gets candidate positions around its point or along its line (:func:`drafting.sheet.labels.candidates`:
the compass positions on rings of growing distance, sixteen directions from every anchor
further out), each with a cost of its own (:func:`_unary`: its leader's length, its distance
from the element, strokes it touches, a leader running along a line, a leader crossing a step
number's leader), and pairs of candidates of two labels conflict (:func:`_pair`: boxes closer
than the labels' gap, leaders that cross, a leader through the other's box). The search
(:func:`place`) takes for each label, hardest first, the candidate of least cost against those
already taken, then sweeps over the labels again and again, each time moving a label to its
best candidate against all the others (iterated conditional modes), until no move lowers the
total. A crossing of two straight leaders is never the cheapest: swapping their ends shortens
both (the uncrossing argument of boundary labelling), so a search that weighs leader length
removes crossings as well as it can. Everything runs in a fixed order: the result depends only
on the input.

Hard limits: a label box inside the frame, clear of the keep-out rectangles (title block, tables,
step numbers, the scale bar), its leader through none of them and at most :data:`MAX_LEADER` mm
long; a label with no such candidate is looked for on the far rings
(:data:`drafting.sheet.labels.FAR_RINGS`), so that no label is lost.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence

from drafting.core.boxes import seg_meets_box, seg_near_box
from drafting.core.record import record, replace
from drafting.sheet import Rect, lettering
from drafting.sheet.labels import (
    ALONG_FROM,
    FAR_RINGS,
    LABEL_GAP,
    REACH,
    WORD_GAP,
    LabelRequest,
    Obstacles,
    PlacedLabel,
    candidates,
    leader_for,
    leader_runs_along,
    natural_order,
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
#: Clear candidates kept per label (the nearest), and candidates touching line work kept when
#: fewer than :data:`MIN_CLEAR` are clear.
KEEP = 6
#: places (passing the hard limits) looked at for them at first
BUDGET = 48
KEEP_DIRTY = 8
#: Costs: per mm of leader, per mm of distance, per stroke touched, a leader along a line, a
#: leader crossing a fixed leader; pairs: a contact, a leader crossing, a leader through a label.
PER_LEADER_MM = 1.0
PER_MM = 0.35
LEADER = 3.0
TOUCH = 5000.0
ALONG = 400.0
CONTACT = 20000.0
CROSS = 300.0
THROUGH = 5000.0
#: a leader longer than MAX_LEADER (found only on the far rings): its cost and per mm beyond
LONG = 300.0
LONG_PER_MM = 5.0
#: Clear candidates more a label still touching another after the search looks through, each round
REPAIR_STEP = 48
REPAIR_BUDGET = 40
#: places looked at, per place found, by the last resort (it stops when the stream runs dry)
LEGAL_BUDGET = 100000
REPAIRS = 2
#: labels are taken points first, then lines, then circles (each by natural order of id)
_KIND_ORDER = {"point": 0, "line": 1, "circle": 2}
#: Sweeps of the search at most (it stops when a sweep moves nothing).
SWEEPS = 4
#: the cost of a place by an anchor that is not the element's own (LabelRequest.own): as a
#: leader of about 6 mm
OTHER_ANCHOR = 9.0
#: rounds of the last improvement over all of each label's places (:func:`_improve`)
IMPROVE_ROUNDS = 2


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
    check: bool = False  #: its leader may run along a line: :meth:`_Stream.cost` asks


def _cross(s: Seg, t: Seg) -> bool:
    (ax, ay), (bx, by) = s
    (cx, cy), (dx, dy) = t
    d1 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    d2 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax)
    if d1 * d2 >= 0:
        return False
    d3 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)
    d4 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx)
    return d3 * d4 < 0


def _seg_near(s: Seg, b: Box4, r: float) -> bool:
    (x0, y0), (x1, y1) = s
    if min(x0, x1) > b[2] + r or max(x0, x1) < b[0] - r or min(y0, y1) > b[3] + r or max(y0, y1) < b[1] - r:
        return False
    return seg_near_box(x0, y0, x1, y1, b[0], b[1], b[2], b[3], r)


def _pair(a: Cand, b: Cand) -> float:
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
        if lb is not None and _cross(la, lb):
            c += CROSS
        if _seg_near(la, bb, REACH):
            c += THROUGH
    if lb is not None and _seg_near(lb, ba, REACH):
        c += THROUGH
    return c


def _envelope(box: Box4, leader: Seg | None) -> Box4:
    g = WORD_GAP + REACH
    x0, y0, x1, y1 = box
    if leader is not None:
        (p, q) = leader
        x0, x1 = min(x0, p[0], q[0]), max(x1, p[0], q[0])
        y0, y1 = min(y0, p[1], q[1]), max(y1, p[1], q[1])
    return (x0 - g, y0 - g, x1 + g, y1 + g)


#: the end of a candidate stream
_END = object()


class _Stream:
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
    ) -> None:
        self.req, self.w, self.h = req, w, h
        self.obstacles, self.frame, self.all_keep = obstacles, frame, keep
        self.fixed_leaders, self.leader_fn, self.along, self.region = fixed_leaders, leader_fn, along, region
        self.dirty: list[Cand] = []
        self.done = False
        self.tired = False  #: the repair found nothing more within its budget
        self._along: dict[int, bool] = {}
        self._it = self._run()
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

    def _run(self) -> Iterator[Cand | None]:
        """Clear candidates, and ``None`` for each place looked at that touches line work."""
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
        axs = [a[0] for a in req.anchors]
        ays = [a[1] for a in req.anchors]
        # the far passes go out in sixteen directions from each distinct point of the element
        # (the two sides of a line share their points)
        far_req = replace(req, anchors=tuple(dict.fromkeys((a[0], a[1], 0.0, 0.0) for a in req.anchors)))
        for rings, far, limit in (
            (RINGS, False, MAX_LEADER),
            (RINGS[6:], True, MAX_LEADER),
            (FAR_RINGS, True, 1e9),
        ):
            reach = rings[-1] + w + h + 1.0  # only what this pass's candidates can meet
            x0, y0, x1, y1 = min(axs) - reach, min(ays) - reach, max(axs) + reach, max(ays) + reach
            keep = [k for k in self.all_keep if k[0] < x1 and x0 < k[2] and k[1] < y1 and y0 < k[3]]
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
                    cost += LEADER + PER_LEADER_MM * length
                    if length > MAX_LEADER:
                        cost += LONG + LONG_PER_MM * (length - MAX_LEADER)
                    cost += CROSS * sum(1 for fl in fixed_leaders if _cross(leader, fl))
                if dirty:
                    self.dirty.append(Cand(cx, cy, b, d, ax, ay, leader, cost, _envelope(b, leader), 1))
                    yield None
                    continue
                # whether a long leader runs along a line is asked only of the places the search
                # weighs (:meth:`along`): the test is dear, and most places are never weighed
                check = leader is not None and self.along and d >= ALONG_FROM - 1.0
                yield Cand(cx, cy, b, d, ax, ay, leader, cost, _envelope(b, leader), 0, check)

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


def place(
    requests: Iterable[LabelRequest],
    obstacles: Obstacles,
    frame: Rect,
    *,
    fixed: Iterable[PlacedLabel] = (),
    fixed_leaders: Sequence[Seg] = (),
    leaders: bool = True,
    leader_fn: LeaderFn | None = None,
    region: Callable[[Box4], bool] | None = None,
    leader_fns: Mapping[str, LeaderFn] | None = None,
) -> list[PlacedLabel]:
    """Place every label (see the module docstring); the placed labels in a fixed order.

    ``fixed``: labels already placed (kept clear of, as keep-outs); ``fixed_leaders``: leaders
    already drawn (a step number's), which a label's leader should not cross; ``leaders=False``:
    the caller draws its own leaders (with ``leader_fn``, else none), ``leader_fn`` gives the
    leader of a candidate (default: :func:`drafting.sheet.labels.leader_for`, for labels); ``region``,
    when given, says which label boxes are allowed (a detail view's: those inside its circle);
    ``leader_fns``, by request id, the leaders of some requests (step numbers placed with the
    labels: :func:`drafting.sheet.markers.place_together`).
    """
    fixed = list(fixed)
    keep: list[Box4] = [(r.x, r.y, r.right, r.bottom) for r in obstacles.keep_out]
    keep += [
        (
            p.bbox[0] - LABEL_GAP,
            p.bbox[1] - LABEL_GAP,
            p.bbox[0] + p.bbox[2] + LABEL_GAP,
            p.bbox[1] + p.bbox[3] + LABEL_GAP,
        )
        for p in fixed
    ]
    fn: LeaderFn
    if leader_fn is not None:
        fn = leader_fn
    elif leaders:
        fn = leader_for
    else:
        fn = _no_leader
    reqs = sorted(requests, key=lambda r: (_KIND_ORDER[r.kind], natural_order(r.id), r.text))
    items: list[tuple[LabelRequest, float, float, list[Cand]]] = []
    streams: list[_Stream] = []
    for req in reqs:
        w, h = lettering.measure(req.text, req.height)
        if w == 0:
            continue
        own = leader_fns.get(req.id) if leader_fns else None
        st = _Stream(
            req,
            w,
            h,
            obstacles,
            frame,
            keep,
            fixed_leaders,
            own or fn,
            leaders or leader_fn is not None or own is not None,
            region,
        )
        cands = st.take(KEEP, BUDGET * max(1, len(req.anchors) // 8))
        if not cands:
            cands = st.dirty_ones()
        if cands:
            cands.sort(key=lambda c: c.cost)  # stable: equal costs keep the preference order
            items.append((req, w, h, cands))
            streams.append(st)
    n = len(items)
    # the conflict graph, label by label: which labels' candidates may meet
    env = [_union(c.env for c in it[3]) for it in items]
    nbrs: list[list[int]] = [[] for _ in range(n)]
    for i in range(n):
        ei = env[i]
        for j in range(i + 1, n):
            ej = env[j]
            if ei[0] <= ej[2] and ej[0] <= ei[2] and ei[1] <= ej[3] and ej[1] <= ei[3]:
                nbrs[i].append(j)
                nbrs[j].append(i)
    choice: list[int] = [-1] * n

    def best(i: int) -> tuple[int, float]:
        cands = items[i][3]
        others = [items[j][3][choice[j]] for j in nbrs[i] if choice[j] >= 0]
        top, top_cost = 0, math.inf
        st = streams[i]
        for k, c in enumerate(cands):
            if c.cost >= top_cost:
                break  # sorted by own cost (a lower bound): no later candidate can beat it
            cost = st.cost(c)
            for o in others:
                cost += _pair(c, o)
                if cost >= top_cost:
                    break
            if cost < top_cost:
                top, top_cost = k, cost
        return top, top_cost

    def grow(i: int, new: Sequence[Cand]) -> None:
        """More candidates for label ``i``: the conflict graph grows with their reach."""
        if not new:
            return
        items[i][3].extend(new)
        env[i] = _union([env[i], *(c.env for c in new)])
        for j in range(n):
            if j != i and j not in nbrs[i] and _overlap(env[i], env[j]):
                nbrs[i].append(j)
                nbrs[j].append(i)

    # greedy start, the labels with the fewest candidates first (then the fixed order)
    for i in sorted(range(n), key=lambda i: (len(items[i][3]), i)):
        choice[i] = best(i)[0]

    def sweep() -> None:
        for _ in range(SWEEPS):
            moved = False
            for i in range(n):
                k, _cost = best(i)
                if k != choice[i]:
                    choice[i] = k
                    moved = True
            if not moved:
                break

    sweep()
    # repair: a label still touching another is moved to the cheapest place touching none, from
    # all its candidates (two labels never touch; a far place is better than a contact)
    for i in [i for _ in range(REPAIRS) for i in range(n)]:
        cands = items[i][3]
        c = cands[choice[i]]
        others = [items[j][3][choice[j]] for j in nbrs[i] if choice[j] >= 0]
        if c.hits == 0 and not any(_pair(c, o) >= THROUGH for o in others):
            continue
        if streams[i].tired:
            continue
        got = streams[i].take(REPAIR_STEP, REPAIR_BUDGET)
        if not got:
            streams[i].tired = True  # nothing clear within the budget: no use looking again here
        more = cands + got
        everyone = [items[j][3][choice[j]] for j in range(n) if j != i]
        st = streams[i]
        ok = [(st.cost(x) + sum(_pair(x, o) for o in everyone), k) for k, x in enumerate(more)]
        if ok and min(ok)[0] < st.cost(c) + sum(_pair(c, o) for o in everyone):
            grow(i, more[len(cands) :])
            choice[i] = min(ok)[1]
    # the lists grown by the repair sorted again, and a last search over them
    for i, it in enumerate(items):
        chosen = it[3][choice[i]]
        it[3].sort(key=lambda c: c.cost)
        choice[i] = next(k for k, c in enumerate(it[3]) if c is chosen)
    sweep()
    # legalise, in the fixed order, as a sequential placer would: a label that touches a label
    # before it, or line work, or whose leader runs through one of them (or theirs through it),
    # takes its cheapest place that does none of these, from its list and then down its stream,
    # however far: the hard goals before the soft ones

    def legalise(i: int, done: Sequence[Cand]) -> None:
        cands = items[i][3]
        c = cands[choice[i]]
        if c.hits == 0 and not any(_pair(c, o) >= THROUGH for o in done):
            return
        st = streams[i]
        legal = [
            (st.cost(x), k)
            for k, x in enumerate(cands)
            if x.hits == 0 and not any(_pair(x, o) >= THROUGH for o in done)
        ]
        if legal:
            choice[i] = min(legal)[1]
            return

        # none: the first legal place down the stream; failing that the least bad place met
        # (touching no label first, then the fewest strokes, then no leader through one)
        def badness(x: Cand) -> tuple[int, int, int, float]:
            pairs = [_pair(x, o) for o in done]
            return (sum(p >= CONTACT for p in pairs), x.hits, sum(p >= THROUGH for p in pairs), st.cost(x))

        least = min(range(len(cands)), key=lambda k: badness(cands[k]))
        worst = badness(cands[least])
        listed = {id(c) for c in cands}
        for x in st.every():
            if id(x) in listed:
                continue
            bad = badness(x)
            if bad < worst:
                grow(i, [x])
                listed.add(id(x))
                least, worst = len(cands) - 1, bad
                if bad[:3] == (0, 0, 0):
                    break
        choice[i] = least

    def nbrs_all(i: int) -> list[int]:
        return [j for j in range(n) if j != i]

    done: list[Cand] = []
    for i in range(n):
        legalise(i, done)
        done.append(items[i][3][choice[i]])
    # a label a later one could not keep clear of moves in its turn, against all the others
    for i in range(n):
        legalise(i, [items[j][3][choice[j]] for j in range(n) if j != i])
    # last, each label in turn, the dearest first, looks through all its places nearer than
    # its own for one clear of line work that costs less against all the others (a shorter
    # leader, a crossing undone): the search's candidate lists hold only the nearest few
    for _ in range(IMPROVE_ROUNDS):
        moved = False
        order = sorted(range(n), key=lambda i: (-streams[i].cost(items[i][3][choice[i]]), i))
        for i in order:
            others = [items[j][3][choice[j]] for j in nbrs_all(i)]
            better = _improve(streams[i], items[i][3][choice[i]], others)
            if better is not None:
                grow(i, [better])
                choice[i] = len(items[i][3]) - 1
                moved = True
        if not moved:
            break
    out: list[PlacedLabel] = []
    for i, (req, w, h, cands) in enumerate(items):
        c = cands[choice[i]]
        b = c.box
        clear = c.hits == 0
        out.append(
            PlacedLabel(
                req.id,
                req.text,
                req.kind,
                round(c.cx, 3),
                round(c.cy, 3),
                (round(b[0], 3), round(b[1], 3), round(w, 3), round(h, 3)),
                req.height,
                c.leader if leaders or (leader_fns and req.id in leader_fns) else None,
                clear,
                (round(c.ax, 3), round(c.ay, 3)),
            )
        )
    return out


def _improve(st: _Stream, cur: Cand, others: Sequence[Cand]) -> Cand | None:
    """A place for a label cheaper than ``cur`` against ``others`` (its own cost and the
    conflicts), clear of line work and touching no other label, from all its places in order
    (nearest first) until no later one can be cheaper; ``None`` when there is none."""
    total = st.cost(cur) + sum(_pair(cur, o) for o in others)
    if cur.leader is None and cur.hits == 0 and total - cur.cost < 1.0:
        return None  # beside its element, in no one's way: nothing to gain but a millimetre
    best: Cand | None = None
    for c in st.every():
        # a lower bound of every later place's cost: its distance, and beyond LEADER_FROM its leader
        bound = PER_MM * c.d + (LEADER + PER_LEADER_MM * (c.d - 1.5) if c.d >= ALONG_FROM - 4.0 else 0.0)
        if bound >= total:
            break
        cost = st.cost(c)
        if cost >= total:
            continue
        for o in others:
            cost += _pair(c, o)
            if cost >= total:
                break
        if cost < total:
            best, total = c, cost
    return best


def _overlap(a: Box4, b: Box4) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def _no_leader(ax: float, ay: float, b: Box4, d: float) -> Seg | None:
    return None


def _union(boxes: Iterable[Box4]) -> Box4:
    x0 = y0 = math.inf
    x1 = y1 = -math.inf
    for b in boxes:
        x0, y0, x1, y1 = min(x0, b[0]), min(y0, b[1]), max(x1, b[2]), max(y1, b[3])
    return (x0, y0, x1, y1)


def place_labels(
    requests: Iterable[LabelRequest],
    obstacles: Obstacles,
    frame: Rect,
    *,
    fixed: Iterable[PlacedLabel] = (),
    leaders: bool = True,
    fixed_leaders: Sequence[tuple[tuple[float, float], tuple[float, float]]] = (),
) -> list[PlacedLabel]:
    """Place every label: candidates around each element, chosen together by
    :func:`drafting.sheet.placer.place` (see there); the result depends only on the input.

    ``frame`` bounds every label box; ``fixed`` labels are already placed and are kept clear of;
    ``fixed_leaders``, leaders already drawn, are not crossed where it can be helped.
    ``leaders=False``: the caller draws no leader from these boxes.
    """
    return place(requests, obstacles, frame, fixed=fixed, fixed_leaders=fixed_leaders, leaders=leaders)
