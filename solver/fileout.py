"""Writing files safely: never over an existing file unless asked, and never half a file.

Every command that writes (reports, documents, pictures) goes through :func:`write_atomic`.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .errors import RaysolveError


class OutputExists(RaysolveError):
    pass


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def refuse_existing(*paths: str | os.PathLike | None, force: bool = False) -> None:
    """Raise ``OutputExists`` for the first of ``paths`` that exists (None skipped), unless
    ``force``: a command checks every output this way before it writes any."""
    if force:
        return
    for path in paths:
        if path is not None and Path(path).exists():
            raise OutputExists(f"{path} already exists; pass --force to overwrite it")


def write_atomic(path: str | os.PathLike, data: str | bytes, force: bool = False) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename.

    Refuses (``OutputExists``) when the file exists and ``force`` is false, so a user's file is
    never lost; a failure part-way leaves the old file, if any, untouched.
    """
    target = Path(path)
    refuse_existing(target, force=force)
    if target.is_dir():
        raise RaysolveError(f"{target} is a folder, not a file")
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        raise RaysolveError(f"cannot write {target}: the folder {folder} does not exist")
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; a document is for sharing
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target
