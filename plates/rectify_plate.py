"""The plate of ``monge rectify abdel-messih --points``: the map net at the map scale (the plate
``abdel-messih-map-net``), each image point carried over through its net cell by the construction
``abdel-messih-transfer`` (:mod:`constructions.abdel_messih.transfer_point`: drafted from the given
data on a scratch sheet, read with the scale; its protocol verifies like every construction's) and
marked with its id, and a table of the net method's RMS and worst errors against the exact
solution."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from drafting.core.errors import UserError
from drafting.core.geometry import Point
from drafting.core.record import replace
from drafting.sheet import Sheet
from drafting.sheet.plate import Plate, Table
from drafting.sheet.title_block import TitleBlock
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass
#: more points than this are listed in rectified.csv only: their ids would crowd the plate
MAX_LABELLED = 60
#: more points than this are drafted up to this many (2.3 ms each); the rest are marked where the
#: vectorised transfer puts them, and a note says so
MAX_DRAFTED = 2000


def drafted_points(
    values: Mapping[str, Any], points: Sequence[tuple[str, float, float]], corrected: bool = True
) -> list[tuple[float, float]]:
    """(x_m, y_m) of each point by the construction ``abdel-messih-transfer``, drafted exactly."""
    from constructions.abdel_messih.construction import SCRATCH
    from constructions.abdel_messih.transfer_point import draft
    from drafting.tools.instruments import READINGS
    from plates.rectify_nets import image_rays

    base = {k: values[k] for k in ("c", "h", "nu", "n", "radii", "distortion", "exaggerate")}
    base["image_rays"] = tuple(image_rays(values))
    base["corrected"] = corrected
    out = []
    for _pid, x, y in points:
        res = draft({**base, "point": (x, y)}, SCRATCH, READINGS)[1]
        out.append((float(res["x_m"]), float(res["y_m"])))  # type: ignore[arg-type]
    return out


def _rms(values: Sequence[float]) -> float:
    return (sum(v * v for v in values) / len(values)) ** 0.5 if values else 0.0


def build_plate(
    values: Mapping[str, Any], points: Sequence[tuple[str, float, float]], rows: Sequence[Mapping[str, Any]]
) -> tuple[Plate, float]:
    """The plate, and the largest distance (m) between a drafted point and the computed one."""
    from plates.abdel_messih.map_net import build_map_net

    sheet = Sheet("A1", "landscape")
    title = TitleBlock("Rectified points", "abdel-messih", "Abdel-Messih, Projective nets, §I, §III–IV")
    base = build_map_net(dict(values), sheet, None, title)
    drafted = drafted_points(values, points[:MAX_DRAFTED])
    k = base.scale.model_per_mm  # ground m per sheet mm
    nx, ny = base.views[0].origin
    last = max((s.number for s in base.steps), default=0)
    d = Drafter()
    for number in range(1, last + 1):  # the map net's steps are drawn: this drafter continues after them
        d.step(number, "")
    worst = 0.0
    for n_, (p, r) in enumerate(zip(points, rows, strict=True)):
        xm, ym = drafted[n_] if n_ < len(drafted) else (float(r["x_m"]), float(r["y_m"]))
        worst = max(worst, abs(xm - r["x_m"]), abs(ym - r["y_m"]))
        label = p[0] if len(points) <= MAX_LABELLED else None
        d.mark(Point(nx + xm / k, ny - ym / k, "map"), label, C.RESULT)
    d.step(
        last + 1, "The image points carried over through the nets, cell by cell (drafted), with their ids."
    )
    err = [float(r["error_m"]) for r in rows]
    unc = [float(r["error_uncorrected_m"]) for r in rows]
    table = Table(
        f"Net method against the exact solution, {len(rows)} points (ground m)",
        (
            ("nets", "RMS", "worst"),
            ("corrected (solid)", f"{_rms(err):.3f}", f"{max(err):.3f}"),
            ("uncorrected", f"{_rms(unc):.3f}", f"{max(unc):.3f}"),
        ),
        at=base.notes_at or "auto",
        id="errors",
    )
    from drafting.sheet import drawing_area, freetext

    notes_at = base.notes_at
    extra = [
        f"Points: each drafted through its net cell (abdel-messih-transfer) and read; drafted − computed ≤ {worst:.1e} m."
    ]
    if len(points) > MAX_DRAFTED:
        extra.append(f"Points beyond the first {MAX_DRAFTED}: by the vectorised transfer.")
    if notes_at is not None:
        extra = freetext.wrap(extra, drawing_area(sheet).right - notes_at[0] - 2.0)
        notes_at = (notes_at[0], notes_at[1] + 8.0 + 4.9 * len(table.rows) + 10.0)
    notes = (*base.notes, *extra)
    plate = replace(
        base,
        steps=(*base.steps, d.steps[-1]),
        tables=(*base.tables, table),
        notes=notes,
        notes_at=notes_at,
        name="rectified",
    )
    return plate, worst


def plate_files(
    values: Mapping[str, Any],
    points: Sequence[tuple[str, float, float]],
    rows: Sequence[Mapping[str, Any]],
    out: Path,
    formats: str,
) -> dict[Path, bytes | str]:
    """``rectified.<fmt>`` for each of ``formats`` (svg, pdf, png, dxf)."""
    from drafting.render import build_outputs

    fmts = [f.strip().lower() for f in formats.split(",") if f.strip()]
    bad = [f for f in fmts if f not in ("svg", "pdf", "png", "dxf")]
    if bad or not fmts:
        raise UserError(f"--format {formats}: the plate's formats are svg, pdf, png and dxf")
    plate, _ = build_plate(values, points, rows)
    files = build_outputs(plate, "rectified", fmts)
    return {out / name: data for name, data in files.items()}
