"""Two pieces kept on measurement, not by habit: ``drafting.core.record`` (end to end ``solve``
84 ms against 114 ms, ``build`` 237 ms against 348 ms with frozen slotted dataclasses) and the
PNG encoder of ``drafting.render.png`` (0.11 s against Pillow's 0.23 s on A3 at 150 dpi). Their
feature sets are frozen: a new need is met by the standard library or a well-kept package, not
by growing them. The PNG encoder is checked against Pillow's decoding in test_png_output.py."""

from __future__ import annotations

import inspect

from drafting.core import record
from drafting.render import png


def test_record_offers_what_it_offers_and_no_more() -> None:
    assert record.__all__ == ["FrozenInstanceError", "field", "fields", "record", "replace"]
    assert list(inspect.signature(record.record).parameters) == ["cls"]  # no options
    assert list(inspect.signature(record.field).parameters) == [
        "default",
        "default_factory",
        "init",
        "repr",
        "compare",
    ]


def test_the_png_encoder_offers_what_it_offers_and_no_more() -> None:
    public = sorted(
        n
        for n, v in vars(png).items()
        if inspect.isfunction(v) and not n.startswith("_") and v.__module__ == png.__name__
    )
    assert public == ["check_size", "encode", "largest_dpi", "png_size", "render_png", "svg_to_png"]
    assert list(inspect.signature(png.encode).parameters) == ["data", "width", "height", "stride", "dpi"]
