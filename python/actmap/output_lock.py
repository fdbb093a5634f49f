"""The lock of an output folder: one writer at a time (``actmap.output_dir``'s rule). An
exclusive, non-blocking ``fcntl.flock`` on ``.<name>.lock`` beside the target (or in it, when the
folder is written in place), holding the writer's process id; a file of that name that holds
anything else is someone's own and is never truncated or removed."""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import re
from pathlib import Path

from ._errors import OutputBusyError, OutputError

__all__ = ["OutputLock"]

# What actmap writes in its lock: its process id (or nothing, between creation and writing).
_LOCK_TEXT = re.compile(rb"(\d+\n)?")


class OutputLock:
    """An exclusive, non-blocking ``flock`` on a lock file, removed again on release. The file
    is checked to be the one locked after locking, so a writer that removes it while another
    opens it cannot let two writers in."""

    def __init__(self, path: Path, target: Path) -> None:
        self.path = path
        while True:
            try:
                fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            except OSError as err:
                raise OutputError(
                    f"output folder {target}: cannot make the lock file {path}: {err}"
                ) from err
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as err:
                holder = ""
                with contextlib.suppress(OSError, ValueError):
                    holder = f" (process {int(os.pread(fd, 32, 0).decode().strip())})"
                os.close(fd)
                if err.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                    raise OutputBusyError(
                        f"output folder {target}: another actmap run is writing it{holder}; "
                        f"wait for it to finish or choose another folder (lock: {path})"
                    ) from None
                raise OutputError(f"output folder {target}: cannot lock {path}: {err}") from err
            try:
                same = os.path.samestat(os.fstat(fd), os.stat(path))
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)  # removed by the writer before us: lock the new file instead
        if not _LOCK_TEXT.fullmatch(os.pread(fd, 64, 0)):
            # Someone's own file under the lock's name: never truncated, never removed.
            os.close(fd)
            raise OutputError(
                f"output folder {target}: {path} is in the way of actmap's lock and is not one "
                "(actmap's lock holds a process id); move it away or choose another folder"
            )
        self._fd: int | None = fd
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)

    def release(self) -> None:
        if self._fd is not None:
            with contextlib.suppress(OSError):
                os.unlink(self.path)
            os.close(self._fd)
            self._fd = None
