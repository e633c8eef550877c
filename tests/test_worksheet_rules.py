"""Worksheet rules, over every construction of the registry that has a sampler and results to
grade (an analytic solution and declared results; the nets' sampler serves the honesty tests,
their many readings are no worksheet's answers) and a drawing that fits its sheet at 1:1:
worksheets build
at several seeds; their tolerances grade; the task, the drawing and the key come from one
drawing; the student's sheet gives away no step; every table lies on the sheet."""

from __future__ import annotations

import re

import pytest

from constructions.protocol import flat
from constructions.registry import builtin
from drafting.core.errors import UserError
from drafting.render.scene import layout_plate
from drafting.sheet import Sheet, drawing_area, parse_scale
from drafting.tools.steps import LineClass
from plates import worksheet as ws

A3 = Sheet("A3", "landscape")
SAMPLED = sorted(
    n
    for n, c in builtin().items()
    if c.sample is not None and c.solve is not None and c.results and c.fits(c.defaults)
)  # worksheets are drawn at 1:1 or larger: a drawing that needs 1:2 (the net cell's transfer) makes none
SEEDS = (1, 2, 3)


def test_the_registry_has_samplers() -> None:
    assert {"cone-section", "cylinders-intersection", "hashish-shebl", "skew-lines"} <= set(SAMPLED)
    assert len(SAMPLED) >= 20  # the classics and the new chapters


def test_a_drawing_that_needs_a_reduction_gets_one_clear_line() -> None:
    """abdel-messih-transfer draws at 1:2 on A3: no 1:1 worksheet, and the reason in one line."""
    c = builtin()["abdel-messih-transfer"]
    with pytest.raises(UserError, match=r"no variant for student s1 fits a A3 sheet at 1:1"):
        ws.variants([c], [ws.Student("s1")], 11, A3, ws.careful_sigma())


@pytest.fixture(scope="module", params=SAMPLED)
def built(request: pytest.FixtureRequest) -> tuple[str, list[ws.Pages]]:
    name = request.param
    c = builtin()[name]
    students = [ws.Student(f"s{k}") for k in SEEDS]
    pages = ws.variants([c], students, 11, A3, ws.careful_sigma())
    return name, pages


def test_every_sampler_makes_worksheets_and_their_tolerances_grade(built: tuple[str, list[ws.Pages]]) -> None:
    name, pages = built
    c = builtin()[name]
    assert len(pages) == len(SEEDS)
    for p in pages:
        v = p.variant
        an = flat(c.solve(v.values))  # type: ignore[misc]
        assert v.scale in ws.SCALES
        assert len(v.answers) >= ws.MIN_GRADED * (len(v.answers) + len(v.left_out))
        for a in v.answers:
            assert a.unit in ("mm", "deg", "mm²")
            assert a.value == pytest.approx(an[a.quantity], abs=1e-9)
            if a.unit == "deg":
                assert 0 < a.tolerance <= 3.0
            elif a.unit == "mm":
                assert 0 < a.tolerance <= max(0.05 * abs(a.value), 2.0)
            else:
                assert 0 < a.tolerance <= 0.05 * abs(a.value)
            assert a.tolerance == float(f"{a.tolerance:.2g}")  # printed = compared


def test_task_drawing_and_key_agree(built: tuple[str, list[ws.Pages]]) -> None:
    """The task is the drawing's own steps, the quantities it asks for are the key's rows."""
    name, pages = built
    c = builtin()[name]
    for p in pages:
        v = p.variant
        key = ws.key_plate(c, v, 11, A3, None)
        placed = c.place(v.values, A3, parse_scale(v.scale))
        words = ws.task_words(placed.steps, v)
        drawn = [s.text for s in key.steps if s.number > 1]
        assert [re.sub(r"^\d+\. ", "", w) for w in words[1:-1]] == drawn
        assert v.scale in words[0] and key.scale.text == v.scale
        for a in v.answers:
            assert f"{a.label} [{ws.shown_unit(a.unit)}]" in words[-1]
        table = next(t for t in key.tables if t.id == "key")
        col = -1 if table.rows[0][-1] == "code" else 0
        coded = {r[col].replace("\\_", "_"): r for r in table.rows[1:]}
        for a in v.answers:  # every graded quantity on the key, with its tolerance as printed
            row = coded[a.quantity]
            assert a.label in row and any(f"{a.tolerance:g}" in cell for cell in row), row
        for code, _, _ in v.left_out:
            assert "not graded" in coded[code]


def test_the_sheet_gives_away_no_step(built: tuple[str, list[ws.Pages]]) -> None:
    name, pages = built
    c = builtin()[name]
    for p in pages:
        v = p.variant
        sheet = ws.worksheet_plate(c, v, 11, A3, None)
        placed = c.place(v.values, A3, parse_scale(v.scale))
        keys = {sp.key for sp in c.specs}

        def given_point(e: object, keys: set[str] = keys) -> bool:  # a parameter's P′, P″
            label = getattr(e, "label", "") or ""
            return (
                getattr(e, "cls", None) is LineClass.GIVEN
                and label != label.rstrip("′″")
                and label.rstrip("′″") in keys
            )

        later = {e.id for s in placed.steps if s.number > 1 for e in s.elements if not given_point(e)}
        shown = [e for s in sheet.steps for e in s.elements]
        assert shown and not [e.id for e in shown if e.id in later]
        assert not [e for e in shown if e.cls in (LineClass.RESULT, LineClass.CONSTRUCTION, LineClass.RECALL)]


def test_every_table_lies_on_the_sheet(built: tuple[str, list[ws.Pages]]) -> None:
    name, pages = built
    c = builtin()[name]
    area = drawing_area(A3)
    for p in pages[:1]:
        for plate in (
            ws.key_plate(c, p.variant, 11, A3, None),
            ws.worksheet_plate(c, p.variant, 11, A3, None),
        ):
            # the sheet's drawing area, or a free layout's own drawing area (its room: the frame
            # less a narrower inset, plates/generic.py; hashish-shebl's is its drawing's clip)
            rooms = [area] + ([plate.drawing_area] if plate.drawing_area is not None else [])
            for r in layout_plate(plate).tables:
                assert any(room.contains(r, tol=0.01) for room in rooms), (plate.name, r)


def test_the_sheets_tables_keep_off_the_students_drawing(built: tuple[str, list[ws.Pages]]) -> None:
    """The answers and the task never cover where the key draws: the student draws there."""
    name, pages = built
    c = builtin()[name]
    for p in pages:
        sheet = ws.worksheet_plate(c, p.variant, 11, A3, None)
        room = c.place(p.variant.values, A3, parse_scale(p.variant.scale)).extent
        for t, r in zip(sheet.tables, layout_plate(sheet).tables, strict=True):
            assert not r.intersects(room), (name, t.id, r, room)


def test_a_construction_named_twice_is_refused() -> None:
    with pytest.raises(UserError, match="skew-lines is named twice"):
        ws.build_worksheets(["skew-lines", "true-length", "skew-lines"], [ws.Student("1")], 1, A3)


def test_hashish_shebl_tolerances_discriminate() -> None:
    """The trial: at 1:1 the key accepted θ within ±24.5° and c within ±5.3 mm (13 %). Now a
    quantity is graded only within the rule, else it is listed as not graded on the key (θ, read
    with the protractor on a drawing that fits A3 only at 1:1, mostly is)."""
    c = builtin()["hashish-shebl"]
    vs = [ws.make_variant(c, ws.Student(str(k)), 5, A3, ws.careful_sigma()) for k in range(6)]
    for v in vs:
        graded = {a.quantity: a for a in v.answers}
        left = {code for code, _, _ in v.left_out}
        assert set(graded) | left == {r.key for r in c.results} and not set(graded) & left
        if "theta_deg" in graded:
            assert graded["theta_deg"].tolerance <= 3.0
        if "c" in graded:
            assert graded["c"].tolerance <= max(0.05 * graded["c"].value, 2.0)
    key = ws.key_plate(c, vs[0], 5, A3, None)
    rows = next(t for t in key.tables if t.id == "key").rows
    assert [r[-1].replace("\\_", "_") for r in rows if "not graded" in r] == [
        code for code, _, _ in vs[0].left_out
    ]


def test_a_variant_is_enlarged_until_it_grades() -> None:
    """A variant stays at 1:1 only when every quantity grades there or 2:1 does not fit the sheet;
    some Hashish & Shebl variants are enlarged."""
    c = builtin()["hashish-shebl"]
    vs = [ws.make_variant(c, ws.Student(str(k)), 1, A3, ws.careful_sigma()) for k in range(1, 7)]
    for v in vs:
        if v.scale == "1:1":
            assert not v.left_out or not c.fits(v.values, "2:1", A3)
    assert {v.scale for v in vs} - {"1:1"}
