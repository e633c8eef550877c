"""The generic plate of a construction: its drawing fitted to the sheet beside a results table
(the values read on the sheet), the given data, the scale bar,
the title block and a circled number per step.

Every construction that has no plate of its own is built this way: the classic problems, and a
construction a user defines in a file (``monge build ./mine.py``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.protocol import Construction, flat
from drafting.sheet import Scale, Sheet, TitleBlock, default_scale_bar
from drafting.sheet.layout import monge_views, tall_drawing_area
from drafting.sheet.markers import step_markers
from drafting.sheet.plate import Plate, Table
from drafting.tools.steps import Step


def _num(v: float, n: int = 3) -> str:
    """``v`` to ``n`` decimals with a true minus; a value that rounds to zero has no sign."""
    text = f"{v:.{n}f}"
    if float(text) == 0:
        text = text.lstrip("-")
    return text.replace("-", "−")


#: a parameter named after a Greek letter is shown as the letter (``theta`` → θ)
_GREEK_NAMES = (
    "alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi omicron pi rho sigmaf "
    "sigma tau upsilon phi chi psi omega"
)
GREEK = {name: chr(0x3B1 + i) for i, name in enumerate(_GREEK_NAMES.split())}  # α … ω in order


def _symbol(key: str) -> str:
    """How the table names a parameter: its Greek letter, if it is named after one, else its key."""
    return GREEK.get(key, key.replace("_", " "))  # "_" would letter a subscript


def _given(v: Any) -> str:
    if isinstance(v, (list, tuple)):
        return ", ".join(_given(x) for x in v)
    if isinstance(v, float):
        return f"{v + 0.0:g}".replace("-", "−")  # + 0.0: −0.0 shows as 0
    return str(v)


def result_rows(
    c: Construction, values: Mapping[str, Any], graphical: Mapping[str, Any]
) -> tuple[tuple[str, ...], ...]:
    """The results table's rows: a header, one row per result read on the sheet, then the given
    data. The plate shows what was drawn and read, never the analytic solution (``monge check``
    sets the two side by side): building a plate does not import the analytic module."""
    gr = flat(graphical)
    keys = [r for r in c.results if r.key in gr] if c.results else []
    rows: list[tuple[str, ...]] = [("", "graphical")]
    for r in keys:
        unit = "°" if r.unit == "deg" else ""
        rows.append((r.label or r.key, _num(gr[r.key]) + unit))
    for k, v in graphical.items():  # results in words (a line's quadrants): read, not measured
        if isinstance(v, (list, tuple)) and v and all(isinstance(x, str) for x in v):
            rows.append((k, ", ".join(v)))
    for s in c.specs:
        if s.key not in values:  # idle for these values (a sampler leaves it out): not given
            continue
        text = _given(values[s.key])  # a long list (36 ray angles) cut short: the table stays narrow
        rows.append((_symbol(s.key), text if len(text) <= 40 else text[:39].rstrip(", ") + " …"))
    return tuple(rows)


def _reading_steps(steps: tuple[Step, ...], keys: list[str], n_rest: int) -> tuple[int, ...]:
    """Per row, the step whose reading fills it: a result ``P.X`` is read as ``X_P`` (or ``P``);
    a result derived from readings (an area) fills in with the last reading of the steps."""
    taken = {r.name: s.number for s in steps for r in s.readings}
    last = max(taken.values(), default=0)

    def step_of(key: str) -> int:
        name, _, axis = key.partition(".")
        return taken.get(f"{axis}_{name}") or taken.get(key) or taken.get(name) or last

    return (0, *(step_of(k) for k in keys), *([0] * n_rest))


def _anchors(steps: tuple[Step, ...]) -> dict[int, str]:
    """Each step's circled number stands near the first element it labelled."""
    out: dict[int, str] = {}
    for s in steps:
        for e in s.elements:
            if e.label:
                out[s.number] = e.label
                break
    return out


def build(
    c: Construction, values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock
) -> Plate:
    """The generic plate of ``c`` for parameter ``values``."""
    placed = c.place(values, sheet, scale)
    room = c.drawing_room(sheet)
    graphical: Mapping[str, Any] = placed.result  # type: ignore[assignment]
    from constructions.user_code import refuse_non_finite

    refuse_non_finite(c.name, graphical)  # a plate never shows nan or inf
    rows = result_rows(c, values, graphical)
    keys = [r.key for r in c.results if r.key in flat(graphical)]
    row_steps = _reading_steps(placed.steps, keys, len(rows) - 1 - len(keys))
    at: tuple[float, float] | str = tall_drawing_area(sheet, c.layout.table_w)[1] if c.layout.tall else "auto"
    table = Table(
        "Results read on the sheet",
        rows,
        at=at,  # type: ignore[arg-type]
        height=2.5,
        id="results",
        row_steps=row_steps if len(row_steps) == len(rows) else (),
    )
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=placed.scale,
        steps=placed.steps,
        views=monge_views(placed.frame),
        tables=(table,),
        scale_bar=default_scale_bar(sheet, placed.scale),
        step_numbers=step_markers(placed.steps, _anchors(placed.steps), room),
        name=c.name,
        room=room,
        # a free layout's drawing may reach down beside the title block: its area is its room
        drawing_area=room if c.layout.free else None,
    )
