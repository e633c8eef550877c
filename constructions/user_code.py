"""A user's construction file is the user's code: when it fails, Monge says so.

:func:`guarded` wraps the callables of a :class:`~constructions.protocol.Construction` read from
a file (``monge build ./mine.py``): an exception it raises, a ``sys.exit`` it calls, a result of
the wrong type or a result that is not a finite number becomes a
:class:`~drafting.core.errors.UserError` naming the file, the line in it and the exception, instead
of "a bug in Monge". A :class:`~drafting.core.errors.GeometryError` (a drafting operation that
failed: parallel lines, a missed intersection) and any other ``ArithmeticError`` (a division by
zero) pass through: the command line reports them with the parameters that caused them. :func:`refuse_non_finite` is the check every plate makes of its
readings before it is drawn.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING, Any

from drafting.core.errors import UserError

if TYPE_CHECKING:  # kept out of the command line's start-up (pathlib: ~15 ms)
    from pathlib import Path
    from types import TracebackType

#: the draughtsman's word for what each callable does
WHAT = {
    "draft": "draft (the drawing)",
    "solve": "solve (the analytic solution)",
    "validate": "validate",
    "sample": "sample (the worksheet sampler)",
    "table": "table",
    "check": "check",
}


class ConstructionFileError(UserError):
    """A construction read from a file failed in its own code."""


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """``"; did you mean 'hashish-shebl'?"`` for the closest known names (difflib), or ``";"``:
    what follows an unknown name before the list of known ones."""
    import difflib

    close = difflib.get_close_matches(name, list(known), n=2, cutoff=0.6)
    if not close:
        return ";"
    return "; did you mean " + " or ".join(repr(c) for c in close) + "?"


def where(tb: TracebackType | None, path: Path) -> str:
    """``line N, in FUNC`` of the innermost frame of ``tb`` in the file ``path`` ('' if none)."""
    import traceback
    from pathlib import Path

    target = path.resolve()
    found = ""
    for fs in traceback.extract_tb(tb):
        try:
            same = Path(fs.filename).resolve() == target
        except OSError:
            same = False
        if same:
            found = f"line {fs.lineno}, in {fs.name}"
    return found


def failure(path: Path, what: str, exc: BaseException) -> ConstructionFileError:
    """The one-line error for ``exc`` raised by ``what`` of the file ``path``."""
    at = where(exc.__traceback__, path)
    if isinstance(exc, SystemExit) and what == "loading it":
        return ConstructionFileError(
            f"{path}{', ' + at if at else ''}: called sys.exit({exc.code!r}) while loading; a "
            "construction file defines Construction objects at top level and exits nothing"
        )
    if isinstance(exc, SystemExit):
        return ConstructionFileError(
            f"{path}{', ' + at if at else ''}: {what} called sys.exit({exc.code!r}); a construction "
            "returns its steps and results, and raises drafting.core.errors.UserError for bad input"
        )
    detail = " ".join(f"{type(exc).__name__}: {exc}".split())
    return ConstructionFileError(
        f"{path}{', ' + at if at else ''}: {what} failed: {detail} (an error in the construction file)"
    )


def refuse_non_finite(name: str, results: Mapping[str, Any], what: str = "draft") -> None:
    """Refuse a result that is not a finite number (``inf``, ``nan``), before a plate shows it."""
    for k, v in results.items():
        vals = v if isinstance(v, (list, tuple)) else (v,)
        for x in vals:
            if isinstance(x, float) and not math.isfinite(x):
                raise UserError(
                    f"{what} of {name} returned {k} = {v!r}, not a finite number; nothing is drawn "
                    "(a reading that failed: check the construction and its parameters)"
                )


def _check_draft(path: Path, name: str, out: Any) -> Any:
    from drafting.tools.steps import Step

    if not (isinstance(out, tuple) and len(out) == 2):
        raise ConstructionFileError(
            f"{path}: draft of {name} returned {type(out).__name__}; it must return (steps, results): "
            "d.steps and a dict of readings"
        )
    steps, results = out
    if not isinstance(steps, (tuple, list)) or not all(isinstance(s, Step) for s in steps):
        raise ConstructionFileError(
            f"{path}: draft of {name} returned steps of type {type(steps).__name__}; return d.steps "
            "(the Drafter's steps) first"
        )
    _check_results(path, name, "draft", results)
    return out


def _check_results(path: Path, name: str, what: str, results: Any) -> None:
    if not isinstance(results, Mapping):
        raise ConstructionFileError(
            f"{path}: {what} of {name} returned results of type {type(results).__name__}; "
            "it must return a dict of name → number (or a list of numbers)"
        )
    for k, v in results.items():
        ok = (
            v is None
            or isinstance(v, str)
            or (isinstance(v, (int, float)) and not isinstance(v, bool))
            or (isinstance(v, (list, tuple)) and all(isinstance(x, (int, float, str)) for x in v))
        )
        if not isinstance(k, str) or not ok:
            raise ConstructionFileError(
                f"{path}: {what} of {name} returned {k!r}: {type(v).__name__}; results are numbers, "
                "lists of numbers or words"
            )
    refuse_non_finite(name, results, f"{path}: {what}")


def guarded(path: Path, name: str, key: str, fn: Callable[..., Any]) -> Callable[..., Any]:
    """``fn`` (the construction's ``key`` callable) with its failures blamed on ``path``."""
    what = f"{WHAT.get(key, key)} of {name}"

    def call(*args: Any, **kwargs: Any) -> Any:
        try:
            out = fn(*args, **kwargs)
        except (UserError, ArithmeticError):  # GeometryError is one: named with the parameters
            raise
        except (Exception, SystemExit) as exc:
            raise failure(path, what, exc) from None
        if key == "draft":
            return _check_draft(path, name, out)
        if key == "solve":
            _check_results(path, name, "solve", out)
        return out

    call.__name__ = getattr(fn, "__name__", key)
    call.__doc__ = getattr(fn, "__doc__", None)
    return call
