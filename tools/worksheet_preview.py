"""Previews of one student's worksheet and key page for the gallery (``make gallery``).

Usage: ``python tools/worksheet_preview.py OUT_DIR [DPI]``: writes ``worksheet-sheet.png`` and
``worksheet-key.png`` for the first student of a 30-student class, seed 2026, hashish-shebl.
"""

from __future__ import annotations

import sys
from pathlib import Path

from drafting.render.png import svg_to_png
from drafting.render.scene import scene
from drafting.render.svg import emit
from drafting.sheet import Sheet
from plates import worksheet as ws


def main(out: str, dpi: float = 40.0) -> None:
    from constructions.registry import get

    c = get("hashish-shebl")
    sheet = Sheet("A3", "landscape")
    v = ws.make_variant(c, ws.Student("s01", "Student 1"), 2026, sheet, ws.careful_sigma())
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    for name, plate in (
        ("worksheet-sheet", ws.worksheet_plate(c, v, 2026, sheet, None)),
        ("worksheet-key", ws.key_plate(c, v, 2026, sheet, None)),
    ):
        (folder / f"{name}.png").write_bytes(svg_to_png(emit(scene(plate, merge_strokes=True)), dpi))


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 40.0)
