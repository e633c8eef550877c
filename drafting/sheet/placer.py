"""Label placement as an optimisation: candidates, a conflict graph, a deterministic search.

After QGIS's PAL engine and Christensen, Marks & Shieber (1995): every label (a step number too)
gets candidate positions around its point or along its line (:func:`drafting.sheet.labels.candidates`:
sixteen directions on rings 1 mm apart near the element, further apart beyond), each with a cost
of its own (:class:`drafting.sheet.places.Stream`: its leader's length, its distance from the
element, strokes it touches, a leader running along a line, a leader crossing a fixed leader),
and pairs of candidates of two labels conflict (:func:`drafting.sheet.places.pair_cost`: boxes
closer than the labels' gap, leaders that cross, a leader through the other's box). The search
(:func:`place`) takes for each label, hardest first, the candidate of least cost against those
already taken, then sweeps over the labels again and again, each time moving a label to its
best candidate against all the others (iterated conditional modes), until no move lowers the
total; labels still touching line work or another label are then legalised in a fixed order,
and last each label, the dearest first, looks through all its places nearer than its own for a
cheaper one against all the others (:func:`drafting.sheet.places.improve`: a shorter leader, a
crossing undone). A crossing of two straight leaders is never the cheapest: swapping their ends
shortens both (the uncrossing argument of boundary labelling), so a search that weighs leader
length removes crossings as well as it can. Step numbers are placed in the same search as the
labels (:func:`drafting.sheet.markers.place_together`). Everything runs in a fixed order: the
result depends only on the input.

Hard limits: a label box inside the frame, clear of the keep-out rectangles (title block, tables,
the scale bar), its leader through none of them and at most :data:`MAX_LEADER` mm long; a label
with no such candidate is looked for on the far rings (:data:`drafting.sheet.labels.FAR_RINGS`),
so that no label is lost.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence

from drafting.sheet import Rect, lettering
from drafting.sheet.labels import (
    LABEL_GAP,
    LabelRequest,
    Obstacles,
    PlacedLabel,
    leader_for,
    natural_order,
)
from drafting.sheet.places import (
    CONTACT,
    MAX_LEADER,
    RINGS,
    THROUGH,
    Box4,
    Cand,
    LeaderFn,
    Places,
    Seg,
    Stream,
    cross,
    improve,
    pair_cost,
    swapped,
)

__all__ = ["MAX_LEADER", "RINGS", "place", "place_labels"]

#: Clear candidates kept per label (the nearest), and places (passing the hard limits) looked at
#: for them at first
KEEP = 6
BUDGET = 48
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
#: rounds of swaps of two labels whose leaders cross
SWAP_ROUNDS = 2
#: rounds of the last improvement over all of each label's places (:func:`drafting.sheet.places.improve`)
IMPROVE_ROUNDS = 2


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
    resume: list[Callable[[], list[PlacedLabel]]] | None = None,
    places: Places | None = None,
) -> list[PlacedLabel]:
    """Place every label (see the module docstring); the placed labels in a fixed order.

    ``fixed``: labels already placed (kept clear of, as keep-outs); ``fixed_leaders``: leaders
    already drawn (a step number's), which a label's leader should not cross; ``leaders=False``:
    the caller draws its own leaders (with ``leader_fn``, else none), ``leader_fn`` gives the
    leader of a candidate (default: :func:`drafting.sheet.labels.leader_for`, for labels); ``region``,
    when given, says which label boxes are allowed (a detail view's: those inside its circle);
    ``leader_fns``, by request id, the leaders of some requests (step numbers placed with the
    labels: :func:`drafting.sheet.markers.place_together`); ``resume``, when given, makes the
    search a quick one: without the last improvement and the swaps (a layout weighed against
    others, :func:`drafting.sheet.detail_plan.with_details`), and appends to it a function that
    goes on from there to the full search's placed labels;
    ``places``: the labels' scans shared with other layouts on the same line work
    (:class:`drafting.sheet.places.Places`, with :class:`drafting.sheet.layered.Layered` obstacles).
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
    streams: list[Stream] = []
    for req in reqs:
        w, h = lettering.measure(req.text, req.height)
        if w == 0:
            continue
        own = leader_fns.get(req.id) if leader_fns else None
        st = Stream(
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
            places,
            "marker" if own is not None else ("label" if fn is leader_for else ""),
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
                cost += pair_cost(c, o)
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
        if c.hits == 0 and not any(pair_cost(c, o) >= THROUGH for o in others):
            continue
        if streams[i].tired:
            continue
        got = streams[i].take(REPAIR_STEP, REPAIR_BUDGET)
        if not got:
            streams[i].tired = True  # nothing clear within the budget: no use looking again here
        more = cands + got
        everyone = [items[j][3][choice[j]] for j in range(n) if j != i]
        st = streams[i]
        ok = [(st.cost(x) + sum(pair_cost(x, o) for o in everyone), k) for k, x in enumerate(more)]
        if ok and min(ok)[0] < st.cost(c) + sum(pair_cost(c, o) for o in everyone):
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
        if c.hits == 0 and not any(pair_cost(c, o) >= THROUGH for o in done):
            return
        st = streams[i]
        legal = [
            (st.cost(x), k)
            for k, x in enumerate(cands)
            if x.hits == 0 and not any(pair_cost(x, o) >= THROUGH for o in done)
        ]
        if legal:
            choice[i] = min(legal)[1]
            return

        # none: the first legal place down the stream; failing that the least bad place met
        # (touching no label first, then the fewest strokes, then no leader through one)
        def badness(x: Cand) -> tuple[int, int, int, float]:
            pairs = [pair_cost(x, o) for o in done]
            return (sum(p >= CONTACT for p in pairs), x.hits, sum(p >= THROUGH for p in pairs), x.cost)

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

    def polish() -> None:
        """The last improvement and the swaps (left out of a quick search until resumed)."""
        # last, each label in turn, the dearest first, looks through all its places nearer
        # than its own for one clear of line work that costs less against all the others (a
        # shorter leader, a crossing undone): the search's candidate lists hold only the
        # nearest few
        for _ in range(IMPROVE_ROUNDS):
            moved = False
            order = sorted(range(n), key=lambda i: (-streams[i].cost(items[i][3][choice[i]]), i))
            for i in order:
                others = [items[j][3][choice[j]] for j in nbrs_all(i)]
                better = improve(streams[i], items[i][3][choice[i]], others)
                if better is not None:
                    grow(i, [better])
                    choice[i] = len(items[i][3]) - 1
                    moved = True
            if not moved:
                break
        # leaders still crossing: the two labels swap places where that is clear and cheaper
        for _ in range(SWAP_ROUNDS):
            now = [items[i][3][choice[i]] for i in range(n)]
            led = [(i, c.leader) for i, c in enumerate(now) if c.leader is not None]
            pairs = [(i, j) for a, (i, li) in enumerate(led) for j, lj in led[a + 1 :] if cross(li, lj)]
            if not pairs:
                break
            for i, j in pairs:
                ci, cj = items[i][3][choice[i]], items[j][3][choice[j]]
                rest = [items[k][3][choice[k]] for k in range(n) if k not in (i, j)]
                pair = swapped(streams[i], ci, streams[j], cj, rest)
                if pair is not None:
                    grow(i, [pair[0]])
                    choice[i] = len(items[i][3]) - 1
                    grow(j, [pair[1]])
                    choice[j] = len(items[j][3]) - 1

    def placed() -> list[PlacedLabel]:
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

    if resume is None:
        polish()
        return placed()

    def rest() -> list[PlacedLabel]:
        polish()
        return placed()

    resume.append(rest)  # the search goes on from here when asked: the same as a full one
    return placed()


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
