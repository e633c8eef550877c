"""The pages of a worksheet set (see :mod:`plates.worksheet`): the student's sheet — the given
data of step 1, the data box, the answer boxes with codes and units, the task in the drawing's
own words — and the key, the solved plate with the tolerances in its results table; and where
their tables go, off the drawing and on the sheet."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from drafting.core.record import replace

if TYPE_CHECKING:
    from constructions.protocol import Construction
    from plates.worksheet import Variant


def fmt_value(v: float, unit: str, d: int = 2) -> str:
    return (f"{v:.{d}f}°" if unit == "deg" else f"{v:.{d}f}").replace("-", "−")


def shown_unit(unit: str) -> str:
    """A unit as the sheet prints it (``°`` for degrees)."""
    return "°" if unit == "deg" else unit


def _given_rows(c: Construction, values: Mapping[str, Any]) -> tuple[tuple[str, ...], ...]:
    def g(v: Any) -> str:
        if isinstance(v, (list, tuple)):
            return ", ".join(g(x) for x in v)
        return f"{v:g}".replace("-", "−") if isinstance(v, float) else str(v)

    def unit(s: Any) -> str:  # model lengths are mm on a worksheet; counts have no unit
        if s.unit:
            return shown_unit(s.unit)
        return "mm" if s.kind in ("vector", "float", "floats") else "–"

    # the parameters the variant gives: a sampler leaves out those its choices make idle (a
    # development's α by its traces: not the points Q, R, U of plane=points)
    return (
        ("given", "value", "unit"),
        *((s.key, g(values[s.key]), unit(s)) for s in c.specs if s.key in values),
    )


def _title(c: Construction, v: Variant, seed: int, title: str | None, key: bool) -> Any:
    from drafting.sheet import TitleBlock

    what = "Answer key" if key else "Worksheet"
    return TitleBlock(
        title=title or f"{what}: {c.title or c.description}",
        construction=c.name,
        source=f"variant {v.code}, seed {seed}",
        drawing_number=v.code,
        author=v.student.who,
        institution="",
    )


def given_elements(steps: Sequence[Any], keys: Sequence[str] = ()) -> list[Any]:
    """What the student's sheet shows of a drawing: step 1's given data, ground line and axes,
    and a given point of a later step only in plan or elevation (its label a parameter's name
    with primes: Hashish & Shebl's P′, P″) — nothing a step constructs, no auxiliary view (S₁)."""
    from drafting.tools.steps import LineClass

    def placed_given(e: Any) -> bool:
        label = (e.label or "").rstrip("′″")
        return e.cls is LineClass.GIVEN and type(e.shape).__name__ == "Point" and label in keys

    keep = []
    for s in steps:
        for e in s.elements:
            if (s.number == 1 and e.cls in (LineClass.GIVEN, LineClass.REFERENCE, LineClass.AXIS)) or (
                placed_given(e) and e.label != (e.label or "").rstrip("′″")
            ):
                keep.append(e)
    return keep


def worksheet_plate(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Any:
    """The student's sheet at the variant's scale: the given data placed in the views
    (:func:`given_elements`), a data box, the task in words and the answer boxes (code, quantity,
    unit)."""
    from drafting.sheet import default_scale_bar, parse_scale
    from drafting.sheet.layout import monge_views, tall_drawing_area
    from drafting.sheet.plate import Plate, Table
    from drafting.tools.steps import Step

    placed = c.place(v.values, sheet, parse_scale(v.scale))
    keys = [sp.key for sp in c.specs]
    given = Step(1, "Given data", tuple(replace(e, step=1) for e in given_elements(placed.steps, keys)))
    tall = c.layout.tall and not c.layout.free  # the free layout (HS) draws in that column
    at = tall_drawing_area(sheet, c.layout.table_w)[1] if tall else "auto"
    data = Table("Given", _given_rows(c, v.values), at=at, height=2.5, id="given")  # type: ignore[arg-type]
    answers = Table(
        "Your answers (read on the sheet)",
        (
            ("code", "quantity", "unit", "answer"),
            *((literal(a.quantity), a.label, shown_unit(a.unit), " " * 20) for a in v.answers),
        ),
        at="auto",
        height=2.5,
        id="answers",
    )
    plate = Plate(
        sheet=sheet,
        title_block=_title(c, v, seed, title, key=False),
        scale=placed.scale,
        steps=(given,),
        views=monge_views(placed.frame),
        tables=(data,),
        scale_bar=default_scale_bar(sheet, placed.scale),
        name=f"{c.name}-worksheet",
    )
    room = placed.extent.inset(-4.0)  # where the student draws: the key's line work
    if not tall:  # the tables in a column right of the drawing, if there is one
        from drafting.render.scene import table_size
        from drafting.sheet import drawing_area

        area, x = drawing_area(sheet), room.right + 4.0
        fits = x + table_size(data)[0] <= area.right
        spot = (x, area.y) if fits else beside_tables(replace(plate, tables=()), data, room)
        plate = replace(plate, tables=(replace(data, at=spot),))
    plate = replace(plate, tables=(*plate.tables, replace(answers, at=beside_tables(plate, answers, room))))
    return replace(plate, tables=(*plate.tables, task_table(plate, task_words(placed.steps, v), room)))


def task_table(plate: Any, words: Sequence[str], room: Any) -> Any:
    """The task, wrapped to the widest free strip beside the drawing's ``room`` (right of it
    first, then left), below the tables already in that strip; else 90 mm wide, placed like
    the other tables."""
    from drafting.render.scene import layout_plate, table_size
    from drafting.sheet import Rect, drawing_area
    from drafting.sheet.freetext import wrap
    from drafting.sheet.plate import Table

    def make(width: float) -> Any:
        lines = wrap(list(words), width - 6.0, 2.5, indent="   ")
        return Table("Task", tuple((ln,) for ln in lines), at="auto", height=2.5, header=False, id="task")

    area = drawing_area(plate.sheet)
    placement = layout_plate(plate, labels=False)  # room for a table: the labels go round it
    keep = (*placement.keep_out, *placement.tables, room)
    g = 4.0
    for x0, x1 in ((max(room.right + g, area.x), area.right), (area.x, min(room.x - g, area.right))):
        inside = [r for r in placement.tables if r.x >= x0 - 1e-9 and r.right <= x1 + 1e-9]
        if inside:
            x0 = min(r.x for r in inside)
        width = min(170.0, x1 - x0)
        if width < 60.0:
            continue
        t = make(width)
        w, h, _ = table_size(t)
        for y in sorted({area.y, *(r.bottom + g for r in inside)}):
            r = Rect(x0, y, w, h)
            if area.contains(r) and not any(r.intersects(k) for k in keep):
                return replace(t, at=(x0, y))
        for r in sorted(inside, key=lambda r: -r.right):  # beside a tall table, in what is left
            if x1 - (r.right + g) >= 60.0:
                t = make(x1 - (r.right + g))
                w, h, _ = table_size(t)
                q = Rect(r.right + g, r.y, w, h)
                if area.contains(q) and not any(q.intersects(k) for k in keep):
                    return replace(t, at=(q.x, q.y))
    t = make(90.0)
    return replace(t, at=beside_tables(plate, t, room))


def task_words(steps: Sequence[Any], v: Variant) -> list[str]:
    """The task: the drawing's own steps after the given one, in its words, then what to read."""
    words = [f"Drawn at {v.scale}: construct, step by step:"]
    words += [f"{s.number - 1}. {s.text}" for s in steps if s.number > 1]
    reads = ", ".join(f"{a.label} [{shown_unit(a.unit)}]" for a in v.answers)
    words.append(f"Read {reads} on the sheet (lengths in model mm: the scale bar's).")
    return words


def key_plate(c: Construction, v: Variant, seed: int, sheet: Any, title: str | None) -> Any:
    """The solved plate at the variant's scale with the answer table: code, analytic value and
    tolerance at the precision grading compares, and the quantities left out."""
    from drafting.sheet import parse_scale
    from drafting.sheet.plate import Table
    from plates.catalogue import PLATES, generic_def
    from plates.grading import decimals
    from plates.options import drawn

    pdef = next(
        (p for p in PLATES.values() if p.construction is c and p.sheet and p.series), None
    ) or generic_def(c)
    scale = parse_scale(v.scale)
    build = pdef.load()
    plate = drawn(pdef, lambda: build(v.values, sheet, scale, _title(c, v, seed, title, key=True)))
    merged = _key_in_results(plate, v)
    if merged is not None:
        plate = merged
    else:  # no results table names every quantity: the key as a table of its own
        rows: list[tuple[str, ...]] = [("code", "quantity", "value", "±", "unit")]
        for a in v.answers:
            d = decimals(a.tolerance)
            value, tol = fmt_value(a.value, a.unit, d), fmt_value(a.tolerance, a.unit, d)
            rows.append((literal(a.quantity), a.label, value, tol, shown_unit(a.unit)))
        for code, label, tol in v.left_out:
            rows.append((literal(code), label, "not graded", tol, ""))
        table = Table(KEY_TITLE, tuple(rows), at="auto", height=2.5, id="key")
        plate = replace(plate, tables=(*plate.tables, replace(table, at=beside_tables(plate, table))))
    if v.left_out:
        note = Table(
            "Not graded",
            (("± the 95 % pencil spread at the largest scale that fits: too loose to grade",),),
            at="auto",
            height=2.5,
            header=False,
            id="key-note",
        )
        plate = replace(plate, tables=(*plate.tables, replace(note, at=beside_tables(plate, note))))
    return replace(plate, name=f"{c.name}-key")


def literal(code: str) -> str:
    """A quantity's code as the lettering prints it verbatim (``theta_deg``, not θ subscript
    deg): ``_`` escaped."""
    return code.replace("_", "\\_")


KEY_TITLE = "Answer key (± what a careful draughtsman meets)"


def _key_in_results(plate: Any, v: Variant) -> Any:
    """``plate`` with its results table turned into the key: a ± column (the tolerance, or "not
    graded") and the code, on the row of each quantity; ``None`` when the table does not name
    every quantity by its label."""
    from drafting.render.scene import table_size
    from drafting.sheet import drawing_area
    from plates.grading import decimals

    at = next((i for i, t in enumerate(plate.tables) if t.id == "results"), None)
    if at is None:
        return None
    t = plate.tables[at]
    by_label = {a.label: a for a in v.answers}
    left = {label: (code, tol) for code, label, tol in v.left_out}
    labels = [r[0] for r in t.rows[1:]]
    if not all(lab in labels for lab in [*by_label, *left]):
        return None
    rows = [(*t.rows[0], "±", "code")]
    for r in t.rows[1:]:
        if r[0] in by_label:
            a = by_label[r[0]]
            rows.append((*r, fmt_value(a.tolerance, a.unit, decimals(a.tolerance)), literal(a.quantity)))
        elif r[0] in left:
            rows.append((*r, "not graded", literal(left[r[0]][0])))
        else:
            rows.append((*r, "", ""))
    key = replace(t, title=KEY_TITLE, rows=tuple(rows), id="key", row_steps=())
    if isinstance(key.at, tuple):  # keep it on the sheet: widened to the left where need be
        right = drawing_area(plate.sheet).right
        w = table_size(key)[0]
        key = replace(key, at=(min(key.at[0], right - w), key.at[1]))
    return replace(plate, tables=(*plate.tables[:at], key, *plate.tables[at + 1 :]))


def beside_tables(plate: Any, table: Any, avoid: Any = None) -> tuple[float, float] | str:
    """Where ``table`` goes on ``plate``: below or beside one of its tables, or in a corner of the
    drawing area, wholly inside the area, on no table, title block or scale bar, and on the least
    line work; ``"auto"`` when no such place is free."""
    from drafting.render.scene import layout_plate, table_size
    from drafting.sheet import drawing_area
    from drafting.sheet.labels import Obstacles, shape_coords

    placement = layout_plate(plate, labels=False)  # room for a table: the labels go round it
    area = drawing_area(plate.sheet)  # the whole sheet's, not the construction's fitted part
    w, h, _ = table_size(table)
    g = 4.0
    cands = []
    for r in placement.tables:
        cands += [(r.right - w, r.bottom + g), (r.x, r.bottom + g), (r.x - g - w, r.y), (r.x, r.y - g - h)]
    cands += [
        (area.right - w, area.y),
        (area.x, area.y),
        (area.x, area.bottom - h),
        (area.right - w, area.bottom - h),
    ]
    from drafting.sheet import Rect

    rects = [Rect(x, y, w, h) for x, y in cands]
    keep = (*placement.keep_out, *placement.tables)
    ok = [r for r in rects if area.contains(r) and not any(r.intersects(k) for k in keep)]
    if avoid is not None:  # the room the construction is drawn in, when another place is free
        ok = [r for r in ok if not r.intersects(avoid)] or ok
    if not ok:
        return "auto"
    lines = [pts for st in plate.steps for e in st.elements for pts in shape_coords(e.shape, plate.area)]
    hits = Obstacles(lines, ()).hits([(r.x - 1, r.y - 1, r.right + 1, r.bottom + 1) for r in ok])
    best = ok[min(range(len(ok)), key=lambda i: (hits[i], i))]
    return (best.x, best.y)
