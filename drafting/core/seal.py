"""The kernel sealed while a construction draws: no kernel function may be replaced.

While :func:`sealed` is open (``Construction.run`` opens it around a construction's ``draft``),
replacing or deleting an existing attribute of a class made with the :class:`Sealed` metaclass
(the drafter, its logbook, the operation log) or of a kernel module (``drafting.*``, once
:func:`seal_modules` has turned them into :class:`SealedModule`) raises :class:`KernelTampering`:
a construction cannot swap the instruments or the log for its own and restore them afterwards.
Outside a drawing, tests may patch what they like.
"""

from __future__ import annotations

import contextvars
import sys
import types
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from drafting.core.errors import UserError

_DRAWING: contextvars.ContextVar[str | None] = contextvars.ContextVar("monge_drawing", default=None)


class KernelTampering(UserError):
    """A construction replaced a part of the kernel while it was drawing."""


def drawing() -> str | None:
    """The construction being drawn, if any."""
    return _DRAWING.get()


def _refuse(owner: str, name: str) -> None:
    who = _DRAWING.get()
    if who is not None:
        raise KernelTampering(
            f"construction {who} replaced {owner}.{name} while drawing: a construction uses the "
            "kernel's instruments, it does not change them"
        )


class Sealed(type):
    """The metaclass of the kernel classes a construction must not patch while it draws."""

    def __setattr__(cls, name: str, value: Any) -> None:
        if hasattr(cls, name):  # its own or inherited: shadowing a base's method replaces it too
            _refuse(f"{cls.__module__}.{cls.__qualname__}", name)
        super().__setattr__(name, value)

    def __delattr__(cls, name: str) -> None:
        _refuse(f"{cls.__module__}.{cls.__qualname__}", name)
        super().__delattr__(name)


class SealedModule(types.ModuleType):
    """A kernel module whose existing attributes cannot be replaced while a construction draws
    (new ones, such as a submodule imported on first use, can be added)."""

    def __setattr__(self, name: str, value: Any) -> None:
        if name in self.__dict__ and self.__dict__[name] is not value:
            _refuse(self.__name__, name)
        super().__setattr__(name, value)

    def __delattr__(self, name: str) -> None:
        _refuse(self.__name__, name)
        super().__delattr__(name)


_SEEN = [-1]  #: len(sys.modules) at the last sealing


def seal_modules(prefix: str = "drafting") -> None:
    """Make every loaded module ``prefix`` or ``prefix.*`` a :class:`SealedModule` (a scan only
    when modules were loaded since the last one)."""
    if _SEEN[0] == len(sys.modules):
        return
    _SEEN[0] = len(sys.modules)
    for name, module in list(sys.modules.items()):
        if (name == prefix or name.startswith(prefix + ".")) and type(module) is types.ModuleType:
            module.__class__ = SealedModule


@contextmanager
def sealed(construction: str) -> Iterator[None]:
    """While open, ``construction`` is drawing: the kernel is sealed (see the module docstring)."""
    seal_modules()
    token = _DRAWING.set(construction)
    try:
        yield
    finally:
        _DRAWING.reset(token)
