"""Label placement: near the element, clear of strokes, of each other, of keep-outs, inside the frame."""

from __future__ import annotations

import math
import random

import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from drafting.core.boxes import seg_box_distance, seg_box_distance_le
from drafting.core.geometry import Circle, Line, Point, Segment
from drafting.sheet import Rect
from drafting.sheet.labels import (
    LABEL_GAP,
    LEADER_FROM,
    Obstacles,
    PlacedLabel,
    circle_label,
    point_label,
    request_for,
    segment_label,
)
from drafting.sheet.placer import place_labels
from drafting.tools.steps import Element, LineClass

FRAME = Rect(20, 10, 390, 277)


def box(p: PlacedLabel) -> tuple[float, float, float, float]:
    x, y, w, h = p.bbox
    return (x, y, x + w, y + h)


def disjoint(a: PlacedLabel, b: PlacedLabel, gap: float = 0.0) -> bool:
    (ax0, ay0, ax1, ay1), (bx0, by0, bx1, by1) = box(a), box(b)
    return ax1 + gap <= bx0 or bx1 + gap <= ax0 or ay1 + gap <= by0 or by1 + gap <= ay0


def inside(p: PlacedLabel, r: Rect) -> bool:
    x0, y0, x1, y1 = box(p)
    return x0 >= r.x and y0 >= r.y and x1 <= r.right and y1 <= r.bottom


def mm(lo: float, hi: float) -> st.SearchStrategy[float]:
    """Sheet coordinates to a micrometre, as the renderer writes them."""
    return st.floats(lo, hi).map(lambda v: round(v, 3))


#: a segment's ends (ax, ay, bx, by) and a box's corner (x0, y0), for the segment-box tests
SEGMENT_AND_CORNER = (mm(-50, 50), mm(-50, 50), mm(-50, 50), mm(-50, 50), mm(-20, 20), mm(-20, 20))


@given(*SEGMENT_AND_CORNER, mm(0.1, 15), mm(0.1, 15), mm(0, 3))
@settings(max_examples=300, deadline=None)
def test_segment_box_distance_matches_shapely(
    ax: float, ay: float, bx: float, by: float, x0: float, y0: float, w: float, h: float, r: float
) -> None:
    b = (x0, y0, x0 + w, y0 + h)
    seg = shapely.Point(ax, ay) if (ax, ay) == (bx, by) else shapely.LineString([(ax, ay), (bx, by)])
    d = shapely.distance(seg, shapely.box(*b))
    if abs(d - r) > 1e-7:
        assert seg_box_distance_le(ax, ay, bx, by, b, r) == (d <= r)


@given(
    mm(-50, 50),
    mm(-50, 50),
    st.one_of(mm(-50, 50), st.just(None)),
    st.one_of(mm(-50, 50), st.just(None)),
    mm(-20, 20),
    mm(-20, 20),
    mm(0, 15),
    mm(0, 15),
)
@settings(max_examples=400, deadline=None)
def test_segment_meets_box_as_shapely_says(
    ax: float, ay: float, bx: float | None, by: float | None, x0: float, y0: float, w: float, h: float
) -> None:
    """The written-out Liang–Barsky of the label placer, axis-parallel and point segments and
    boxes of no width included (``None``: the end shares the start's coordinate)."""
    from drafting.core.boxes import seg_crosses_box

    bx = ax if bx is None else bx
    by = ay if by is None else by
    b = (x0, y0, x0 + w, y0 + h)
    seg = shapely.Point(ax, ay) if (ax, ay) == (bx, by) else shapely.LineString([(ax, ay), (bx, by)])
    rect = shapely.box(*b)
    if (
        shapely.distance(seg, rect) > 1e-7
        or shapely.intersection(seg, rect).length > 1e-7
        or shapely.within(seg, rect)
    ):
        assert seg_crosses_box(ax, ay, bx, by, b) == shapely.intersects(seg, rect)


@given(*SEGMENT_AND_CORNER, mm(0, 15), mm(0, 15))
@settings(max_examples=300, deadline=None)
def test_segment_box_distance_is_shapely_s(
    ax: float, ay: float, bx: float, by: float, x0: float, y0: float, w: float, h: float
) -> None:
    b = (x0, y0, x0 + w, y0 + h)
    seg = shapely.Point(ax, ay) if (ax, ay) == (bx, by) else shapely.LineString([(ax, ay), (bx, by)])
    assert seg_box_distance(ax, ay, bx, by, b) == pytest.approx(
        shapely.distance(seg, shapely.box(*b)), abs=1e-9
    )


def test_point_label_goes_upper_right_first() -> None:
    [lab] = place_labels([point_label("1.1", "P′", 100, 100)], Obstacles(), FRAME)
    x0, _y0, _x1, y1 = box(lab)
    assert x0 > 100 and y1 < 100  # upper right of the point
    assert math.hypot(x0 - 100, y1 - 100) < 2.0
    assert lab.clear and lab.leader is None


def test_point_label_avoids_lines_through_the_point() -> None:
    lines = [[(50, 100), (150, 100)], [(100, 50), (100, 150)], [(60, 60), (140, 140)], [(60, 140), (140, 60)]]
    obst = Obstacles(lines)
    [lab] = place_labels([point_label("1.1", "A″", 100, 100)], obst, FRAME)
    assert lab.clear
    assert Obstacles(lines).count(box(lab)) == 0  # (obst now also holds the label's leader)
    assert math.hypot(lab.x - 100, lab.y - 100) < 15


def test_crowded_points_all_placed_disjoint_inside() -> None:
    rnd = random.Random(7)
    reqs = [
        point_label(f"1.{k}", f"P_{k}", 60 + rnd.uniform(0, 30), 60 + rnd.uniform(0, 20)) for k in range(25)
    ]
    placed = place_labels(reqs, Obstacles(), FRAME)
    assert len(placed) == 25
    for i, a in enumerate(placed):
        assert inside(a, FRAME)
        for b in placed[i + 1 :]:
            assert disjoint(a, b, LABEL_GAP - 1e-6)


def test_far_labels_get_a_leader() -> None:
    # a point whose neighbourhood is filled with strokes
    lines = [[(80, 80 + k * 0.8), (120, 80 + k * 0.8)] for k in range(50)]
    [lab] = place_labels([point_label("1.1", "X", 100, 100)], Obstacles(lines), FRAME)
    assert lab.clear
    d = math.hypot(lab.x - 100, lab.y - 100)
    assert d > LEADER_FROM and lab.leader is not None


def test_labels_stay_inside_the_frame() -> None:
    reqs = [point_label("1.1", "Corner", 21, 11), point_label("1.2", "Q", 409, 286)]
    for lab in place_labels(reqs, Obstacles(), FRAME):
        assert inside(lab, FRAME)


def test_keep_out_rectangles_are_respected() -> None:
    keep = Rect(95, 80, 40, 19.5)  # just above and right of the point
    [lab] = place_labels([point_label("1.1", "A", 100, 100)], Obstacles((), [keep]), FRAME)
    x0, y0, x1, y1 = box(lab)
    assert x1 <= keep.x or x0 >= keep.right or y1 <= keep.y or y0 >= keep.bottom


def test_fixed_labels_are_kept_clear_of() -> None:
    fixed = PlacedLabel("0", "old", "point", 103, 97, (101.0, 94.0, 6.0, 4.0), 3.5)
    [lab] = place_labels([point_label("1.1", "A", 100, 100)], Obstacles(), FRAME, fixed=[fixed])
    assert disjoint(lab, fixed, LABEL_GAP - 1e-6)


def test_deterministic_whatever_the_input_order() -> None:
    rnd = random.Random(3)
    reqs = [
        point_label(f"{k % 3}.{k}", f"P{k}", 100 + rnd.uniform(0, 20), 100 + rnd.uniform(0, 20))
        for k in range(15)
    ]
    lines = Obstacles([[(90, 90), (130, 130)], [(90, 130), (130, 90)]])
    a = place_labels(reqs, lines, FRAME)
    shuffled = reqs[:]
    rnd.shuffle(shuffled)
    b = place_labels(shuffled, Obstacles([[(90, 90), (130, 130)], [(90, 130), (130, 90)]]), FRAME)
    assert a == b
    assert [p.id for p in a][:3] == ["0.0", "0.3", "0.6"]  # natural order of ids


def test_segment_label_near_an_end_beside_the_line() -> None:
    seg = [(50.0, 150.0), (250.0, 150.0)]
    obst = Obstacles([seg])
    [lab] = place_labels([segment_label("2.1", "h_ρ", seg[0], seg[1])], obst, FRAME)
    assert lab.clear and obst.count(box(lab)) == 0
    assert lab.x > 50 + 0.8 * 200  # near the q end
    assert abs(lab.y - 150) < 6


def test_circle_label_outside_the_circle() -> None:
    c = Circle(Point(200, 150), 30.0)
    obst = Obstacles.from_elements([Element(c, LineClass.CONSTRUCTION, 1, "1.1")], FRAME)
    [lab] = place_labels([circle_label("1.1", "Γ_1", 200, 150, 30.0)], obst, FRAME)
    x0, y0, x1, y1 = box(lab)
    nearest = math.hypot(min(max(200, x0), x1) - 200, min(max(150, y0), y1) - 150)
    assert nearest > 30 and lab.clear


def test_request_for_elements() -> None:
    area = Rect(25, 15, 380, 220)
    assert request_for(Element(Point(1, 2), LineClass.GIVEN, 1, "1.1"), 3.5, area) is None
    r = request_for(Element(Point(1, 2), LineClass.GIVEN, 1, "1.1", "A"), 3.5, area)
    assert r is not None and r.kind == "point"
    r = request_for(
        Element(Segment(Point(30, 30), Point(90, 30)), LineClass.GIVEN, 1, "1.2", "h_ρ"), 3.5, area
    )
    assert r is not None and r.kind == "line"
    line = Element(Line(Point(100, 100), Point(101, 101)), LineClass.CONSTRUCTION, 1, "1.3", "l")
    r = request_for(line, 3.5, area)
    assert r is not None and all(area.x - 1e-9 <= a[0] <= area.right + 1e-9 for a in r.anchors)


@pytest.mark.parametrize("n", [60])
def test_many_labels_among_many_strokes(n: int) -> None:
    rnd = random.Random(11)
    lines = [
        [(rnd.uniform(30, 400), rnd.uniform(20, 280)), (rnd.uniform(30, 400), rnd.uniform(20, 280))]
        for _ in range(80)
    ]
    obst = Obstacles(lines)
    reqs = [point_label(f"1.{k}", f"P{k}′", rnd.uniform(40, 390), rnd.uniform(30, 270)) for k in range(n)]
    placed = place_labels(reqs, obst, FRAME)
    assert len(placed) == n
    for i, a in enumerate(placed):
        assert inside(a, FRAME)
        for b in placed[i + 1 :]:
            assert disjoint(a, b)
    assert sum(p.clear for p in placed) >= 0.9 * n


def test_a_leader_keeps_the_reach_from_other_labels() -> None:
    """A leader 0.3 mm beside a placed label's box does not cross it but grazes it."""
    from drafting.sheet.labels import REACH, _leader_crosses

    box = (10.0, 10.0, 14.0, 13.0)
    # a candidate 20 mm above its anchor (0, 0): its leader runs up the line x = 14.3
    cand = (14.3, 22.0, 20.0, 14.3, 0.0)
    b = (13.3, 21.0, 15.3, 23.0)
    assert not _leader_crosses(cand, b, [box])
    assert _leader_crosses(cand, b, [box], REACH)
    far = (15.0, 22.0, 20.0, 15.0, 0.0)  # 1 mm beside it: clear either way
    assert not _leader_crosses(far, (14.0, 21.0, 16.0, 23.0), [box], REACH)


def test_cylinders_p2_leader_keeps_clear_of_p1() -> None:
    """The case that showed it: on the cylinders' plate P₂″ was led in 0.27 mm past P₁″'s box
    and read as one with it; its leader now keeps the reach (the label goes elsewhere)."""
    from drafting.render.scene import layout_plate
    from drafting.sheet import Sheet, TitleBlock
    from drafting.sheet.labels import REACH
    from plates.catalogue import PLATES

    pdef = PLATES["cylinders-intersection"]
    assert pdef.construction is not None
    p = pdef.load()(pdef.construction.defaults, Sheet("A3", "landscape"), None, TitleBlock("t"))
    labels = {lab.text: lab for lab in layout_plate(p).labels.values()}
    x, y, w, h = labels["P₁″"].bbox
    leader = labels["P₂″"].leader
    if leader is not None:
        (ax, ay), (bx, by) = leader
        assert seg_box_distance(ax, ay, bx, by, (x, y, x + w, y + h)) >= REACH - 1e-9
