"""Free text in any script the shipped font covers: names, titles, authors, institutions.

The drawing's lettering is ISO 3098 stroke lettering (:mod:`drafting.sheet.lettering`); its Hershey glyphs
draw Latin with the common accents, Greek and Russian Cyrillic. Free text, what a user types into
a title block or a class list, may be in any language: ``Łukasz Wróblewski``, ``Groß``, ``Nguyễn
Thị Ánh``, ``Σωκράτης``, ``Ілля``, ``יעל כהן``, ``محمد عبد المسيح``. A value the stroke lettering
can draw whole is lettered with strokes as before (the same bytes); any other is **set in outlines
of DejaVu Sans** and drawn as a filled path (:class:`drafting.sheet.paper.FilledPath`), which every
backend draws as ordinary geometry: no font is needed on the reader's machine, and no system font
is ever read.

Scripts: Latin with every diacritic (Vietnamese included), Greek (polytonic included), Cyrillic,
Hebrew and Arabic (:data:`SUPPORTED`). A character outside the font raises
:class:`~drafting.core.errors.FreeTextError` naming it as ``U+4E2D CJK UNIFIED IDEOGRAPH-4E2D``.

How it is set
-------------
1. The text is composed (NFC) and split into runs by a minimal Unicode bidirectional algorithm
   (UAX #9 rules P2–P3, W1–W7, N1–N2, I1–I2, L1–L2 on the classes of
   :func:`unicodedata.bidirectional`, no explicit embeddings: enough for a name or a title that
   mixes one right-to-left script with Latin, digits and punctuation). :func:`bidi_levels` gives the
   embedding level of each character, :func:`visual_runs` the runs in visual order.
2. Each run is shaped by HarfBuzz (``uharfbuzz``) in its direction, with the whole text as context
   (Arabic letters join across a run boundary; HarfBuzz mirrors brackets in a right-to-left run).
3. The glyphs' outlines are drawn by HarfBuzz, their quadratic curves written as the cubic ones
   that draw them exactly, and scaled so that the cap height (the height of ``H``) is the
   lettering height, as the stroke lettering's is; coordinates are sheet mm, y down, rounded to
   0.001 mm.

Text set in outlines is taken literally: the stroke lettering's markup (``_x`` subscripts) is not
interpreted there, since a name or a title has none.

The font is ``drafting/sheet/data/DejaVuSans-free-text.ttf`` (:data:`FONT_FILE`): DejaVu Sans 2.37
subset to :data:`RANGES` by ``tools/make_font.py``, under its licence (Bitstream Vera and Arev
terms, ``DejaVuSans-LICENSE.txt`` beside it). ``uharfbuzz`` is imported on the first text that
needs it, so that a plate lettered in ASCII never loads it. (fontTools, which subsets the font, is
not needed at run time: HarfBuzz reads the cmap and draws the outlines itself, and reading the font
with fontTools as well cost 2.5 times HarfBuzz's import and load, measured here.)
"""

from __future__ import annotations

import unicodedata
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path
from typing import Any

from drafting.core.errors import FreeTextError
from drafting.sheet import lettering
from drafting.sheet.paper import FilledPath, Lettering

__all__ = [
    "FONT_FILE",
    "LICENSE_FILE",
    "RANGES",
    "SUPPORTED",
    "advance",
    "bidi_levels",
    "check",
    "fit_line",
    "is_rtl",
    "letter",
    "needs_outlines",
    "set_text",
    "shaped_advance",
    "visual_runs",
    "visual_text",
]

FONT_FILE = Path(__file__).with_name("data") / "DejaVuSans-free-text.ttf"
LICENSE_FILE = Path(__file__).with_name("data") / "DejaVuSans-LICENSE.txt"

#: The scripts free text may use (the message of :class:`~drafting.core.errors.FreeTextError`).
SUPPORTED = "Latin (with every diacritic, Vietnamese included), Greek, Cyrillic, Hebrew and Arabic"

#: The code point ranges kept in the shipped font (what the font has of them).
RANGES: tuple[tuple[int, int], ...] = (
    (0x0020, 0x007E),  # Basic Latin
    (0x00A0, 0x024F),  # Latin-1 Supplement, Latin Extended-A and -B
    (0x02B0, 0x02FF),  # spacing modifier letters (ʻ ʼ in names)
    (0x0300, 0x036F),  # combining diacritical marks
    (0x0370, 0x03FF),  # Greek and Coptic
    (0x0400, 0x052F),  # Cyrillic and its supplement
    (0x0590, 0x05FF),  # Hebrew
    (0x0600, 0x06FF),  # Arabic
    (0x0750, 0x077F),  # Arabic Supplement
    (0x1E00, 0x1EFF),  # Latin Extended Additional (Vietnamese)
    (0x1F00, 0x1FFF),  # Greek Extended (polytonic)
    (0x2000, 0x206F),  # general punctuation
    (0x20A0, 0x20BF),  # currency signs
    (0x2100, 0x218F),  # letterlike symbols, number forms (№, ½)
    (0x2212, 0x2212),  # minus sign
    (0xFB00, 0xFB4F),  # alphabetic presentation forms (ﬁ, Hebrew)
    (0xFB50, 0xFDFF),  # Arabic presentation forms A
    (0xFE70, 0xFEFF),  # Arabic presentation forms B
)

_R = frozenset(("R", "AL"))
_NEUTRAL = frozenset(
    ("B", "S", "WS", "ON", "BN", "LRE", "RLE", "LRO", "RLO", "PDF", "LRI", "RLI", "FSI", "PDI")
)


# --- the bidirectional algorithm (a minimal UAX #9) --------------------------------------------


def bidi_levels(text: str) -> tuple[int, list[int]]:
    """The paragraph level (0 left-to-right, 1 right-to-left: its first strong character, rules
    P2–P3) and the resolved embedding level of each character of ``text`` (rules W1–W7, N0–N2,
    I1–I2, L1), without explicit embeddings, overrides or isolates (their controls are neutral).

    >>> bidi_levels("abc")
    (0, [0, 0, 0])
    >>> bidi_levels("שלום 12")
    (1, [1, 1, 1, 1, 1, 2, 2])
    """
    classes = [unicodedata.bidirectional(ch) or "L" for ch in text]
    base = next((1 if c in _R else 0 for c in classes if c in ("L", "R", "AL")), 0)
    sor = "R" if base else "L"
    t = list(classes)
    n = len(t)
    # W1: a non-spacing mark takes the type of the character before it
    for i in range(n):
        if t[i] == "NSM":
            t[i] = t[i - 1] if i else sor
    # W2: European digits after Arabic letters are Arabic digits; W3: AL is R
    last = sor
    for i in range(n):
        if t[i] in ("L", "R", "AL"):
            last = t[i]
        elif t[i] == "EN" and last == "AL":
            t[i] = "AN"
    t = ["R" if c == "AL" else c for c in t]
    # W4: one separator between two numbers of a kind joins them
    for i in range(1, n - 1):
        if t[i] == "ES" and t[i - 1] == "EN" and t[i + 1] == "EN":
            t[i] = "EN"
        elif t[i] == "CS" and t[i - 1] == t[i + 1] and t[i - 1] in ("EN", "AN"):
            t[i] = t[i - 1]
    # W5: terminators (%, $, °) next to European digits are European digits
    i = 0
    while i < n:
        if t[i] == "ET":
            j = i
            while j < n and t[j] == "ET":
                j += 1
            if (i and t[i - 1] == "EN") or (j < n and t[j] == "EN"):
                t[i:j] = ["EN"] * (j - i)
            i = j
        else:
            i += 1
    # W6: other separators and terminators are neutral; W7: European digits after L are L
    t = ["ON" if c in ("ES", "ET", "CS") else c for c in t]
    last = sor
    for i in range(n):
        if t[i] in ("L", "R"):
            last = t[i]
        elif t[i] == "EN" and last == "L":
            t[i] = "L"
    # N0: a bracket pair takes the direction it encloses, or, enclosing only the other one, its context's
    e = "R" if base else "L"
    for o, c in _bracket_pairs(text, t):  # (opening, closing) indices
        inside = {_strong(x) for x in t[o + 1 : c]} - {None}
        if not inside:
            continue
        if e in inside:
            d = e
        else:
            d = next((sd for x in reversed(t[:o]) if (sd := _strong(x))), "R" if base else "L")
        for k in (o, c):
            t[k] = d
            k += 1
            while k < n and classes[k] == "NSM":  # marks on a bracket follow it
                t[k] = d
                k += 1
    # N1–N2: a run of neutrals between two strong types of one direction takes it, else the base
    eor = sor
    i = 0
    while i < n:
        if t[i] in _NEUTRAL:
            j = i
            while j < n and t[j] in _NEUTRAL:
                j += 1
            before = sor if i == 0 else ("L" if t[i - 1] == "L" else "R")
            after = eor if j == n else ("L" if t[j] == "L" else "R")
            t[i:j] = [before if before == after else ("R" if base else "L")] * (j - i)
            i = j
        else:
            i += 1
    # I1–I2: implicit levels
    levels = []
    for ty in t:
        if base == 0:
            levels.append(1 if ty == "R" else 2 if ty in ("AN", "EN") else 0)
        else:
            levels.append(2 if ty in ("L", "EN", "AN") else 1)
    # L1: trailing white space (and segment separators) at the paragraph level
    k = n
    while k and classes[k - 1] in ("WS", "S", "B", "BN"):
        k -= 1
        levels[k] = base
    return base, levels


_OPENING = {"(": ")", "[": "]", "{": "}"}


def _strong(t: str) -> str | None:
    """The direction a resolved type counts as for N0–N1 (numbers count as right to left)."""
    return "L" if t == "L" else "R" if t in ("R", "EN", "AN") else None


def _bracket_pairs(text: str, types: list[str]) -> list[tuple[int, int]]:
    """The bracket pairs of ``text`` (rule BD16: a stack of 63 openings; a closing bracket pairs
    with the nearest open one of its kind, closing those above it), sorted by their opening."""
    stack: list[tuple[str, int]] = []
    pairs = []
    for i, ch in enumerate(text):
        if types[i] != "ON":
            continue
        if ch in _OPENING:
            if len(stack) == 63:
                break
            stack.append((_OPENING[ch], i))
        else:
            for depth in range(len(stack) - 1, -1, -1):
                if stack[depth][0] == ch:
                    pairs.append((stack[depth][1], i))
                    del stack[depth:]
                    break
    return sorted(pairs)


def visual_runs(text: str) -> list[tuple[int, int, int]]:
    """The level runs of ``text`` as ``(start, end, level)`` (logical indices), in visual order
    from left to right (rule L2: from the highest level down to the lowest odd level, every
    maximal sequence of runs at that level or higher is reversed).

    >>> visual_runs("abc שלום def")
    [(0, 4, 0), (4, 8, 1), (8, 12, 0)]
    """
    _, levels = bidi_levels(text)
    runs: list[tuple[int, int, int]] = []
    for i, lv in enumerate(levels):
        if runs and runs[-1][2] == lv:
            runs[-1] = (runs[-1][0], i + 1, lv)
        else:
            runs.append((i, i + 1, lv))
    if not runs:
        return runs
    top = max(r[2] for r in runs)
    low = min((r[2] for r in runs if r[2] % 2), default=top + 1)
    for lv in range(top, low - 1, -1):
        i = 0
        while i < len(runs):
            if runs[i][2] >= lv:
                j = i
                while j < len(runs) and runs[j][2] >= lv:
                    j += 1
                runs[i:j] = runs[i:j][::-1]
                i = j
            else:
                i += 1
    return runs


def visual_text(text: str) -> str:
    """The characters of ``text`` (composed) in visual order, left to right: each right-to-left
    run reversed, its brackets mirrored (what a PDF's text layer holds for a text extractor).

    >>> visual_text("abc שלום (1)")
    'abc (1) םולש'
    """
    text = _prepared(text)
    out = []
    for start, end, level in visual_runs(text):
        run = text[start:end]
        out.append("".join(_MIRROR.get(ch, ch) for ch in reversed(run)) if level % 2 else run)
    return "".join(out)


_MIRROR = dict(zip("()[]{}<>«»‹›", ")(][}{><»«›‹", strict=True))


def is_rtl(text: str) -> bool:
    """Whether ``text`` is a right-to-left paragraph (its first strong character is Hebrew or Arabic)."""
    return bidi_levels(_prepared(text))[0] == 1


# --- the font --------------------------------------------------------------------------------


class _Font:
    """The shipped font as HarfBuzz reads it: the font (scale: font units), the code points it
    maps, and its cap height (the top of ``H``, font units)."""

    def __init__(self, data: bytes) -> None:
        import uharfbuzz as hb

        face = hb.Face(data)
        self.hb = hb.Font(face)
        self.unicodes = frozenset(face.unicodes)
        h = self.hb.get_nominal_glyph(ord("H"))
        self.cap = float(self.hb.get_glyph_extents(h).y_bearing)


@lru_cache(maxsize=1)
def _font() -> _Font:
    """The shipped font, read on the first text set in outlines."""
    try:
        data = FONT_FILE.read_bytes()
    except FileNotFoundError:
        raise RuntimeError(
            f"the free-text font {FONT_FILE} is missing: the installation lacks the package data "
            "drafting/sheet/data/DejaVuSans-free-text.ttf (in a checkout, python tools/make_font.py writes it)"
        ) from None
    return _Font(data)


def _prepared(text: str) -> str:
    """``text`` composed (NFC), with tabs, line breaks and other white space as plain spaces."""
    text = unicodedata.normalize("NFC", text)
    return "".join(" " if ch.isspace() else ch for ch in text)


def _missing(text: str) -> list[str]:
    """The characters of ``text`` the font cannot draw, each once, in order."""
    cmap = _font().unicodes
    bad = []
    for ch in text:
        if ord(ch) in cmap:
            continue
        cat = unicodedata.category(ch)
        if cat == "Cf" or (cat == "Mn" and unicodedata.combining(ch)):
            continue  # format controls (ZWNJ, LRM …) are not drawn; marks are checked after shaping
        bad.append(ch)
    return list(dict.fromkeys(bad))


def check(text: str) -> None:
    """Raise :class:`~drafting.core.errors.FreeTextError` if the font cannot draw every character of ``text``."""
    bad = _missing(_prepared(text))
    if bad:
        raise FreeTextError(text, bad, SUPPORTED)


def needs_outlines(text: str) -> bool:
    """Whether ``text`` must be set in outlines: the stroke lettering cannot draw all of it."""
    return not text.isascii() and bool(lettering.undrawable(text))


def advance(text: str, height_mm: float) -> float:
    """The advance width (mm) of ``text`` as :func:`letter` draws it (strokes or outlines)."""
    if needs_outlines(text):
        return shaped_advance(text, height_mm)
    return lettering.advance(text, height_mm)


def letter(
    text: str, x: float, y: float, height_mm: float, anchor: lettering.Anchor = "start"
) -> Lettering | FilledPath:
    """``text`` as sheet furniture: stroke :class:`~drafting.sheet.paper.Lettering` when the stroke
    lettering can draw it whole (the same output as before), else set in outlines
    (:func:`set_text`)."""
    if needs_outlines(text):
        return set_text(text, x, y, height_mm, anchor)
    return Lettering(text, x, y, height_mm, anchor)


# --- shaping ---------------------------------------------------------------------------------

#: A shaped glyph: its id in the font, and its origin's x, y in font units from the text's start on
#: the base line.
_Glyph = tuple[int, float, float]


@lru_cache(maxsize=1024)
def _shape(text: str) -> tuple[tuple[_Glyph, ...], float]:
    """The glyphs of ``text`` (prepared) in visual order from left to right, and the advance (font units)."""
    import uharfbuzz as hb

    check(text)
    hb_font = _font().hb
    codepoints = [ord(ch) for ch in text]
    glyphs: list[_Glyph] = []
    x = 0.0
    for start, end, level in visual_runs(text):
        buf = hb.Buffer()
        buf.add_codepoints(codepoints, start, end - start)
        # a fixed language: HarfBuzz would otherwise take the process's locale (LANG), and the
        # font's language-specific forms (locl) would make the bytes depend on the machine
        buf.language = "und"
        buf.direction = "rtl" if level % 2 else "ltr"
        buf.guess_segment_properties()  # the script, from the run's letters
        hb.shape(hb_font, buf, {})
        infos = buf.glyph_infos
        if any(info.codepoint == 0 for info in infos):
            raise FreeTextError(text, _notdef_chars(text, start, end, infos), SUPPORTED)
        for info, pos in zip(infos, buf.glyph_positions, strict=True):
            glyphs.append((info.codepoint, x + pos.x_offset, float(pos.y_offset)))
            x += pos.x_advance
    return tuple(glyphs), x


def _notdef_chars(text: str, start: int, end: int, infos: list[Any]) -> list[str]:
    """The characters of the clusters HarfBuzz drew as .notdef (a mark the font lacks on a base it
    has): those of each such cluster that the font's cmap lacks, else the cluster's first."""
    starts = sorted({info.cluster for info in infos} | {end})
    bad: list[str] = []
    for info in infos:
        if info.codepoint != 0:
            continue
        stop = starts[starts.index(info.cluster) + 1]
        chars = text[info.cluster : stop]
        missing = [ch for ch in chars if ord(ch) not in _font().unicodes]
        bad.extend(missing or chars[:1])
    return list(dict.fromkeys(bad))


class _Pen:
    """Collects a glyph's contours as HarfBuzz draws them (font units, y up), each quadratic
    curve raised to the cubic one that draws it exactly (control points 2/3 of the way to the
    quadratic control point)."""

    def __init__(self) -> None:
        self.contours: list[list[tuple[float, ...]]] = []
        self.at = (0.0, 0.0)

    def moveTo(self, p: tuple[float, float]) -> None:
        self.contours.append([(float(p[0]), float(p[1]))])
        self.at = p

    def lineTo(self, p: tuple[float, float]) -> None:
        self.contours[-1].append((float(p[0]), float(p[1])))
        self.at = p

    def qCurveTo(self, q: tuple[float, float], p: tuple[float, float]) -> None:
        (x0, y0), (qx, qy), (x, y) = self.at, q, p
        c1 = (x0 + 2 * (qx - x0) / 3, y0 + 2 * (qy - y0) / 3)
        c2 = (x + 2 * (qx - x) / 3, y + 2 * (qy - y) / 3)
        self.contours[-1].append((*c1, *c2, float(x), float(y)))
        self.at = p

    def curveTo(self, c1: tuple[float, float], c2: tuple[float, float], p: tuple[float, float]) -> None:
        self.contours[-1].append(
            (float(c1[0]), float(c1[1]), float(c2[0]), float(c2[1]), float(p[0]), float(p[1]))
        )
        self.at = p

    def closePath(self) -> None:
        contour = self.contours[-1]
        if len(contour) > 2 and contour[-1] == contour[0]:
            contour.pop()  # a line back to the start: the closing of the contour draws it


@lru_cache(maxsize=1024)
def _outline(gid: int) -> tuple[tuple[tuple[float, ...], ...], ...]:
    """A glyph's contours in font units (y up): start point, then (x, y) lines and cubic
    (x1, y1, x2, y2, x, y) segments."""
    pen = _Pen()
    _font().hb.draw_glyph_with_pen(gid, pen)
    return tuple(tuple(c) for c in pen.contours if len(c) > 1)


def shaped_advance(text: str, height_mm: float) -> float:
    """The advance width (mm) of ``text`` set in outlines at cap height ``height_mm``."""
    text = _prepared(text)
    _, adv = _shape(text)
    return adv * height_mm / _font().cap


def _r(v: float) -> float:
    r = round(v, 3)
    return 0.0 if r == 0 else r


def set_text(text: str, x: float, y: float, height_mm: float, anchor: str = "start") -> FilledPath:
    """``text`` set in outlines at cap height ``height_mm``, (x, y) at ``anchor``, as a filled path.

    ``anchor`` as for :func:`drafting.sheet.lettering.place`: ``"start"``, ``"middle"``, ``"end"`` a point
    on the base line at the left end, the middle or the right end of the advance (whatever the
    text's direction: a right-to-left name set with ``"end"`` ends at x); a compass point that
    point of the ink box.

    Raises :class:`~drafting.core.errors.FreeTextError` for a character the font cannot draw.
    """
    prepared = _prepared(text)
    glyphs, adv = _shape(prepared)
    k = height_mm / _font().cap
    placed: list[tuple[tuple[float, ...], ...]] = []
    for gid, gx, gy in glyphs:
        for contour in _outline(gid):
            placed.append(
                tuple(
                    tuple((gx + seg[i]) * k if i % 2 == 0 else -(gy + seg[i]) * k for i in range(len(seg)))
                    for seg in contour
                )
            )
    xs = [s[i] for c in placed for s in c for i in range(0, len(s), 2)]
    ys = [s[i] for c in placed for s in c for i in range(1, len(s), 2)]
    ink = (min(xs), min(ys), max(xs), max(ys)) if xs else (0.0, 0.0, 0.0, 0.0)
    if anchor in ("start", "middle", "end"):
        ox = x - {"start": 0.0, "middle": adv * k / 2, "end": adv * k}[anchor]
        oy = y
    else:
        if anchor not in ("nw", "n", "ne", "w", "c", "e", "sw", "s", "se"):
            raise ValueError(f"unknown anchor {anchor!r}")
        fx = 0.0 if "w" in anchor else 1.0 if "e" in anchor else 0.5
        fy = 0.0 if "n" in anchor else 1.0 if "s" in anchor else 0.5
        ox = x - (ink[0] + fx * (ink[2] - ink[0]))
        oy = y - (ink[1] + fy * (ink[3] - ink[1]))
    contours = tuple(
        tuple(tuple(_r((ox if i % 2 == 0 else oy) + v) for i, v in enumerate(seg)) for seg in c)
        for c in placed
    )
    bx, by = _r(ox + ink[0]), _r(oy + ink[1])
    bbox = (bx, by, _r(_r(ox + ink[2]) - bx), _r(_r(oy + ink[3]) - by))
    return FilledPath(text, contours, bbox)


def fit_line(text: str, width: float, nominal: float, smallest: float = 2.5) -> tuple[str, float]:
    """The text and height (≥ ``smallest``, ≤ ``nominal``) at which ``text`` set in outlines fits
    ``width``, by the rule of :func:`drafting.sheet.title_block._fit_line`: lettered smaller (to 0.1 mm),
    then cut after the last whole character (a base letter with its marks) that leaves room for
    ``…``, which ends the text in its reading order."""
    import math

    adv = shaped_advance(text, nominal)
    if adv <= width:
        return text, nominal
    h = max(smallest, math.floor(nominal * width / adv * 10) / 10)
    if shaped_advance(text, h) <= width:
        return text, h
    text = _prepared(text)
    cuts = [i for i in range(1, len(text)) if not unicodedata.combining(text[i])]
    lo, hi = 0, len(cuts) - 1  # the longest prefix that fits (advance grows with the prefix)
    best = ""
    while lo <= hi:
        mid = (lo + hi) // 2
        head = text[: cuts[mid]].rstrip()
        if shaped_advance(head + "…", h) <= width:
            best, lo = head, mid + 1
        else:
            hi = mid - 1
    return best + "…", h


def wrap(lines: Sequence[str], width_mm: float, height: float = 3.5, indent: str = "  ") -> list[str]:
    """Lines broken at spaces so that each is at most ``width_mm`` long lettered at ``height``;
    a continued line starts with ``indent``. A single word longer than the width stays whole.
    A line the stroke lettering cannot draw is measured as free text set in outlines
    (:func:`advance`)."""
    out: list[str] = []
    for line in lines:
        cur = ""
        for w in line.split(" "):
            trial = f"{cur} {w}" if cur else w
            if cur and advance(trial, height) > width_mm:
                out.append(cur)
                cur = indent + w
            else:
                cur = trial
        out.append(cur)
    return out
