"""Drawing scales: ISO 5455 preferred scales, forced ratios, and whether a drawing fits.

- :class:`Scale`: model units per sheet millimetre and the ratio text (``1:5``, ``2:1``).
- :func:`choose_scale`: the largest ISO 5455 preferred scale (:data:`PREFERRED`) at which an
  extent fits an area.
- :func:`parse_scale`: any forced ratio such as the ``1:3.852`` printed under Hashish & Shebl's
  Fig. 5.
- :func:`check_fit`: whether an extent fits at a forced scale, and the scale that would.

:mod:`drafting.sheet` re-exports every public name here.
"""

from __future__ import annotations

import math
import re

from drafting.core.errors import UserError
from drafting.core.record import record


@record
class Scale:
    """A drawing scale: ``model_per_mm`` model units per sheet millimetre, and its ratio text.

    ``1:5`` is ``Scale(5.0, "1:5")``; ``2:1`` is ``Scale(0.5, "2:1")``.
    """

    model_per_mm: float
    text: str

    def __post_init__(self) -> None:
        if not (self.model_per_mm > 0 and math.isfinite(self.model_per_mm)):
            raise ValueError(f"a scale needs model units per mm > 0, got {self.model_per_mm!r}")

    def to_sheet(self, model_length: float) -> float:
        """Sheet mm for a model length."""
        return model_length / self.model_per_mm

    def to_model(self, sheet_mm: float) -> float:
        """Model length for sheet mm."""
        return sheet_mm * self.model_per_mm


def number_text(v: float) -> str:
    """A short exact-looking decimal: 5 → "5", 3.852 → "3.852", 0.25 → "0.25"."""
    r = round(v, 9)
    if r == int(r) and abs(r) < 1e15:
        return str(int(r))
    return f"{r:.9f}".rstrip("0").rstrip(".")


def _preferred() -> list[tuple[float, str]]:
    """ISO 5455 preferred scales, from the largest enlargement to the smallest reduction."""
    out: list[tuple[float, str]] = []
    for k in range(9, -1, -1):
        for m in (5, 2, 1):
            if k == 0 and m == 1:
                continue
            if m * 10**k >= 2:
                out.append((1.0 / (m * 10**k), f"{m * 10**k}:1"))
    out.append((1.0, "1:1"))
    for k in range(0, 10):
        for m in (2, 5, 10):
            out.append((float(m * 10**k), f"1:{m * 10**k}"))
    return out


PREFERRED: tuple[tuple[float, str], ...] = tuple(_preferred())


def choose_scale(extent_w: float, extent_h: float, area_w: float, area_h: float) -> Scale:
    """The largest ISO 5455 preferred scale at which an extent (model units) fits an area (mm).

    Preferred scales: 50:1, 20:1, 10:1, 5:1, 2:1, 1:1, 1:2, 1:5, 1:10, 1:20, 1:50 … (and their
    decades). A zero extent fits at any scale: 1:1 is returned.
    """
    if extent_w < 0 or extent_h < 0 or not (area_w > 0 and area_h > 0):
        raise ValueError(f"extent {extent_w} x {extent_h} and area {area_w} x {area_h} mm must be positive")
    if extent_w == 0 and extent_h == 0:
        return Scale(1.0, "1:1")
    for model_per_mm, text in PREFERRED:
        if extent_w / model_per_mm <= area_w * (1 + 1e-12) and extent_h / model_per_mm <= area_h * (
            1 + 1e-12
        ):
            return Scale(model_per_mm, text)
    raise ValueError(f"extent {extent_w} x {extent_h} is too large for any scale down to 1:10^10")


_SCALE_RE = re.compile(r"\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*:\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*")
_ALLOWED = '"auto", "1:N" (a reduction) or "N:1" (an enlargement), N a number > 0, e.g. 1:5, 1:3.852, 2:1'


def parse_scale(text: str) -> Scale | None:
    """``"1:5"``, ``"1:3.852"``, ``"2:1"`` → a :class:`Scale`; ``"auto"`` → ``None``.

    Raises :class:`~drafting.core.errors.UserError` naming the value and the allowed forms.
    """
    if text.strip().lower() == "auto":
        return None
    m = _SCALE_RE.fullmatch(text)
    if not m:
        raise UserError(f"scale {text!r}: allowed forms are {_ALLOWED}")
    a, b = float(m.group(1)), float(m.group(2))
    if a <= 0 or b <= 0:
        raise UserError(f"scale {text!r}: both sides must be > 0; allowed forms are {_ALLOWED}")
    if a != 1 and b != 1:
        raise UserError(f"scale {text!r}: one side must be 1; allowed forms are {_ALLOWED}")
    return Scale(b / a, f"{number_text(a)}:{number_text(b)}")


@record
class Fit:
    """Whether an extent fits an area at a scale, its drawn size, and the scale that would fit."""

    fits: bool
    drawn_w: float
    drawn_h: float
    would_fit: Scale

    def message(self, scale: Scale, area_w: float, area_h: float) -> str:
        """The one-line reason a forced ``scale`` fails: drawn size, the area, the scale that fits.

        It speaks of scales and sizes only; the command line names its own options.
        """
        return (
            f"the drawing does not fit the sheet at {scale.text}: it would be {self.drawn_w:.1f} x "
            f"{self.drawn_h:.1f} mm, the drawing area is {area_w:.1f} x {area_h:.1f} mm; "
            f"use a scale of {self.would_fit.text} or smaller (or the automatic scale)"
        )


def check_fit(extent_w: float, extent_h: float, area_w: float, area_h: float, scale: Scale) -> Fit:
    """Whether an extent (model units) fits an area (mm) at ``scale``; else the scale that fits."""
    dw, dh = scale.to_sheet(extent_w), scale.to_sheet(extent_h)
    ok = dw <= area_w * (1 + 1e-12) and dh <= area_h * (1 + 1e-12)
    return Fit(ok, dw, dh, choose_scale(extent_w, extent_h, area_w, area_h))
