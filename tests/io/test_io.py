"""lang2sym.io.atomic.atomic_write: regular files replaced atomically, special files and symlinks written
through."""

import os
import signal
import stat
import threading
from pathlib import Path

import pytest

from lang2sym.io.atomic import Terminated, atomic_write


def leftovers(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_new_file_gets_the_umask_mode(tmp_path):
    old = os.umask(0o027)
    try:
        with atomic_write(tmp_path / "new.txt") as out:
            out.write("hello\n")
    finally:
        os.umask(old)
    assert (tmp_path / "new.txt").read_text() == "hello\n"
    assert stat.S_IMODE((tmp_path / "new.txt").stat().st_mode) == 0o640
    assert leftovers(tmp_path) == []


def test_existing_file_keeps_its_mode(tmp_path):
    path = tmp_path / "out.txt"
    path.write_text("old\n")
    path.chmod(0o640)
    with atomic_write(path) as out:
        out.write("new\n")
    assert path.read_text() == "new\n"
    assert stat.S_IMODE(path.stat().st_mode) == 0o640


def test_failure_midway_leaves_the_old_file_and_no_temporary_file(tmp_path):
    path = tmp_path / "out.txt"
    path.write_text("precious\n")
    with pytest.raises(RuntimeError), atomic_write(path) as out:
        out.write("half")
        assert leftovers(tmp_path), "the data goes to a temporary file first"
        raise RuntimeError("disk on fire")
    assert path.read_text() == "precious\n"
    assert leftovers(tmp_path) == []


def test_sigterm_midway_is_an_exit_143_that_cleans_up(tmp_path):
    path = tmp_path / "out.txt"
    path.write_text("precious\n")
    with pytest.raises(Terminated) as caught, atomic_write(path) as out:
        out.write("half")
        os.kill(os.getpid(), signal.SIGTERM)
    assert caught.value.code == 143
    assert path.read_text() == "precious\n"
    assert leftovers(tmp_path) == []
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL  # the default handler is back


def test_symlink_survives_and_its_target_gets_the_content(tmp_path):
    target = tmp_path / "real.txt"
    target.write_text("old\n")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    with atomic_write(link) as out:
        out.write("new\n")
    assert link.is_symlink() and link.resolve() == target.resolve()
    assert target.read_text() == "new\n"
    assert leftovers(tmp_path) == []


def test_dangling_symlink_creates_its_target(tmp_path):
    link = tmp_path / "link.txt"
    link.symlink_to(tmp_path / "made.txt")
    with atomic_write(link) as out:
        out.write("x\n")
    assert link.is_symlink() and (tmp_path / "made.txt").read_text() == "x\n"


def test_fifo_is_written_through(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_text()))
    reader.start()
    with atomic_write(fifo) as out:
        out.write("through the pipe\n")
    reader.join(timeout=10)
    assert received == ["through the pipe\n"]
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert leftovers(tmp_path) == []


def test_dev_null_stays_a_character_device():
    # As root a rename over /dev/null would succeed and turn it into a regular file; as another user it would
    # fail with EACCES. Either way this test fails unless the device is written through.
    with atomic_write("/dev/null") as out:
        out.write("nothing\n")
    assert stat.S_ISCHR(os.lstat("/dev/null").st_mode)


def test_binary_mode(tmp_path):
    with atomic_write(tmp_path / "x.bin", "wb") as out:
        out.write(b"\x00\x01")
    assert (tmp_path / "x.bin").read_bytes() == b"\x00\x01"


def test_errors_name_the_path_asked_for(tmp_path):
    missing = tmp_path / "no" / "such" / "dir.txt"
    with pytest.raises(FileNotFoundError) as caught, atomic_write(missing):
        pass
    assert caught.value.filename == str(missing)
    with pytest.raises(IsADirectoryError), atomic_write(tmp_path):
        pass


def test_dev_stdout_appends_where_the_shell_appends(tmp_path):
    import subprocess
    import sys

    log = tmp_path / "log.jsonl"
    log.write_text("earlier\n")
    code = (
        "from lang2sym.io.atomic import atomic_write\n"
        "with atomic_write('/dev/stdout') as out:\n"
        "    out.write('later\\n')"
    )
    with log.open("ab") as appended:  # like `>> log.jsonl`
        subprocess.run([sys.executable, "-c", code], stdout=appended, check=True)
    assert log.read_text() == "earlier\nlater\n"
    assert leftovers(tmp_path) == []


def test_save_figure_writes_the_format_of_the_suffix_atomically(tmp_path):
    pytest.importorskip("matplotlib")  # the plot extra
    from matplotlib.figure import Figure

    from lang2sym.io.atomic import save_figure

    figure = Figure(figsize=(2, 2))
    figure.add_subplot().plot([0, 1], [1, 0])
    save_figure(figure, tmp_path / "a.svg")
    save_figure(figure, tmp_path / "b")
    assert (tmp_path / "a.svg").read_text().lstrip().startswith("<?xml")
    assert (tmp_path / "b").read_bytes().startswith(b"\x89PNG")
    with pytest.raises(ValueError, match=r"cannot write 'docx' images; use one of .*png"):
        save_figure(figure, tmp_path / "c.docx")
    assert not (tmp_path / "c.docx").exists() and leftovers(tmp_path) == []
