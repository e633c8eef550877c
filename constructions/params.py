"""Typed parameters of a construction: parsing from the command line and from TOML, validation.

A construction declares its parameters as a tuple of :class:`Spec`. :func:`resolve` merges the
defaults, a TOML table (a parameter file) and ``KEY=VALUE`` assignments, in that order,
and returns a plain ``dict`` of typed values. Every failure is a :class:`~drafting.core.errors.ParamError`
(or :class:`~drafting.core.errors.UserError`) naming the key, the value and what is allowed.
"""

from __future__ import annotations

import math
import re
import stat
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

from drafting.core.errors import ParamError, UserError
from drafting.core.record import record

Kind = Literal["float", "vector", "floats", "int", "bool", "str", "path"]


@record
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


def limit_text(v: float) -> str:
    """A limit as one would type it: ``10000``, ``1e9``, ``0.001``, ``1e-5``."""
    return re.sub(r"e([+-])0*(\d)", lambda m: f"e{'-' if m.group(1) == '-' else ''}{m.group(2)}", f"{v:g}")


def between(
    lo: float, hi: float, unit: str = "", *, lo_open: bool = False, hi_open: bool = False
) -> Callable[[float], str | None]:
    """A range check ``lo ≤ v ≤ hi`` (``<`` at an open end), stated in words:
    ``between(0, 1e4, lo_open=True)`` says "must be > 0 and ≤ 10000". A range of positive
    values says first that a value ≤ 0 must be > 0."""
    lo_op, hi_op = (">" if lo_open else "≥"), ("<" if hi_open else "≤")
    words = f"{lo_op} {limit_text(lo)}{unit} and {hi_op} {limit_text(hi)}{unit}"

    def check(v: float) -> str | None:
        ok = (lo < v if lo_open else lo <= v) and (v < hi if hi_open else v <= hi)
        if ok:
            return None
        if v <= 0 and lo > 0:
            return f"must be > 0 (allowed: {words})"
        return f"must be {words}"

    left, right = ("(" if lo_open else "["), (")" if hi_open else "]")
    check.allowed = f"{left}{limit_text(lo)}{unit}, {limit_text(hi)}{unit}{right}"  # type: ignore[attr-defined]
    return check


def each(limit: float, unit: str = "", what: str = "component") -> Callable[[Sequence[float]], str | None]:
    """A magnitude check on every component of a vector or list: ``|v| ≤ limit``."""

    def check(vs: Sequence[float]) -> str | None:
        bad = [v for v in vs if not abs(v) <= limit]
        if not bad:
            return None
        top = f"{limit_text(limit)}{unit}"
        return f"every {what} must lie in [-{top}, {top}] (got {limit_text(bad[0])}{unit})"

    check.allowed = f"each |v| ≤ {limit_text(limit)}{unit}"  # type: ignore[attr-defined]
    return check


#: a number as the command line and the TOML strings write it: digits, one optional point, an
#: optional exponent (no ``_`` digit separators, no other scripts' digits, which ``float()`` takes)
_NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_NON_FINITE = re.compile(r"[+-]?(?:nan|inf|infinity)", re.IGNORECASE)


def parse_number(text: str) -> float | None:
    """``"42.5"``, ``"-1e3"`` → the float; ``None`` for anything else (``"6_0"``, ``"٣"``, ``"nan"``)."""
    t = text.strip().replace("\u2212", "-")  # U+2212, the minus Monge itself prints
    return float(t) if _NUMBER.fullmatch(t) else None


def _float(key: str, text: object) -> float:
    if isinstance(text, bool):
        raise ParamError(key, text, "must be a number")
    if isinstance(text, (int, float)):
        value = float(text)
    elif isinstance(text, str):
        if _NON_FINITE.fullmatch(text.strip()):
            raise ParamError(key, text, "must be a finite number (not NaN or inf)")
        parsed = parse_number(text)
        if parsed is None:
            hint = " (write digits without '_' separators)" if "_" in text else ""
            raise ParamError(key, text, f"must be a number, e.g. 42.5 or -1e3{hint}")
        value = parsed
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
    except ParamError as exc:
        hint = " (write digits without '_' separators)" if "_" in str(exc.value) else ""
        raise ParamError(
            key, raw, f"must be a comma-separated list of finite numbers, e.g. 1,2,3{hint}"
        ) from None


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
    """``["nu=60", "P=40,30,42.5"]`` → ``{"nu": "60", "P": "40,30,42.5"}`` (one item per
    ``--param KEY=VALUE``; a key given twice is refused: which one was meant?)."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise UserError(f"parameter assignment {item!r}: expected KEY=VALUE, e.g. nu=60")
        if key.strip() in out:
            raise UserError(
                f"parameter assignment {item!r}: {key.strip()} is given twice "
                f"({key.strip()}={out[key.strip()]} and {item.strip()}); give it once"
            )
        out[key.strip()] = value.strip()
    return out


#: the largest ``--params`` file read: a parameter table is a few hundred bytes
MAX_TOML_BYTES = 1 << 20

_TOML_WHERE = re.compile(r"\s*\(at (line \d+, column \d+|end of document)\)\s*$")


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a ``--params`` TOML file: a flat table of the same keys as ``--param``.

    Only a regular file of at most :data:`MAX_TOML_BYTES` is read (not ``/dev/zero``, a FIFO or
    a folder); a UTF-8 byte-order mark is skipped. A syntax error names its line and column.
    """
    import tomllib  # 12 ms: only when a parameter file is read

    p = Path(path)
    where = f"parameter file {path}"
    if not str(path):
        raise UserError("parameter file '': give the path of a TOML file")
    try:
        st = p.stat()
        if not stat.S_ISREG(st.st_mode):
            kind = "is a folder" if stat.S_ISDIR(st.st_mode) else "is not a regular file"
            raise UserError(f"{where}: {kind}; give a TOML file of parameters")
        if st.st_size > MAX_TOML_BYTES:
            raise UserError(
                f"{where}: is {st.st_size} bytes; a parameter file may have at most {MAX_TOML_BYTES} (1 MiB)"
            )
        with p.open("rb") as f:
            data = f.read(MAX_TOML_BYTES + 1)
    except FileNotFoundError:
        raise UserError(f"{where}: no such file") from None
    except OSError as exc:
        raise UserError(f"{where}: cannot read ({exc.strerror})") from None
    if len(data) > MAX_TOML_BYTES:  # it grew while being read
        raise UserError(f"{where}: more than {MAX_TOML_BYTES} bytes; a parameter file is a short table")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise UserError(f"{where}: line {line}: not UTF-8 text") from None
    text = text.removeprefix("\ufeff")  # a byte-order mark, as some editors write
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        message = str(exc)
        m = _TOML_WHERE.search(message)
        if m:
            message = f"{m.group(1)}: {message[: m.start()]}"
        raise UserError(f"{where}: TOML syntax error at {message}") from None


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


def _default_text(default: Any) -> str:
    """A default as ``--param`` writes it; a long list as its first values, … and the last."""
    if not isinstance(default, tuple):
        return str(default)
    items = [f"{v:g}" for v in default]
    if len(items) > 6:
        return f"{','.join(items[:3])},…,{items[-1]} ({len(items)} values)"
    return ",".join(items)


def describe_table(specs: Sequence[Spec]) -> str:
    """``monge params``: one row per parameter: key, kind, default, unit, allowed, help."""
    rows = [("key", "kind", "default", "unit", "allowed", "meaning")]
    for s in specs:
        kind = f"vector of {s.size}" if s.kind == "vector" else s.kind
        rows.append((s.key, kind, _default_text(s.default), s.unit or "-", s.allowed or "any", s.help))
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    return "\n".join(
        "  ".join(f"{c:<{w}}" for c, w in zip(r[:5], widths, strict=True)) + "  " + r[5] for r in rows
    )
