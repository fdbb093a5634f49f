"""Output folders that are either complete or absent.

A run writes into a hidden staging folder beside the target and moves it into place only once
every file is written, so an interrupted or failed run never leaves a half-written folder that
looks complete. The staging folder is made when the run starts, so an unwritable destination
fails before any work.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from types import TracebackType

from ._errors import InputError

__all__ = ["OutputError", "StagedOutput"]


class OutputError(InputError):
    """An output folder that cannot be written; the message names it."""


class StagedOutput:
    """Context manager: ``with StagedOutput(dir) as out:`` write into ``out.path``, then
    ``out.commit()``.

    Leaving the block without ``commit()`` (an exception, a failed run) removes the staging
    folder and leaves ``dir`` as it was.
    """

    def __init__(self, target: str | Path) -> None:
        self.target = Path(target).absolute()
        parent = self.target.parent
        if self.target.exists() and not self.target.is_dir():
            raise OutputError(f"output folder {self.target}: exists and is not a folder")
        try:
            parent.mkdir(parents=True, exist_ok=True)
            self.path = Path(tempfile.mkdtemp(prefix=f".{self.target.name}.", suffix=".partial",
                                              dir=parent))
        except OSError as err:
            raise OutputError(f"output folder {self.target}: cannot write there: {err}") from err
        self._done = False

    def __enter__(self) -> StagedOutput:
        return self

    def commit(self) -> Path:
        """Moves the complete staging folder into place (replacing an older run's folder)."""
        old = None
        if self.target.exists():
            old = self.target.with_name(f".{self.target.name}.{os.getpid()}.old")
            os.replace(self.target, old)
        os.replace(self.path, self.target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        self._done = True
        return self.target

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if not self._done:
            shutil.rmtree(self.path, ignore_errors=True)
