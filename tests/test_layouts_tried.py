"""The layouts a plate tries (issue 24): details where the labels fare worst, weighed against
the details where points crowd, fewer details and none (drafting.sheet.detail_plan.with_details),
and what makes trying them cheap: the view's line work shared (labels.Layered), the labels'
scans shared (places.Places) and a quick search resumed into the full one (placer.place).
Each shortcut must give what the plain search gives; the choice must be the best it weighed."""

from __future__ import annotations

import random
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drafting.render.scene import layout_plate
from drafting.sheet import Rect, Sheet, TitleBlock
from drafting.sheet import detail_plan as dp
from drafting.sheet.labels import Obstacles, point_label
from drafting.sheet.layered import Layered
from drafting.sheet.markers import place_together
from drafting.sheet.placer import place
from drafting.sheet.places import Places
from plates.catalogue import PLATES

coord = st.floats(0.0, 100.0, allow_nan=False)
seg = st.tuples(coord, coord, coord, coord)


@settings(max_examples=60, deadline=None)
@given(
    base=st.lists(seg, min_size=0, max_size=12),
    own=st.lists(seg, min_size=0, max_size=6),
    boxes=st.lists(
        st.tuples(coord, coord, st.floats(0.5, 20.0), st.floats(0.5, 20.0)), min_size=1, max_size=10
    ),
)
def test_layered_obstacles_answer_as_one(base: list[Any], own: list[Any], boxes: list[Any]) -> None:
    """A Layered base + own strokes answers every query as one Obstacles holding both (the base
    first), the remembered "is it clear?" included, asked twice."""
    lines = lambda ss: [[(a, b), (c, d)] for a, b, c, d in ss]  # noqa: E731
    shared = Obstacles(lines(base))
    layered = Layered(shared, lines(own))
    plain = Obstacles([*lines(base), *lines(own)])
    for x, y, w, h in boxes:
        b = (x, y, x + w, y + h)
        for stop in (0, 1, 2):
            assert layered.count(b, stop) == plain.count(b, stop), (b, stop)
        assert layered.count(b, 1) == plain.count(b, 1)  # the second time from the memo
        assert shared.clear(b) == (Obstacles(lines(base)).count(b, 1) == 0)
        assert layered.segments_near(b, 1.0) == plain.segments_near(b, 1.0)


def _scene(seed: int) -> tuple[list[Any], list[list[tuple[float, float]]], Rect]:
    rnd = random.Random(seed)
    lines = []
    for _ in range(40):
        x, y = rnd.uniform(20, 180), rnd.uniform(20, 130)
        lines.append([(x, y), (x + rnd.uniform(-40, 40), y + rnd.uniform(-40, 40))])
    reqs = [point_label(f"p{k}", f"P{k}", rnd.uniform(40, 160), rnd.uniform(40, 110), 3.5) for k in range(12)]
    return reqs, lines, Rect(0.0, 0.0, 200.0, 150.0)


@pytest.mark.parametrize("seed", range(4))
def test_shared_scans_and_a_resumed_search_place_as_the_plain_search(seed: int) -> None:
    """place() with the view's line work Layered and the labels' scans shared (replayed for a
    second layout with its own keep-outs and strokes), and a quick search resumed, gives the
    labels the plain search gives."""
    reqs, lines, frame = _scene(seed)
    keep = [Rect(150.0, 0.0, 50.0, 40.0)]
    extra = [[(60.0, 60.0), (120.0, 90.0)]]
    shared, base = Places(), Obstacles(lines)
    first = place(reqs, Layered(base, (), ()), frame, places=shared)
    assert first == place(reqs, Obstacles(lines), frame)
    # a second layout: another keep-out and a stroke of its own, over the same scans
    want = place(reqs, Obstacles([*lines, *extra], keep), frame)
    assert place(reqs, Layered(base, extra, keep), frame, places=shared) == want
    hold: list[Any] = []
    quick = place(reqs, Layered(base, extra, keep), frame, places=shared, resume=hold)
    assert len(quick) == len(want) and len(hold) == 1
    assert hold[0]() == want


def _hs(size: str, orientation: str, values: dict[str, Any] | None = None) -> Any:
    pdef = PLATES["hashish-shebl"]
    vals = dict(pdef.construction.defaults)  # type: ignore[union-attr]
    vals.update(values or {})
    return pdef.load()(vals, Sheet(size, orientation), None, TitleBlock("t"))  # type: ignore[arg-type]


def _quality(lay: Any) -> tuple[float, ...]:
    return dp.quality(list(lay.labels.values()), lay.step_numbers, lay.details)


@pytest.mark.parametrize(("size", "orientation", "seed"), [("A3", "landscape", 3), ("A4", "landscape", 4)])
def test_the_plate_takes_the_best_layout_it_weighed(
    size: str, orientation: str, seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The layout a plate ends with fares no worse (issue 24's measures, in quality()'s order)
    than the details where points crowd alone, the layout the plate took before it weighed
    others; on these configurations (short of the goals) it fares strictly better."""
    from constructions.hashish_shebl.sampler import sample

    plate = _hs(size, orientation, sample(random.Random(seed)))
    chosen = _quality(layout_plate(plate))

    def first_only(*a: Any, **k: Any) -> bool:
        return True  # every first layout "meets the goals": nothing else is weighed

    monkeypatch.setattr(dp, "meets_goals", first_only)
    crowd = _quality(layout_plate(plate))
    assert chosen < crowd, (chosen, crowd)


def test_a_detail_that_takes_nothing_is_not_drawn(monkeypatch: pytest.MonkeyPatch) -> None:
    """A detail whose enlarged line work leaves no room for any of its labels or step numbers
    is left out and the letters run on (A, B … with none missing); its labels stay on the view."""
    from drafting.render.scene import request_for
    from drafting.sheet import placer
    from drafting.sheet.labels import shape_coords

    plate = _hs("A4", "landscape")
    elements = [e for s in plate.steps for e in s.elements]
    requests = [r for e in elements if (r := request_for(e, plate.label_height, plate.area)) is not None]
    lines = [pts for e in elements for pts in shape_coords(e.shape, plate.area)]
    before = dp.plan_details(plate, elements, requests, lines, [], 2)
    assert len(before.plans) == 2
    real = placer.place
    calls = {"n": 0}

    def no_room_in_the_first(*a: Any, region: Any = None, **k: Any) -> Any:
        if region is not None:  # a detail's search
            calls["n"] += 1
            if calls["n"] == 1:
                return []
        return real(*a, region=region, **k)

    monkeypatch.setattr(placer, "place", no_room_in_the_first)
    planned = dp.plan_details(plate, elements, requests, lines, [], 2)
    assert len(planned.plans) == 1
    assert planned.plans[0].detail.source == before.plans[1].detail.source  # B, now lettered A
    letters = [pl.detail.letter for pl in planned.plans]
    assert letters == ["ABCDEFGH"[k] for k in range(len(letters))]
    assert all(pl.labels or pl.markers for pl in planned.plans)
    on_view = {r.id for r in planned.requests}
    ids = {r.id for r in requests}
    held = ids - on_view
    assert held == {lab.id for pl in planned.plans for lab in pl.labels}
    marks = [r for r in planned.requests if r.id.startswith("detail-")]
    assert [m.text for m in marks] == letters


def test_place_together_over_a_shared_base_is_the_plain_one() -> None:
    """Step numbers and labels together (markers.place_together) over a Layered base give what
    the plain line work gives."""
    reqs, lines, frame = _scene(7)
    plain = place_together(reqs, (), lines, [], frame)
    shared = place_together(reqs, (), (), [], frame, base=Obstacles(lines), places=Places())
    assert plain == shared
