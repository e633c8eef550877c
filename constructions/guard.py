"""A construction draws with its analytic solution out of reach.

:func:`drawing` is what :meth:`constructions.protocol.Construction.run` draws in: while it is
open, importing a module named ``analytic`` or ``solver`` (``*.analytic``, :data:`ANALYTIC`) is refused, so is opening an analytic
module's source or compiled file and creating a process (``subprocess``, ``os.system``, ``os.exec*``,
``os.posix_spawn``, ``os.spawn*``, ``os.fork``), and the kernel is sealed
(:mod:`drafting.core.seal`). An analytic module loaded before (``monge check`` solves, then draws
its Monte Carlo) is taken out of ``sys.modules`` and off its package while drawing, so that
importing it is refused all the same (other threads must not use it meanwhile). The import finder and the audit hook are installed once and act only
while a construction draws; an audit hook cannot be removed, which is why they stay, inert.
"""

from __future__ import annotations

import importlib.abc
import os
import sys
import types
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from drafting.core.errors import UserError
from drafting.core.seal import drawing as _drawing
from drafting.core.seal import sealed

T = TypeVar("T")

#: the modules that hold an analytic solution: ``analytic`` and the ``solver`` (``monge solve``'s
#: front) of the papers' packages, which imports it
ANALYTIC = frozenset({"analytic", "solver"})

#: the audit events that create a process
PROCESS_EVENTS = frozenset(
    {
        "subprocess.Popen",
        "os.system",
        "os.exec",
        "os.posix_spawn",
        "os.spawn",
        "os.fork",
        "os.forkpty",
        "pty.spawn",
    }
)


class AnalyticReached(UserError):
    """A construction reached for its analytic solution while drawing."""


def _analytic_file(p: object) -> bool:
    if not isinstance(p, (str, bytes, os.PathLike)):
        return False
    name = os.path.basename(os.fsdecode(p))
    stem, _, suffix = name.partition(".")
    return stem in ANALYTIC and (suffix == "py" or suffix.endswith("pyc"))


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname: str, path: Any, target: Any = None) -> None:
        who = _drawing()
        if who is not None and fullname.rpartition(".")[2] in ANALYTIC:
            raise AnalyticReached(
                f"construction {who} imported {fullname} while drawing: the graphical path draws, "
                "it does not compute the answer"
            )
        return None


def _hook(event: str, args: tuple[Any, ...]) -> None:
    who = _drawing()
    if who is None:
        return
    if event == "open" and args and _analytic_file(args[0]):
        raise AnalyticReached(f"construction {who} opened {args[0]} while drawing: an analytic source")
    if event in PROCESS_EVENTS:
        raise AnalyticReached(f"construction {who} started a process ({event}) while drawing")


_INSTALLED: list[bool] = []
_SEEN: list[Any] = [-1, []]  #: len(sys.modules) at the last scan, and the analytic modules found


def install() -> None:
    """Install the finder and the audit hook (once per process)."""
    if not _INSTALLED:
        sys.meta_path.insert(0, _Finder())
        sys.addaudithook(_hook)
        _INSTALLED.append(True)


def _hide() -> list[tuple[str, types.ModuleType, types.ModuleType | None]]:
    """Take every loaded ``*.analytic`` module out of ``sys.modules`` and off its package, so
    that an import of one while drawing reaches the finder (a process that solved first, then
    draws, keeps its analytic out of reach too); what was taken, to put back."""
    hidden: list[tuple[str, types.ModuleType, types.ModuleType | None]] = []
    if _SEEN[0] != len(sys.modules):  # a scan only when modules were loaded since the last one
        _SEEN[:] = [len(sys.modules), [n for n in sys.modules if n.rpartition(".")[2] in ANALYTIC]]
    for name in _SEEN[1]:
        found = sys.modules.get(name)
        if not isinstance(found, types.ModuleType):
            continue
        module: types.ModuleType = sys.modules.pop(name)
        parent = sys.modules.get(name.rpartition(".")[0])
        leaf = name.rpartition(".")[2]
        if parent is not None and parent.__dict__.get(leaf) is module:
            del parent.__dict__[leaf]
        else:
            parent = None
        hidden.append((name, module, parent))
    return hidden


def _restore(hidden: list[tuple[str, types.ModuleType, types.ModuleType | None]]) -> None:
    for name, module, parent in hidden:
        sys.modules.setdefault(name, module)
        if parent is not None:
            parent.__dict__.setdefault(name.rpartition(".")[2], module)


@contextmanager
def drawing(construction: str) -> Iterator[None]:
    """While open, ``construction`` draws with its analytic out of reach and the kernel sealed."""
    install()
    hidden = _hide() if _drawing() is None else []
    try:
        with sealed(construction):
            yield
    finally:
        _restore(hidden)


def guarded(construction: str, draw: Callable[..., T], *args: Any, **kwargs: Any) -> T:
    """``draw(*args, **kwargs)`` inside :func:`drawing`: how a check module that compares the
    two paths runs a drawing, the analytic solution it holds out of reach meanwhile."""
    with drawing(construction):
        return draw(*args, **kwargs)
