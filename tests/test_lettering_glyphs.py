"""The glyph data file: what it holds equals the Hershey-Fonts package, and lettering reads only it."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

from drafting.sheet import lettering

ROOT = Path(__file__).resolve().parent.parent


def _make_glyphs() -> ModuleType:
    spec = importlib.util.spec_from_file_location("make_glyphs", ROOT / "tools" / "make_glyphs.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_glyph_file_is_in_the_package() -> None:
    assert lettering.GLYPH_FILE.is_file()
    assert lettering.GLYPH_FILE.parent == Path(lettering.__file__).parent / "data"


def test_glyph_file_holds_exactly_the_keys_lettering_uses() -> None:
    fonts = json.loads(lettering.GLYPH_FILE.read_text(encoding="utf-8"))["fonts"]
    assert {name: sorted(glyphs) for name, glyphs in fonts.items()} == {
        name: sorted(keys) for name, keys in lettering.hershey_keys().items()
    }


def test_glyph_file_equals_the_hershey_fonts_package() -> None:
    pytest.importorskip(
        "HersheyFonts",
        reason="the Hershey-Fonts package is not installed: the glyph file cannot be compared with it",
    )
    mg = _make_glyphs()
    built = mg.build()
    stored = json.loads(lettering.GLYPH_FILE.read_text(encoding="utf-8"))
    assert stored["fonts"] == built["fonts"]
    # the file is exactly what the script writes (run `python tools/make_glyphs.py` after a change)
    assert lettering.GLYPH_FILE.read_text(encoding="utf-8") == mg.dumps(built)


def test_glyphs_equal_the_package_glyphs_as_drawn() -> None:
    """Every stored glyph, scaled as the lettering draws it, equals the package's glyph."""
    hf = pytest.importorskip(
        "HersheyFonts",
        reason="the Hershey-Fonts package is not installed: the glyph file cannot be compared with it",
    )
    for name, keys in lettering.hershey_keys().items():
        font = hf.HersheyFonts()
        font.load_default_font(name)
        for key in keys:
            g = font.all_glyphs[key]
            left = g.left_offset
            want = tuple(tuple(((x - left) / 21.0, (y - 9.0) / 21.0) for x, y in s) for s in g.strokes if s)
            got = lettering._from_hershey(name, key)
            assert got.strokes == want, (name, key)
            assert got.advance == g.char_width / 21.0, (name, key)


def test_lettering_does_not_import_hershey_fonts() -> None:
    code = (
        "import sys, time\n"
        "from drafting.sheet import lettering\n"
        "t = time.perf_counter()\n"
        "lettering.text_path('Hashish & Shebl: νφθ′ ×1000', 0, 0, 3.5)\n"
        "print('HersheyFonts' in sys.modules, time.perf_counter() - t)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    imported, seconds = out.stdout.split()
    assert imported == "False"
    assert float(seconds) < 0.5  # the glyph file loads in about a millisecond


def test_a_missing_glyph_file_is_named(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(lettering, "GLYPH_FILE", tmp_path / "glyphs.json")
    lettering._fonts.cache_clear()
    lettering._lookup.cache_clear()
    lettering._layout.cache_clear()
    try:
        with pytest.raises(RuntimeError, match=r"glyph file .*glyphs\.json is missing"):
            lettering.text_path("A", 0, 0, 3.5)
    finally:
        monkeypatch.undo()
        lettering._fonts.cache_clear()
        lettering._lookup.cache_clear()
        lettering._layout.cache_clear()
    assert lettering.text_path("A", 0, 0, 3.5)[0]
