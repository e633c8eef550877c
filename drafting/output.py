"""Atomic output: a file is either its old content or its complete new content, never half.

Each file is written to a temporary file in the same directory, flushed and fsynced, then moved
over the target with :func:`os.replace` (atomic on POSIX and Windows within one file system).
:func:`write_all` first writes every temporary file and only then renames them, so a build that
fails while producing or writing any output leaves every earlier file untouched.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path


def _temp(path: Path, data: bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return Path(tmp)


def _bytes(data: bytes | str) -> bytes:
    return data.encode("utf-8") if isinstance(data, str) else data


def write_atomic(path: str | os.PathLike[str], data: bytes | str) -> Path:
    """Write ``data`` (``str`` as UTF-8) to ``path`` atomically; returns the path."""
    target = Path(path)
    tmp = _temp(target, _bytes(data))
    try:
        os.replace(tmp, target)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return target


def write_all(files: Mapping[str | os.PathLike[str], bytes | str]) -> list[Path]:
    """Write several files: all temporary files first, then all renames.

    If any temporary file cannot be written, none of the targets is touched.
    """
    temps: list[tuple[Path, Path]] = []
    try:
        for path, data in files.items():
            target = Path(path)
            temps.append((_temp(target, _bytes(data)), target))
    except BaseException:
        for tmp, _ in temps:
            tmp.unlink(missing_ok=True)
        raise
    for tmp, target in temps:
        os.replace(tmp, target)
    return [t for _, t in temps]
