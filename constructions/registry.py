"""One registry of constructions, filled from three places.

1. The packages of :mod:`constructions`: each exports ``CONSTRUCTIONS`` (a tuple of
   :class:`~constructions.protocol.Construction`) from its ``__init__``.
2. Installed distributions, through the entry-point group ``monge.constructions``: an entry
   point names a :class:`Construction` or a sequence of them
   (``[project.entry-points."monge.constructions"] mine = "my_package:CONSTRUCTION"``).
3. A file: a NAME that ends in ``.py`` or contains a path separator is read as a Python file
   whose top-level :class:`Construction` objects are taken (``monge build ./mine.py``); a file
   with several names one with ``./mine.py:NAME``.

Names are unique: a second construction of a known name is an error naming both sources.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from constructions.protocol import Construction
from drafting.core.errors import UserError

ENTRY_POINT_GROUP = "monge.constructions"

_BUILTIN: dict[str, Construction] | None = None


def _add(table: dict[str, Construction], items: Iterable[Any], source: str) -> None:
    for c in items:
        if not isinstance(c, Construction):
            raise UserError(f"{source}: {c!r} is not a Construction (see constructions/protocol.py)")
        if c.name in table:
            raise UserError(f"{source}: a construction named {c.name!r} is already registered")
        table[c.name] = c


def _packages(path: Iterable[str]) -> list[str]:
    """The names of the packages (folders with an ``__init__.py``) in ``path``, sorted: what
    ``pkgutil.iter_modules`` lists as packages, without the 5 ms its import of ``inspect`` costs."""
    names = set()
    for folder in path:
        with os.scandir(folder) as entries:
            for e in entries:
                if (
                    e.is_dir()
                    and e.name.isidentifier()
                    and os.path.isfile(os.path.join(e.path, "__init__.py"))
                ):
                    names.add(e.name)
    return sorted(names)


def builtin() -> dict[str, Construction]:
    """The constructions of the packages in :mod:`constructions`, by name, in package order."""
    global _BUILTIN
    if _BUILTIN is None:
        import constructions

        table: dict[str, Construction] = {}
        for name in _packages(constructions.__path__):
            module = importlib.import_module(f"constructions.{name}")
            _add(table, getattr(module, "CONSTRUCTIONS", ()), f"constructions.{name}")
        _BUILTIN = table
    return _BUILTIN


def installed() -> dict[str, Construction]:
    """The constructions of installed distributions (entry-point group ``monge.constructions``)."""
    from importlib.metadata import entry_points

    table: dict[str, Construction] = {}
    for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        try:
            obj = ep.load()
        except Exception as exc:  # a broken plug-in is a user error, not a crash of monge
            raise UserError(f"entry point {ep.name} = {ep.value}: cannot be loaded ({exc})") from None
        _add(table, obj if isinstance(obj, (list, tuple)) else (obj,), f"entry point {ep.name}")
    return table


def _split(name: str) -> tuple[str, str]:
    """``"dir/mine.py:NAME"`` → ``("dir/mine.py", "NAME")``; ``"mine.py"`` → ``("mine.py", "")``."""
    if ".py:" in name:
        path, _, wanted = name.rpartition(":")
        return path, wanted
    return name, ""


def is_file_name(name: str) -> bool:
    path = _split(name)[0]
    return path.endswith(".py") or os.sep in path or "/" in path


def from_file(name: str) -> Construction:
    """The construction defined in a Python file: ``path.py`` (its only one) or ``path.py:NAME``."""
    path_text, wanted = _split(name)
    path = Path(path_text)
    if not path.is_file():
        raise UserError(f"{name}: no such file; give the path of a Python file that defines a Construction")
    module_name = "monge_user_" + "".join(ch if ch.isalnum() else "_" for ch in path.stem)
    spec = importlib.util.spec_from_file_location(module_name, path)
    if spec is None or spec.loader is None:
        raise UserError(f"{path}: not a Python file")
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    from constructions.user_code import failure

    try:
        spec.loader.exec_module(module)
    except UserError:
        raise
    except (Exception, SystemExit) as exc:
        raise failure(path, "loading it", exc) from None
    found = {v.name: _guard(path, v) for v in vars(module).values() if isinstance(v, Construction)}
    if wanted:
        if wanted not in found:
            raise UserError(
                f"{path} defines no construction {wanted!r}; it defines: {', '.join(found) or 'none'}"
            )
        return _not_shadowing(path, found[wanted])
    if len(found) != 1:
        names = ", ".join(found) or "none"
        raise UserError(
            f"{path}: expected one Construction at top level, found {len(found)} ({names}); "
            f"name one as {path}:NAME"
        )
    return _not_shadowing(path, next(iter(found.values())))


def _guard(path: Path, c: Construction) -> Construction:
    """``c`` with its callables' failures blamed on the file (:mod:`constructions.user_code`)."""
    from constructions.user_code import guarded
    from drafting.core.record import replace

    keys = ("draft", "solve", "validate", "sample", "table", "check")
    changes = {k: guarded(path, c.name, k, getattr(c, k)) for k in keys if getattr(c, k) is not None}
    return replace(c, **changes)


def _not_shadowing(path: Path, c: Construction) -> Construction:
    """Refuse a file's construction that takes a shipped construction's (or plate's) name: which
    one a plate, a worksheet or a key names would depend on how it was called."""
    if c.name in all_constructions():
        raise UserError(
            f"{path}: its construction is named {c.name!r}, the name of a shipped construction; "
            f'give it a name of its own (e.g. name="my-{c.name}")'
        )
    return c


def _by_package_name(name: str) -> Construction | None:
    """The construction ``name`` from the package of the same name (``true-length`` in
    ``constructions.true_length``) without importing the others, when there is one."""
    module = name.replace("-", "_")
    if not module.isidentifier() or _BUILTIN is not None:
        return _BUILTIN.get(name) if _BUILTIN is not None else None
    try:
        found = importlib.util.find_spec(f"constructions.{module}")
    except (ImportError, ValueError):
        return None
    if found is None:
        return None
    for c in getattr(importlib.import_module(f"constructions.{module}"), "CONSTRUCTIONS", ()):
        if isinstance(c, Construction) and c.name == name:
            return c
    return None


def all_constructions() -> dict[str, Construction]:
    """Built-in and installed constructions, by name."""
    table = dict(builtin())
    for name, c in installed().items():
        if name in table:
            raise UserError(f"entry point {name}: a built-in construction has that name")
        table[name] = c
    return table


def get(name: str) -> Construction:
    """The construction called ``name``, or defined in the file ``name``; a clear error if none."""
    if is_file_name(name):
        return from_file(name)
    quick = _by_package_name(name)
    if quick is not None:
        return quick
    table = builtin()
    if name in table:
        return table[name]
    table = all_constructions()
    if name in table:
        return table[name]
    from constructions.user_code import did_you_mean

    raise UserError(
        f"unknown construction {name!r}{did_you_mean(name, table)} choose one of: {', '.join(table)} "
        "(see 'monge list')"
    )
