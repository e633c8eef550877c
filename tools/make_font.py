"""Write ``drafting/sheet/data/DejaVuSans-free-text.ttf``: DejaVu Sans subset to the scripts of free text.

Free text (names, titles, authors, institutions in the title block) is set in DejaVu Sans outlines
by :mod:`drafting.sheet.freetext`. The whole font is 760 KB; this keeps what Latin with every diacritic
(Vietnamese included), Greek, Cyrillic, Hebrew and Arabic need: the code points of
:data:`drafting.sheet.freetext.RANGES`, every glyph GSUB reaches from them (Arabic joining forms,
ligatures), all layout features (shaping, kerning, mark positioning), no hinting (the outlines are
drawn as paths, never rasterised by the font's instructions). The licence text is the font's own
(its ``name`` record 13), written beside it as ``DejaVuSans-LICENSE.txt``.

Run from a checkout, with fonts-dejavu-core (Debian) installed::

    python tools/make_font.py [/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf]

The output is deterministic (``head.modified`` is the source's): a test rebuilds it byte for byte.
"""

from __future__ import annotations

import sys
from pathlib import Path

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from drafting.sheet.freetext import FONT_FILE, LICENSE_FILE, RANGES  # noqa: E402

SOURCE = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def main(source: str = SOURCE, out: Path | None = None) -> Path:
    """Write the subset font (and its licence beside it) into ``out`` (default: the package data)."""
    font_file = FONT_FILE if out is None else out / FONT_FILE.name
    licence_file = LICENSE_FILE if out is None else out / LICENSE_FILE.name
    font = TTFont(source, recalcTimestamp=False)
    licence = next(n.toUnicode() for n in font["name"].names if n.nameID == 13 and n.platformID == 3)
    options = subset.Options()
    options.layout_features = ["*"]
    options.hinting = False
    options.name_IDs = ["*"]
    options.name_languages = ["*"]
    options.notdef_outline = True
    options.recalc_timestamp = False
    options.drop_tables += ["FFTM", "DSIG"]
    sub = subset.Subsetter(options)
    sub.populate(unicodes=[c for lo, hi in RANGES for c in range(lo, hi + 1)])
    sub.subset(font)
    font.save(str(font_file), reorderTables=True)
    licence_file.write_text(
        "drafting/sheet/data/DejaVuSans-free-text.ttf is DejaVu Sans 2.37 (Debian fonts-dejavu-core),\n"
        "subset by tools/make_font.py to the code points Monge's free text uses. Its licence,\n"
        "as the font states it (name record 13):\n\n" + licence.strip() + "\n",
        encoding="utf-8",
    )
    print(f"{font_file}: {font_file.stat().st_size} bytes, {font['maxp'].numGlyphs} glyphs")
    return font_file


if __name__ == "__main__":
    main(*sys.argv[1:])
