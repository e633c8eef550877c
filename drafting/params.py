"""Typed parameters of a construction: parsing from the command line and from TOML, validation.

A construction declares its parameters as a tuple of :class:`Spec`. :func:`resolve` merges the
defaults, a TOML table (``--params FILE.toml``) and ``--param KEY=VALUE`` overrides, in that order,
and returns a plain ``dict`` of typed values. Every failure is a :class:`~drafting.errors.ParamError`
(or :class:`~drafting.errors.UserError`) naming the key, the value and what is allowed.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from drafting.errors import ParamError, UserError

Kind = Literal["float", "vector", "floats", "int", "bool", "str", "path"]


@dataclass(frozen=True, slots=True)
class Spec:
    """One parameter: its key, kind, default and an optional range check.

    ``check`` returns ``None`` when the value is allowed, else the text saying what is allowed.
    ``size`` is the number of components of a ``vector``. ``unit`` is shown in help and tables.
    """

    key: str
    kind: Kind
    default: Any
    help: str
    unit: str = ""
    size: int = 0
    check: Callable[[Any], str | None] | None = None

    @property
    def allowed(self) -> str:
        """What the range check allows, in words (``"(0°, 90°)"``); empty when unchecked."""
        return str(getattr(self.check, "allowed", "")) if self.check is not None else ""


def positive(v: float) -> str | None:
    return None if v > 0 else "must be > 0"


positive.allowed = "> 0"  # type: ignore[attr-defined]


def open_interval(lo: float, hi: float, unit: str = "°") -> Callable[[float], str | None]:
    def check(v: float) -> str | None:
        return None if lo < v < hi else f"must lie in ({lo:g}{unit}, {hi:g}{unit})"

    check.allowed = f"({lo:g}{unit}, {hi:g}{unit})"  # type: ignore[attr-defined]
    return check


def half_open_interval(lo: float, hi: float, unit: str = "°") -> Callable[[float], str | None]:
    def check(v: float) -> str | None:
        return None if lo < v <= hi else f"must lie in ({lo:g}{unit}, {hi:g}{unit}]"

    check.allowed = f"({lo:g}{unit}, {hi:g}{unit}]"  # type: ignore[attr-defined]
    return check


def _float(key: str, text: object) -> float:
    if isinstance(text, bool):
        raise ParamError(key, text, "must be a number")
    if isinstance(text, (int, float)):
        value = float(text)
    elif isinstance(text, str):
        try:
            value = float(text.strip())
        except ValueError:
            raise ParamError(key, text, "must be a number") from None
    else:
        raise ParamError(key, text, "must be a number")
    if not math.isfinite(value):
        raise ParamError(key, text, "must be a finite number (not NaN or inf)")
    return value


def _floats(key: str, raw: object) -> tuple[float, ...]:
    if isinstance(raw, str):
        parts: Sequence[object] = [p for p in raw.split(",")]
        if any(not str(p).strip() for p in parts):
            raise ParamError(key, raw, "must be a comma-separated list of numbers, e.g. 1,2,3")
    elif isinstance(raw, (list, tuple)):
        parts = raw
    elif isinstance(raw, (int, float)) and not isinstance(raw, bool):
        parts = [raw]
    else:
        raise ParamError(key, raw, "must be a comma-separated list of numbers, e.g. 1,2,3")
    try:
        return tuple(_float(key, p) for p in parts)
    except ParamError:
        raise ParamError(key, raw, "must be a comma-separated list of finite numbers, e.g. 1,2,3") from None


def parse_value(spec: Spec, raw: object) -> Any:
    """Convert one raw value (a command-line string or a TOML value) to the spec's kind."""
    key = spec.key
    if spec.kind == "float":
        value: Any = _float(key, raw)
    elif spec.kind == "int":
        f = _float(key, raw)
        if f != int(f):
            raise ParamError(key, raw, "must be a whole number")
        value = int(f)
    elif spec.kind == "vector":
        value = _floats(key, raw)
        if len(value) != spec.size:
            example = ",".join(str(10 * (i + 1)) for i in range(spec.size))
            raise ParamError(key, raw, f"must have {spec.size} comma-separated numbers, e.g. {example}")
    elif spec.kind == "floats":
        value = _floats(key, raw)
        if not value:
            raise ParamError(key, raw, "must list at least one number")
    elif spec.kind == "bool":
        if isinstance(raw, bool):
            value = raw
        elif isinstance(raw, str) and raw.strip().lower() in ("true", "yes", "1", "on"):
            value = True
        elif isinstance(raw, str) and raw.strip().lower() in ("false", "no", "0", "off"):
            value = False
        else:
            raise ParamError(key, raw, "must be true or false")
    elif spec.kind in ("str", "path"):
        if not isinstance(raw, str):
            raise ParamError(key, raw, "must be a string")
        value = raw
    else:  # pragma: no cover - the Kind literal is exhaustive
        raise AssertionError(spec.kind)
    if spec.check is not None and value is not None:
        problem = spec.check(value)
        if problem:
            raise ParamError(key, raw, problem)
    return value


def parse_assignments(items: Iterable[str]) -> dict[str, str]:
    """``["nu=60", "P=40,30,42.5"]`` → ``{"nu": "60", "P": "40,30,42.5"}``.

    ``--param nu=60 phi=40`` and ``--param nu=60 --param phi=40`` both arrive here as a flat list.
    """
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise UserError(f"--param {item!r}: expected KEY=VALUE, e.g. --param nu=60")
        out[key.strip()] = value.strip()
    return out


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a ``--params`` TOML file: a flat table of the same keys as ``--param``."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UserError(f"--params {path}: no such file") from None
    except OSError as exc:
        raise UserError(f"--params {path}: cannot read ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise UserError(f"--params {path}: not UTF-8 text") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"--params {path}: TOML syntax error: {exc}") from None
    return data


def resolve(
    specs: Sequence[Spec],
    overrides: Mapping[str, object] | None = None,
    toml: Mapping[str, object] | None = None,
    *,
    construction: str = "",
) -> dict[str, Any]:
    """Defaults, then the TOML table, then ``--param`` overrides; typed and range-checked."""
    by_key = {s.key: s for s in specs}
    values: dict[str, Any] = {s.key: s.default for s in specs}
    for source in (toml or {}), (overrides or {}):
        for key, raw in source.items():
            if key not in by_key:
                known = ", ".join(by_key)
                where = f" of {construction}" if construction else ""
                raise UserError(f"unknown parameter {key!r}{where}; known keys: {known}")
            values[key] = parse_value(by_key[key], raw)
    return values


def describe(specs: Sequence[Spec]) -> list[str]:
    """One line per parameter, for ``--help`` texts and the README."""
    lines = []
    for s in specs:
        default = s.default
        if isinstance(default, tuple):
            default = ",".join(f"{v:g}" for v in default)
        unit = f" [{s.unit}]" if s.unit else ""
        lines.append(f"{s.key}{unit} (default {default}): {s.help}")
    return lines


def describe_table(specs: Sequence[Spec]) -> str:
    """``monge params``: one row per parameter: key, kind, default, unit, allowed, help."""
    rows = [("key", "kind", "default", "unit", "allowed", "meaning")]
    for s in specs:
        default = s.default
        if isinstance(default, tuple):
            default = ",".join(f"{v:g}" for v in default)
        kind = f"vector of {s.size}" if s.kind == "vector" else s.kind
        rows.append((s.key, kind, str(default), s.unit or "-", s.allowed or "any", s.help))
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    return "\n".join(
        "  ".join(f"{c:<{w}}" for c, w in zip(r[:5], widths, strict=True)) + "  " + r[5] for r in rows
    )
