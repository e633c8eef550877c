"""The legibility report (drafting/sheet/legibility.py): what it measures, and the catalogue's plates
held to it — no two labels (or a label and a step number) closer than 1 mm, no label crossed by
line work other than its own element and leader, the drawing filling at least half its room."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from drafting.render.scene import layout_plate
from drafting.sheet import Sheet, TitleBlock
from drafting.sheet.legibility import report
from plates.catalogue import PLATES
from plates.cli import main

SHEET_PLATES = sorted(n for n, p in PLATES.items() if p.sheet)


def _plate(name: str) -> Any:
    pdef = PLATES[name]
    c = pdef.construction
    sheet = Sheet(pdef.sheet, pdef.orientation)  # type: ignore[arg-type]
    return pdef.load()(c.defaults if c else {}, sheet, None, TitleBlock("t"))


@pytest.mark.parametrize("name", SHEET_PLATES)
def test_catalogue_plate_is_legible(name: str) -> None:
    p = _plate(name)
    r = report(p, layout_plate(p))
    assert r.labels > 0
    assert not r.contacts, r.contacts
    assert not r.crossings, r.crossings
    assert not r.small_lettering
    assert r.fill_best >= 0.5, r.fill  # the goal is 0.6: point-line-distance fills 0.50


def test_the_report_sees_a_label_on_a_line() -> None:
    """The report can fail: a label moved onto another element's line is counted."""
    from drafting.core.record import replace

    p = _plate("demo")
    layout = layout_plate(p)
    labels = dict(layout.labels)
    lab = labels["s1-e1"] if "s1-e1" in labels else next(iter(labels.values()))
    other = next(
        e for s in p.steps for e in s.elements if type(e.shape).__name__ == "Segment" and e.id != lab.id
    )
    mx, my = (other.shape.p.x + other.shape.q.x) / 2, (other.shape.p.y + other.shape.q.y) / 2
    w, h = lab.bbox[2], lab.bbox[3]
    moved = replace(lab, x=mx, y=my, bbox=(mx - w / 2, my - h / 2, w, h), leader=None)
    labels[lab.id] = moved
    r = report(p, replace(layout, labels=labels))
    assert r.crossings


def test_build_report_writes_json(tmp_path: Path) -> None:
    assert main(["build", "demo", "--format", "svg", "--report", "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "demo-report.json").read_text(encoding="utf-8"))
    assert data["plate"] == "demo" and data["scale"] == "1:1"
    assert {"contacts", "crossings", "near", "fill", "fill_best", "outside", "labels"} <= set(data)


@pytest.mark.parametrize("seed", range(25))
def test_random_hashish_shebl_on_a3_is_legible(seed: int) -> None:
    """25 sampled configurations of Fig. 5 on A3: no contacts, no crossings, the sheet used."""
    import random

    from constructions.hashish_shebl import HASHISH_SHEBL

    values = HASHISH_SHEBL.sample(random.Random(1000 + seed))  # type: ignore[misc]
    p = PLATES["hashish-shebl"].load()(values, Sheet("A3", "landscape"), None, TitleBlock("t"))
    r = report(p, layout_plate(p))
    assert not r.contacts and not r.crossings, (r.contacts, r.crossings)
    assert r.fill_best >= 0.6


#: labels that a later label's leader passes within drafting.sheet.legibility.NEAR of, for want of
#: a clear place within three rings (drafting.sheet.labels.GRAZE_RINGS): known, and kept to these
KNOWN_NEAR = {"point-line-distance": {"P′"}}


@pytest.mark.parametrize("name", SHEET_PLATES)
def test_catalogue_labels_keep_clear_of_line_work(name: str) -> None:
    """No label of a catalogue plate comes within NEAR of line work other than its own element
    and leader (the report's ``near``), but for the known ones."""
    p = _plate(name)
    r = report(p, layout_plate(p))
    assert {t for t, _ in r.near} <= KNOWN_NEAR.get(name, set()), r.near


def test_the_report_sees_a_label_grazing_a_line() -> None:
    """A label moved to 0.2 mm beside another element's line, not onto it: near, not crossed."""
    from drafting.core.geometry import Segment
    from drafting.core.record import replace
    from drafting.sheet.legibility import NEAR

    p = _plate("demo")
    layout = layout_plate(p)
    labels = dict(layout.labels)
    lab = next(iter(labels.values()))
    seg = next(
        e for s in p.steps for e in s.elements if isinstance(e.shape, Segment) and e.shape.p.y == e.shape.q.y
    )
    x = (seg.shape.p.x + seg.shape.q.x) / 2
    y = seg.shape.p.y
    w, h = lab.bbox[2], lab.bbox[3]
    moved = replace(lab, x=x, y=y - 0.2 - h / 2, bbox=(x - w / 2, y - 0.2 - h, w, h), leader=None)
    labels[lab.id] = moved
    r = report(p, replace(layout, labels=labels))
    assert lab.text not in dict(r.crossings)
    gap = dict(r.near)[lab.text]
    assert gap == pytest.approx(0.2, abs=1e-6) and gap < NEAR


@pytest.mark.parametrize("name", SHEET_PLATES)
def test_labels_side_by_side_keep_a_word_space(name: str) -> None:
    """Two labels on one line are at least a word space apart (drafting.sheet.labels.WORD_GAP), so
    that "T′ O′" does not read as "T′O′"; above one another LABEL_GAP is enough."""
    from drafting.sheet.labels import LABEL_GAP, WORD_GAP

    p = _plate(name)
    boxes = [(lab.text, lab.bbox) for lab in layout_plate(p).labels.values()]
    for i, (ta, (ax, ay, aw, ah)) in enumerate(boxes):
        for tb, (bx, by, bw, bh) in boxes[i + 1 :]:
            dy = max(by - (ay + ah), ay - (by + bh))  # > 0: one above the other
            dx = max(bx - (ax + aw), ax - (bx + bw))  # > 0: side by side
            if dy < LABEL_GAP - 1e-6:
                assert dx >= WORD_GAP - 1e-3, (ta, tb, dx)
