"""Plate ``hashish-shebl``: Fig. 5 of Hashish & Shebl (1989), the nine-step graphical solution.

The construction (``constructions/hashish_shebl/construction.py``) is drafted on a frame that
:func:`drafting.sheet.layout.place_monge` fits to the sheet; beside it stand the table of results read
on the sheet (for the paper's own example beside the values the paper prints, as in its §3.3),
the scale bar and the title block.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from constructions.hashish_shebl import HASHISH_SHEBL
from constructions.hashish_shebl import construction as hs
from drafting.dg.monge import MongeFrame
from drafting.sheet import (
    AREA_INSET,
    Rect,
    Scale,
    ScaleBar,
    Sheet,
    TitleBlock,
    round_length,
    scale_bar_extent,
)
from drafting.sheet.free_layout import BAR_UNDER, FreePlacement, place_free
from drafting.sheet.layout import TRIAL_FRAME, monge_views
from drafting.sheet.markers import step_markers
from drafting.sheet.plate import Plate, Table
from drafting.tools.steps import Step

SOURCE = "Hashish & Shebl (1989), Alexandria Eng. J., §3.2, Fig. 5"
#: the step whose reading fills each row of the results table (header, c, x₁, y₁, P₁ ×3, θ, data)
ROW_STEPS = (0, 8, 8, 8, 7, 7, 7, 9, 0, 0, 0)

#: the element whose label each circled step number stands near
MARKER_AT = {1: "O″", 2: "D″", 3: "P″", 4: "ε", 5: "[P₁]", 6: "v_ρ", 7: "P₁″", 8: "(B)", 9: "x"}


def build(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """The full plate for parameters ``values`` (keys of ``monge solve hashish-shebl``).

    The drawing is fitted into the frame less the title block and the results table
    (:func:`drafting.sheet.free_layout.place_free`): at the largest ISO 5455 scale at which its points,
    circles and a piece of every labelled line fit, centred in the room it has; the table, the
    scale bar and the notes stand together in a corner of the frame."""
    from drafting.render.scene import table_size

    given = hs.Given.from_values(values)

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return hs.solve(given, frame)

    trial_steps = hs.solve(given, TRIAL_FRAME)[0]  # fits the drawing
    fp = place_free(run, sheet, TABLE_W, TABLE_H, scale, trial=trial_steps)
    placed = fp.placed
    graphical: dict[str, Any] = placed.result  # type: ignore[assignment]
    frame = placed.frame
    rows = _rows(values, graphical)
    tw = table_size(Table("Results read on the sheet", rows, height=2.5))[0]
    table_at = (fp.table_at[0] + TABLE_W - tw, fp.table_at[1])  # at the right of its room
    table = Table(
        "Results read on the sheet",
        rows,
        at=table_at,
        height=2.5,
        id="results",
        row_steps=ROW_STEPS,
    )
    x, y, room = fp.bar
    bar = ScaleBar(round_length(placed.scale, min(100.0, room)), x, y)
    steps = placed.steps
    width = max(tw, TABLE_W)
    notes = _wrapped(_clip_notes(placed.outside), width) + _conditioning_note(values, frame, width)
    area = sheet.frame.inset(AREA_INSET)
    keep = (*fp.keep_out, scale_bar_extent(bar, placed.scale))
    notes_at = _notes_at(notes, steps, sheet, fp, keep) if notes else None
    markers = step_markers(steps, MARKER_AT, area)
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=placed.scale,
        steps=steps,
        views=monge_views(frame),
        tables=(table,),
        notes=notes,
        notes_at=notes_at,
        scale_bar=bar,
        step_numbers=markers,
        name="hashish-shebl",
        drawing_area=fp.clip,
        room=fp.room,
    )


def layout_probe(
    run: Callable[[MongeFrame], tuple[tuple[Step, ...], object]], trial: tuple[Step, ...]
) -> Callable[[Sheet, Scale | None], tuple[Scale, tuple[str, ...]]]:
    """For ``--sheet auto`` (:data:`plates.build.Probe`): the plate's layout on a sheet, as
    :func:`build` lays it out (:func:`drafting.sheet.free_layout.place_free`, from the one trial drawing),
    without the notes and step numbers; its scale and the labelled lines it leaves outside."""

    def probe(sheet: Sheet, scale: Scale | None) -> tuple[Scale, tuple[str, ...]]:
        placed = place_free(run, sheet, TABLE_W, TABLE_H, scale, trial=trial).placed
        return placed.scale, tuple(dict.fromkeys(placed.outside))

    return probe


#: The room (mm) kept for the results table, at a corner of the frame: the paper's example's
#: table (the widest: it has the paper's column) lettered at 2.5 mm. The drawing's frame depends
#: on the values, the sheet and the scale only, so that ``monge protocol`` and ``monge check``
#: (:meth:`constructions.protocol.Construction.place`) draft on the plate's frame: the
#: construction's :class:`~constructions.protocol.Layout` holds the numbers, for both.
TABLE_W, TABLE_H = HASHISH_SHEBL.layout.table_w, HASHISH_SHEBL.layout.table_h
#: mm between the scale bar's strip and the notes under it
NOTE_GAP = 3.0


def _notes_at(
    notes: tuple[str, ...], steps: tuple[Step, ...], sheet: Sheet, fp: FreePlacement, keep: tuple[Rect, ...]
) -> tuple[float, float]:
    """Where the notes go: under the table and scale bar, else in another corner of the frame,
    the first place clear of the line work (else the one crossing the fewest strokes), never on
    the centring marks' reach into the frame."""
    from drafting.render.scene import centring_keep_out, notes_size
    from drafting.sheet.labels import Obstacles

    marks = centring_keep_out(sheet)
    keep = (*keep, *marks)
    w, h = notes_size(notes)
    f = sheet.frame.inset(AREA_INSET)
    tb = fp.keep_out[0]
    x = fp.table_at[0] + TABLE_W - w if fp.table_at[0] + TABLE_W / 2 > f.x + f.w / 2 else fp.table_at[0]
    under = fp.table_at[1] + TABLE_H + BAR_UNDER + NOTE_GAP
    above = fp.table_at[1] - NOTE_GAP - h
    # under the table, else moved left past a centring mark's reach, else the other places
    reach = max((k.right - k.x for k in marks), default=0.0)
    cands = [
        (x, under),
        (x - reach - 0.5, under),
        (x, above),
        (f.right - w, f.y),
        (f.x, f.y),
        (f.x, f.bottom - h),
        (f.right - w, tb.y - h),
    ]
    rects = [Rect(cx, cy, w, h) for cx, cy in cands]
    ok = [r for r in rects if f.contains(r) and not any(r.intersects(k) for k in keep)]
    if not ok:
        return cands[0]
    obstacles = Obstacles.from_elements((e for s in steps for e in s.elements), fp.clip)
    hits = obstacles.hits([(r.x - 1, r.y - 1, r.right + 1, r.bottom + 1) for r in ok])
    best = min(range(len(ok)), key=lambda i: (hits[i], i))
    return ok[best].x, ok[best].y


def _wrapped(lines: tuple[str, ...], width: float) -> tuple[str, ...]:
    from drafting.sheet.freetext import wrap

    return tuple(wrap([" ".join(lines)], width, 3.5)) if lines else ()


def _rows(values: dict[str, Any], gr: dict[str, Any]) -> tuple[tuple[str, ...], ...]:
    """The results table: the values read on the sheet and, for the paper's own example only,
    the values the paper prints (§3.3, analytical and graphical); then the given data.

    The plate is what was drawn and read: it shows no analytic solution of its own
    (``monge check hashish-shebl`` sets the readings beside it)."""
    from constructions.hashish_shebl.paper import PAPER, is_example

    pa, pg = (PAPER["analytical"], PAPER["graphical"]) if is_example(values) else ({}, {})

    def f(v: float, n: int = 3) -> str:
        return f"{v:.{n}f}".replace("-", "−")

    def row(name: str, g: str, a: str, p: str) -> tuple[str, ...]:
        return (name, g, a, p) if pg else (name, g)

    rows: list[tuple[str, ...]] = [row("", "graphical", "paper an.", "paper gr.")]
    for key, name in (("c", "c"), ("x1", "x₁"), ("y1", "y₁")):
        rows.append(row(name, f(gr[key]), f(pa[key]) if pa else "", f(pg[key], 2) if pg else ""))
    for i, axis in enumerate("XYZ"):
        rows.append(
            row(f"{axis}_P₁", f(gr["P1"][i]), f(pa["P1"][i]) if pa else "", f(pg["P1"][i], 2) if pg else "")
        )
    rows.append(
        row(
            "θ",
            f(gr["theta_deg"], 2) + "°",
            f(pa["theta_deg"], 2) + "°" if pa else "",
            f(pg["theta_deg"], 2) + "°" if pg else "",
        )
    )

    def g(v: float) -> str:
        return f"{v:g}".replace("-", "−")

    rows.append(row("ν, φ", f"{g(values['nu'])}°, {g(values['phi'])}°", "", ""))
    rows.append(row("P", ", ".join(g(v) for v in values["P"]), "", ""))
    rows.append(row("Z₀; x, y", f"{g(values['Z0'])}; " + ", ".join(g(v) for v in values["xy"]), "", ""))
    return tuple(rows)


def _clip_notes(outside: tuple[str, ...]) -> tuple[str, ...]:
    """Say so when a labelled line of the construction runs wholly outside the drawing."""
    if not outside:
        return ()
    names = ", ".join(dict.fromkeys(outside))
    return (
        f"{names}: wholly outside the drawing at this scale (its intersections are found on the "
        "whole line); lines are cut at the edge.",
    )


#: noisy drawings behind the plate's conditioning note: a screen (the CLI's check uses 200)
NOTE_SAMPLES = 30


def _conditioning_note(values: dict[str, Any], frame: MongeFrame, width: float) -> tuple[str, ...]:
    """The ill-conditioning warning (:func:`constructions.checking.conditioning`) as a note,
    wrapped to ``width`` (the results table's)."""
    from constructions import checking
    from drafting.sheet.freetext import wrap

    line = checking.conditioning(
        checking.study(HASHISH_SHEBL, values, with_analytic=False), samples=NOTE_SAMPLES, frame=frame
    )
    if not line:
        return ()
    return tuple(wrap([_typeset(line.removeprefix("warning: "))], width, 3.5))


def _typeset(text: str) -> str:
    """A note as lettered: a true minus before a number (not a hyphen), and no line break inside
    ``σ = 0.1 mm``, ``± 21°`` or ``95 %`` (no-break spaces, which :func:`drafting.sheet.freetext.wrap`
    keeps)."""
    text = re.sub(r"(?<![\w.])-(?=\d)", "−", text)
    text = re.sub(r"(\d) (mm|%)", "\\1\u00a0\\2", text)
    return re.sub(r"(σ|=|±) (?=\S)", "\\1\u00a0", text)
