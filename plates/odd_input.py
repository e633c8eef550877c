"""The command line's small verdicts, in one line each: a ``SOURCE_DATE_EPOCH`` that is not a
sane integer (reportlab would die on it deep inside a PDF), the "did you mean" for a misspelt
command, and the exit status of a check whose graphical and analytic values disagree."""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Iterable
from typing import Any

from constructions.user_code import did_you_mean as did_you_mean  # re-exported for the CLI
from drafting.core.errors import UserError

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


def command_hint(message: str, commands: Iterable[str]) -> str:
    """``"; did you mean 'build'?"`` for argparse's "invalid choice" of a command, else ``""``."""
    wrong = re.search(r"invalid choice: '([^']*)'", message)
    if not wrong or "COMMAND" not in message:
        return ""
    hint = did_you_mean(wrong.group(1), commands)
    return "" if hint == ";" else hint


def disagree_status(report: Any) -> int:
    """1, with a ``DISAGREE`` line on stderr, when a check's graphical and analytic values differ
    beyond its tolerance (:meth:`constructions.checking.Report.disagreements`); else 0."""
    keys: list[str] = getattr(report, "disagreements", list)()
    if keys:
        print(f"monge: DISAGREE: graphical and analytic differ in {', '.join(keys)}", file=sys.stderr)
        return 1
    return 0
