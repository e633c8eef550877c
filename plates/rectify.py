"""The ``monge rectify abdel-messih`` command: image points and photographs carried over to the
map through the Abdel-Messih nets, and the error study of the nets' density (issue 25).

- ``--points image.csv`` (header ``id,x_mm,y_mm``; ``x_cm,y_cm`` or ``x_um,y_um`` accepted) →
  ``rectified.csv`` (per point the net method corrected and uncorrected, the exact solution and
  the errors, ground metres from N) and the plate ``rectified.svg``/``.pdf``: the map net at the
  map scale, each point as drafted through the nets with its id, a table of RMS and worst errors;
- ``--image photo.png`` with ``--pixel-mm`` or ``--dpi`` → ``map.png`` (transparent outside the
  footprint) and ``map.pgw`` (ground metres), ``--method exact|net``, ``--gsd``;
- ``--study`` → the RMS and worst ground error of the net method against the nets' density, with
  and without the correction, for both shipped tables: printed, ``study.csv`` and ``study.svg``/``.png``.

Frame (eqs. 1–4): ground origin N, y along the principal direction; image origin H′ (the photo's
centre unless ``--principal-point``), x′ to the right, y′ up, the positive as the camera sees it.
Every output is written only when the whole run succeeded (:func:`plates.build.write`).
"""

from __future__ import annotations

import argparse
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from drafting.core.errors import UserError
from plates.rectify_nets import camera_of as camera_of
from plates.rectify_nets import image_rays as image_rays
from plates.rectify_nets import nets_of as nets_of

UNITS = {"mm": 0.1, "cm": 1.0, "um": 1e-4, "µm": 1e-4}  #: to cm
_COL = re.compile(r"^([xy])_(mm|cm|um|µm)$")


# --- parameters -----------------------------------------------------------------------------------


def _values(args: argparse.Namespace) -> tuple[Any, dict[str, Any]]:
    from constructions.abdel_messih import ABDEL_MESSIH
    from plates.abdel_messih.shared import SPECS
    from plates.values import resolve_given

    values = resolve_given(ABDEL_MESSIH, args.param, args.params, SPECS)[0]
    return ABDEL_MESSIH, values


# --- points ------------------------------------------------------------------------------------------


def read_points(path: str) -> list[tuple[str, float, float]]:
    """(id, x′ cm, y′ cm) of each row of the points CSV; a UserError naming the line otherwise."""
    from constructions.params import parse_number

    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UserError(f"--points {path}: no such file") from None
    except IsADirectoryError:
        raise UserError(f"--points {path}: is a folder; give a CSV file") from None
    except UnicodeDecodeError:
        raise UserError(f"--points {path}: is not UTF-8 text; give a CSV file") from None
    except OSError as exc:
        raise UserError(f"--points {path}: cannot be read ({exc.strerror})") from None
    lines = [(i + 1, ln.strip()) for i, ln in enumerate(text.splitlines())]
    lines = [(i, ln) for i, ln in lines if ln and not ln.startswith("#")]
    if not lines:
        raise UserError(f"--points {path}: is empty; expected a header id,x_mm,y_mm and rows")
    head_no, head = lines[0]
    names = [c.strip().lower() for c in head.split(",")]
    cols: dict[str, tuple[int, float]] = {}
    for j, name in enumerate(names):
        m = _COL.match(name)
        if m and m.group(1) not in cols:
            cols[m.group(1)] = (j, UNITS[m.group(2)])
    if "id" not in names or "x" not in cols or "y" not in cols:
        raise UserError(
            f"--points {path}: line {head_no}: header {head!r} lacks the columns id, x_<unit>, y_<unit>; "
            "expected e.g. id,x_mm,y_mm (units mm, cm or um)"
        )
    jid = names.index("id")
    out: list[tuple[str, float, float]] = []
    seen: set[str] = set()
    for no, ln in lines[1:]:
        cells = [c.strip() for c in ln.split(",")]
        if len(cells) != len(names):
            raise UserError(
                f"--points {path}: line {no}: {len(cells)} columns where the header has {len(names)}"
            )
        pid = cells[jid]
        if not pid:
            raise UserError(f"--points {path}: line {no}: the id is empty")
        if pid in seen:
            raise UserError(f"--points {path}: line {no}: the id {pid!r} is used twice")
        seen.add(pid)
        xy = []
        for axis in ("x", "y"):
            j, unit = cols[axis]
            v = parse_number(cells[j])
            if v is None or not math.isfinite(v):
                raise UserError(f"--points {path}: line {no}: {cells[j]!r} is not a finite number")
            xy.append(v * unit)
        out.append((pid, xy[0], xy[1]))
    if not out:
        raise UserError(f"--points {path}: has a header but no points")
    return out


def rectify_points(
    values: Mapping[str, Any], points: Sequence[tuple[str, float, float]]
) -> list[dict[str, Any]]:
    """Per point: the net method corrected (x_m, y_m) and uncorrected, the exact solution, the
    errors (m). Points outside the nets or beyond the horizon are UserErrors naming them."""
    import numpy as np

    cam, net, plain = nets_of(values)
    x = np.array([p[1] for p in points])
    y = np.array([p[2] for p in points])
    _check_points(cam, net, points, x, y)
    ex, ey = cam.to_ground(x, y)
    nx, ny = net.to_ground(x, y)
    ux, uy = plain.to_ground(x, y)
    rows = []
    for k, (pid, xi, yi) in enumerate(points):
        rows.append(
            {
                "id": pid,
                "x_image_mm": xi * 10.0,
                "y_image_mm": yi * 10.0,
                "x_m": nx[k] / 100.0,
                "y_m": ny[k] / 100.0,
                "x_exact_m": ex[k] / 100.0,
                "y_exact_m": ey[k] / 100.0,
                "x_uncorrected_m": ux[k] / 100.0,
                "y_uncorrected_m": uy[k] / 100.0,
                "error_m": math.hypot(nx[k] - ex[k], ny[k] - ey[k]) / 100.0,
                "error_uncorrected_m": math.hypot(ux[k] - ex[k], uy[k] - ey[k]) / 100.0,
            }
        )
    return rows


def _check_points(cam: Any, net: Any, points: Sequence[tuple[str, float, float]], x: Any, y: Any) -> None:
    """A UserError naming the first point beyond the distortion table, the horizon or the nets."""
    import numpy as np

    def fail(mask: Any, why: str) -> None:
        if not np.all(mask):
            k = int(np.argmin(mask))
            pid, xi, yi = points[k]
            raise UserError(f"point {pid} ({xi * 10:g}, {yi * 10:g}) mm {why}")

    r = np.hypot(x, y)
    if cam.table is not None:
        fail(
            r <= cam.table.r_max,
            f"lies beyond the distortion table {cam.table.source} (r′ ≤ {cam.table.r_max * 10:g} mm)",
        )
    _, yu = cam.undistort(x, y)
    fail(
        cam.below_horizon(yu),
        f"lies on or beyond the horizon y′ = c·cot ν = {cam.horizon * 10:.4g} mm: it does not see the ground",
    )
    fail(net.transfer(x, y)[2], f"lies outside the nets (circles up to r′ = {float(net.radii[-1]) * 10:g} mm): "
         "add circles (--param radii=…) or leave the point out")  # fmt: skip


COLUMNS = (
    "id", "x_image_mm", "y_image_mm", "x_m", "y_m", "x_exact_m", "y_exact_m",
    "x_uncorrected_m", "y_uncorrected_m", "error_m", "error_uncorrected_m",
)  # fmt: skip


def points_csv(rows: Sequence[Mapping[str, Any]]) -> str:
    """``rectified.csv``: one row per point, fixed formats (mm to 1 µm, metres to 1 mm … 0.1 µm)."""
    lines = [",".join(COLUMNS)]
    for r in rows:
        cells = [_csv_id(str(r["id"]))]
        for k in COLUMNS[1:]:
            cells.append(f"{r[k]:.4f}" if k.endswith("_mm") else f"{r[k]:.6f}")
        lines.append(",".join(c.replace("-0.000000", "0.000000") for c in cells))
    return "\n".join(lines) + "\n"


def _csv_id(text: str) -> str:
    return f'"{text.replace(chr(34), chr(34) * 2)}"' if any(ch in text for ch in ',"\n') else text


def rms_worst(errors: Sequence[float]) -> tuple[float, float]:
    if not errors:
        return 0.0, 0.0
    return math.sqrt(sum(e * e for e in errors) / len(errors)), max(errors)


# --- the command ----------------------------------------------------------------------------------------


def principal_point(text: str) -> tuple[float, float]:
    from constructions.params import parse_number

    parts = [parse_number(t.strip()) for t in text.split(",")]
    if len(parts) != 2 or any(v is None or not math.isfinite(v) for v in parts):
        raise UserError(
            f"--principal-point {text}: expected X,Y in mm from the photo's centre, e.g. 0.012,-0.004"
        )
    return float(parts[0]), float(parts[1])  # type: ignore[arg-type]


def pixel_size(args: argparse.Namespace) -> float | None:
    if args.pixel_mm is not None:
        if not (math.isfinite(args.pixel_mm) and 1e-4 <= args.pixel_mm <= 10.0):
            raise UserError(f"--pixel-mm {args.pixel_mm:g}: give the pixel size in mm, 0.0001 to 10")
        return float(args.pixel_mm)
    if args.dpi is not None:
        if not (math.isfinite(args.dpi) and 2.54 <= args.dpi <= 254_000):
            raise UserError(f"--dpi {args.dpi:g}: give the scan resolution, 2.54 to 254000 dots per inch")
        return 25.4 / float(args.dpi)
    return None


def cmd_rectify(args: argparse.Namespace) -> int:
    from plates.console import emit
    from plates.files import check_out, write

    out = check_out(args.out)
    pp = principal_point(args.principal_point)
    px = pixel_size(args)
    if args.gsd is not None and not (math.isfinite(args.gsd) and args.gsd > 0):
        raise UserError(f"--gsd {args.gsd:g}: give the ground sample distance in metres, > 0")
    _, values = _values(args)
    if args.study:
        from plates.rectify_study import study_outputs

        text, found = study_outputs(values, out)
        write(found)
        emit(text)
        return 0
    if args.points is not None:
        from plates.rectify_plate import plate_files

        points = read_points(args.points)
        rows = rectify_points(values, points)
        files: dict[Path, bytes | str] = {out / "rectified.csv": points_csv(rows)}
        files.update(plate_files(values, points, rows, out, args.format))
        write(files)
        e, u = rms_worst([r["error_m"] for r in rows]), rms_worst([r["error_uncorrected_m"] for r in rows])
        emit(
            f"{len(rows)} points: net method RMS {e[0]:.3f} m, worst {e[1]:.3f} m; uncorrected nets "
            f"RMS {u[0]:.3f} m, worst {u[1]:.3f} m (against the exact solution)"
        )
        return 0
    return _photo(args, values, out, px, pp)


def _photo(
    args: argparse.Namespace, values: Mapping[str, Any], out: Path, px: float | None, pp: tuple[float, float]
) -> int:
    import numpy as np

    from plates import rectify_raster as rr
    from plates.console import emit
    from plates.files import write

    photo = rr.read_photo(args.image, px, pp)
    cam, net, _ = nets_of(values) if args.method == "net" else (camera_of(values), None, None)
    cut = 0.75 * cam.horizon

    def ground(x: Any, y: Any) -> tuple[Any, Any]:
        if net is not None:
            gx, gy, ok = net.transfer(x, y)
            return np.where(ok, gx, np.nan), np.where(ok, gy, np.nan)
        keep = y <= cut
        if cam.table is not None:
            keep &= np.hypot(x, y) <= cam.table.r_max
        gx, gy = cam.to_ground(np.where(keep, x, 0.0), np.where(keep, y, 0.0), check=False)
        return np.where(keep, gx, np.nan), np.where(keep, gy, np.nan)

    gsd = args.gsd if args.gsd is not None else rr.default_gsd(cam, photo.pixel_mm)
    grid = rr.footprint_grid(photo, ground, gsd, fit=args.gsd is None)
    gsd = grid.gsd
    rgba = rr.rectify_photo(photo, cam, grid, net)
    write(rr.outputs(out, rgba, grid))
    covered = int(np.count_nonzero(rgba[..., 3]))
    emit(
        f"map.png: {grid.cols} × {grid.rows} pixels at {gsd:g} m ({args.method}), "
        f"{covered} on the footprint; map.pgw: upper-left ({grid.x0:g}, {grid.y1:g}) m from N"
    )
    return 0
