"""Output folders that are either complete or absent, and that never cost a file actmap did not
write.

A run writes into a hidden staging folder and moves it into place only once every file is
written, so an interrupted or failed run never leaves a half-written folder that looks complete.
The rules, each for a file that was once lost:

- **Ours or nothing.** Every output folder holds a marker, ``.actmap-output.json``, listing the
  files actmap wrote there. An existing target folder is replaced only when it is empty or holds
  exactly such an earlier output (folders of versions before the marker are recognised by their
  file names alone). Any other non-empty folder is refused before any work, unless ``force``;
  then actmap's files are written *into* it, replacing only same-named files and the files its
  marker lists, and everything else stays.
- **The current folder is never removed.** A target that is the current directory or one of its
  ancestors (``--out .``), a symlink, or a folder whose parent cannot be written is updated in
  place (as with ``force``), never renamed or deleted.
- **A failed run never replaces a good one.** ``commit(valid=False)`` over an earlier valid
  output writes to the sibling ``<target>.failed`` instead and says so (``diverted``).
- **One writer at a time.** An ``fcntl.flock`` on ``.<name>.lock`` beside the target is held
  from the start of the run to the end of the move; a second writer gets ``OutputBusyError`` at
  once, before any work.
- **No debris.** SIGTERM (like Ctrl-C) raises in the main thread while the folder is staged, so
  leaving the ``with`` block removes the staging folder; the move itself runs with both signals
  deferred. Staging folders (``.<name>.<pid>.*.partial``) of processes that died anyway are
  removed by the next writer of the same target, and a half-done swap is rolled back.

POSIX only (``fcntl``), like the rest of the project.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import signal
import tempfile
import threading
from pathlib import Path, PurePosixPath
from types import FrameType, TracebackType
from typing import Any

from ._errors import OutputBusyError, OutputError
from .output_lock import OutputLock

__all__ = [
    "MARKER",
    "OutputError",
    "OutputBusyError",
    "StagedOutput",
    "is_actmap_output",
    "record_output_file",
]

MARKER = ".actmap-output.json"
# What versions before the marker wrote (run folders and actuation folders).
_LEGACY_FILES = {
    "domain.pddl",
    "problem.pddl",
    "plan.txt",
    "parallel_plan.txt",
    "report.json",
    "map.png",
    "summary.json",
}
# What `actmap bench` wrote before the marker (besides its runs/ folder).
_BENCH_FILES = {"tables.md", "runs.json", "runs.csv"}
# A folder updated in place holds its own lock and staging folder while a run writes it.
_IN_PLACE_LOCK = ".actmap.lock"
_IN_PLACE_STAGING = ".actmap-staging"
_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)
# What a lock file of actmap holds (its writer's pid; empty for an instant after creation).


def _manifest(folder: Path) -> set[str] | None:
    """The files (relative posix paths) a folder's marker says actmap wrote; None when there is
    no marker or it is not one actmap could have written (a forged or broken marker makes the
    folder someone else's)."""
    try:
        data = json.loads((folder / MARKER).read_text(encoding="utf-8"))
        files = data["files"]
    except (OSError, ValueError, TypeError, KeyError):
        return None
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        return None
    out = set()
    for name in files:
        path = PurePosixPath(name)
        if path.is_absolute() or not path.parts or ".." in path.parts or str(path) != name:
            return None
        out.add(name)
    return out


def _files_in(folder: Path) -> tuple[set[str], bool]:
    """Relative posix paths of the files under ``folder`` (the marker excluded), and whether
    anything else is there (a symlink, a special file, an empty subfolder, an unreadable one)."""
    files: set[str] = set()
    errors: list[OSError] = []
    other = False
    for root, dirs, names in os.walk(folder, onerror=errors.append):
        base = Path(root)
        rel = base.relative_to(folder)
        if rel == Path("."):  # a writer's own lock and staging folder, while it runs
            names[:] = [n for n in names if n != _IN_PLACE_LOCK]
            dirs[:] = [d for d in dirs if not d.startswith(_IN_PLACE_STAGING + ".")]
        for d in dirs:
            if (base / d).is_symlink():
                other = True
        if rel != Path(".") and not dirs and not names:
            other = True  # an empty subfolder actmap did not leave
        for name in names:
            path = base / name
            if path.is_symlink() or not path.is_file():
                other = True
            elif not (rel == Path(".") and name == MARKER):
                files.add((rel / name).as_posix())
    return files, other or bool(errors)


def _legacy_output(files: set[str]) -> bool:
    """A folder of an actmap version before the marker: only the names it wrote."""
    if _BENCH_FILES <= files:  # a bench folder: its tables, and its runs under runs/
        return all(name in _BENCH_FILES or name.startswith("runs/") for name in files)
    if not files & {"report.json", "summary.json"}:
        return False
    for name in files:
        parts = name.split("/")
        if len(parts) == 1 and parts[0] in _LEGACY_FILES:
            continue
        if len(parts) == 2 and parts[0] == "agents" and parts[1].endswith(".pddl"):
            continue
        return False
    return True


def _marker_says_valid(folder: Path) -> bool:
    try:
        return json.loads((folder / MARKER).read_text(encoding="utf-8")).get("valid") is True
    except (OSError, ValueError, AttributeError):
        # An earlier output without a (readable) marker: valid when it has a plan.
        return (folder / "plan.txt").is_file()


def is_actmap_output(folder: str | Path) -> bool:
    """True when ``folder`` holds exactly an earlier actmap output (nothing anyone else wrote)."""
    folder = Path(folder)
    if not folder.is_dir() or folder.is_symlink():
        return False
    files, other = _files_in(folder)
    if other:
        return False
    manifest = _manifest(folder)
    if manifest is not None:
        return files <= manifest
    return not (folder / MARKER).exists() and _legacy_output(files)


def record_output_file(folder: str | Path, name: str) -> None:
    """Adds ``name`` (a file actmap just wrote into the finished output ``folder``, such as
    ``actmap progress``'s progress.json) to the folder's marker, so that the folder stays an
    actmap output that a later run may replace. A folder without a readable marker is left as
    it is."""
    folder = Path(folder)
    try:
        data = json.loads((folder / MARKER).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return
    if not isinstance(data, dict) or not isinstance(data.get("files"), list):
        return
    data["files"] = sorted(set(data["files"]) | {name})
    tmp = folder / f".{MARKER}.tmp"
    tmp.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    tmp.replace(folder / MARKER)


def _foreign_at_top(folder: Path) -> str | None:
    """The first entry of ``folder``'s top level that shows it is not an earlier actmap output
    (a name its marker does not list, or one no older actmap wrote), None when its top level
    could be one. Decided without walking the tree, and stopping at that entry: refusing a
    foreign folder of 200,000 files (or ``--out /``) took seconds to minutes."""
    manifest = _manifest(folder)
    if manifest is None and (folder / MARKER).exists():
        return MARKER  # a broken or forged marker: someone else's folder
    if manifest is not None:
        tops = {name.split("/", 1)[0] for name in manifest}
    else:
        tops = _LEGACY_FILES | _BENCH_FILES | {"agents", "runs"}
    try:
        with os.scandir(folder) as entries:
            for entry in entries:
                name = entry.name
                if name in (MARKER, _IN_PLACE_LOCK) or name.startswith(_IN_PLACE_STAGING + "."):
                    continue
                if name not in tops:
                    return name
    except OSError:
        return None  # unreadable: the full check below says so
    return None


def _state(folder: Path) -> str:
    """'absent', 'empty', 'ours' (an earlier actmap output) or 'foreign'."""
    if not os.path.lexists(folder):
        return "absent"
    if not folder.is_dir():
        return "file"
    if not folder.is_symlink() and _foreign_at_top(folder) is not None:
        return "foreign"
    files, other = _files_in(folder)  # a running writer's own lock and staging do not count
    if not files and not other and not (folder / MARKER).exists():
        return "empty"
    return "ours" if is_actmap_output(folder) else "foreign"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return pid < 2**31  # another user's process
    return True


class StagedOutput:
    """Context manager: ``with StagedOutput(dir) as out:`` write into ``out.path``, then
    ``out.commit()``; the rules are in the module docstring.

    Leaving the block without ``commit()`` (an exception, a failed run, SIGTERM, Ctrl-C)
    removes the staging folder and leaves ``dir`` as it was. Everything that can be refused
    (a file in the way, someone else's folder, another writer, an unwritable place) is refused
    here, before any work. ``kind`` goes into the marker ("run" or "actuation").
    """

    def __init__(self, target: str | Path, *, force: bool = False, kind: str = "run") -> None:
        if isinstance(target, bytes) or not isinstance(target, (str, os.PathLike)):
            raise OutputError(f"output folder must be a path, got {target!r:.60}")
        if not isinstance(force, bool):
            raise OutputError(f"force must be True or False, got {force!r:.60}")
        try:
            self.target = Path(os.path.abspath(target))
            os.getcwd()  # _must_stay compares with it
        except FileNotFoundError:
            raise OutputError(
                f"output folder {os.fspath(target)!r:.200}: the current folder no longer exists "
                "(it was deleted); change to an existing folder or give an absolute path"
            ) from None
        self.force = force
        self.kind = kind
        self.diverted = False  # True when commit() wrote to <target>.failed instead
        self._done = False
        self._lock: OutputLock | None = None
        self._old_handlers: dict[int, Any] = {}
        state = _state(self.target)
        if state == "file":
            raise OutputError(f"output folder {self.target}: exists and is not a folder")
        if state == "foreign" and not force:
            raise OutputError(self._foreign_message(self.target))
        self._in_place = state != "absent" and self._must_stay(self.target)
        try:
            self._lock = self._lock_for(self.target, self._in_place)
            self._remove_stale(self.target)
            self.path = self._make_staging(self.target, self._in_place)
            self._catch_signals()
        except BaseException:
            self.close()
            raise

    # -- the parts of __init__ -------------------------------------------------------------
    @staticmethod
    def _foreign_message(folder: Path) -> str:
        first = _foreign_at_top(folder)
        if first is not None:  # the top level decided: its names, not the whole tree's
            with os.scandir(folder) as entries:
                theirs = sorted(e.name for e, _ in zip(entries, range(1000)) if e.name != MARKER)
            theirs = [first] + [n for n in theirs if n != first]
        else:
            files, _ = _files_in(folder)
            theirs = sorted(files - (_manifest(folder) or set())) or sorted(
                p.name for p in folder.iterdir() if p.name != MARKER
            )
        shown = ", ".join(theirs[:3]) + (f" and {len(theirs) - 3} more" if len(theirs) > 3 else "")
        return (
            f"output folder {folder}: not empty and not an earlier actmap output (it holds "
            f"{shown}); choose another folder, or use --force (force=True) to write actmap's "
            "files into it, keeping the others"
        )

    @staticmethod
    def _must_stay(folder: Path) -> bool:
        """The folder itself must not be renamed or removed (see the module docstring)."""
        if folder.is_symlink():
            return True
        here = Path(os.path.realpath(os.getcwd()))
        real = Path(os.path.realpath(folder))
        if here == real or real in here.parents:
            return True
        return not os.access(folder.parent, os.W_OK | os.X_OK)

    @staticmethod
    def _lock_for(folder: Path, in_place: bool) -> OutputLock:
        if in_place:
            return OutputLock(folder / _IN_PLACE_LOCK, folder)
        try:
            folder.parent.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise OutputError(f"output folder {folder}: cannot write there: {err}") from err
        return OutputLock(folder.parent / f".{folder.name}.lock", folder)

    @staticmethod
    def _remove_stale(folder: Path) -> None:
        """Staging and swap folders of dead writers of ``folder`` (we hold its lock)."""
        name = re.escape(folder.name)
        places = [
            (folder.parent, re.compile(rf"\.{name}\.(\d+)\.[^.]+\.partial")),
            (folder.parent, re.compile(rf"\.{name}\.(\d+)\.old")),
            (folder, re.compile(rf"{re.escape(_IN_PLACE_STAGING)}\.(\d+)\.[^.]+\.partial")),
        ]
        for place, pattern in places:
            try:
                entries = list(os.scandir(place))
            except OSError:
                continue
            for entry in entries:
                match = pattern.fullmatch(entry.name)
                if not match or _pid_alive(int(match.group(1))) or entry.is_symlink():
                    continue
                path = Path(entry.path)
                if path.name.endswith(".old") and not os.path.lexists(folder):
                    # A swap cut short between its two renames: the old output goes back (and
                    # stays where it is if even that fails).
                    with contextlib.suppress(OSError):
                        os.rename(path, folder)
                    continue
                shutil.rmtree(path, ignore_errors=True)

    @staticmethod
    def _make_staging(folder: Path, in_place: bool) -> Path:
        try:
            if in_place:
                path = Path(
                    tempfile.mkdtemp(
                        prefix=f"{_IN_PLACE_STAGING}.{os.getpid()}.", suffix=".partial", dir=folder
                    )
                )
            else:
                path = Path(
                    tempfile.mkdtemp(
                        prefix=f".{folder.name}.{os.getpid()}.",
                        suffix=".partial",
                        dir=folder.parent,
                    )
                )
            # mkdtemp makes it 0700; the folder it becomes gets the mode any new folder gets.
            path.chmod(0o777 & ~_umask())
            return path
        except OSError as err:
            raise OutputError(f"output folder {folder}: cannot write there: {err}") from err

    def _catch_signals(self) -> None:
        """SIGTERM and SIGHUP (a closed terminal) raise SystemExit(128 + signal) in the main
        thread (by default they would kill the process before the staging folder and the lock
        are removed); Ctrl-C already raises KeyboardInterrupt. Handlers someone else installed
        are left alone."""
        if threading.current_thread() is not threading.main_thread():
            return
        for signum in (signal.SIGTERM, signal.SIGHUP):
            previous = signal.getsignal(signum)
            if previous == signal.SIG_DFL:
                self._old_handlers[signum] = previous
                signal.signal(signum, _raise_terminated)

    # -- the move into place ---------------------------------------------------------------
    def __enter__(self) -> StagedOutput:
        return self

    def commit(self, *, valid: bool = True) -> Path:
        """Moves the complete staging folder into place and returns where it went: the target,
        or ``<target>.failed`` when ``valid`` is False and the target holds a valid earlier
        output (then ``diverted`` is True)."""
        if self._done:
            raise OutputError(f"output folder {self.target}: already committed")
        with _signals_deferred():
            dest = self.target
            extra_lock = None
            try:
                if not valid and _state(dest) == "ours" and _marker_says_valid(dest):
                    dest = dest.with_name(f"{dest.name}.failed")
                    state = _state(dest)
                    if state in ("file", "foreign"):
                        raise OutputError(
                            f"output folder {self.target}: this run failed and the earlier valid "
                            f"output there is kept, but its report cannot go to {dest}: "
                            + (
                                "a file is in the way"
                                if state == "file"
                                else self._foreign_message(dest)
                            )
                        )
                    extra_lock = OutputLock(dest.parent / f".{dest.name}.lock", dest)
                    self.diverted = True
                self._write_marker(valid)
                self._place(dest)
            except (OSError, OutputError) as err:
                # The run's files are never thrown away for a folder that changed under us.
                kept = self._keep_unplaced()
                raise OutputError(
                    f"output folder {dest}: cannot move the finished output into "
                    f"place ({err}); it is kept in {kept}"
                ) from err
            finally:
                if extra_lock is not None:
                    extra_lock.release()
            self._done = True
        self.close()
        return dest

    def _write_marker(self, valid: bool) -> None:
        from ._core import __version__

        files, _ = _files_in(self.path)
        (self.path / MARKER).write_text(
            json.dumps(
                {
                    "written_by": f"actmap {__version__}",
                    "kind": self.kind,
                    "valid": bool(valid),
                    "files": sorted(files),
                    "note": "actmap replaces this folder (or, with --force, these files) on its "
                    "next run into it; files not listed here stop that unless --force is given",
                },
                indent=2,
            )
            + "\n",
            encoding="utf-8",
        )

    def _place(self, dest: Path) -> None:
        state = _state(dest)
        stay = state != "absent" and self._must_stay(dest)
        if state == "absent":
            dest.parent.mkdir(parents=True, exist_ok=True)
            os.rename(self.path, dest)
        elif state == "empty" and not stay:
            os.rmdir(dest)
            os.rename(self.path, dest)
        elif state == "ours" and not stay:
            old = dest.with_name(f".{dest.name}.{os.getpid()}.old")
            os.rename(dest, old)
            os.rename(self.path, dest)
            shutil.rmtree(old, ignore_errors=True)
        elif state == "foreign" and not self.force:
            # Someone else's files arrived while we worked: never overwrite them unasked.
            raise OutputError(self._foreign_message(dest))
        else:
            self._merge_into(dest)

    def _merge_into(self, dest: Path) -> None:
        """Writes the staged files into ``dest`` file by file: first the files of the earlier
        output there (per its marker) go, then the new ones replace same-named files. Nothing
        else in ``dest`` is touched."""
        for name in sorted(_manifest(dest) or ()):
            path = dest / name
            if path.is_file() and not path.is_symlink():
                path.unlink()
                with contextlib.suppress(OSError):  # remove folders it leaves empty
                    for parent in path.relative_to(dest).parents:
                        if parent != Path("."):
                            (dest / parent).rmdir()
        staged_files, _ = _files_in(self.path)
        for name in sorted(staged_files) + [MARKER]:
            target = dest / name
            target.parent.mkdir(parents=True, exist_ok=True)
            if target.is_dir() and not target.is_symlink():
                raise OutputError(f"output folder {dest}: a folder is in the way of {name}")
            os.replace(self.path / name, target)
        shutil.rmtree(self.path, ignore_errors=True)

    def _keep_unplaced(self) -> Path:
        """After a failed move: the staged output under a name no cleanup removes."""
        self._done = True
        kept = self.target.with_name(f"{self.target.name}.unplaced-{os.getpid()}")
        try:
            os.rename(self.path, kept)
            return kept
        except OSError:
            return self.path

    # -- the end -----------------------------------------------------------------------------
    def _inside(self, filename: str | bytes | int) -> str:
        """A file the writing failed on, named as it would be in the target (the staging
        folder is a hidden name of its own, gone by the time the error is read)."""
        staging = getattr(self, "path", None)
        name = os.fsdecode(filename) if isinstance(filename, (str, bytes)) else str(filename)
        if staging is not None:
            try:
                return str(Path(name).relative_to(staging))
            except ValueError:
                pass
        return name

    def close(self) -> None:
        """Removes the staging folder unless committed, releases the lock, restores signal
        handlers. Called by ``__exit__``; safe to call twice."""
        if not self._done and getattr(self, "path", None) is not None:
            shutil.rmtree(self.path, ignore_errors=True)
            self._done = True
        for signum, handler in self._old_handlers.items():
            signal.signal(signum, handler)
        self._old_handlers = {}
        if self._lock is not None:
            self._lock.release()
            self._lock = None

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
        if isinstance(exc, OSError):
            # Disk full (ENOSPC), a file-size limit (EFBIG), a quota: the staging folder is gone
            # and the target is as it was, which the one-line error says.
            where = f" {self._inside(exc.filename)}" if exc.filename else ""
            raise OutputError(
                f"output folder {self.target}: cannot write{where}: {exc.strerror or exc}; "
                "nothing was changed there"
            ) from exc


def _umask() -> int:
    """The process's umask (read by setting it, the only way POSIX offers, and back at once)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _raise_terminated(signum: int, frame: FrameType | None) -> None:
    del frame
    raise SystemExit(128 + signum)


@contextlib.contextmanager
def _signals_deferred() -> Any:
    """Defers SIGTERM and SIGINT while folders are renamed, so that a signal cannot leave the
    target renamed away and the new output not yet in its place; a signal that came meanwhile
    is acted on afterwards, as its handler would have. (Python runs signal handlers in the main
    thread only, so a handler that records is enough; masking the signal in the main thread
    would not stop another thread from taking it.)"""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    previous = {s: signal.getsignal(s) for s in _SIGNALS}
    previous = {s: h for s, h in previous.items() if h is not None}  # None: not settable
    for signum in previous:
        signal.signal(signum, lambda signum, frame: pending.append(signum))
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        for number in pending:
            handler = previous[signal.Signals(number)]
            if callable(handler):
                handler(number, None)
            elif handler == signal.SIG_DFL:
                os.kill(os.getpid(), number)
