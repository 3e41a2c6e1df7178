"""Writing files safely: never over an existing file unless asked, never half a file, and one
winner when two runs write the same name at once.

Every command that writes (reports, documents, pictures) goes through :func:`write_atomic`, or
:func:`write_all` for a document and its figures. The bytes go to a file with no name (Linux's
``O_TMPFILE``; elsewhere a hidden ``.raysolve-PID-XXXX.tmp``), flushed to disk, which is then
*linked* to its name: the link fails if the name exists, so of two writers without ``--force``
exactly one succeeds, and a reader never sees a partial file. An exception, or a signal that
raises one (Ctrl-C, and SIGTERM/SIGHUP through the CLI), removes what it made; a run killed
outright (SIGKILL) leaves no named output, and at most a hidden temporary file that the next
write into that folder sweeps away once it is a minute old.
"""

from __future__ import annotations

import errno
import os
import secrets
import signal
import stat
import threading
import time
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from .errors import RaysolveError
from .filein import _short, kind_of
from .words import message, wording


class OutputExists(RaysolveError):
    pass


class OutputError(RaysolveError):
    """An output path that cannot be written: its folder is missing or read-only, it is a
    folder, its name is too long…"""


def is_folder(path: Path) -> bool:
    return os.path.isdir(path)  # False for a name the system refuses too


_exists = os.path.lexists  # a symbolic link to nothing exists; a name refused does not


def _said(key: str, path: object, of: Path | None = None, **values: object) -> str:
    """A refusal; a diagram of the document ``of`` (never named by the user) said as its own."""
    if of is not None:
        return message(f"{key}-diagram", path=path, document=of.name)
    return message(key, path=path, **values)


def _folder_error(target: Path, ending: str = "", of: Path | None = None) -> OutputError:
    """``target`` is a folder: a name in it is suggested, with the ``ending`` the command takes."""
    hint = message("output-folder-name", name=f"{target / 'out'}{ending}")
    if target.suffix:  # 'x.md/out.md' would be no better
        hint = message("output-folder-file")
    return OutputError(_said("output-folder", target, of, hint=hint))


_Name = str | os.PathLike | None


def refuse_existing(
    *paths: _Name, force: bool = False, ending: str = "", of: Path | None = None
) -> None:
    """Raise ``OutputExists`` for the first of ``paths`` that exists (None skipped), unless
    ``force``; a folder even with ``force`` (a name in it suggested with the command's
    ``ending``), a device or FIFO always. ``of``: the document whose diagrams ``paths`` are."""
    for path in paths:
        if path is None:
            continue
        target = Path(path)
        if is_folder(target):
            raise _folder_error(target, ending, of)
        if not force and _exists(target):
            raise OutputExists(_said("output-exists", path, of))
        special = _special(target)
        if special:
            raise OutputError(message("output-special", path=_short(target), kind=special))


def check_outputs(
    *paths: _Name, force: bool = False, ending: str | tuple = "", of: Path | None = None, options=""
) -> None:
    """Every output a command will write, checked before it writes or prints anything (None
    skipped): no file named twice (``options``, the options that named them, say what to
    rename), then :func:`refuse_existing` (``ending`` one for all, or one per path), and each
    one's folder must exist and take files. The write itself decides again (:func:`write_all`)."""
    endings = (ending,) * len(paths) if isinstance(ending, str) else ending
    given = [(p, e) for p, e in zip(paths, endings, strict=True) if p is not None]
    seen = [_same(Path(p)) for p, _ in given]
    for i, (path, _) in enumerate(given):
        if seen[i] in seen[:i]:
            fix = message("output-rename", options=options) if options else message("output-own")
            raise OutputError(message("output-twice", path=path, fix=fix))
    for path, end in given:
        refuse_existing(path, force=force, ending=end, of=of)
    for target in (Path(p) for p, _ in given):
        folder = target.parent if str(target.parent) else Path(".")
        if not is_folder(folder):
            key = "output-not-folder" if _exists(folder) else "output-no-folder"
            raise OutputError(message(key, path=_short(target), folder=_short(folder)))
        if not os.access(folder, os.W_OK):
            raise OutputError(message("output-read-only", path=_short(target), folder=folder))


def _same(path: Path) -> str:
    """The one name two names of a file share: resolved, symbolic links followed."""
    try:
        return str(path.resolve())
    except (OSError, RuntimeError, ValueError):
        return os.path.abspath(path)


def _special(path: Path) -> str | None:
    """What ``path`` is when it exists and is not a regular file (a device such as /dev/null, a
    named pipe, a socket), itself or where its symbolic link points; else None."""
    for look in (os.lstat, os.stat):
        try:
            mode = look(path).st_mode
        except (OSError, ValueError):
            return None
        if stat.S_ISLNK(mode):
            continue
        if not stat.S_ISREG(mode) and not stat.S_ISDIR(mode):
            return kind_of(mode)
    return None


def _os_error(target: Path, err: OSError) -> OutputError:
    folder = target.parent if str(target.parent) else Path(".")
    if err.errno == errno.ENOENT and is_folder(folder):
        return OutputError(message("output-no-new-files", path=_short(target), folder=folder))
    said = wording()["write-errors"].get(errno.errorcode.get(err.errno or 0, ""))
    reason = said or err.strerror or str(err)
    return OutputError(message("output-cannot", path=_short(target), reason=reason))


#: whether to try Linux's unnamed files; off once this system has shown it cannot name one
_unnamed = [hasattr(os, "O_TMPFILE")]
_PREFIX = ".raysolve-"
_STALE = 60.0  # seconds after which a dead run's temporary file is swept away


def _temp_name(folder: Path) -> Path:
    return folder / f"{_PREFIX}{os.getpid()}-{secrets.token_hex(4)}.tmp"


def _sweep(folder: Path) -> None:
    """Remove temporary files left in ``folder`` by runs that were killed (SIGKILL leaves
    them): ours by name, their process gone, and more than a minute old."""
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return
    now = time.time()
    for entry in entries:
        name = entry.name
        if not (name.startswith(_PREFIX) and name.endswith(".tmp")):
            continue
        pid = name[len(_PREFIX) :].split("-", 1)[0]
        try:
            old = now - entry.stat(follow_symlinks=False).st_mtime >= _STALE
            if old and pid.isdigit() and not _alive(int(pid)):
                os.unlink(entry.path)
        except OSError:
            continue


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except OSError as err:  # another user's process is alive too
        return not isinstance(err, ProcessLookupError)
    return True


class _Pending:
    """One file written but not yet named: an unnamed ``O_TMPFILE`` file where the system has
    them, else a hidden temporary file in the target's folder."""

    def __init__(self, target: Path) -> None:
        self.target = target
        self.folder = target.parent if str(target.parent) else Path(".")
        self.data = b""
        self.fd: int | None = None
        self.tmp: Path | None = None

    def write(self, data: bytes) -> None:
        """Put ``data`` in a new file that has no name yet (flushed to disk)."""
        self.data = data
        if _unnamed[0]:
            try:
                self.fd = os.open(self.folder, os.O_TMPFILE | os.O_WRONLY, 0o666)  # type: ignore[attr-defined]
            except OSError as err:
                if err.errno not in (errno.EOPNOTSUPP, errno.EISDIR, errno.EINVAL):
                    raise
        if self.fd is None:
            self._named()
        self._write()

    def write_chunks(self, chunks: Iterable[str | bytes]) -> None:
        """Like :meth:`write`, the data made as it is written (a report's rows as they are
        marked), a chunk held at a time, in a named temporary file (named without a rewrite)."""
        self._named()
        held, size = [], 0
        for chunk in chunks:
            held.append(_as_bytes(chunk))
            size += len(held[-1])
            if size >= 1 << 16:  # written 64 KB at a time, flushed to disk once at the end
                self._put(b"".join(held))
                held, size = [], 0
        self._put(b"".join(held))
        os.fsync(self.fd)  # type: ignore[arg-type]

    def _put(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            view = view[os.write(self.fd, view) :]  # type: ignore[arg-type]

    def _named(self) -> None:
        self.tmp = _temp_name(self.folder)  # named before it exists, so discard() finds it
        self.fd = os.open(self.tmp, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o666)  # less umask

    def _write(self) -> None:
        self._put(self.data)
        os.fsync(self.fd)  # type: ignore[arg-type]

    def _source(self) -> str:
        return str(self.tmp) if self.tmp is not None else f"/proc/self/fd/{self.fd}"

    def link(self, force: bool) -> None:
        """Give the file its name: exclusively (FileExistsError if taken), or with ``force``
        over what is there, in one rename."""
        try:
            self._link(force)
        except OSError as err:
            if self.tmp is not None or isinstance(err, FileExistsError):
                raise
            _unnamed[0] = False  # an unnamed file this system cannot name (no /proc…)
            self.discard()
            self._named()
            self._write()
            self._link(force)

    def _link(self, force: bool) -> None:
        if not force:
            os.link(self._source(), self.target, follow_symlinks=True)
            return
        spare = _temp_name(self.folder)
        os.link(self._source(), spare, follow_symlinks=True)
        try:
            os.replace(spare, self.target)
        except BaseException:
            spare.unlink(missing_ok=True)
            raise

    def discard(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None
        if self.tmp is not None:
            self.tmp.unlink(missing_ok=True)
            self.tmp = None


@contextmanager
def _signals_held() -> Iterator[None]:
    """Hold SIGINT, SIGTERM and SIGHUP while files are being named, so the naming is all or
    nothing; they are delivered the moment it ends."""
    held = {getattr(signal, n) for n in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, n)}
    can = (
        hasattr(signal, "pthread_sigmask") and threading.current_thread() is threading.main_thread()
    )
    old = signal.pthread_sigmask(signal.SIG_BLOCK, held) if can else None
    try:
        yield
    finally:
        if old is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _as_bytes(data: str | bytes) -> bytes:
    return data if isinstance(data, bytes) else data.encode("utf-8")


def write_all(
    files: Sequence[tuple[str | os.PathLike, str | bytes | Iterable[str]]],
    force: bool = False,
    options: str = "",
) -> list[Path]:
    """Write several files (a document and its figures) as one: all of them or none.

    All are checked (:func:`check_outputs`; ``options``, the options that named them, for a name
    given twice), each written unnamed, then named together with signals held, the first (the
    document) last. Without ``force``, if any name is taken the ones named so far are removed
    again and :class:`OutputExists` is raised: nothing is left that would stop the next run.
    """
    targets = [Path(p) for p, _ in files]
    check_outputs(*targets, force=force, options=options)
    for folder in {t.parent if str(t.parent) else Path(".") for t in targets}:
        _sweep(folder)
    pending: list[_Pending] = []
    try:
        for target, (_, data) in zip(targets, files, strict=True):
            pending.append(_Pending(target))  # before any file exists: the finally removes it
            try:
                if isinstance(data, str | bytes):
                    pending[-1].write(_as_bytes(data))
                else:  # chunks made as they are written (a streamed report)
                    pending[-1].write_chunks(data)
            except OSError as err:
                raise _os_error(target, err) from None
        if force:  # a device or FIFO that appeared since the check is still never replaced
            refuse_existing(*targets, force=True)
        with _signals_held(), _folder_lock(pending[0].folder):
            _name_all(pending, force)
    finally:
        for p in pending:
            p.discard()
    return targets


def _name_all(pending: list[_Pending], force: bool) -> None:
    """Name every pending file, the main one last; if one cannot be named, put back what was
    there before each name already given (the old file, with ``force``), so the set is the old
    one or the new one, never part of each."""
    named: list[tuple[Path, Path | None]] = []
    try:
        for p in reversed(pending):
            old = _set_aside(p.target) if force else None
            try:
                p.link(force)
            except BaseException:
                if old is not None:
                    old.unlink(missing_ok=True)
                raise
            named.append((p.target, old))
    except BaseException as err:
        for target, old in reversed(named):
            if old is not None:
                os.replace(old, target)
            else:
                target.unlink(missing_ok=True)
        if isinstance(err, OSError) and is_folder(p.target):
            raise _folder_error(p.target) from None
        if isinstance(err, FileExistsError):
            raise OutputExists(_said("output-exists", p.target)) from None
        if isinstance(err, OSError):
            raise _os_error(p.target, err) from None
        raise
    for _, old in named:
        if old is not None:
            old.unlink(missing_ok=True)


def _set_aside(target: Path) -> Path | None:
    """A hidden second name for the file at ``target`` (a hard link: no bytes copied), so that
    it can be put back if the rest of its set cannot be written; None if there is none."""
    if not _exists(target) or is_folder(target):
        return None
    spare = _temp_name(target.parent if str(target.parent) else Path("."))
    try:
        os.link(target, spare, follow_symlinks=False)
    except OSError:
        return None
    return spare


@contextmanager
def _folder_lock(folder: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``folder`` while a set of files is named in it, so two runs
    writing the same set at once name theirs one after the other: the set is one run's."""
    try:
        import fcntl

        fd = os.open(folder, os.O_RDONLY)
    except (ImportError, OSError):
        yield
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing releases the lock


def write_atomic(
    path: str | os.PathLike, data: str | bytes | Iterable[str], force: bool = False
) -> Path:
    """Write ``data`` to ``path`` whole, or not at all (see the module): never over a file
    unless ``force``; a failure part-way leaves the old file, if any, and no temporary file."""
    return write_all([(path, data)], force)[0]


__all__ = ["OutputError", "OutputExists", "check_outputs", "refuse_existing", "write_all"]
__all__ += ["write_atomic"]
