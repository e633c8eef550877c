"""Atomic output: a file is either its old content or its complete new content, never half.

Each file is written to a temporary file in the same directory (``.NAME.XXXXXXXX.tmp``), flushed
and fsynced, then moved over the target with :func:`os.replace` (atomic on POSIX and Windows
within one file system); the directory is then fsynced, so that the rename survives a crash.
:func:`write_all` first writes every temporary file and only then renames them, so a build that
fails while producing or writing any output leaves every earlier file untouched.

Files are created with mode ``0o666`` less the process's umask, like any file a program creates:
``0644`` (``rw-r--r--``) under the usual umask 022. Missing folders are made (mode ``0o777`` less
the umask).

A failure to write raises :class:`~drafting.core.errors.OutputError`, a user error (and an
:class:`OSError`) whose one-line message names the path and the reason: ``cannot write
out/demo.svg: out is not a folder``, ``… no space left on device``, ``… no file can be made in
/proc: no such file or directory``. No temporary file is left behind, whatever fails.
"""

from __future__ import annotations

import contextlib
import errno
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from drafting.core.errors import OutputError

if TYPE_CHECKING:
    from drafting.sheet.plate import Plate

_REASONS = {
    getattr(errno, name): text
    for name, text in (
        ("EACCES", "permission denied"),
        ("EPERM", "operation not permitted"),
        ("EROFS", "read-only file system"),
        ("ENOSPC", "no space left on device"),
        ("EDQUOT", "disk quota exceeded"),
        ("ENOENT", "no such file or directory"),
        ("ENAMETOOLONG", "file name too long"),
        ("EISDIR", "is a folder"),
        ("ENOTDIR", "not a folder"),
        ("EIO", "input/output error"),
    )
    if hasattr(errno, name)
}


def _why(exc: OSError) -> str:
    """The reason of an OS error, short and in lower case where the OS gave one."""
    if exc.errno in _REASONS:
        return _REASONS[exc.errno]
    return exc.strerror or str(exc) or type(exc).__name__


def _not_a_folder(path: Path) -> Path | None:
    """The nearest existing ancestor of ``path`` if it is not a folder (a file, /dev/null …)."""
    for parent in path.parents:
        if os.path.lexists(parent):
            return None if os.path.isdir(parent) else parent
    return None


def _make_parent(path: Path) -> None:
    parent = path.parent
    if os.path.isdir(parent):
        return
    blocker = _not_a_folder(path)
    if blocker is not None:
        raise OutputError(str(path), f"{blocker} is not a folder")
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(str(path), f"the folder {parent} cannot be made: {_why(exc)}") from None


def _unlink(path: Path) -> None:
    with contextlib.suppress(OSError):
        path.unlink(missing_ok=True)


def _temp(path: Path, data: bytes) -> Path:
    """Write ``data`` to a new temporary file beside ``path``; returns its path."""
    _make_parent(path)
    if os.path.isdir(path):
        raise OutputError(str(path), "it is a folder")
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_BINARY", 0)
    for _ in range(100):
        tmp = path.with_name(f".{path.name}.{os.urandom(4).hex()}.tmp")
        try:
            fd = os.open(tmp, flags, 0o666)
            break
        except FileExistsError:
            continue
        except OSError as exc:
            raise OutputError(str(path), f"no file can be made in {path.parent}: {_why(exc)}") from None
    else:  # pragma: no cover - 100 collisions of 32 random bits
        raise OutputError(str(path), f"no temporary file name is free in {path.parent}")
    try:
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
        except OSError as exc:
            raise OutputError(str(path), _why(exc)) from None
    except BaseException:
        _unlink(tmp)
        raise
    return tmp


def _bytes(data: bytes | str) -> bytes:
    return data.encode("utf-8") if isinstance(data, str) else data


def _replace(tmp: Path, target: Path) -> None:
    try:
        os.replace(tmp, target)
    except OSError as exc:
        reason = "it is a folder" if os.path.isdir(target) else _why(exc)
        raise OutputError(str(target), reason) from None


def _sync_dirs(paths: list[Path]) -> None:
    """Fsync each folder once, so that the renames are on disk (where the OS allows it)."""
    for folder in dict.fromkeys(p.parent for p in paths):
        try:
            fd = os.open(folder, os.O_RDONLY)
        except OSError:
            continue
        try:
            with contextlib.suppress(OSError):
                os.fsync(fd)
        finally:
            os.close(fd)


def write_atomic(path: str | os.PathLike[str], data: bytes | str) -> Path:
    """Write ``data`` (``str`` as UTF-8) to ``path`` atomically; returns the path.

    Raises :class:`~drafting.core.errors.OutputError` naming the path and the reason.
    """
    return write_all({path: data})[0]


def write_all(files: Mapping[str | os.PathLike[str], bytes | str]) -> list[Path]:
    """Write several files: all temporary files first, then all renames.

    If any temporary file cannot be written, none of the targets is touched. A rename that
    fails (rare: the temporary file is already in the target's folder) leaves the files renamed
    before it in place and removes the other temporary files. Raises
    :class:`~drafting.core.errors.OutputError` naming the path and the reason.
    """
    temps: list[tuple[Path, Path]] = []
    try:
        for path, data in files.items():
            target = Path(path)
            temps.append((_temp(target, _bytes(data)), target))
    except BaseException:
        for tmp, _ in temps:
            _unlink(tmp)
        raise
    done = 0
    try:
        for tmp, target in temps:
            _replace(tmp, target)
            done += 1
    except BaseException:
        for tmp, _ in temps[done:]:
            _unlink(tmp)
        raise
    _sync_dirs([t for _, t in temps])
    return [t for _, t in temps]


def write_plate(
    plate: Plate,
    out_dir: str | os.PathLike[str],
    stem: str,
    formats: Iterable[str] = ("svg",),
    *,
    dpi: float = 150,
    series: bool = False,
) -> list[Path]:
    """Render and write the plate's files into ``out_dir`` atomically; returns the paths written."""
    from drafting.render import build_outputs

    files = build_outputs(plate, stem, formats, dpi=dpi, series=series)
    out = Path(out_dir)
    return write_all({out / name: data for name, data in files.items()})
