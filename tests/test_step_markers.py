"""Step numbers (issue 13): every circled step number placed away from its element leads to it
with a thin leader, drawn in the SVG, the PDF and the DXF, and labels keep off those leaders."""

from __future__ import annotations

import itertools
import math
import re
from typing import Any

import pytest

from drafting.core.boxes import seg_box_distance_le
from drafting.render.scene import layout_plate
from drafting.sheet import Sheet, TitleBlock
from drafting.sheet.labels import shape_coords
from drafting.sheet.markers import BESIDE, MARKER_LEADER_GAP, marker_leader
from drafting.sheet.plate import Plate
from plates.catalogue import PLATES

R = 3.0  #: the step number's circle (drafting.render.style.MARKER_RADIUS)


def _plate(name: str, sheet: Sheet | None = None) -> Plate:
    pdef = PLATES[name]
    c = pdef.construction
    values: dict[str, Any] = dict(c.defaults) if c is not None else {}
    s = sheet or Sheet(pdef.sheet, pdef.orientation)  # type: ignore[arg-type]
    return pdef.load()(values, s, None, TitleBlock(pdef.title, pdef.name, pdef.source))


def _marker_plates() -> list[tuple[str, Sheet | None]]:
    out: list[tuple[str, Sheet | None]] = [
        ("hashish-shebl", None),
        ("hashish-shebl", Sheet("A4", "landscape")),
        ("hashish-shebl", Sheet("A4", "portrait")),
    ]
    for name, pdef in PLATES.items():
        if pdef.sheet and name != "hashish-shebl" and _plate(name).step_numbers:
            out.append((name, None))
    return out


def _step_ink(plate: Plate, step: int) -> list[list[tuple[float, float]]]:
    area = plate.area
    return [
        pl for s in plate.steps if s.number == step for e in s.elements for pl in shape_coords(e.shape, area)
    ]


def _near_ink(x: float, y: float, lines: list[list[tuple[float, float]]], r: float) -> bool:
    box = (x, y, x, y)
    return any(
        seg_box_distance_le(a[0], a[1], b[0], b[1], box, r) for pl in lines for a, b in itertools.pairwise(pl)
    )


@pytest.mark.parametrize(("name", "sheet"), _marker_plates(), ids=lambda v: v if isinstance(v, str) else "")
def test_every_step_number_away_from_its_element_leads_to_it(name: str, sheet: Sheet | None) -> None:
    plate = _plate(name, sheet)
    assert plate.step_numbers, "the plate numbers its steps"
    layout = layout_plate(plate)
    drawn = layout.step_numbers if layout.step_numbers is not None else plate.step_numbers
    for mk in (*plate.step_numbers, *drawn):
        ink = _step_ink(plate, mk.step)
        if mk.leader is None:
            # no leader only when the circle stands right at its step's line work
            assert _near_ink(mk.x, mk.y, ink, R + BESIDE + 1e-6), (name, mk)
            continue
        (x0, y0), (x1, y1) = mk.leader
        assert math.hypot(x0 - mk.x, y0 - mk.y) == pytest.approx(R + MARKER_LEADER_GAP, abs=2e-3)
        # the leader is radial: it points from the circle's centre at its element …
        cross = (x0 - mk.x) * (y1 - mk.y) - (y0 - mk.y) * (x1 - mk.x)
        assert abs(cross) < 1e-3 * math.hypot(x0 - mk.x, y0 - mk.y) * math.hypot(x1 - mk.x, y1 - mk.y)
        # … and ends just short of that step's drawing
        assert _near_ink(x1, y1, ink, MARKER_LEADER_GAP + 1e-3), (name, mk.step)


def test_a_step_number_with_room_beside_its_drawing_needs_no_leader() -> None:
    """Issue 24: a step number stands right at what its step drew where there is room; on the
    paper's example on A3 most of the nine do (each leaderless one within reach of its ink, as
    the test above checks)."""
    plate = _plate("hashish-shebl")
    layout = layout_plate(plate)
    assert layout.step_numbers is not None
    drawn = [*layout.step_numbers, *(mk for pl in layout.details for mk in pl.markers)]
    assert sorted(mk.step for mk in drawn) == list(range(1, 10))
    assert sum(mk.leader is None for mk in drawn) >= 5, drawn


def test_labels_keep_off_the_step_numbers_leaders() -> None:
    """Labels are placed with the step numbers' leaders as line work: none crosses one."""
    from drafting.core.boxes import seg_crosses_box

    for sheet in (None, Sheet("A4", "landscape")):
        plate = _plate("hashish-shebl", sheet)
        layout = layout_plate(plate)
        # the step numbers as drawn: on the view, and in the detail views with their labels
        drawn = [
            (
                layout.step_numbers if layout.step_numbers is not None else plate.step_numbers,
                layout.labels.values(),
            )
        ]
        drawn += [(pl.markers, pl.labels) for pl in layout.details]
        for mk, labels in ((mk, labels) for markers, labels in drawn for mk in markers):
            if mk.leader is None:
                continue
            (x0, y0), (x1, y1) = mk.leader
            for lab in labels:
                bx, by, bw, bh = lab.bbox
                assert not seg_crosses_box(
                    x0, y0, x1, y1, (bx + 0.15, by + 0.15, bx + bw - 0.15, by + bh - 0.15)
                ), (
                    mk.step,
                    lab.text,
                )


def test_marker_leader_geometry() -> None:
    assert marker_leader(0.0, 0.0, 3.5, 0.0, R) is None  # the circle touches its element
    (a, b) = marker_leader(0.0, 0.0, 0.0, 10.0, R)  # type: ignore[misc]
    assert a == (0.0, R + MARKER_LEADER_GAP) and b == (0.0, 10.0 - MARKER_LEADER_GAP)
    assert marker_leader(10.0, 10.0, 13.0, 14.0, R) is None  # 5 mm away: the circle 2 mm off, beside it
    lead = marker_leader(10.0, 10.0, 16.0, 18.0, R)  # 10 mm away: 6 mm of leader
    assert lead is not None
    assert math.dist(*lead) == pytest.approx(10.0 - R - 2 * MARKER_LEADER_GAP)
    assert marker_leader(0.0, 0.0, R + BESIDE + 0.01, 0.0, R) is not None


def test_the_backends_draw_the_leaders(tmp_path: Any) -> None:
    import ezdxf

    from drafting.core.record import replace as _replace
    from plates.cli import main

    # without detail views: every step number and label in its step's layers (details: test_details.py)
    args = ["build", "hashish-shebl", "--format", "svg,pdf,dxf", "--details", "none", "--out", str(tmp_path)]
    assert main(args) == 0
    plate = _replace(_plate("hashish-shebl"), details="none")
    drawn = layout_plate(plate).step_numbers  # the layout places them with the labels
    assert drawn is not None
    leaders = [mk for mk in drawn if mk.leader]
    assert leaders
    svg = (tmp_path / "hashish-shebl.svg").read_text(encoding="utf-8")
    groups = re.findall(r'<g id="step-number-[^"]*" class="step-number"[^>]*>(.*?)</g>', svg)
    assert len(groups) == len(plate.step_numbers)
    assert sum('<line class="leader"' in g for g in groups) == len(leaders)
    doc = ezdxf.readfile(tmp_path / "hashish-shebl.dxf")
    label_leaders = sum(1 for lab in layout_plate(plate).labels.values() if lab.leader)
    lines = [e for e in doc.modelspace() if e.dxftype() == "LINE" and e.dxf.layer.endswith("-LABELS")]
    assert len(lines) == label_leaders + len(leaders)
    import pypdfium2 as pdfium  # the PDF: its page differs without the leaders

    from drafting.core.record import replace
    from drafting.render import build_outputs

    # as drawn, and kept where they are (no points to move to): with and without their leaders
    kept = replace(plate, step_numbers=tuple(replace(mk, anchors=()) for mk in drawn))
    with_l = build_outputs(kept, "a", ("pdf",))["a.pdf"]
    bare = replace(kept, step_numbers=tuple(replace(mk, leader=None) for mk in kept.step_numbers))
    without = build_outputs(bare, "b", ("pdf",))["b.pdf"]

    def ink(data: bytes) -> int:
        import numpy as np

        page = pdfium.PdfDocument(data)[0].render(scale=1.0).to_pil().convert("L")
        return int((np.asarray(page) < 200).sum())

    assert ink(with_l) > ink(without)  # type: ignore[arg-type]


def _runs_along(leader: tuple[tuple[float, float], tuple[float, float]], lines: Any) -> float:
    """The longest stretch (mm) of a leader, past its first 2 mm, that lies within 0.35 mm of one
    stroke (one polyline: a line, or a curve drawn as many short segments), sampled every 0.25 mm."""
    from drafting.sheet.labels import ALONG_REACH

    (x0, y0), (x1, y1) = leader
    length = math.hypot(x1 - x0, y1 - y0)
    steps = int(length / 0.25)
    best = 0.0
    for pl in lines:
        run = 0
        for k in range(8, steps + 1):
            t = k / steps
            px, py = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            near = any(
                seg_box_distance_le(a[0], a[1], b[0], b[1], (px, py, px, py), ALONG_REACH)
                for a, b in itertools.pairwise(pl)
            )
            run = run + 1 if near else 0
            best = max(best, run * 0.25)
    return best


@pytest.mark.parametrize(
    "overrides",
    [{}, {"nu": 35.0, "phi": 70.0}, {"nu": 50.0, "phi": 45.0, "P": (-25.0, 40.0, 10.0), "Z0": 30.0}],
)
def test_no_long_leader_runs_along_a_line(overrides: dict[str, Any]) -> None:
    """A label led in from afar does not have its leader lie along another line, where it would
    read as that line (ν = 35°, φ = 70° led θ in 33 mm along the K″ line). On A3; on A4 the
    paper's (A) has no clear place whose leader is free, and keeps one along a line (a label on a
    line would be worse)."""
    from drafting.sheet.labels import ALONG_RUN

    pdef = PLATES["hashish-shebl"]
    values = {**dict(pdef.construction.defaults), **overrides}  # type: ignore[union-attr]
    for sheet in (Sheet("A3"),):
        plate = pdef.load()(values, sheet, None, TitleBlock("t"))
        layout = layout_plate(plate)
        lines = [pl for s in plate.steps for e in s.elements for pl in shape_coords(e.shape, plate.area)]
        for lab in layout.labels.values():
            if lab.leader and math.dist(*lab.leader) >= 10.0:  # ALONG_FROM
                assert _runs_along(lab.leader, lines) <= ALONG_RUN + 1, (sheet.size, lab.text)
