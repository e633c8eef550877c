"""The Hashish & Shebl plate laid out on the sheet (issue 13): the drawing fitted into the frame
less the title block and the results table (drafting/sheet/layout.py: place_free), at the largest
ISO 5455 scale, centred in its room, every labelled line kept on the sheet; held to the
legibility report (drafting/sheet/legibility.py) on A3 and A4, for the paper's example, the issue's
two other configurations and 25 sampled ones."""

from __future__ import annotations

import random
import re
from pathlib import Path
from typing import Any

import pytest

from constructions.hashish_shebl import HASHISH_SHEBL
from drafting.core.geometry import Point, Segment
from drafting.render.scene import layout_plate, notes_size, table_size
from drafting.sheet import AREA_INSET, Rect, Sheet, TitleBlock, parse_scale, title_block_rect
from drafting.sheet.free_layout import block_corners, fit_footprint, footprint, place_free
from drafting.sheet.layout import TRIAL_FRAME
from drafting.sheet.legibility import report
from plates.catalogue import PLATES
from plates.cli import main

SHEETS = {
    "A3": Sheet("A3", "landscape"),
    "A4-landscape": Sheet("A4", "landscape"),
    "A4-portrait": Sheet("A4", "portrait"),
}
NU35 = {**HASHISH_SHEBL.defaults, "nu": 35.0, "phi": 70.0}
NU50 = {"nu": 50.0, "phi": 45.0, "P": (-25.0, 40.0, 10.0), "Z0": 30.0, "xy": (12.0, 4.0)}


def _plate(values: dict[str, Any], sheet: Sheet) -> Any:
    return PLATES["hashish-shebl"].load()(values, sheet, None, TitleBlock("t"))


def _legible(p: Any) -> Any:
    r = report(p, layout_plate(p))
    assert not r.contacts, r.contacts
    assert not r.crossings, r.crossings
    assert not r.outside, r.outside
    assert not r.small_lettering
    assert r.fill_best >= 0.6, r.fill
    return r


@pytest.mark.parametrize("sheet", sorted(SHEETS))
def test_the_papers_example_is_drawn_at_1_to_1_and_legible(sheet: str) -> None:
    """The issue's goal: 1:1 on A3, A4 landscape and A4 portrait, no labelled line outside."""
    p = _plate(HASHISH_SHEBL.defaults, SHEETS[sheet])
    r = _legible(p)
    assert r.scale == "1:1"
    assert not p.notes  # nothing to say: every line is on the sheet, the drawing well conditioned
    labels = {e.label for s in p.steps for e in s.elements if e.label}
    assert {"h_ρ", "v_ρ", "θ", "(B)", "[P]"} <= labels


@pytest.mark.parametrize("values", [NU35, NU50], ids=["nu35-phi70", "nu50-phi45"])
def test_the_traces_stay_on_the_sheet(values: dict[str, Any]) -> None:
    """The issue's two configurations whose h_ρ was "wholly outside" at 1:1 on A3: the frame is
    shifted (the right half of the sheet was empty), and the plate no longer says so."""
    p = _plate(values, SHEETS["A3"])
    r = _legible(p)
    scale = parse_scale(r.scale)
    assert scale is not None and scale.model_per_mm <= 1.0  # 1:1 or larger
    assert not any("outside" in n for n in p.notes), p.notes
    kept = {e.label for s in p.steps for e in s.elements if isinstance(e.shape, Segment) and e.label}
    assert {"h_ρ", "v_ρ"} <= kept


@pytest.mark.parametrize("sheet", ["A4-landscape", "A4-portrait"])
@pytest.mark.parametrize("seed", range(25))
def test_random_configurations_on_a4_are_legible(sheet: str, seed: int) -> None:
    """25 sampled configurations of Fig. 5 on A4 (A3: tests/test_legibility.py): no contacts,
    no crossings, no labelled line outside, the room used; 1:1 wherever it fits, else 1:2."""
    values = HASHISH_SHEBL.sample(random.Random(1000 + seed))  # type: ignore[misc]
    r = _legible(_plate(values, SHEETS[sheet]))
    assert r.scale in ("1:1", "1:2")


def test_most_random_configurations_on_a4_are_drawn_at_1_to_1() -> None:
    """The scales of the 25 sampled configurations: 1:1 for all but a few (measured: A4
    landscape 15 of 25, A4 portrait 24 of 25; before issue 13: 0 and 17)."""
    for sheet, least in (("A4-landscape", 15), ("A4-portrait", 24)):
        n = 0
        for seed in range(25):
            values = HASHISH_SHEBL.sample(random.Random(1000 + seed))  # type: ignore[misc]
            n += _plate(values, SHEETS[sheet]).scale.text == "1:1"
        assert n >= least, (sheet, n)


@pytest.mark.parametrize("sheet", sorted(SHEETS))
def test_table_bar_notes_and_drawing_keep_apart_inside_the_frame(sheet: str) -> None:
    """The table, the scale bar and the notes stand inside the frame, clear of the title block
    and of each other; the drawing's lines keep out of the title block and the table."""
    sh = SHEETS[sheet]
    for values in (HASHISH_SHEBL.defaults, NU35, NU50):
        p = _plate(values, sh)
        lay = layout_plate(p)
        inner = sh.frame.inset(1.0)
        tb = title_block_rect(sh)
        (table,) = lay.tables
        rects = [table]
        if p.notes:
            assert lay.notes is not None
            w, _ = notes_size(p.notes)
            assert lay.notes.x + w <= sh.frame.right - 1.0  # wrapped to stay inside the frame
            rects.append(lay.notes)
        for r in rects:
            assert inner.contains(r), (r, inner)
            assert not r.intersects(tb)
        if len(rects) == 2:
            assert not rects[0].intersects(rects[1])
        for s in p.steps:
            for e in s.elements:
                if isinstance(e.shape, Segment):
                    for q in (e.shape.p, e.shape.q):
                        assert inner.x <= q.x <= inner.right and inner.y <= q.y <= inner.bottom
                        assert not _strictly_in(q, tb) and not _strictly_in(q, table)


def _strictly_in(q: Point, r: Rect) -> bool:
    return r.x + 1e-6 < q.x < r.right - 1e-6 and r.y + 1e-6 < q.y < r.bottom - 1e-6


def test_a_note_is_wrapped_inside_the_frame_on_a4() -> None:
    """The ill-conditioning note on A4 landscape (the issue: its text ran across the frame)."""
    p = _plate(NU35, SHEETS["A4-landscape"])
    assert p.notes and any("ill-conditioned" in n for n in " ".join(p.notes).split("\n"))
    lay = layout_plate(p)
    assert lay.notes is not None
    w, h = notes_size(p.notes)
    f = SHEETS["A4-landscape"].frame
    assert lay.notes.x >= f.x and lay.notes.x + w <= f.right and lay.notes.y + h <= f.bottom


def test_the_drawing_is_centred_in_its_room() -> None:
    """A3, the paper's example: the line work stands about as far from either side of the room
    it was fitted into as the footprint's label room allows (within a few mm)."""
    p = _plate(HASHISH_SHEBL.defaults, SHEETS["A3"])
    room = p.room
    pts = [(q.x, q.y) for s in p.steps for e in s.elements if isinstance(e.shape, Point) for q in (e.shape,)]
    xs, ys = [x for x, _ in pts], [y for _, y in pts]
    left, right = min(xs) - room.x, room.right - max(xs)
    top, bottom = min(ys) - room.y, room.bottom - max(ys)
    assert abs(left - right) < 0.2 * room.w, (left, right)
    assert abs(top - bottom) < 12.0, (top, bottom)


def test_step_plates_share_the_full_plates_layout_and_scale(tmp_path: Path) -> None:
    """`--steps` on A4: every step plate has the full plate's scale and view placement."""
    assert (
        main(
            ["build", "hashish-shebl", "--sheet", "A4", "--steps", "--format", "svg", "--out", str(tmp_path)]
        )
        == 0
    )

    def attrs(name: str) -> dict[str, str]:
        head = (tmp_path / name).read_text(encoding="utf-8")[:3000]
        return dict(
            re.findall(r'(data-(?:scale|view-[a-z]+-origin|view-[a-z]+-ground-line-y))="([^"]*)"', head)
        )

    full = attrs("hashish-shebl.svg")
    assert full["data-scale"] == "1:1"
    for k in range(1, 10):
        assert attrs(f"hashish-shebl-step-{k}.svg") == full, k


# --- the layout's parts -----------------------------------------------------------------------


def test_fit_footprint_nests_a_drawing_over_the_title_block() -> None:
    """An L-shaped footprint (wide at the top, narrow below) fits beside a title block it could
    not stand above as a bounding box; a footprint too large fits nowhere."""
    area = Rect(0.0, 0.0, 100.0, 100.0)
    tb = Rect(50.0, 70.0, 60.0, 40.0)  # touches the right edge
    wide_top = [(0.0, 0.0, 90.0, 60.0), (0.0, 60.0, 40.0, 95.0)]
    spot = fit_footprint(wide_top, area, [tb])
    assert spot is not None
    assert spot.ox + 40.0 <= 50.0 + 1e-9 and spot.oy + 95.0 <= 100.0 + 1e-9
    assert fit_footprint([(0.0, 0.0, 90.0, 95.0)], area, [tb]) is None
    assert fit_footprint([(0.0, 0.0, 101.0, 10.0)], area, []) is None


def test_fit_footprint_centres_in_the_room() -> None:
    area = Rect(0.0, 0.0, 100.0, 60.0)
    spot = fit_footprint([(0.0, 0.0, 20.0, 20.0)], area, [])
    assert spot is not None
    assert spot.ox == pytest.approx(40.0, abs=1.0) and spot.oy == pytest.approx(20.0, abs=1.0)
    assert spot.room == Rect(0.0, 0.0, 100.0, 60.0)


def test_footprint_holds_a_piece_of_a_far_labelled_line() -> None:
    """ν = 35°: h_ρ lies about 115 mm left of the points; its piece is part of the footprint."""
    from constructions.hashish_shebl import construction as hs

    steps = hs.solve(hs.Given.from_values(NU35), TRIAL_FRAME)[0]
    _, _, lo_pts, lo_lines = footprint(steps)
    points_left = min(b[0] for b in lo_pts)
    assert min(b[0] for b in lo_lines) < points_left - 100.0


def test_table_corners_avoid_the_title_block() -> None:
    for sh in SHEETS.values():
        tb = title_block_rect(sh)
        corners = block_corners(sh, 88.0, 77.0)
        assert corners
        for x, y in corners:
            r = Rect(x, y, 88.0, 77.0)
            assert sh.frame.inset(AREA_INSET).contains(r) and not r.intersects(tb)


def test_a_forced_scale_that_fits_nowhere_names_one_that_does() -> None:
    from constructions.hashish_shebl import construction as hs
    from drafting.core.errors import UserError

    given = hs.Given.from_values(HASHISH_SHEBL.defaults)

    def run(frame: Any) -> Any:
        return hs.solve(given, frame)

    with pytest.raises(UserError, match=r"does not fit the sheet at 5:1: .*use a scale of 1:1 or smaller"):
        place_free(run, SHEETS["A4-landscape"], 88.0, 61.0, parse_scale("5:1"))


def test_the_table_room_holds_every_table() -> None:
    """The room kept for the table (plates/hashish_shebl.py: TABLE_W × TABLE_H) holds the
    paper's example's table and those of sampled configurations."""
    from constructions.hashish_shebl import construction as hs
    from drafting.sheet.plate import Table
    from plates.hashish_shebl import TABLE_H, TABLE_W, _rows

    for seed in range(-1, 40):
        values = HASHISH_SHEBL.defaults if seed < 0 else HASHISH_SHEBL.sample(random.Random(seed))  # type: ignore[misc]
        result = hs.solve(hs.Given.from_values(values), TRIAL_FRAME)[1]
        w, h, _ = table_size(Table("Results read on the sheet", _rows(values, result), height=2.5))
        assert w <= TABLE_W + 1e-9 and h <= TABLE_H + 1e-9, (seed, w, h)


def test_a_label_with_no_room_near_is_led_in_from_further() -> None:
    """A point inside a hatch of lines 50 mm around: no near candidate is clear, so the label is
    placed clear of the hatch (drafting/sheet/labels.py: FAR_RINGS) with a leader to the point."""
    from drafting.sheet.labels import Obstacles, point_label
    from drafting.sheet.placer import place_labels

    hatch = [[(50.0, y), (150.0, y)] for y in [50.0 + 2.0 * k for k in range(51)]]
    (lab,) = place_labels([point_label("p", "P", 100.0, 101.0)], Obstacles(hatch), Rect(0, 0, 300, 300))
    assert lab.clear and lab.leader is not None
    x0, y0, w, h = lab.bbox
    assert x0 + w < 50.0 or x0 > 150.0 or y0 + h < 50.0 or y0 > 150.0


@pytest.mark.parametrize(
    ("size", "orientation"), [("A4", "landscape"), ("A4", "portrait"), ("A3", "landscape")]
)
def test_the_notes_keep_off_the_centring_marks(size: str, orientation: str) -> None:
    """A plate's notes (the conditioning note of a configuration drawn at 1:2) stand inside the
    frame and off the centring marks' reach into it, on sampled configurations."""
    from drafting.render.scene import centring_keep_out

    sheet = Sheet(size, orientation)
    seen = 0
    for seed in range(1, 9):
        p = _plate(HASHISH_SHEBL.sample(random.Random(seed)), sheet)  # type: ignore[misc]
        if not p.notes:
            continue
        seen += 1
        w, h = notes_size(p.notes)
        r = Rect(*p.notes_at, w, h)
        assert sheet.frame.contains(r), (seed, r)
        assert not any(r.intersects(k) for k in centring_keep_out(sheet)), (seed, r)
    assert seen, "no sampled configuration had a note: the test tests nothing"
