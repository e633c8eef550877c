"""The legibility gallery (issue 13): the plates a reviewer looks at, at 150 dpi, in
``plates/gallery/legibility/``: the paper's example on A3 and on A4 in both orientations, the
two ill-placed configurations of the issue on A3, and Figs. 3 and 4 at 120 mm.

Run: ``.venv/bin/python tools/legibility_gallery.py [OUT_DIR]`` (``make gallery`` runs it).
"""

from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from plates.cli import main  # noqa: E402

#: output name → the plate and the ``monge build`` options that make it
SHOTS: dict[str, tuple[str, list[str]]] = {
    "hashish-shebl-a3": ("hashish-shebl", []),
    "hashish-shebl-a4-landscape": ("hashish-shebl", ["--sheet", "A4"]),
    "hashish-shebl-a4-portrait": ("hashish-shebl", ["--sheet", "A4", "--orientation", "portrait"]),
    "hashish-shebl-nu35-phi70": ("hashish-shebl", ["--param", "nu=35", "--param", "phi=70"]),
    "hashish-shebl-nu50-phi45": (
        "hashish-shebl",
        [
            "--param",
            "nu=50",
            "--param",
            "phi=45",
            "--param",
            "P=-25,40,10",
            "--param",
            "Z0=30",
            "--param",
            "xy=12,4",
        ],
    ),
    "fig3-120mm": ("hashish-shebl-fig3", ["--width", "120mm"]),
    "fig4-120mm": ("hashish-shebl-fig4", ["--width", "120mm"]),
}


def build(out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    made = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, (plate, options) in SHOTS.items():
            where = Path(tmp) / name
            code = main(["build", plate, *options, "--format", "png", "--dpi", "150", "--out", str(where)])
            if code != 0:
                raise SystemExit(f"monge build {plate} {' '.join(options)} failed ({code})")
            target = out / f"{name}.png"
            shutil.copyfile(where / f"{plate}.png", target)
            made.append(target)
    return made


if __name__ == "__main__":
    for p in build(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "plates" / "gallery" / "legibility"):
        print(p)
