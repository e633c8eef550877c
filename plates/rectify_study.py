"""The paper's claim measured (``monge rectify abdel-messih --study``): the net method's RMS and
worst ground error against the nets' density (rays × circles), with the nets corrected for the
radial distortion and without, for both shipped tables; printed, written as ``study.csv`` and
plotted (``study.svg``, ``study.png``: a log–log plot drawn with the project's render path).

The test points: a fixed grid of image points 0.3 cm apart inside the outermost circle (r′ < 9
cm), rectified exactly (distortion removed, eqs. 3–4) for the reference. The densities: the
default nets (36 rays every 10°, 9 circles 1 cm apart) scaled by 1/3 … 8. The floor an
uncorrected net converges to is the distortion's own ground displacement (exact rectification
without removing it), printed beside it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from constructions.abdel_messih import distortion as dist
from constructions.abdel_messih import rectify as rc

#: density factors of the default nets: rays 36·f, circles 9·f up to r′ = 9 cm
FACTORS = (1 / 3, 2 / 3, 1.0, 2.0, 4.0, 8.0)
R_MAX = 9.0


def test_points(r_max: float = R_MAX, step: float = 0.3) -> tuple[np.ndarray, np.ndarray]:
    """The study's image points: a square grid ``step`` cm apart strictly inside r′ = r_max."""
    v = np.arange(-r_max, r_max + 1e-9, step)
    x, y = np.meshgrid(v, v)
    keep = np.hypot(x, y) < r_max - 1e-9
    return x[keep], y[keep]


def study(values: Mapping[str, Any]) -> list[dict[str, Any]]:
    """One row per table and density: rays, circles, RMS and worst (m) corrected and uncorrected,
    and the distortion's floor (RMS, worst)."""
    c, h, nu = float(values["c"]), float(values["h"]), float(values["nu"])
    x, y = test_points()
    rows = []
    for name in dist.SHIPPED:
        cam = rc.Camera(c, h, nu, dist.load(name))
        ex, ey = cam.to_ground(x, y)
        bare = rc.Camera(c, h, nu)
        fx, fy = bare.to_ground(x, y)
        floor = np.hypot(fx - ex, fy - ey) / 100.0
        for f in FACTORS:
            n_rays, n_circ = round(36 * f), round(9 * f)
            radii = [R_MAX * (i + 1) / n_circ for i in range(n_circ)]
            rays = [360.0 * j / n_rays for j in range(n_rays)]
            row: dict[str, Any] = {"table": name, "rays": n_rays, "circles": n_circ}
            for corr in (True, False):
                gx, gy = rc.net_of(cam, radii, rays, corr).to_ground(x, y)
                e = np.hypot(gx - ex, gy - ey) / 100.0
                key = "corrected" if corr else "uncorrected"
                row[f"rms_{key}_m"] = float(np.sqrt(np.mean(e * e)))
                row[f"worst_{key}_m"] = float(e.max())
            row["rms_floor_m"] = float(np.sqrt(np.mean(floor * floor)))
            row["worst_floor_m"] = float(floor.max())
            rows.append(row)
    return rows


KEYS = ("rms_corrected_m", "worst_corrected_m", "rms_uncorrected_m", "worst_uncorrected_m",
        "rms_floor_m", "worst_floor_m")  # fmt: skip


def study_text(rows: list[dict[str, Any]], points: int) -> str:
    head = f"{'table':28} {'rays':>5} {'circ':>5} {'RMS corr':>9} {'worst':>8} {'RMS unc':>9} {'worst':>8} {'floor':>8}"
    lines = [f"net method vs exact, {points} image points within r′ < {R_MAX:g} cm, ground metres", head]
    for r in rows:
        lines.append(
            f"{r['table']:28} {r['rays']:5d} {r['circles']:5d} {r['rms_corrected_m']:9.4f} "
            f"{r['worst_corrected_m']:8.4f} {r['rms_uncorrected_m']:9.4f} {r['worst_uncorrected_m']:8.4f} "
            f"{r['rms_floor_m']:8.4f}"
        )
    return "\n".join(lines)


def study_csv(rows: list[dict[str, Any]]) -> str:
    out = ["table,rays,circles," + ",".join(KEYS)]
    for r in rows:
        out.append(f"{r['table']},{r['rays']},{r['circles']}," + ",".join(f"{r[k]:.6f}" for k in KEYS))
    return "\n".join(out) + "\n"


def study_plate(rows: list[dict[str, Any]], values: Mapping[str, Any]) -> Any:
    """An A4 plate: RMS error (log) against rays × circles (log), solid corrected, dashed
    uncorrected, one pair per table, the distortion floors dotted."""
    from drafting.core.geometry import Point, Polyline
    from drafting.sheet import Rect, Scale, Sheet, drawing_area
    from drafting.sheet.plate import Plate
    from drafting.sheet.title_block import TitleBlock
    from drafting.tools.instruments import Drafter
    from drafting.tools.steps import LineClass as C

    sheet = Sheet("A4", "landscape")
    area = drawing_area(sheet)
    box = Rect(area.x + 30.0, area.y + 18.0, area.w - 90.0, 75.0)
    cells = [r["rays"] * r["circles"] for r in rows]
    ys = [r[k] for r in rows for k in ("rms_corrected_m", "rms_uncorrected_m", "rms_floor_m")]
    lx0, lx1 = math.floor(math.log10(min(cells))), math.ceil(math.log10(max(cells)))
    ly0, ly1 = math.floor(math.log10(max(min(ys), 1e-4))), math.ceil(math.log10(max(ys)))

    def at(n: float, e: float) -> Point:
        u = (math.log10(n) - lx0) / (lx1 - lx0)
        v = (math.log10(max(e, 10.0**ly0)) - ly0) / (ly1 - ly0)
        return Point(box.x + u * box.w, box.bottom - v * box.h, "plot")

    d = Drafter()
    d.segment(at(10.0**lx0, 10.0**ly0), at(10.0**lx1, 10.0**ly0), C.REFERENCE, "rays × circles")
    d.segment(at(10.0**lx0, 10.0**ly0), at(10.0**lx0, 10.0**ly1), C.REFERENCE, "RMS [m]")
    for p in range(lx0, lx1 + 1):
        d.mark(at(10.0**p, 10.0**ly0), f"10^{p}" if p else "1", C.REFERENCE)
    for p in range(ly0, ly1 + 1):
        d.mark(at(10.0**lx0, 10.0**p), f"{10.0**p:g}", C.REFERENCE)
    short = {"usgs-osl3221-wild-rc30-uag": "RC30", "aviogon-infrared-laboratory": "lab"}
    for name in dist.SHIPPED:
        sel = [r for r in rows if r["table"] == name]
        n = [r["rays"] * r["circles"] for r in sel]
        for key, cls, tag in (
            ("rms_corrected_m", C.RESULT, "corrected"),
            ("rms_uncorrected_m", C.HIDDEN, "uncorr."),
        ):
            pts = tuple(at(a, r[key]) for a, r in zip(n, sel, strict=True))
            d.draw(Polyline(pts), cls, None)
            for q in pts:
                d.mark(q, None, C.GIVEN)
            d.mark(pts[-1], f"{short[name]} {tag}", C.GIVEN)
        fl = sel[0]["rms_floor_m"]
        d.draw(Polyline((at(n[0], fl), at(n[-1], fl))), C.AUXILIARY, f"{short[name]} Δr′ floor")
    d.step(1, "RMS ground error of the net method against the nets' density.")
    c, h, nu = values["c"], values["h"], values["nu"]
    notes = (
        f"c = {c:g} cm, h = {h:g} cm, ν = {nu:g}°; test points 0.3 cm apart within r′ < {R_MAX:g} cm.",
        "Nets: 36f rays, 9f circles to 9 cm, f = 1/3 … 8 (f = 1: the default nets).",
        "Solid: nets corrected for distortion (ellipses of r′ − Δr′); dashed: uncorrected.",
        "Dotted: the distortion's own ground RMS, the floor of an uncorrected net.",
        "Lab: the Aviogon laboratory curve (0.47 mm); RC30: USGS OSL/3221 (3 µm).",
    )
    return Plate(
        sheet=sheet,
        title_block=TitleBlock("Net density and distortion", "abdel-messih", "Abdel-Messih, §I, §IV"),
        scale=Scale(1.0, "—"),
        steps=d.steps,
        notes=notes,
        notes_at=(box.x - 20.0, box.bottom + 14.0),
        label_height=2.5,
        name="rectify-study",
    )


def study_outputs(values: Mapping[str, Any], out: Path) -> tuple[str, dict[Path, bytes | str]]:
    """The printed table and the files of the study."""
    from drafting.render import build_outputs

    rows = study(values)
    text = study_text(rows, len(test_points()[0]))
    plate = study_plate(rows, values)
    files: dict[Path, bytes | str] = {out / "study.csv": study_csv(rows)}
    files.update({out / k: v for k, v in build_outputs(plate, "study", ("svg", "png")).items()})
    return text, files
