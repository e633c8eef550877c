"""Frozen value classes: what ``@dataclass(frozen=True, slots=True)`` gives, built at a fifth of its cost.

Monge's values (points, lines, steps, plates, render primitives…) are frozen, slotted classes
with generated ``__init__``, ``__repr__``, ``__eq__`` and ``__hash__``. The standard library's
``dataclasses`` compiles six methods per class from source text, about 0.4 ms each class; with
some eighty classes on the path of one ``monge build`` that was 30 ms of every cold run, and
importing ``dataclasses`` (with ``inspect``, ``ast`` and ``dis``) 9 ms more. :func:`record`
compiles only ``__init__`` (the method that runs thousands of times per plate), and that once for
each pattern of field kinds, shared by the classes of that pattern under their own field names
(compiling is most of what making a class costs); equality, hashing,
``repr`` and the frozen guard are closures over the class's field names, with the same meaning as
the dataclass ones:

- fields are the class's annotations in order (``ClassVar`` annotations excluded), with defaults
  from the class body or from :func:`field`;
- ``__eq__`` compares the ``compare=True`` fields of two instances of the same class,
  ``__hash__`` hashes them; ``__repr__`` shows the ``repr=True`` ones;
- assigning or deleting an attribute raises :class:`FrozenInstanceError` (an ``AttributeError``);
  ``__post_init__`` may set fields with ``object.__setattr__``, as with dataclasses;
- instances pickle and copy (``__getstate__`` / ``__setstate__``), so they cross process pools.

:func:`replace` makes a changed copy, as ``dataclasses.replace`` does. The decorator is declared
with :func:`typing.dataclass_transform`, so type checkers treat it as a frozen dataclass.
Inheriting fields from another record is not supported (no Monge value needs it).
"""

from __future__ import annotations

from collections.abc import Callable
from operator import attrgetter
from types import CodeType, FunctionType
from typing import Any, ClassVar, TypeVar, dataclass_transform, overload

__all__ = ["FrozenInstanceError", "field", "fields", "record", "replace"]

T = TypeVar("T")


class FrozenInstanceError(AttributeError):
    """An attribute of a record was assigned or deleted."""


class _Missing:
    def __repr__(self) -> str:
        return "MISSING"


MISSING: Any = _Missing()


class Field:
    """One field of a record: its name, default or factory, and whether it is in ``__init__``,
    ``__repr__`` and the comparison."""

    __slots__ = ("compare", "default", "default_factory", "init", "name", "repr")

    def __init__(
        self,
        default: Any = MISSING,
        default_factory: Any = MISSING,
        init: bool = True,
        repr: bool = True,
        compare: bool = True,
    ) -> None:
        if default is not MISSING and default_factory is not MISSING:
            raise ValueError("a field cannot have both a default and a default_factory")
        self.name = ""
        self.default = default
        self.default_factory = default_factory
        self.init = init
        self.repr = repr
        self.compare = compare


@overload
def field(*, default: T, init: bool = ..., repr: bool = ..., compare: bool = ...) -> T: ...
@overload
def field(
    *, default_factory: Callable[[], T], init: bool = ..., repr: bool = ..., compare: bool = ...
) -> T: ...
@overload
def field(*, init: bool = ..., repr: bool = ..., compare: bool = ...) -> Any: ...
def field(
    *,
    default: Any = MISSING,
    default_factory: Any = MISSING,
    init: bool = True,
    repr: bool = True,
    compare: bool = True,
) -> Any:
    """A field with options, as ``dataclasses.field``: ``default`` or ``default_factory``;
    ``init=False`` leaves it out of ``__init__`` (``__post_init__`` sets it), ``repr=False`` out
    of the ``repr``, ``compare=False`` out of equality and hashing."""
    return Field(default, default_factory, init, repr, compare)


def _is_classvar(annotation: Any) -> bool:
    if isinstance(annotation, str):
        return annotation.startswith(("ClassVar", "typing.ClassVar"))
    return annotation is ClassVar or getattr(annotation, "__origin__", None) is ClassVar


def _fields_of(cls: type) -> tuple[Field, ...]:
    out: list[Field] = []
    own: dict[str, Any] = cls.__dict__.get("__annotations__", {})  # noqa: RUF063 - no inspect import
    for name, annotation in own.items():
        if _is_classvar(annotation):
            continue
        value = cls.__dict__.get(name, MISSING)
        f = value if isinstance(value, Field) else Field(default=value)
        if isinstance(f.default, (list, dict, set)):
            raise ValueError(
                f"mutable default {type(f.default).__name__} for field {name}: use default_factory"
            )
        f.name = name
        out.append(f)
    return tuple(out)


#: ``__init__`` compiled once for each pattern of field kinds (see :func:`_init`)
_TEMPLATES: dict[tuple[str, ...], CodeType] = {}


def _kind(f: Field) -> str:
    """A field's part in ``__init__``: a parameter ("p"), a parameter whose default is made by a
    factory ("pf"), or set without a parameter from a default ("d") or a factory ("f")."""
    if f.init:
        return "pf" if f.default_factory is not MISSING else "p"
    return "d" if f.default is not MISSING else "f" if f.default_factory is not MISSING else ""


def _template(kinds: tuple[str, ...]) -> CodeType:
    """The code of ``__init__`` for fields of these kinds (the last one "post": it calls
    ``__post_init__``), field *i* named ``_pi`` and set by ``_s__pi``, its slot's setter; a
    parameter's plain default is not in the code (it is the function's ``__defaults__``), so
    classes of one pattern share it."""
    code = _TEMPLATES.get(kinds)
    if code is None:
        params: list[str] = []
        body: list[str] = []
        for i, k in enumerate(kinds):
            n = f"_p{i}"
            if k in ("p", "pf"):
                params.append(n)
                if k == "pf":
                    body.append(f" if {n} is MISSING: {n} = _f_{n}()")
                body.append(f" _s_{n}(self, {n})")
            elif k == "d":
                body.append(f" _s_{n}(self, _d_{n})")
            elif k == "f":
                body.append(f" _s_{n}(self, _f_{n}())")
            elif k == "post":
                body.append(" self.__post_init__()")
        env: dict[str, Any] = {}
        exec(f"def __init__(self, {', '.join(params)}):\n" + ("\n".join(body) or " pass"), env)
        code = _TEMPLATES[kinds] = env["__init__"].__code__
    return code


def _init(cls: type, fs: tuple[Field, ...]) -> Callable[..., None]:
    """``__init__``: positional-or-keyword parameters in field order. The code is compiled once
    for each pattern of field kinds (:func:`_template`, some twenty patterns for eighty classes:
    compiling is most of what making a class costs) and given the class's field names. A field
    is set by its slot's own setter (a third faster than ``object.__setattr__``, which looks the
    slot up first): every point and line drawn is made this way."""
    env: dict[str, Any] = {"MISSING": MISSING}
    defaults: list[Any] = []
    names: dict[str, str] = {}
    for i, f in enumerate(fs):
        n = f"_p{i}"
        names[n] = f.name
        if f.init or f.default is not MISSING or f.default_factory is not MISSING:
            env[f"_s_{n}"] = cls.__dict__[f.name].__set__  # the slot's member descriptor
        if f.init:
            if f.default is not MISSING:
                defaults.append(f.default)
            elif f.default_factory is not MISSING:
                env[f"_f_{n}"] = f.default_factory
                defaults.append(MISSING)
            elif defaults:
                raise TypeError(f"non-default field {f.name!r} follows a default field in {cls.__qualname__}")
        elif f.default is not MISSING:
            env[f"_d_{n}"] = f.default
        elif f.default_factory is not MISSING:
            env[f"_f_{n}"] = f.default_factory
    kinds = (*(_kind(f) for f in fs), "post" if hasattr(cls, "__post_init__") else "")
    code = _template(kinds)
    code = code.replace(
        co_varnames=tuple(names.get(v, v) for v in code.co_varnames),
        co_qualname=f"{cls.__qualname__}.__init__",
    )
    init: Callable[..., None] = FunctionType(code, env, "__init__", tuple(defaults) or None)
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    return init


def _methods(cls: type, fs: tuple[Field, ...]) -> dict[str, Any]:
    names = tuple(f.name for f in fs)
    shown = tuple(f.name for f in fs if f.repr)
    compared = tuple(f.name for f in fs if f.compare)
    if len(compared) > 1:
        key: Callable[[Any], Any] = attrgetter(*compared)
    elif compared:
        only = compared[0]

        def key(self: Any) -> Any:
            return (getattr(self, only),)
    else:

        def key(self: Any) -> Any:
            return ()

    def __eq__(self: Any, other: object) -> Any:
        if other.__class__ is self.__class__:
            return key(self) == key(other)
        return NotImplemented

    def __hash__(self: Any) -> int:
        return hash(key(self))

    def __repr__(self: Any) -> str:
        inner = ", ".join(f"{n}={getattr(self, n)!r}" for n in shown)
        return f"{self.__class__.__qualname__}({inner})"

    def __setattr__(self: Any, name: str, value: Any) -> None:
        raise FrozenInstanceError(f"cannot assign to field {name!r}")

    def __delattr__(self: Any, name: str) -> None:
        raise FrozenInstanceError(f"cannot delete field {name!r}")

    def __getstate__(self: Any) -> tuple[Any, ...]:
        return tuple(getattr(self, n) for n in names)  # an unset field raises, as with dataclasses

    def __setstate__(self: Any, state: tuple[Any, ...]) -> None:
        for n, v in zip(names, state, strict=True):
            object.__setattr__(self, n, v)

    return {
        "__eq__": __eq__,
        "__hash__": __hash__,
        "__repr__": __repr__,
        "__setattr__": __setattr__,
        "__delattr__": __delattr__,
        "__getstate__": __getstate__,
        "__setstate__": __setstate__,
    }


@dataclass_transform(frozen_default=True, field_specifiers=(field, Field))
def record(cls: type[T]) -> type[T]:
    """``cls`` as a frozen, slotted value class (see the module docstring)."""
    fs = _fields_of(cls)
    body = dict(cls.__dict__)
    for n in ("__dict__", "__weakref__"):
        body.pop(n, None)
    for f in fs:
        body.pop(f.name, None)  # defaults live in __init__; the slot takes the name
    own = cls.__dict__
    methods = _methods(cls, fs)
    for name, method in methods.items():
        if name not in own or name in ("__setattr__", "__delattr__"):
            body[name] = method
    if own.get("__hash__", MISSING) is None and "__eq__" in own:
        body["__hash__"] = methods["__hash__"]  # Python set None for the own __eq__
    body["__slots__"] = tuple(f.name for f in fs)
    body["__match_args__"] = tuple(f.name for f in fs if f.init)
    body["__record_fields__"] = fs
    body["__qualname__"] = cls.__qualname__  # a class nested in a class or a function keeps its path
    meta: Any = type(cls)
    new: type[T] = meta(cls.__name__, cls.__bases__, body)
    if "__init__" not in own:
        setattr(new, "__init__", _init(new, fs))  # noqa: B010 - mypy forbids assigning to __init__
    return new


def fields(obj: Any) -> tuple[Field, ...]:
    """The fields of a record class or instance, in order."""
    fs: tuple[Field, ...] | None = getattr(obj, "__record_fields__", None)
    if fs is None:
        raise TypeError(f"{obj!r} is not a record")
    return fs


def replace(obj: T, /, **changes: Any) -> T:
    """A copy of the record ``obj`` with ``changes`` (field name → value), as ``dataclasses.replace``:
    fields outside ``__init__`` cannot be changed (``__post_init__`` derives them again)."""
    kw: dict[str, Any] = {}
    for f in fields(obj):
        if not f.init:
            if f.name in changes:
                raise ValueError(f"field {f.name} is not in __init__ and cannot be replaced")
            continue
        kw[f.name] = changes.pop(f.name) if f.name in changes else getattr(obj, f.name)
    if changes:
        raise TypeError(f"{type(obj).__qualname__} has no field {', '.join(changes)}")
    return type(obj)(**kw)
