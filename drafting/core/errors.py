"""The error hierarchy of Monge.

Every error a user can cause is a :class:`UserError`: the CLI prints its message on one line and
exits with status 2. Geometric failures of a drafting operation are :class:`GeometryError`
subclasses whose message names the elements and values involved.
"""

from __future__ import annotations


class MongeError(Exception):
    """Base of every error Monge raises on purpose."""


class UserError(MongeError, ValueError):
    """Bad input from the user: reported as one line, exit status 2 (a :class:`ValueError` to
    Python callers of :mod:`plates.api`)."""


class ParamError(UserError):
    """A parameter has a value that is not allowed.

    The message names the parameter, the value given, and what is allowed.
    """

    def __init__(self, key: str, value: object, allowed: str) -> None:
        self.key = key
        self.value = value
        self.allowed = allowed
        super().__init__(f"parameter {key}={_show(value)}: {allowed}")


class LetteringError(UserError):
    """Text has characters the stroke lettering cannot draw (CJK, emoji, unassigned code points …).

    ``text`` is the text, ``chars`` the characters that cannot be drawn, each once, in order.
    The message shows the text (cut at 60 characters) and names each character with its code
    point.
    """

    def __init__(self, text: str, chars: list[str]) -> None:
        self.text = text
        self.chars = chars
        shown = text if len(text) <= 60 else text[:59] + "…"
        names = ", ".join(f"{c!r} (U+{ord(c):04X})" for c in chars[:8])
        if len(chars) > 8:
            names += f" and {len(chars) - 8} more"
        super().__init__(
            f"text {shown!r} has characters the stroke lettering cannot draw: {names}; "
            "use Latin, Greek or Russian Cyrillic letters, digits and common signs"
        )

    def __reduce__(self) -> tuple[type[LetteringError], tuple[str, list[str]]]:
        return (type(self), (self.text, self.chars))


class FreeTextError(LetteringError):
    """Free text (a name, a title) has characters the free-text font cannot draw.

    ``text`` is the text, ``chars`` the characters, each once, in order; ``supported`` names the
    scripts that can be drawn. The message names each character as ``U+XXXX NAME``.
    """

    def __init__(self, text: str, chars: list[str], supported: str = "") -> None:
        self.text = text
        self.chars = chars
        self.supported = supported
        shown = text if len(text) <= 60 else text[:59] + "…"
        names = ", ".join(_char_name(c) for c in chars[:8])
        if len(chars) > 8:
            names += f" and {len(chars) - 8} more"
        UserError.__init__(
            self,
            f"text {shown!r} has {'a character' if len(chars) == 1 else 'characters'} that Monge's "
            f"fonts cannot draw: {names}; names and titles may use {supported or 'the covered scripts'}",
        )

    def __reduce__(self) -> tuple[type[FreeTextError], tuple[str, list[str], str]]:  # type: ignore[override]
        return (type(self), (self.text, self.chars, self.supported))


def _char_name(ch: str) -> str:
    """``U+4E2D CJK UNIFIED IDEOGRAPH-4E2D``: a character by its code point and Unicode name."""
    import unicodedata

    name = unicodedata.name(ch, "")
    if not name:
        name = {"Co": "private use", "Cn": "unassigned", "Cs": "surrogate", "Cc": "control"}.get(
            unicodedata.category(ch), "unnamed"
        )
        name = f"({name})"
    return f"U+{ord(ch):04X} {name}"


class OutputError(UserError, OSError):
    """An output file cannot be written: ``path`` and the ``reason`` (no space left, not a folder …).

    The message is one line, ``cannot write PATH: REASON``. Also an :class:`OSError`, so that
    code catching OS errors around writing still catches it.
    """

    def __init__(self, path: str, reason: str) -> None:
        self.path = path
        self.reason = reason
        super().__init__(f"cannot write {path}: {reason}")

    def __reduce__(self) -> tuple[type[OutputError], tuple[str, str]]:
        return (type(self), (self.path, self.reason))


class ImageSizeError(UserError):
    """A raster image would be too large at the dpi asked for.

    ``dpi`` the resolution asked for, ``width_px`` × ``height_px`` the image it would give,
    ``max_dpi`` the largest whole dpi within the limits (``None`` if unknown). The message starts
    with ``dpi N:`` and names the size, the limit and the largest dpi; it assumes no option name.
    """

    def __init__(self, dpi: float, width_px: int, height_px: int, max_dpi: int | None, message: str) -> None:
        self.dpi = dpi
        self.width_px = width_px
        self.height_px = height_px
        self.max_dpi = max_dpi
        super().__init__(message)

    def __reduce__(self) -> tuple[type[ImageSizeError], tuple[float, int, int, int | None, str]]:
        return (type(self), (self.dpi, self.width_px, self.height_px, self.max_dpi, str(self)))


class GeometryError(MongeError, ArithmeticError):
    """A drafting operation cannot be carried out on the given elements."""


class NoIntersection(GeometryError):
    """Two elements do not meet."""


class Parallel(NoIntersection):
    """Two lines (or a line and a plane) are parallel: no proper intersection."""


class Tangent(GeometryError):
    """Two elements touch within tolerance: the intersection is ill-conditioned."""


class ViewMismatch(GeometryError):
    """An operation joins elements of different views (e.g. a plan point to an elevation point)."""


def _show(value: object) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, (tuple, list)):
        return ",".join(_show(v) for v in value)
    return str(value)
