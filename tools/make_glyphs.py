"""Write ``drafting/sheet/data/glyphs.json``, the lettering's glyph file, from the Hershey-Fonts package.

    python tools/make_glyphs.py           # (re)write the file
    python tools/make_glyphs.py --check   # exit 1 if the file differs from what the package gives

The file holds, for every Hershey font the lettering uses, the glyphs it draws
(:func:`drafting.sheet.lettering.hershey_keys`), each as ``[left offset, advance width, strokes]`` in
Hershey's integer units, a stroke a flat list ``[x0, y0, x1, y1, …]``; empty strokes are left out.
One glyph per line, keys sorted, so that a change of the data shows as a readable diff. The
``Hershey-Fonts`` package is needed only here (and by the test that compares the file with it),
never when lettering is drawn.
"""

from __future__ import annotations

import argparse
import json
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from drafting.sheet.lettering import GLYPH_FILE, hershey_keys  # noqa: E402


def build() -> dict[str, Any]:
    """The glyph file's content, as read from the Hershey-Fonts package."""
    from HersheyFonts import HersheyFonts

    fonts: dict[str, dict[str, list[Any]]] = {}
    for name, keys in hershey_keys().items():
        font = HersheyFonts()
        font.load_default_font(name)
        glyphs = font.all_glyphs
        fonts[name] = {
            key: [
                int(glyphs[key].left_offset),
                int(glyphs[key].char_width),
                [[int(v) for p in s for v in p] for s in glyphs[key].strokes if s],
            ]
            for key in sorted(keys)
        }
    return {
        "about": "Hershey stroke glyphs used by drafting.sheet.lettering; written by tools/make_glyphs.py",
        "source": f"Hershey-Fonts {metadata.version('Hershey-Fonts')} (public-domain Hershey data)",
        "units": "Hershey units: x from the glyph centre, y down, cap line -12, base line 9",
        "glyph": "[left offset, advance width, [[x0, y0, x1, y1, ...], ...]]",
        "fonts": fonts,
    }


def dumps(data: dict[str, Any]) -> str:
    """The file's text: the header fields, then one glyph per line."""
    lines = ["{"]
    for key, value in data.items():
        if key != "fonts":
            lines.append(f"{json.dumps(key)}: {json.dumps(value)},")
    lines.append('"fonts": {')
    names = list(data["fonts"])
    for i, name in enumerate(names):
        lines.append(f"{json.dumps(name)}: {{")
        glyphs = data["fonts"][name]
        for j, (key, g) in enumerate(glyphs.items()):
            comma = "," if j < len(glyphs) - 1 else ""
            lines.append(f"{json.dumps(key)}: {json.dumps(g, separators=(',', ':'))}{comma}")
        lines.append("}," if i < len(names) - 1 else "}")
    lines.append("}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only compare; exit 1 if the file differs")
    args = parser.parse_args(argv)
    text = dumps(build())
    if args.check:
        current = GLYPH_FILE.read_text(encoding="utf-8") if GLYPH_FILE.exists() else ""
        if current != text:
            print(f"{GLYPH_FILE} differs from the Hershey-Fonts package: run tools/make_glyphs.py")
            return 1
        print(f"{GLYPH_FILE} is up to date")
        return 0
    GLYPH_FILE.parent.mkdir(parents=True, exist_ok=True)
    GLYPH_FILE.write_text(text, encoding="utf-8")
    n = sum(len(g) for g in json.loads(text)["fonts"].values())
    print(f"wrote {GLYPH_FILE} ({n} glyphs, {len(text.encode())} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
