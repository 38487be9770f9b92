"""Output files of the commands (`run --json/--csv/--log`, `design --out/--header`, `fmu build --out`).

`check_writable` is called for every output path before a command does any work, so a path that
cannot be written (a read-only folder, a folder that is a file, a directory given as the file)
is refused with exit 2 before a run starts; a write that fails later (a full disk) raises the
same OutputError, which the CLI prints as one line with the same exit code.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from hilbench.errors import OutputError


def check_writable(path: str | Path, what: str, *, create_parents: bool = False) -> Path:
    """Refuse `path` unless a `what` file can be written there now; returns it as a Path.

    create_parents: the writer makes missing folders itself (the recording's runs/ folder), so
    the nearest existing ancestor must take a new entry; otherwise the folder must exist. Nothing
    is left behind: an existing file is opened for appending (not truncated), a missing one is
    probed with an anonymous temporary file in its folder.
    """
    path = Path(path)
    if path.is_dir():
        raise OutputError(f"{path}: is a folder, expected the {what} file to write")
    folder = path.parent
    if not create_parents and not folder.is_dir():
        reason = "is not a folder" if folder.exists() else "no such folder"
        raise OutputError(f"{path}: cannot write the {what} ({folder}: {reason})")
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise OutputError(f"{path}: cannot write the {what} ({existing}: is not a folder)")
    try:
        if path.exists():
            with open(path, "ab"):
                pass
        else:
            with tempfile.TemporaryFile(dir=existing):
                pass
            if not os.access(existing, os.W_OK | os.X_OK):
                raise PermissionError(13, "Permission denied")
    except OSError as exc:
        raise OutputError(f"{path}: cannot write the {what} ({exc.strerror or exc})") from None
    return path
