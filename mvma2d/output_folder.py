"""A results folder written safely: checked before the run, locked, staged, moved into place.

``mvma2d run`` and ``report`` write a few dozen files into one folder. What
that folder may hold and how it changes:

* The manifest ``.mvma2d-files`` lists the files an earlier run wrote; only
  those may be replaced or removed, and only plain names inside the folder
  (a manifest line naming ``../x`` or ``/x`` is ignored: the manifest is just a
  file in the folder, anyone may have edited it).
* Any other file is the user's. Without ``force`` the folder is refused; with
  it the user's files are left alone, and a user's file that has the name of
  an output (``summary.txt``) stops the run: nothing is ever replaced that
  mvma2d did not write.
* :func:`check_folder` says all this before anything is simulated, with the
  reason (not a folder, not writable, someone else's files).
* :func:`staged` holds an exclusive lock (``.mvma2d-lock``, released by the
  system if the process dies) so that a second run into the same folder is
  refused, lets the caller write every file into a hidden staging folder
  inside it, and only when all are written moves them into place, each with an
  atomic rename, under a marker ``.mvma2d-incomplete``. A write that fails or
  is interrupted before the moves leaves the folder as it was; one interrupted
  during the moves leaves the marker, which :func:`check_folder` reports.
"""

from __future__ import annotations

import errno
import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

MANIFEST = ".mvma2d-files"
LOCK = ".mvma2d-lock"
INCOMPLETE = ".mvma2d-incomplete"
_STAGING_PREFIX = ".mvma2d-staging-"


class FolderError(Exception):
    """The results folder cannot be used; the message says why and what to do."""


def _ours(name: str) -> bool:
    """mvma2d's bookkeeping names: the manifest, the lock, the marker, staging folders."""
    return name in (MANIFEST, LOCK, INCOMPLETE) or name.startswith(_STAGING_PREFIX)


def _plain(name: str) -> bool:
    return bool(name) and name not in (".", "..") and "/" not in name and "\\" not in name and "\0" not in name \
        and not _ours(name)


def manifest_names(folder: Path) -> set[str]:
    """The files an earlier run wrote into ``folder``, as its manifest lists them (plain names only)."""
    try:
        text = (folder / MANIFEST).read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return set()
    return {line.strip() for line in text.splitlines() if _plain(line.strip())}


def check_folder(folder: Path, names: Iterable[str], force: bool) -> list[str]:
    """Check, before simulating, that ``names`` can be written into ``folder``.

    Returns notes for the user (an earlier run's interrupted write);
    raises :class:`FolderError` naming what stands in the way.
    """
    folder = Path(folder)
    names = set(names)
    notes = []
    if folder.exists() and not folder.is_dir():
        raise FolderError(f"{folder} is a file, not a folder: choose another --out")
    existing = folder
    while not existing.exists():  # the nearest ancestor that exists must be a writable folder
        existing = existing.parent
    if not existing.is_dir():
        raise FolderError(f"{folder} cannot be made: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise FolderError(f"{existing} is not writable: choose another --out")
    if existing != folder:
        return notes
    ours = manifest_names(folder)
    present = {p.name for p in folder.iterdir() if not _ours(p.name)}
    foreign = sorted(present - ours)
    if foreign and not force:
        shown = ", ".join(foreign[:5]) + (" ..." if len(foreign) > 5 else "")
        raise FolderError(f"{folder} holds files mvma2d did not write ({shown}); choose another folder with --out, "
                          "or pass --force to write beside them (they are left untouched)")
    clash = sorted(set(foreign) & names)
    if clash:
        raise FolderError(f"{folder} holds your own {', '.join(clash[:5])}, which has the name of an output: "
                          "mvma2d never replaces a file it did not write, even with --force; move it or "
                          "choose another --out")
    if (folder / INCOMPLETE).exists():
        notes.append(f"{folder}: an earlier run was interrupted while moving its files into place; "
                     "this run replaces them")
    return notes


def _lock(folder: Path):
    import fcntl

    handle = open(folder / LOCK, "a+")  # held for the whole write; closing it releases the lock
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as exc:
        handle.close()
        if exc.errno in (errno.EAGAIN, errno.EACCES):
            raise FolderError(f"another mvma2d run is writing into {folder}: wait for it, or choose another "
                              "--out") from None
        raise
    return handle


def _replace_manifest(folder: Path, names: set[str]) -> None:
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=_STAGING_PREFIX, suffix=".manifest")
    with os.fdopen(fd, "w", encoding="utf-8") as fh:
        fh.write("\n".join(sorted(names)) + "\n")
    os.replace(tmp, folder / MANIFEST)


@contextmanager
def staged(folder: Path, names: Iterable[str], force: bool) -> Iterator[Path]:
    """Lock ``folder``, give a staging folder to write ``names`` into, then move them into place.

    Raises :class:`FolderError` (see :func:`check_folder`), also when another
    run holds the lock. A file of ``names`` the block did not write is an
    error; on any exception (Ctrl-C included) the staged files are removed and
    the folder keeps its earlier files.
    """
    folder = Path(folder)
    names = set(names)
    check_folder(folder, names, force)
    folder.mkdir(parents=True, exist_ok=True)
    lock = _lock(folder)
    try:
        check_folder(folder, names, force)  # again, under the lock: the folder may have changed meanwhile
        for old in folder.glob(_STAGING_PREFIX + "*"):  # left by a run that died (the lock is free)
            if old.is_dir():
                shutil.rmtree(old, ignore_errors=True)
            else:
                old.unlink(missing_ok=True)
        staging = Path(tempfile.mkdtemp(dir=folder, prefix=_STAGING_PREFIX))
        try:
            yield staging
            missing = sorted(n for n in names if not (staging / n).is_file())
            if missing:
                raise RuntimeError(f"results not written: {', '.join(missing)}")
            earlier = manifest_names(folder)
            (folder / INCOMPLETE).write_text("an mvma2d run was moving its files into place\n")
            _replace_manifest(folder, earlier | names)  # every file that may be ours during the moves
            for name in sorted(names):
                os.replace(staging / name, folder / name)
            for name in sorted(earlier - names):  # an earlier run's files this one does not write
                (folder / name).unlink(missing_ok=True)
            _replace_manifest(folder, names)
            (folder / INCOMPLETE).unlink()
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    finally:
        lock.close()
