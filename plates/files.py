"""A build's files: every output of one plate rendered in memory (:func:`render_files`), the
output folder checked before anything is drawn (:func:`check_out`), and all files written
atomically or none (:func:`write`): a failed build leaves earlier outputs untouched."""

from __future__ import annotations

import contextlib
import os
import stat
from collections.abc import Mapping
from pathlib import Path

from drafting.core.errors import UserError
from drafting.sheet.plate import Plate
from drafting.tools.steps import Step
from plates.catalogue import PlateDef
from plates.options import Options
from plates.sheet_choice import SheetChoice


def protocol_text(steps: tuple[Step, ...] | list[Step]) -> str:
    """The construction protocol as ``monge protocol`` prints it and ``--steps`` writes it to
    ``PLATE-protocol.txt``: one text, ending in a newline."""
    from drafting.tools.steps import protocol

    return protocol(steps) + "\n"


def render_files(
    pdef: PlateDef, p: Plate, opts: Options, choice: SheetChoice | None = None
) -> dict[Path, bytes | str]:
    """Every output file of one plate, in memory, keyed by path.

    ``PLATE.svg|pdf|png``; with ``--steps`` also ``PLATE-step-K.svg|png`` per step, the series as
    one multi-page ``PLATE-steps.pdf``, and the construction protocol ``PLATE-protocol.txt``.
    ``choice``: how ``--sheet auto`` chose the sheet (the report says so).
    """
    from drafting.render import build_outputs, info

    files: dict[Path, bytes | str] = {}
    for name, data in build_outputs(p, pdef.name, opts.formats, dpi=opts.dpi).items():
        files[opts.out / name] = data
    series_formats = [f for f in opts.formats if info(f).series]
    if opts.steps and pdef.series and p.steps and series_formats:
        series = build_outputs(p, pdef.name, series_formats, dpi=opts.dpi, series=True)
        for name, data in series.items():
            if name == f"{pdef.name}.pdf":
                name = f"{pdef.name}-steps.pdf"
            files[opts.out / name] = data
        files[opts.out / f"{pdef.name}-protocol.txt"] = protocol_text(p.steps)
    if opts.report:
        files[opts.out / f"{pdef.name}-report.json"] = legibility_json(p, choice)
    return files


def legibility_json(p: Plate, choice: SheetChoice | None = None) -> str:
    """``--report``: the legibility report of the plate (:mod:`drafting.sheet.legibility`) as JSON;
    with ``--sheet auto`` also ``sheet``: the sheet chosen and every sheet tried before it."""
    import json

    from drafting.sheet.legibility import report

    if p.figure is not None:
        from drafting.render.figure import layout_figure

        fl = layout_figure(p)
        data = report(fl.plate, fl.layout).as_json()
    else:
        from drafting.render.scene import layout_plate
        from drafting.sheet.legibility import plate_leader_measures

        layout = layout_plate(p)
        rep = report(p, layout)
        data = rep.as_json()
        data.update(plate_leader_measures(p, layout, rep).as_json())
        data["details"] = [
            {
                "detail": pl.detail.letter,
                "scale": pl.detail.scale_text,
                "centre": list(pl.detail.centre),
                "source_centre": list(pl.detail.source),
                "radius_mm": pl.detail.radius,
                "labels": len(pl.labels),
                "step_numbers": len(pl.markers),
                "reason": pl.detail.reason,
            }
            for pl in layout.details
        ]
    if choice is not None:
        data["sheet"] = choice.as_json()
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def check_out(text: str) -> Path:
    """``--out``: a folder that exists or can be made, checked before anything is drawn."""
    if not text.strip():
        raise UserError("--out '': give an output folder, e.g. --out plates/out")
    out = Path(text)
    probe = out
    while True:
        try:
            st = probe.stat()
        except (FileNotFoundError, NotADirectoryError):
            if probe.parent == probe:
                return out
            probe = probe.parent
            continue
        except OSError as exc:
            raise UserError(f"--out {text}: cannot use {probe} ({exc.strerror})") from None
        break
    where = "it" if probe == out else str(probe)
    if not stat.S_ISDIR(st.st_mode):
        raise UserError(f"--out {text}: {where} exists and is not a folder; name a folder for the plates")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise UserError(f"--out {text}: {where} is not writable; choose another folder")
    return out


def write(files: Mapping[Path, bytes | str]) -> None:
    """Write every file atomically; all temporary files are written before any is renamed.

    Folders made for the files are removed again when the files cannot be written."""
    from plates.output import write_all

    made: list[Path] = []
    try:
        for folder in sorted({path.parent for path in files}):
            for d in reversed([folder, *folder.parents]):
                if not d.exists():
                    try:
                        d.mkdir()
                    except OSError as exc:
                        raise UserError(f"the folder {d} cannot be made ({exc.strerror or exc})") from None
                    made.append(d)
        write_all({str(path): data for path, data in files.items()})
    except UserError:  # plates.output's OutputError: its message names the path already
        _remove(made)
        raise
    except OSError as exc:
        _remove(made)
        name = exc.filename or next(iter(files), "")
        raise UserError(f"cannot write {name}: {exc.strerror or exc}") from None
    except BaseException:
        _remove(made)
        raise


def _remove(folders: list[Path]) -> None:
    for d in reversed(folders):
        with contextlib.suppress(OSError):  # not empty: someone else's files
            d.rmdir()
