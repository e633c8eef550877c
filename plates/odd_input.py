"""Odd input met early, in one line each: a ``SOURCE_DATE_EPOCH`` that is not a sane integer
(reportlab would die on it deep inside a PDF), and the "did you mean" for a misspelt name."""

from __future__ import annotations

import os

from constructions.guard import did_you_mean as did_you_mean  # re-exported for the CLI
from drafting.errors import UserError

#: 9999-12-31T23:59:59Z: the last second a PDF date (and reportlab) can hold
MAX_EPOCH = 253402300799


def check_source_date_epoch() -> None:
    """Refuse ``SOURCE_DATE_EPOCH`` unless it is a whole number of seconds, 0 to 9999-12-31."""
    text = os.environ.get("SOURCE_DATE_EPOCH")
    if text is None or text == "":
        return
    t = text.strip()
    if not (t.isascii() and t.isdigit() and int(t) <= MAX_EPOCH):
        raise UserError(
            f"SOURCE_DATE_EPOCH={text!r}: must be a whole number of seconds since 1970-01-01 UTC, "
            f"0 to {MAX_EPOCH} (e.g. 1700000000), or unset"
        )
