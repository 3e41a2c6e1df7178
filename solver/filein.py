"""Reading input files safely (issue 26): never waiting on a named pipe or a device, never
reading more than an input's limit, and a closed standard input said in one line.

Every input file raysolve reads (a scene, a working, a batch, a course file) goes through
:func:`read_regular`; ``-`` (standard input) through :func:`read_stdin`.
"""

from __future__ import annotations

import errno
import os
import stat
import sys
from pathlib import Path

from .errors import RaysolveError


def _short(path: Path) -> str:
    """A path for a one-line message: a very long name cut in the middle."""
    text = str(path)
    return text if len(text) <= 120 else f"{text[:60]}…{text[-40:]}"


class InputFileError(RaysolveError):
    """An input that cannot be read as a file: closed stdin, a FIFO or device, too big…
    ``reason`` is the message without the file's name (for a caller that names it itself)."""

    def __init__(self, message: str, reason: str = "") -> None:
        super().__init__(message)
        self.reason = reason or message


def read_stdin(most: int, what: str) -> str:
    """At most ``most`` characters of standard input (one more, so that the caller can tell it
    was longer); a closed stdin (``<&-``, how some servers run jobs) is one clear error."""
    stream = sys.stdin
    if stream is None:
        raise InputFileError(
            f"standard input is closed, so there is no {what} to read from '-': "
            "pipe it in, or give a file"
        )
    try:
        return stream.read(most + 1)
    except (OSError, ValueError) as err:
        reason = getattr(err, "strerror", None) or "it is closed"
        raise InputFileError(f"cannot read the {what} from standard input: {reason}") from None


def read_regular(path: str | os.PathLike, most: int, what: str) -> bytes:
    """The bytes of the regular file ``path``, at most ``most`` (one more, so that the caller can
    tell it was longer). A FIFO, a device or a socket is refused at once, without waiting for a
    writer that may never come (the file is opened non-blocking, then checked)."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    fd = os.open(path, flags)  # OSError (missing, permission, folder) is the caller's to say
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), os.fspath(path))
        if not stat.S_ISREG(info.st_mode):
            reason = f"it is {kind_of(info.st_mode)}, not a regular file"
            raise InputFileError(
                f"{_short(Path(path))} is {kind_of(info.st_mode)}, not a file: "
                f"raysolve reads a {what} only from a regular file",
                reason,
            )
        chunks, left = [], most + 1
        while left > 0:
            chunk = os.read(fd, min(left, 1 << 20))
            if not chunk:
                break
            chunks.append(chunk)
            left -= len(chunk)
        return b"".join(chunks)
    finally:
        os.close(fd)


def kind_of(mode: int) -> str:
    """What a file that is not a regular file is, for a message."""
    if stat.S_ISFIFO(mode):
        return "a named pipe (FIFO)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "a special file"


__all__ = ["InputFileError", "kind_of", "read_regular", "read_stdin"]
