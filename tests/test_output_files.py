"""plates.output: file modes, and every way writing can fail reported as one clear OutputError."""

from __future__ import annotations

import errno
import os
import stat
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from drafting.core.errors import OutputError, UserError
from plates import output
from plates.output import write_all, write_atomic

ROOT = os.name == "posix" and os.geteuid() == 0


@pytest.fixture
def umask_022() -> Iterator[None]:
    old = os.umask(0o022)
    try:
        yield
    finally:
        os.umask(old)


def _no_temp_files(folder: Path) -> bool:
    return not [p for p in folder.rglob("*") if p.name.endswith(".tmp")]


def _one_line(exc: BaseException, path: object) -> str:
    msg = str(exc)
    assert "\n" not in msg and "Traceback" not in msg
    assert msg.startswith(f"cannot write {path}: ")
    assert isinstance(exc, UserError) and isinstance(exc, OSError)
    return msg


# --- modes and atomicity -------------------------------------------------------------------


@pytest.mark.skipif(os.name != "posix", reason="POSIX file modes")
def test_new_files_are_0644_under_umask_022(tmp_path: Path, umask_022: None) -> None:
    paths = write_all({tmp_path / "a.svg": "a", tmp_path / "sub" / "b.png": b"b"})
    assert [stat.S_IMODE(p.stat().st_mode) for p in paths] == [0o644, 0o644]
    assert stat.S_IMODE(write_atomic(tmp_path / "c.pdf", b"c").stat().st_mode) == 0o644
    assert stat.S_IMODE((tmp_path / "sub").stat().st_mode) == 0o755
    assert _no_temp_files(tmp_path)


@pytest.mark.skipif(os.name != "posix", reason="POSIX file modes")
def test_modes_follow_the_umask(tmp_path: Path) -> None:
    old = os.umask(0o077)
    try:
        p = write_atomic(tmp_path / "private.svg", "x")
    finally:
        os.umask(old)
    assert stat.S_IMODE(p.stat().st_mode) == 0o600


@pytest.mark.skipif(os.name != "posix", reason="POSIX file modes")
def test_replacing_a_file_gives_the_new_content_and_mode(tmp_path: Path, umask_022: None) -> None:
    target = tmp_path / "plate.svg"
    target.write_text("old")
    target.chmod(0o600)
    write_atomic(target, "new")
    assert target.read_text() == "new"
    assert stat.S_IMODE(target.stat().st_mode) == 0o644
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plate.svg"]


# --- failures ------------------------------------------------------------------------------


def test_output_folder_is_an_existing_file(tmp_path: Path) -> None:
    blocker = tmp_path / "out"
    blocker.write_text("x")
    for target in (blocker / "demo.svg", blocker / "deeper" / "demo.svg"):
        with pytest.raises(OutputError) as info:
            write_atomic(target, "x")
        assert _one_line(info.value, target).endswith(f"{blocker} is not a folder")
        assert info.value.path == str(target)
    assert blocker.read_text() == "x" and _no_temp_files(tmp_path)


@pytest.mark.skipif(not os.path.exists("/dev/null") or os.name != "posix", reason="needs /dev/null")
def test_output_folder_is_dev_null() -> None:
    with pytest.raises(OutputError) as info:
        write_all({"/dev/null/demo.svg": "x", "/dev/null/demo.png": b"x"})
    assert _one_line(info.value, "/dev/null/demo.svg").endswith("/dev/null is not a folder")


def test_target_is_an_existing_folder(tmp_path: Path) -> None:
    (tmp_path / "demo.svg").mkdir()
    (tmp_path / "a.svg").write_text("old")
    with pytest.raises(OutputError) as info:
        write_all({tmp_path / "a.svg": "new", tmp_path / "demo.svg": "x"})
    assert _one_line(info.value, tmp_path / "demo.svg").endswith("it is a folder")
    assert (tmp_path / "a.svg").read_text() == "old" and _no_temp_files(tmp_path)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="needs Linux /proc")
def test_under_proc() -> None:
    with pytest.raises(OutputError) as info:
        write_atomic("/proc/monge-test.svg", "x")
    msg = _one_line(info.value, "/proc/monge-test.svg")
    assert "no file can be made in /proc" in msg
    # a missing folder that cannot be made
    with pytest.raises(OutputError) as info:
        write_atomic("/proc/monge-test/out/demo.svg", "x")
    assert "the folder /proc/monge-test/out cannot be made" in _one_line(
        info.value, "/proc/monge-test/out/demo.svg"
    )


@pytest.mark.skipif(ROOT or os.name != "posix", reason="permission bits do not stop root")
def test_read_only_folder_for_real(tmp_path: Path) -> None:
    ro = tmp_path / "ro"
    ro.mkdir()
    (ro / "old.svg").write_text("old")
    ro.chmod(0o555)
    try:
        with pytest.raises(OutputError) as info:
            write_atomic(ro / "old.svg", "new")
        assert _one_line(info.value, ro / "old.svg").endswith(
            f"no file can be made in {ro}: permission denied"
        )
        with pytest.raises(OutputError) as info:
            write_atomic(ro / "sub" / "demo.svg", "x")
        assert f"the folder {ro / 'sub'} cannot be made: permission denied" in str(info.value)
    finally:
        ro.chmod(0o755)
    assert (ro / "old.svg").read_text() == "old" and _no_temp_files(tmp_path)


@pytest.mark.parametrize(
    ("code", "reason"),
    [(errno.EACCES, "permission denied"), (errno.EROFS, "read-only file system")],
)
def test_read_only_folder_simulated(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, code: int, reason: str
) -> None:
    """As root (where chmod does not stop writing) the refusal is simulated at os.open."""
    real_open = os.open

    def refuse(path: Any, flags: int, mode: int = 0o777, *args: Any, **kw: Any) -> int:
        if str(path).endswith(".tmp"):
            raise OSError(code, os.strerror(code), str(path))
        return real_open(path, flags, mode, *args, **kw)

    (tmp_path / "old.svg").write_text("old")
    monkeypatch.setattr(os, "open", refuse)
    with pytest.raises(OutputError) as info:
        write_all({tmp_path / "new.svg": "x", tmp_path / "old.svg": "new"})
    monkeypatch.undo()
    assert _one_line(info.value, tmp_path / "new.svg").endswith(
        f"no file can be made in {tmp_path}: {reason}"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.svg"]


def test_missing_parent_that_cannot_be_made(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(self: Path, *args: Any, **kw: Any) -> None:
        raise PermissionError(errno.EACCES, "Permission denied", str(self))

    monkeypatch.setattr(Path, "mkdir", refuse)
    target = tmp_path / "a" / "b" / "demo.svg"
    with pytest.raises(OutputError) as info:
        write_atomic(target, "x")
    monkeypatch.undo()
    assert _one_line(info.value, target).endswith(
        f"the folder {target.parent} cannot be made: permission denied"
    )
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("where", ["fsync", "write"])
def test_disk_full(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, where: str) -> None:
    def full(*args: Any, **kw: Any) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    (tmp_path / "a.svg").write_text("old a")
    if where == "fsync":
        monkeypatch.setattr(os, "fsync", full)
    else:
        real_fdopen = os.fdopen

        class Full:
            def __init__(self, fd: int, mode: str) -> None:
                self.f = real_fdopen(fd, mode)

            def __enter__(self) -> Full:
                return self

            def __exit__(self, *exc: object) -> None:
                self.f.close()

            def write(self, data: bytes) -> int:
                full()
                return 0

        monkeypatch.setattr(output.os, "fdopen", Full)
    with pytest.raises(OutputError) as info:
        write_all({tmp_path / "a.svg": "new a", tmp_path / "b.png": b"b" * 10_000})
    monkeypatch.undo()
    assert _one_line(info.value, tmp_path / "a.svg").endswith("no space left on device")
    assert (tmp_path / "a.svg").read_text() == "old a"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.svg"]  # no temporary file left


def test_disk_full_on_the_second_file_removes_the_first_temporary_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real_fsync = os.fsync
    calls = []

    def full_second(fd: int) -> None:
        calls.append(fd)
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", full_second)
    with pytest.raises(OutputError, match=r"b\.png: no space left on device$"):
        write_all({tmp_path / "a.svg": "a", tmp_path / "b.png": b"b"})
    monkeypatch.undo()
    assert list(tmp_path.iterdir()) == []


def test_a_failed_rename_leaves_no_temporary_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    real_replace = os.replace

    def fail_second(src: Any, dst: Any) -> None:
        if str(dst).endswith("b.png"):
            raise OSError(errno.EIO, os.strerror(errno.EIO))
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", fail_second)
    with pytest.raises(OutputError, match=r"b\.png: input/output error$"):
        write_all({tmp_path / "a.svg": "a", tmp_path / "b.png": b"b", tmp_path / "c.pdf": b"c"})
    monkeypatch.undo()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.svg"]  # renamed before the failure


def test_interrupt_while_writing_leaves_no_temporary_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def interrupt(fd: int) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "fsync", interrupt)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(tmp_path / "a.svg", "a")
    monkeypatch.undo()
    assert list(tmp_path.iterdir()) == []


def test_write_plate_reports_an_output_error(tmp_path: Path) -> None:
    """Through plates.output.write_plate, which leaves making folders to plates.output."""
    from drafting.render.sample import sample_plate
    from plates.output import write_plate

    blocker = tmp_path / "out"
    blocker.write_text("x")
    with pytest.raises(OutputError) as info:
        write_plate(sample_plate(), blocker, "sample", ("svg",))
    assert str(info.value) == f"cannot write {blocker / 'sample.svg'}: {blocker} is not a folder"
