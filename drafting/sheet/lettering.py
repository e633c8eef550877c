"""Lettering as stroked paths, so that a plate looks the same on every machine.

The font
--------
Glyphs are Hershey stroke glyphs (public-domain data digitised by A. V. Hershey at the NBS):
``futural`` (Futura Light, a single-stroke sans) for Latin letters, digits and punctuation,
``greek`` (the simplex Greek set, reached through Latin keys: ``n`` gives ν, ``f`` φ, ``G`` Γ …),
``mathlow`` for a few signs (× · ± ° ∞ ≤ ≥ ≠ ∠ ∥ ⊥ → ∩ ∪ ⊂ ⊃ ∃), and ``cyrillic`` (with one
capital, Й, from ``cyrilc_1``) for the Russian alphabet. A handful of glyphs the fonts lack are
drawn here from strokes: the primes ′ ″ ‴, lowercase θ (the Greek set only has the script form ϑ),
the small э (the set only has the capital), the dashes – — and the minus sign −, and the accents
of é, è, ü, ç, ё …. Compatibility characters are drawn as what they stand for (① as 1, № as No,
½ as 1/2), and text is composed (NFC) first, so that e + U+0301 is drawn as é.

Hershey digitised no simplex (single-stroke) Cyrillic: its Cyrillic is the complex serif set, whose
doubled stems make Cyrillic lettering look heavier than the Latin and Greek at the same height.

A character the lettering cannot draw (CJK, emoji, unassigned or private-use code points, letters
of other scripts) raises :class:`~drafting.core.errors.LetteringError`, a user error that names the
text and each such character with its code point; nothing is drawn in its place.

The glyphs are read from the package's data file ``drafting/sheet/data/glyphs.json`` (:data:`GLYPH_FILE`),
once, on the first glyph drawn (under a millisecond). The file is written from the ``Hershey-Fonts``
package (module ``HersheyFonts``) by ``tools/make_glyphs.py`` and holds exactly the glyphs listed by
:func:`hershey_keys`; a test checks it against the package. Lettering never imports the package.

Why a stroke font: ISO 3098 lettering is a stroke lettering. Type B, our model, has the line
thickness d = h/10 of the cap height h, round stroke ends, and even strokes of one weight; a
single-stroke sans drawn as a path with ``stroke-width = h/10`` and round caps and joins is exactly
that, and it needs no font on the reader's machine (cairosvg would otherwise substitute whatever
system font it finds). Futura Light's letter shapes are close to type B's; the advance widths are
Hershey's own.

Metrics
-------
``height_mm`` is the cap height h (the height of ``H``). Hershey glyphs are 21 units from cap line
to base line, so one unit is h/21. Subscripts (``P₁``, ``x₁`` with Unicode subscript digits, or the
underscore forms ``h_ρ``, ``Γ_1``, ``x_{12}``) are drawn at 0.7 h with their base line dropped by
0.35 h; superscripts (``x²``) at 0.7 h raised by 0.45 h. ``\\_`` is a literal underscore.

All coordinates are sheet millimetres, y down, rounded to 0.001 mm; the output depends on nothing
but the arguments. Plate lettering is never below 2.5 mm (ISO 3098's smallest height): smaller
heights raise :class:`ValueError` unless ``allow_small=True``.
"""

from __future__ import annotations

import unicodedata
from functools import lru_cache
from pathlib import Path
from typing import Literal

from drafting.core.errors import LetteringError
from drafting.core.record import record

#: The smallest lettering height (mm) on a plate: ISO 3098's smallest nominal height.
MIN_HEIGHT_MM = 2.5
#: Stroke thickness as a fraction of the cap height (ISO 3098 type B: d = h/10).
STROKE_RATIO = 0.1
SUB_SCALE = 0.7
SUB_DROP = 0.35
SUP_RAISE = 0.45

_UNITS = 21.0  # Hershey units from cap line (-12) to base line (9)
_BASE = 9.0

Anchor = Literal["start", "middle", "end", "nw", "n", "ne", "w", "c", "e", "sw", "s", "se"]

Stroke = tuple[tuple[float, float], ...]


@record
class Glyph:
    """One glyph in units of the cap height: origin at the left of the advance, on the base line."""

    strokes: tuple[Stroke, ...]
    advance: float


# --- glyph sources ------------------------------------------------------------------------

_GREEK_KEYS = {
    "Α": "A", "Β": "B", "Χ": "C", "Δ": "D", "Ε": "E", "Φ": "F", "Γ": "G", "Η": "H", "Ι": "I",
    "Κ": "K", "Λ": "L", "Μ": "M", "Ν": "N", "Ο": "O", "Π": "P", "Θ": "Q", "Ρ": "R", "Σ": "S",
    "Τ": "T", "Υ": "U", "Ω": "W", "Ξ": "X", "Ψ": "Y", "Ζ": "Z",
    "α": "a", "β": "b", "χ": "c", "δ": "d", "ε": "e", "ϵ": "e", "φ": "f", "ϕ": "f", "γ": "g",
    "η": "h", "ι": "i", "κ": "k", "λ": "l", "μ": "m", "µ": "m", "ν": "n", "ο": "o", "π": "p",
    "ϑ": "q", "ρ": "r", "σ": "s", "ς": "s", "τ": "t", "υ": "u", "ω": "w", "ξ": "x", "ψ": "y",
    "ζ": "z",
}  # fmt: skip

_MATH_KEYS = {
    "±": "!", "∓": '"', "×": "#", "·": "$", "⋅": "$", "≤": "&", "≥": "'", "≠": "?", "≡": "@",
    "∝": "^", "∞": "_", "°": "`", "∠": "|", "∴": "~", "√": "b", "∈": "h", "→": "i", "↑": "j",
    "←": "k", "↓": "l", "∂": "m", "∇": "n", "÷": "x", "∥": "y", "⊥": "z", "⊂": "d", "∪": "e",
    "⊃": "f", "∩": "g", "∃": "v",
}  # fmt: skip

# The Russian alphabet in Hershey's Cyrillic set (font ``cyrillic``, on a phonetic keyboard of Latin
# keys); its capital Й is missing (its key draws И) and comes from ``cyrilc_1``, its small э is the
# capital (drawn here at x-height, see :func:`_synth`). Ё ё are Е е with a diaeresis.
_CYRILLIC_KEYS = dict(
    zip(
        "АБВГДЕЖЗИКЛМНОПРСТУФХЦЧШЩЪЫЬЭЮЯабвгдежзийклмнопрстуфхцчшщъыьюя",
        "ABVGD[HZIKLMNOPRSTYFX`JQW]$_CU^abvgd{hzieklmnoprstyfx%jqw|&~u}",
        strict=True,
    )
)
_CYRILLIC_EXTRA = {"Й": ("cyrilc_1", "J")}

_SUBSCRIPTS = dict(zip("₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₒₓₕₖₗₘₙₚₛₜ", "0123456789+−=()aeoxhklmnpst", strict=True))
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿ", "0123456789+−=()n", strict=True))
_ALIASES = {
    "’": "'", "‘": "`", "“": '"', "”": '"', "‐": "-", "‑": "-", "\u00a0": " ", "\u2009": " ", "⁄": "/",
}  # fmt: skip


#: The glyph data file: the stroke outlines of every Hershey glyph used here, written from the
#: ``Hershey-Fonts`` package by ``tools/make_glyphs.py`` (see :func:`hershey_keys`).
GLYPH_FILE = Path(__file__).with_name("data") / "glyphs.json"

#: A glyph as stored: its left offset and advance width in Hershey units, and its strokes, each a
#: flat list ``[x0, y0, x1, y1, …]`` of Hershey integer coordinates (x from the glyph's centre, y
#: down, cap line -12, base line 9).
RawGlyph = tuple[int, int, list[list[int]]]


def hershey_keys() -> dict[str, list[str]]:
    """The keys of each Hershey font that the lettering draws: what the glyph file holds."""
    return {
        "futural": [chr(c) for c in range(ord(" "), ord("~") + 1)],
        "greek": sorted(set(_GREEK_KEYS.values())),
        "mathlow": sorted(set(_MATH_KEYS.values())),
        "cyrillic": sorted(set(_CYRILLIC_KEYS.values()) | {"C"}),
        "cyrilc_1": sorted(key for font, key in _CYRILLIC_EXTRA.values() if font == "cyrilc_1"),
    }


@lru_cache(maxsize=1)
def _fonts() -> dict[str, dict[str, RawGlyph]]:
    """The glyph file's fonts (read once, on the first glyph drawn)."""
    import json

    try:
        with GLYPH_FILE.open("rb") as f:
            fonts: dict[str, dict[str, RawGlyph]] = json.load(f)["fonts"]
    except FileNotFoundError:
        raise RuntimeError(
            f"the lettering's glyph file {GLYPH_FILE} is missing: the installation lacks the package "
            "data drafting/sheet/data/glyphs.json (in a checkout, python tools/make_glyphs.py writes it)"
        ) from None
    return fonts


def _raw(font: str, key: str) -> tuple[int, int, list[list[tuple[int, int]]]]:
    """A stored glyph: left offset, advance width and strokes as (x, y) points, Hershey units."""
    left, width, flat = _fonts()[font][key]
    return left, width, [list(zip(s[::2], s[1::2], strict=True)) for s in flat]


def _from_hershey(font: str, key: str) -> Glyph:
    left, width, strokes = _raw(font, key)
    return Glyph(
        tuple(tuple(((x - left) / _UNITS, (y - _BASE) / _UNITS) for x, y in s) for s in strokes if s),
        width / _UNITS,
    )


def _units(strokes: list[list[tuple[float, float]]], advance: float) -> Glyph:
    """A synthesised glyph given in Hershey units (cap line -12, base line 9, x from the left)."""
    return Glyph(
        tuple(tuple((x / _UNITS, (y - _BASE) / _UNITS) for x, y in s) for s in strokes), advance / _UNITS
    )


def _synth(ch: str) -> Glyph | None:
    if ch == "′":
        return _units([[(5.5, -12), (3.5, -6)]], 8)
    if ch == "″":
        return _units([[(5.5, -12), (3.5, -6)], [(9.5, -12), (7.5, -6)]], 12)
    if ch == "‴":
        return _units([[(5.5, -12), (3.5, -6)], [(9.5, -12), (7.5, -6)], [(13.5, -12), (11.5, -6)]], 16)
    if ch == "θ":
        zero = _raw("futural", "0")[2]

        # the digit 0 narrowed, with a bar, and slanted like the Greek set's lower case
        def slant(x: float, y: float) -> tuple[float, float]:
            return x + (_BASE - y) * 0.2, y

        pts = [slant((x + 7) * 0.75 + 2, y) for x, y in zero[0]]
        return _units([pts, [slant(2.6, -1.5), slant(12.9, -1.5)]], 17)
    if ch == "-":
        return _units([[(3, 0), (11, 0)]], 14)  # Futura's hyphen is as wide as its minus: shorten it
    if ch == "–":
        return _units([[(3, 0), (17, 0)]], 20)
    if ch == "—":
        return _units([[(3, 0), (31, 0)]], 34)
    if ch == "−":
        return _units([[(4, 0), (22, 0)]], 26)
    if ch == "§":
        # the section sign: two narrowed S shapes, the lower overlapping the upper
        strokes = _raw("futural", "S")[2]

        def half(dy: float) -> list[list[tuple[float, float]]]:
            return [[(x * 0.75 + 1.0, -12 + (y + 12) * 0.62 + dy) for x, y in st] for st in strokes]

        return _units(half(0.0) + half(8.0), 14)
    if ch == "э":
        # Hershey's Cyrillic set has only the capital Э: brought down to the x-height and narrowed
        left, width, strokes = _raw("cyrillic", "C")
        return _units(
            [[((x - left) * 0.85, _BASE - (_BASE - y) * 14 / 21) for x, y in st] for st in strokes],
            width * 0.85,
        )
    if ch == "…":
        dot = [(0.0, 4.0), (-1.0, 5.0), (0.0, 6.0), (1.0, 5.0), (0.0, 4.0)]
        return _units([[(x + dx, y) for x, y in dot] for dx in (4, 10, 16)], 20)
    return None


# Accents in Hershey units about the glyph's centre x = 0, for lower case (above x-height) and
# capitals (above the cap line); applied to the NFD base letter.
_ACCENTS: dict[str, list[list[tuple[float, float]]]] = {
    "\u0301": [[(-1, 0), (2, -3)]],  # acute
    "\u0300": [[(1, 0), (-2, -3)]],  # grave
    "\u0302": [[(-3, 0), (0, -3), (3, 0)]],  # circumflex
    "\u030c": [[(-3, -3), (0, 0), (3, -3)]],  # caron
    "\u0308": [[(-3, -1), (-3, -0.2)], [(3, -1), (3, -0.2)]],  # diaeresis
    "\u0303": [[(-4, -0.5), (-2, -2), (2, -0.5), (4, -2)]],  # tilde
    "\u0304": [[(-3.5, -1), (3.5, -1)]],  # macron
    "\u030a": [[(0, -3), (-1.5, -1.5), (0, 0), (1.5, -1.5), (0, -3)]],  # ring
}


def _accented(ch: str) -> Glyph | None:
    parts = unicodedata.normalize("NFD", ch)
    if len(parts) != 2 or (parts[1] not in _ACCENTS and parts[1] != "\u0327"):
        return None
    found = _lookup(parts[0])
    if found is None:
        return None
    base = found
    if parts[0] in "ij":  # the accent replaces the dot: keep only the strokes below the x-height
        base = Glyph(tuple(s for s in base.strokes if max(y for _, y in s) > -0.5), base.advance)
    ink = _ink(base.strokes)
    if ink is None:
        return None
    cx = (ink[0] + ink[2]) / 2
    mark = parts[1]
    if mark == "\u0327":  # cedilla below the base line
        pts: list[list[tuple[float, float]]] = [
            [(0.0, 9.0), (0.0, 11.0), (2.0, 12.0), (0.0, 14.0), (-2.0, 13.5)]
        ]
        dy = 0.0
    else:
        pts = _ACCENTS[mark]
        top = ink[1] * _UNITS + _BASE  # top of the base glyph in Hershey units
        dy = top - 2.0  # two units of clearance above the letter
    extra = tuple(tuple((cx + x / _UNITS, (y + dy - _BASE) / _UNITS) for x, y in s) for s in pts)
    return Glyph(base.strokes + extra, base.advance)


def _joined(glyphs: list[Glyph]) -> Glyph:
    """Several glyphs as one, side by side (a compatibility sequence such as № → No)."""
    strokes: list[Stroke] = []
    x = 0.0
    for g in glyphs:
        strokes.extend(tuple((x + px, py) for px, py in st) for st in g.strokes)
        x += g.advance
    return Glyph(tuple(strokes), x)


@lru_cache(maxsize=1024)
def _lookup(ch: str) -> Glyph | None:
    """The glyph for one character, or ``None`` if the lettering cannot draw it."""
    ch = _ALIASES.get(ch, ch)
    synth = _synth(ch)
    if synth is not None:
        return synth
    if " " <= ch <= "~":
        return _from_hershey("futural", ch)
    if ch in _GREEK_KEYS:
        return _from_hershey("greek", _GREEK_KEYS[ch])
    if ch in _MATH_KEYS:
        return _from_hershey("mathlow", _MATH_KEYS[ch])
    if ch in _CYRILLIC_KEYS:
        return _from_hershey("cyrillic", _CYRILLIC_KEYS[ch])
    if ch in _CYRILLIC_EXTRA:
        return _from_hershey(*_CYRILLIC_EXTRA[ch])
    category = unicodedata.category(ch)
    if category in ("Cc", "Cf") or ch.isspace():  # controls and format characters: a space
        return _from_hershey("futural", " ")
    if category.startswith("C"):  # surrogates, private use, unassigned
        return None
    accented = _accented(ch)
    if accented is not None:
        return accented
    compat = unicodedata.normalize("NFKD", ch)
    if compat != ch and len(compat) == 1:
        return _lookup(compat)
    if compat != ch and len(compat) <= 4:  # a compatibility sequence: № → No, ﬁ → fi, ½ → 1/2
        parts = [_lookup(c) for c in compat]
        if all(g is not None for g in parts):
            return _joined([g for g in parts if g is not None])
    return None


def glyph(ch: str) -> Glyph:
    """The glyph for one character (see the module docstring for the sources).

    Raises :class:`~drafting.core.errors.LetteringError` for a character the lettering cannot draw.
    """
    g = _lookup(ch)
    if g is None:
        raise LetteringError(ch, [ch])
    return g


def undrawable(text: str) -> list[str]:
    """The characters of ``text`` the lettering cannot draw, each once, in order of appearance."""
    return list(dict.fromkeys(ch for ch, _ in runs(_nfc(text)) if _lookup(ch) is None))


def _nfc(text: str) -> str:
    """``text`` composed (NFC): a letter followed by a combining accent becomes the accented letter."""
    return text if unicodedata.is_normalized("NFC", text) else unicodedata.normalize("NFC", text)


def _ink(strokes: tuple[Stroke, ...]) -> tuple[float, float, float, float] | None:
    pts = [p for s in strokes for p in s]
    if not pts:
        return None
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    return min(xs), min(ys), max(xs), max(ys)


# --- text layout --------------------------------------------------------------------------


def runs(text: str) -> list[tuple[str, int]]:
    """The characters of ``text`` with their level: 0 normal, -1 subscript, +1 superscript.

    ``_x`` subscripts one character, ``_{xy}`` a group, ``\\_`` is a literal underscore; Unicode
    subscript and superscript characters map to their base characters at level -1 / +1.
    """
    return [(ch, level) for ch, level, _ in _parse(text)]


def _parse(text: str) -> list[tuple[str, int, int]]:
    """:func:`runs` with, for each character, the index in ``text`` just after the markup that
    gave it (one index for all the characters of a ``_{…}`` group). Linear in ``len(text)``."""
    out: list[tuple[str, int, int]] = []
    i, n = 0, len(text)
    close = -2  # the first "}" at or after i + 2 once looked up (-1: there is none)
    while i < n:
        ch = text[i]
        if ch == "\\" and i + 1 < n and text[i + 1] == "_":
            out.append(("_", 0, i + 2))
            i += 2
            continue
        if ch == "_" and i + 1 < n:
            if text[i + 1] == "{":
                if close != -1 and close < i + 2:
                    close = text.find("}", i + 2)
                end = close
                if end > i + 2:
                    out.extend((c, -1, end + 1) for c in text[i + 2 : end])
                    i = end + 1
                    continue
            elif not text[i + 1].isspace():
                out.append((text[i + 1], -1, i + 2))
                i += 2
                continue
        if ch in _SUBSCRIPTS:
            out.append((_SUBSCRIPTS[ch], -1, i + 1))
        elif ch in _SUPERSCRIPTS:
            out.append((_SUPERSCRIPTS[ch], 1, i + 1))
        else:
            out.append((ch, 0, i + 1))
        i += 1
    return out


def _scale(level: int) -> float:
    return 1.0 if level == 0 else SUB_SCALE


def composed(text: str) -> str:
    """``text`` as the lettering draws it: composed (NFC), so that e + U+0301 is é."""
    return _nfc(text)


@lru_cache(maxsize=64)
def cut_points(text: str) -> tuple[tuple[int, float], ...]:
    """Where ``text`` may be cut, and the advance there: ``(i, a)`` for every ``i`` such that
    ``text[:i]`` ends after a whole drawn character (never inside ``_{…}``, ``_x`` or ``\\_``),
    ``a`` the advance of ``text[:i]`` at height 1, exactly as :func:`advance` adds it up; the
    first point is ``(0, 0.0)``. ``text`` must be :func:`composed`. Linear in ``len(text)``.

    Raises :class:`~drafting.core.errors.LetteringError` if ``text`` has characters that cannot be drawn.
    """
    parsed = _parse(text)
    bad = [ch for ch, _, _ in parsed if _lookup(ch) is None]
    if bad:
        raise LetteringError(text, list(dict.fromkeys(bad)))
    out: list[tuple[int, float]] = [(0, 0.0)]
    x = 0.0
    for k, (ch, level, end) in enumerate(parsed):
        g = _lookup(ch)
        assert g is not None
        x += g.advance * _scale(level)
        if k + 1 == len(parsed) or parsed[k + 1][2] != end:
            out.append((end, x))
    return tuple(out)


@lru_cache(maxsize=4096)
def _layout(text: str) -> tuple[tuple[tuple[Stroke, ...], float], tuple[float, float, float, float] | None]:
    """Strokes of ``text`` at h = 1 (x from 0 at the start, base line y = 0) and its ink box."""
    chars = runs(_nfc(text))
    glyphs = [_lookup(ch) for ch, _ in chars]
    if None in glyphs:
        raise LetteringError(
            text, list(dict.fromkeys(ch for (ch, _), g in zip(chars, glyphs, strict=True) if g is None))
        )
    strokes: list[Stroke] = []
    x = 0.0
    for (_ch, level), g in zip(chars, glyphs, strict=True):
        assert g is not None
        if level == 0:
            s, dy = 1.0, 0.0
        elif level < 0:
            s, dy = SUB_SCALE, SUB_DROP
        else:
            s, dy = SUB_SCALE, -SUP_RAISE
        for st in g.strokes:
            strokes.append(tuple((x + px * s, dy + py * s) for px, py in st))
        x += g.advance * s
    return (tuple(strokes), x), _ink(tuple(strokes))


@lru_cache(maxsize=4096)
def glyph_runs(text: str) -> tuple[tuple[str, float, float, float], ...]:
    """The glyphs of ``text`` that have strokes, each as ``(character, x, dy, s)``: drawn scaled
    by ``s`` (a sub- or superscript's size) with its origin at (x, dy) in the units of the cap
    height, as :func:`place` places the text's strokes (its ``unit`` and ``origin``)."""
    out: list[tuple[str, float, float, float]] = []
    x = 0.0
    for ch, level in runs(_nfc(text)):
        g = glyph(ch)
        s, dy = (1.0, 0.0) if level == 0 else (SUB_SCALE, SUB_DROP) if level < 0 else (SUB_SCALE, -SUP_RAISE)
        if g.strokes:
            out.append((ch, x, dy, s))
        x += g.advance * s
    return tuple(out)


def _check_height(height_mm: float, allow_small: bool) -> None:
    if not height_mm > 0:
        raise ValueError(f"lettering height must be > 0 mm, got {height_mm!r}")
    if height_mm < MIN_HEIGHT_MM - 1e-9 and not allow_small:
        raise ValueError(
            f"lettering height {height_mm:g} mm is below the {MIN_HEIGHT_MM:g} mm minimum for plates "
            "(pass allow_small=True only for marks that are not plate lettering)"
        )


def advance(text: str, height_mm: float) -> float:
    """The advance width (mm) of ``text``: where the next character would start."""
    (_, adv), _ = _layout(text)
    return adv * height_mm


def stroke_width(height_mm: float) -> float:
    """The stroke thickness d (mm) for lettering of cap height ``height_mm`` (ISO 3098 type B)."""
    return round(height_mm * STROKE_RATIO, 3)


def measure(text: str, height_mm: float, *, allow_small: bool = False) -> tuple[float, float]:
    """Width and height (mm) of the ink box of ``text``, strokes' half-width included."""
    _check_height(height_mm, allow_small)
    _, ink = _layout(text)
    d = stroke_width(height_mm)
    if ink is None:
        return 0.0, 0.0
    return (ink[2] - ink[0]) * height_mm + d, (ink[3] - ink[1]) * height_mm + d


def _f(v: float) -> str:
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


@record
class Placed:
    """Lettering placed on the sheet: the strokes in glyph units (see :func:`_layout`), drawn at
    ``origin + unit · (px, py)`` (mm), and the ink box (x, y, w, h) including the stroke width."""

    strokes: tuple[Stroke, ...]
    origin: tuple[float, float]
    unit: float
    bbox: tuple[float, float, float, float]


def place(
    text: str,
    x: float,
    y: float,
    height_mm: float,
    anchor: Anchor = "start",
    *,
    allow_small: bool = False,
) -> Placed:
    """``text`` lettered at cap height ``height_mm`` with (x, y) at ``anchor``.

    ``anchor`` says what (x, y) is. ``"start"``, ``"middle"``, ``"end"``: a point on the base line
    at the start, middle or end of the advance (as SVG's ``text-anchor``). A compass point
    (``"nw"``, ``"n"``, ``"ne"``, ``"w"``, ``"c"``, ``"e"``, ``"sw"``, ``"s"``, ``"se"``): that point
    of the ink box, so that ``anchor="c"`` centres the drawn strokes on (x, y). Text with no ink
    (spaces) has no strokes and a zero-size box at the anchor.
    """
    _check_height(height_mm, allow_small)
    (strokes, adv), ink = _layout(text)
    h = height_mm
    half = stroke_width(h) / 2
    if ink is None:
        return Placed((), (x, y), h, (round(x, 3), round(y, 3), 0.0, 0.0))
    ix0, iy0, ix1, iy1 = ink[0] * h - half, ink[1] * h - half, ink[2] * h + half, ink[3] * h + half
    if anchor in ("start", "middle", "end"):
        ox = x - {"start": 0.0, "middle": adv * h / 2, "end": adv * h}[anchor]
        oy = y
    else:
        if anchor not in ("nw", "n", "ne", "w", "c", "e", "sw", "s", "se"):
            raise ValueError(f"unknown anchor {anchor!r}")
        fx = 0.0 if "w" in anchor else 1.0 if "e" in anchor else 0.5
        fy = 0.0 if "n" in anchor else 1.0 if "s" in anchor else 0.5
        ox = x - (ix0 + fx * (ix1 - ix0))
        oy = y - (iy0 + fy * (iy1 - iy0))
    bx, by = round(ox + ix0, 3), round(oy + iy0, 3)
    box = (bx, by, round(round(ox + ix1, 3) - bx, 3), round(round(oy + iy1, 3) - by, 3))
    return Placed(strokes, (ox, oy), h, box)


@lru_cache(maxsize=2048)
def _stroke_points(
    text: str, x: float, y: float, height_mm: float, anchor: Anchor, allow_small: bool
) -> tuple[tuple[str, ...], tuple[float, float, float, float]]:
    """The strokes of ``text`` lettered as :func:`place` puts it, and its ink box. A stroke is
    its points as the SVG path data writes them: ``x,y`` in sheet mm to a micrometre without
    trailing zeros, joined by ``L`` (``"10.5,20L11,20.25"``; one point: a dot).

    Formatting the coordinates is most of what writing lettering costs (a table of figures has
    tens of thousands), so a coordinate that strokes share (the glyphs' base line, both ends of
    an upright stroke) is formatted once, and a text placed again (a label on every plate of a
    step series) is not formatted again."""
    pl = place(text, x, y, height_mm, anchor, allow_small=allow_small)
    ox, oy = pl.origin
    h = pl.unit
    xs: dict[float, str] = {}
    ys: dict[float, str] = {}
    out: list[str] = []
    for st in pl.strokes:
        pts: list[str] = []
        for px, py in st:
            sx = xs.get(px)
            if sx is None:
                sx = xs[px] = _f(ox + px * h)
            sy = ys.get(py)
            if sy is None:
                sy = ys[py] = _f(oy + py * h)
            pts.append(sx + "," + sy)
        out.append("L".join(pts))
    return tuple(out), pl.bbox


def text_path(
    text: str,
    x: float,
    y: float,
    height_mm: float,
    anchor: Anchor = "start",
    *,
    allow_small: bool = False,
) -> tuple[str, tuple[float, float, float, float]]:
    """The SVG path data of ``text`` lettered at cap height ``height_mm``, and its ink box.

    (x, y) and ``anchor`` as for :func:`place`. Returns ``(d, (bx, by, bw, bh))``: ``d`` to be
    stroked with width :func:`stroke_width`, round caps and joins, no fill; the box covers every
    stroke including its half-width. Text with no ink (spaces) gives ``""`` and a zero-size box.
    """
    strokes, bbox = _stroke_points(text, x, y, height_mm, anchor, allow_small)
    # a dot (a stroke of one point): a zero-length stroke drawn by its round caps
    return "".join([f"M{st}" if "L" in st else f"M{st}h0" for st in strokes]), bbox
