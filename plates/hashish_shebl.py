"""Plate ``hashish-shebl``: Fig. 5 of Hashish & Shebl (1989), the nine-step graphical solution.

The construction (``constructions/hashish_shebl/construction.py``) is drafted on a frame that
:func:`drafting.layout.place_monge` fits to the sheet; beside it stand the table of results read
on the sheet (with the analytic values and the paper's, for comparison, as in the paper's §3.3),
the scale bar and the title block.
"""

from __future__ import annotations

from typing import Any

from constructions.hashish_shebl import construction as hs
from drafting.layout import TRIAL_FRAME, best_arrangement, monge_views, step_markers
from drafting.monge import MongeFrame
from drafting.plate import Plate, Table
from drafting.sheet import (
    Scale,
    ScaleBar,
    Sheet,
    TitleBlock,
    default_scale_bar,
    round_length,
)
from drafting.steps import Step

SOURCE = "Hashish & Shebl (1989), Alexandria Eng. J., §3.2, Fig. 5"
#: the step whose reading fills each row of the results table (header, c, x₁, y₁, P₁ ×3, θ, data)
ROW_STEPS = (0, 8, 8, 8, 7, 7, 7, 9, 0, 0, 0)

#: the element whose label each circled step number stands near
MARKER_AT = {1: "O″", 2: "D″", 3: "P″", 4: "ε", 5: "[P₁]", 6: "v_ρ", 7: "P₁″", 8: "(B)", 9: "x"}


def build(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """The full plate for parameters ``values`` (keys of ``monge solve hashish-shebl``).

    The drawing and the results table are arranged (:func:`drafting.layout.best_arrangement`)
    so that the drawing comes out at the largest ISO 5455 scale the sheet allows."""
    from drafting.render.scene import table_size

    given = hs.Given.from_values(values)

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return hs.solve(given, frame)

    trial_steps, trial_result = hs.solve(given, TRIAL_FRAME)  # sizes the table, fits the drawing
    rows = _rows(values, trial_result)
    probe = Table("Results read on the sheet", rows, height=2.5)
    tw, th, _ = table_size(probe)
    arr, placed = best_arrangement(run, sheet, tw + 4.0, th, scale, fit_points=True, trial=trial_steps)
    graphical: dict[str, Any] = placed.result  # type: ignore[assignment]
    frame = placed.frame
    table_at = arr.table_at
    table = Table(
        "Results read on the sheet",
        _rows(values, graphical),
        at=table_at,
        height=2.5,
        id="results",
        row_steps=ROW_STEPS,
    )
    bar = default_scale_bar(sheet, placed.scale)
    if arr.bar is not None:
        x, y, room = arr.bar
        bar = ScaleBar(round_length(placed.scale, min(100.0, room)), x, y, bar.unit)
    steps = placed.steps
    notes = _clip_notes(placed.outside) + _conditioning_note(values, placed.frame)
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=placed.scale,
        steps=steps,
        views=monge_views(frame),
        tables=(table,),
        notes=notes,
        notes_at=(table_at[0], table_at[1] + 8.0 + 5.6 * (len(table.rows) + 1)) if notes else None,
        scale_bar=bar,
        step_numbers=step_markers(steps, MARKER_AT, arr.draw),
        name="hashish-shebl",
        room=arr.draw,
    )


def _rows(values: dict[str, Any], gr: dict[str, Any]) -> tuple[tuple[str, ...], ...]:
    """The results table: graphical, analytic and, for the paper's own example only, the
    paper's graphical values (§3.3); then the given data."""
    from constructions.hashish_shebl import solver

    an = solver.solve(values)
    paper = an.get("paper") or {}
    pg = paper.get("graphical") if paper else None

    def f(v: float, n: int = 3) -> str:
        return f"{v:.{n}f}".replace("-", "−")

    def row(name: str, g: str, a: str, p: str) -> tuple[str, ...]:
        return (name, g, a, p) if pg else (name, g, a)

    rows: list[tuple[str, ...]] = [row("", "graphical", "analytic", "paper (gr.)")]
    for key, name in (("c", "c"), ("x1", "x₁"), ("y1", "y₁")):
        rows.append(row(name, f(gr[key]), f(an[key]), f(pg[key], 2) if pg else ""))
    for i, axis in enumerate("XYZ"):
        rows.append(row(f"{axis}_P₁", f(gr["P1"][i]), f(an["P1"][i]), f(pg["P1"][i], 2) if pg else ""))
    rows.append(
        row(
            "θ",
            f(gr["theta_deg"], 2) + "°",
            f(an["theta_deg"], 2) + "°",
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
        f"{names}: wholly outside the drawing at this",
        "scale (its intersections are found on the",
        "whole line); lines are cut at the edge.",
    )


#: noisy drawings behind the plate's conditioning note: a screen (the CLI's check uses 200)
NOTE_SAMPLES = 30


def _conditioning_note(values: dict[str, Any], frame: MongeFrame) -> tuple[str, ...]:
    """The ill-conditioning warning (:func:`constructions.checking.conditioning`) as a note,
    wrapped to the results table's width."""
    from constructions import checking
    from constructions.hashish_shebl import HASHISH_SHEBL
    from drafting.lettering import wrap

    line = checking.conditioning(checking.study(HASHISH_SHEBL, values), samples=NOTE_SAMPLES, frame=frame)
    if not line:
        return ()
    return tuple(wrap([line.removeprefix("warning: ")], 100.0, 3.5))
