"""A construction's parameter values from what the user gave, and the one line for a drawing
that fails with them: shared by the command line, the API and the worksheets."""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

from drafting.core.errors import GeometryError, UserError

if TYPE_CHECKING:
    from constructions.protocol import Construction


def resolve_given(
    construction: Construction,
    assignments: Sequence[str] = (),
    params_file: str | None = None,
    specs: Any = None,
    overrides: Mapping[str, object] | None = None,
) -> tuple[dict[str, Any], dict[str, Any]]:
    """The construction's parameters from ``KEY=VALUE`` assignments over a TOML file's table
    (``--param`` and ``--params``; against ``specs`` when given: a plate's keys, a superset of
    its construction's), then Python values ``overrides`` (the API's keywords), validated; and
    those the user gave."""
    from constructions.params import parse_assignments, read_toml, resolve

    toml = read_toml(params_file) if params_file is not None else None
    given_now = {**parse_assignments(list(assignments)), **(overrides or {})}
    values = resolve(specs or construction.specs, given_now, toml, construction=construction.name)
    given = {k: values[k] for k in values if k in (toml or {}) or k in given_now}
    with drawing(given):
        construction.validate(values)
    return values, given


def show_value(v: Any) -> str:
    """A parameter value as ``--param`` writes it: ``40,30,42.5``; long lists cut with ``…``."""
    if isinstance(v, (list, tuple)):
        text = ",".join(show_value(x) for x in v)
    elif isinstance(v, bool):
        text = str(v).lower()
    elif isinstance(v, float):
        text = f"{v:g}"
    else:
        text = str(v)
    return text if len(text) <= 40 else text[:39] + "…"


DRAWN = "the construction cannot be drawn"


def cannot_draw(exc: BaseException, given: Mapping[str, Any], what: str = DRAWN, scale: str = "") -> str:
    """The one line for a drafting operation that fails: ``what`` failed, the parameters the
    user gave (they are what made the defaults fail), the forced scale if any, the geometry."""
    shown = ", ".join(f"{k}={show_value(v)}" for k, v in given.items())
    params = f"with these parameters ({shown})" if shown else "with its default parameters"
    at = f" at --scale {scale}" if scale and scale.strip().lower() != "auto" else ""
    detail = str(exc) if isinstance(exc, GeometryError) else f"{type(exc).__name__}: {exc}"
    return f"{what} {params}{at}: {' '.join(detail.split())}"


@contextmanager
def drawing(given: Mapping[str, Any], what: str = DRAWN, scale: str = "") -> Iterator[None]:
    """Turn a kernel :class:`GeometryError` (or a numeric breakdown: an overflow, a division by
    zero) while drawing into a :class:`UserError` naming the parameters given (and ``scale``,
    the ``--scale`` text, unless auto)."""
    try:
        yield
    except UserError:
        raise
    except ArithmeticError as exc:  # GeometryError is one
        raise UserError(cannot_draw(exc, given, what, scale)) from None
