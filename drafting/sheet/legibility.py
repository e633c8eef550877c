"""How legible a laid-out plate is, measured: the legibility report of ``monge build --report``.

For a plate and its layout (:func:`drafting.render.scene.layout_plate`):

- ``contacts``: pairs of labels, or of a label and a circled step number, or of two step
  numbers, closer than :data:`MIN_GAP` mm (boxes; a step number is its circle);
- ``crossings``: labels whose box is crossed by line work other than their own element and
  their own leader (other labels' leaders count as line work);
- ``near``: labels not crossed but closer than :data:`NEAR` mm to such line work, from the
  line's centre (a thin line then leaves under 0.4 mm of white), with the least gap;
- ``fill``: the drawing's bounding box (its line work and lettering inside its room: the part
  of the drawing area it was fitted into, :attr:`Plate.room`) as a share of that room, across
  and down;
  ``fill_best`` the larger of the two;
- ``scale``, the plate's, and ``outside``: labelled elements wholly outside the drawing area;
- ``small_lettering``: labels lettered below 2.5 mm (ISO 3098).

Every figure is a count or a share, so that tests and goals can be stated on them.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from drafting.core.boxes import seg_box_distance, seg_crosses_box
from drafting.core.record import record
from drafting.sheet.labels import CLEARANCE, shape_coords

if TYPE_CHECKING:
    from drafting.sheet.plate import Plate

#: The smallest gap (mm) between two labels, or a label and a step number (ISO: letters apart).
MIN_GAP = 1.0
#: How far (mm) a crossing line must reach into a label's box to count (a stroke grazing the
#: box's edge, within the ink's half-width, does not cross the lettering).
INSET = 0.15
MARKER_R = 3.0
#: A label nearer (mm) than this to a line's centre is ``near`` it: a thin line's half-width and
#: :data:`drafting.sheet.labels.CLEARANCE` of white (the placer keeps 0.25 + CLEARANCE, wide lines too)
NEAR = 0.125 + CLEARANCE


def _box_gap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    """The gap between two boxes (x0, y0, x1, y1); ≤ 0 when they overlap."""
    dx = max(b[0] - a[2], a[0] - b[2], 0.0)
    dy = max(b[1] - a[3], a[1] - b[3], 0.0)
    if dx == 0.0 and dy == 0.0:
        return -min(a[2] - b[0], b[2] - a[0], a[3] - b[1], b[3] - a[1])
    return float((dx * dx + dy * dy) ** 0.5)


def _circle_box_gap(cx: float, cy: float, r: float, b: tuple[float, float, float, float]) -> float:
    dx = max(b[0] - cx, 0.0, cx - b[2])
    dy = max(b[1] - cy, 0.0, cy - b[3])
    return float((dx * dx + dy * dy) ** 0.5) - r


def _inside(x: float, y: float, r: Any) -> bool:
    return bool(r.x <= x <= r.right and r.y <= y <= r.bottom)


@record
class Report:
    plate: str
    scale: str
    labels: int
    contacts: tuple[tuple[str, str, float], ...]
    crossings: tuple[tuple[str, int], ...]
    fill: tuple[float, float]
    outside: tuple[str, ...]
    small_lettering: tuple[str, ...]
    near: tuple[tuple[str, float], ...] = ()

    @property
    def fill_best(self) -> float:
        return max(self.fill)

    def as_json(self) -> dict[str, Any]:
        return {
            "plate": self.plate,
            "scale": self.scale,
            "labels": self.labels,
            "contacts": len(self.contacts),
            "contact_pairs": [{"a": a, "b": b, "gap_mm": round(g, 3)} for a, b, g in self.contacts],
            "crossings": len(self.crossings),
            "crossed_labels": [{"label": t, "lines": n} for t, n in self.crossings],
            "near": len(self.near),
            "near_labels": [{"label": t, "gap_mm": round(g, 3)} for t, g in self.near],
            "fill": [round(v, 3) for v in self.fill],
            "fill_best": round(self.fill_best, 3),
            "outside": list(self.outside),
            "small_lettering": list(self.small_lettering),
        }


def report(plate: Plate, layout: Any) -> Report:
    """The legibility report of ``plate`` laid out as ``layout`` (see the module docstring)."""
    area = plate.area
    elements = [e for s in plate.steps for e in s.elements]
    plans = tuple(getattr(layout, "details", ()) or ())
    labels = list(layout.labels.values()) + [lab for pl in plans for lab in pl.labels]
    labels += list(getattr(layout, "marks", ()))
    boxes = {
        lab.id: (lab.bbox[0], lab.bbox[1], lab.bbox[0] + lab.bbox[2], lab.bbox[1] + lab.bbox[3])
        for lab in labels
    }
    names = {lab.id: lab.text for lab in labels}
    contacts: list[tuple[str, str, float]] = []
    for i, a in enumerate(labels):
        for b in labels[i + 1 :]:
            gap = _box_gap(boxes[a.id], boxes[b.id])
            if gap < MIN_GAP:
                contacts.append((a.text, b.text, gap))
    markers = list(_markers(plate, layout)) + [mk for pl in plans for mk in pl.markers]
    for m in markers:
        for lab in labels:
            gap = _circle_box_gap(m.x, m.y, MARKER_R, boxes[lab.id])
            if gap < MIN_GAP:
                contacts.append((f"step {m.step}", lab.text, gap))
    for i, m in enumerate(markers):
        for other in markers[i + 1 :]:
            gap = ((m.x - other.x) ** 2 + (m.y - other.y) ** 2) ** 0.5 - 2 * MARKER_R
            if gap < MIN_GAP:
                contacts.append((f"step {m.step}", f"step {other.step}", gap))
    # line work by owner: elements by id, leaders by their label's id
    owned: list[tuple[str, list[list[tuple[float, float]]]]] = [
        (e.id, shape_coords(e.shape, area)) for e in elements if e.fill is None
    ]
    for pl in plans:  # a detail's line work is its elements' own, enlarged; its frame is no one's
        owned += [(eid, [list(c) for c in chains]) for eid, chains, _ in pl.lines if chains]
        owned.append((f"detail:{pl.detail.letter}", [pl.frame_polyline()]))
    owned += [(f"leader:{lab.id}", [list(lab.leader)]) for lab in labels if lab.leader]
    owned += [(f"marker:{mk.step}", [list(mk.leader)]) for mk in markers if mk.leader]
    crossings: list[tuple[str, int]] = []
    near: list[tuple[str, float]] = []
    for lab in labels:
        box = boxes[lab.id]
        x0, y0, x1, y1 = box
        inner = (x0 + INSET, y0 + INSET, x1 - INSET, y1 - INSET)
        n = 0
        gap = NEAR
        for owner, polylines in owned:
            if owner in (lab.id, f"leader:{lab.id}"):
                continue
            segments = [(p, q) for pl in polylines for p, q in itertools.pairwise(pl)]
            if any(seg_crosses_box(p[0], p[1], q[0], q[1], inner) for p, q in segments):
                n += 1
            for p, q in segments:  # the bounding boxes first: most line work is far off
                if (
                    min(p[0], q[0]) - x1 < gap
                    and x0 - max(p[0], q[0]) < gap
                    and min(p[1], q[1]) - y1 < gap
                    and y0 - max(p[1], q[1]) < gap
                ):
                    gap = min(gap, seg_box_distance(p[0], p[1], q[0], q[1], box))
        if n:
            crossings.append((names[lab.id], n))
        elif gap < NEAR:
            near.append((names[lab.id], gap))
    room = plate.room if plate.room is not None else area
    inside = [p for _, pls in owned for pl in pls for p in pl if _inside(p[0], p[1], room)]
    # the drawing's lettering is part of it (its footprint keeps room for it, drafting.sheet.layout)
    inside += [
        (x, y) for b in boxes.values() for x in (b[0], b[2]) for y in (b[1], b[3]) if _inside(x, y, room)
    ]
    xs, ys = [p[0] for p in inside], [p[1] for p in inside]
    fill = ((max(xs) - min(xs)) / room.w, (max(ys) - min(ys)) / room.h) if xs else (0.0, 0.0)
    outside = []
    for e in elements:  # labelled elements with no point in the drawing area nor in their room
        if not e.label:
            continue
        pts = [p for pl in shape_coords(e.shape, area) for p in pl]
        if pts and not any(_inside(x, y, area) or _inside(x, y, room) for x, y in pts):
            outside.append(e.label)
    small = tuple(lab.text for lab in labels if lab.height < 2.5 - 1e-9)
    return Report(
        plate.name,
        plate.scale.text,
        len(labels),
        tuple(contacts),
        tuple(crossings),
        fill,
        tuple(dict.fromkeys(outside)),
        small,
        tuple(near),
    )


# --- leaders: the measures of issue 24 ---------------------------------------------------------

Seg = tuple[float, float, float, float]
Box4 = tuple[float, float, float, float]


def segments_cross(s: Seg, t: Seg) -> bool:
    """Whether two segments cross properly (each one's ends strictly on either side of the other:
    leaders that merely meet at an end do not cross)."""
    ax, ay, bx, by = s
    cx, cy, dx, dy = t

    def o(px: float, py: float, qx: float, qy: float, rx: float, ry: float) -> float:
        return (qx - px) * (ry - py) - (qy - py) * (rx - px)

    return (
        o(ax, ay, bx, by, cx, cy) * o(ax, ay, bx, by, dx, dy) < 0
        and o(cx, cy, dx, dy, ax, ay) * o(cx, cy, dx, dy, bx, by) < 0
    )


def _seg_circle_distance(s: Seg, cx: float, cy: float) -> float:
    ax, ay, bx, by = s
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((cx - ax) * dx + (cy - ay) * dy) / L2))
    return float(((ax + t * dx - cx) ** 2 + (ay + t * dy - cy) ** 2) ** 0.5)


@record
class LeaderStats:
    """Issue 24's measures of a plate's labels and leaders, in sheet mm.

    ``leaders``: every leader (a label's and a step number's), as (owner, segment);
    ``crossing_pairs``: pairs of leaders that cross; ``through``: (leader owner, label or step
    number it runs through); ``contacts`` and ``crossed`` as :class:`Report`'s.
    """

    leaders: tuple[tuple[str, Seg], ...]
    crossing_pairs: tuple[tuple[str, str], ...]
    through: tuple[tuple[str, str], ...]
    contacts: int = 0
    crossed: int = 0

    @property
    def lengths(self) -> tuple[float, ...]:
        return tuple(((s[2] - s[0]) ** 2 + (s[3] - s[1]) ** 2) ** 0.5 for _, s in self.leaders)

    @property
    def mean(self) -> float:
        n = len(self.leaders)
        return sum(self.lengths) / n if n else 0.0

    @property
    def longest(self) -> float:
        return max(self.lengths, default=0.0)

    def as_json(self) -> dict[str, Any]:
        return {
            "leaders": len(self.leaders),
            "leader_crossings": len(self.crossing_pairs),
            "crossing_leaders": [list(p) for p in self.crossing_pairs],
            "leaders_through_labels": len(self.through),
            "leaders_through": [list(p) for p in self.through],
            "mean_leader_mm": round(self.mean, 2),
            "longest_leader_mm": round(self.longest, 2),
        }

    def row(self) -> str:
        """One line of a table: contacts, crossed labels, leader crossings, leaders through
        labels, leaders, mean and longest (mm)."""
        return (
            f"{self.contacts:3d} {self.crossed:3d} {len(self.crossing_pairs):3d} {len(self.through):3d} "
            f"{len(self.leaders):3d} {self.mean:5.1f} {self.longest:5.1f}"
        )

    @property
    def clean(self) -> bool:
        """Issue 24's goal: nothing touches or crosses, leaders short (mean ≤ 8, longest ≤ 25 mm)."""
        return (
            not self.contacts
            and not self.crossed
            and not self.crossing_pairs
            and not self.through
            and self.mean <= MEAN_LEADER + 1e-9
            and self.longest <= LONGEST_LEADER + 1e-9
        )


#: Issue 24's goals (mm): the mean and the longest leader.
MEAN_LEADER = 8.0
LONGEST_LEADER = 25.0
#: a leader must reach this far (mm) into a label's box to run through it: not a graze
THROUGH_INSET = 0.1


def leader_measures(
    labels: Sequence[tuple[str, Box4, Seg | None]],
    markers: Sequence[tuple[str, float, float, float, Seg | None]],
    contacts: int = 0,
    crossed: int = 0,
) -> LeaderStats:
    """The leader measures from plain data (a laid-out plate, or an SVG read back):
    ``labels`` (name, box (x0, y0, x1, y1), leader or ``None``), ``markers`` (name, centre x, y,
    radius, leader or ``None``). A leader runs through a label when it meets the label's box
    shrunk by :data:`THROUGH_INSET`, through a step number when it comes inside its circle."""
    leaders = [(n, s) for n, _, s in labels if s is not None]
    leaders += [(n, s) for n, _, _, _, s in markers if s is not None]
    leaders.sort(key=lambda t: (t[0], t[1]))
    pairs = []
    for i, (n1, s1) in enumerate(leaders):
        for n2, s2 in leaders[i + 1 :]:
            if segments_cross(s1, s2):
                pairs.append((n1, n2))
    through = []
    k = THROUGH_INSET
    for owner, s in leaders:
        for name, b, _ in labels:
            if name == owner:
                continue
            if (
                b[2] - b[0] > 2 * k
                and b[3] - b[1] > 2 * k
                and seg_crosses_box(s[0], s[1], s[2], s[3], (b[0] + k, b[1] + k, b[2] - k, b[3] - k))
            ):
                through.append((owner, name))
        for name, cx, cy, r, _ in markers:
            if name != owner and _seg_circle_distance(s, cx, cy) < r - k:
                through.append((owner, name))
    return LeaderStats(tuple(leaders), tuple(pairs), tuple(through), contacts, crossed)


def plate_leader_measures(plate: Plate, layout: Any, rep: Report | None = None) -> LeaderStats:
    """:func:`leader_measures` of a laid-out plate (labels by their text, step numbers as
    ``step N``); ``rep``, the plate's :func:`report` when made already (for the contacts)."""
    rep = rep if rep is not None else report(plate, layout)
    labels = [
        (
            lab.text,
            (lab.bbox[0], lab.bbox[1], lab.bbox[0] + lab.bbox[2], lab.bbox[1] + lab.bbox[3]),
            (lab.leader[0][0], lab.leader[0][1], lab.leader[1][0], lab.leader[1][1]) if lab.leader else None,
        )
        for lab in [
            *layout.labels.values(),
            *(x for pl in getattr(layout, "details", ()) for x in pl.labels),
            *getattr(layout, "marks", ()),
        ]
    ]
    markers = [
        (
            f"step {mk.step}",
            mk.x,
            mk.y,
            MARKER_R,
            (mk.leader[0][0], mk.leader[0][1], mk.leader[1][0], mk.leader[1][1]) if mk.leader else None,
        )
        for mk in [
            *_markers(plate, layout),
            *(x for pl in getattr(layout, "details", ()) for x in pl.markers),
        ]
    ]
    return leader_measures(labels, markers, len(rep.contacts), len(rep.crossings))


def _markers(plate: Plate, layout: Any) -> Sequence[Any]:
    """The step numbers as laid out (a layout may re-place them)."""
    got = getattr(layout, "step_numbers", None)
    return got if got is not None else plate.step_numbers
