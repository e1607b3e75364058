"""The cache of compiled programs: one folder per program structure, one slot per process,
at most :data:`MAX_PROGRAMS` structures kept.

A program depends on its structure only (a frozen dataclass with a ``key()``: the
closed loop's :class:`relnet.control.compiled.cache.Structure`, the calibration's
:class:`relnet.network.calibration_program.BenchStructure`); every other setting is a
run-time argument. Each process compiles into its own slot of a structure's folder,
under a lock held while it uses the slot, so parallel workers never write into a
program another one is running. A new slot starts from a whole program of its own
structure, or else of one that differs in its profile only (whose sources are the
same), so the compiler redoes only what differs. ``relnet cache`` lists and clears the
cache.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import shutil
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any
from collections.abc import Iterable, Iterator

from relnet.errors import SimulationError, UsageError
from relnet.storage import user_cache

#: Environment variable naming the folder of compiled programs (default: the user cache).
CACHE_ENV = "RELNET_STANDALONE_DIR"
#: Structures kept; the least recently used beyond this are removed when one is added.
MAX_PROGRAMS = 8
#: Slots per structure: processes that may run the same program at once.
SLOTS = 64


def cache_dir() -> Path:
    """Folder of the compiled programs: ``$RELNET_STANDALONE_DIR``, or
    ``$XDG_CACHE_HOME/relnet/standalone`` (``~/.cache/relnet/standalone``)."""
    return user_cache("standalone", CACHE_ENV)


def claim_slot(structure: Any, root: Path | None = None) -> tuple[Path, IO[str]]:
    """Lock the first free slot of ``structure``'s folder; return its path and the open
    lock file, which holds the slot until it is closed or this process ends. Marks the
    structure as just used and removes the least recently used beyond
    :data:`MAX_PROGRAMS`."""
    root = Path(root or cache_dir())
    folder = root / structure.key()
    folder.mkdir(parents=True, exist_ok=True)
    # written at every use: its time stamp is when the program was last used
    (folder / "structure.json").write_text(json.dumps(structure.__dict__, default=list))
    prune(root, keep=MAX_PROGRAMS)
    for k in range(SLOTS):
        handle = open(folder / f"slot{k}.lock", "w")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            continue
        return folder / f"slot{k}", handle
    raise SimulationError(f"all {SLOTS} slots of {folder} are in use by other processes")


@contextmanager
def building(slot: Path) -> Iterator[None]:
    """Hold ``slot``'s structure's build lock while ``slot`` is made ready: one process
    compiles a structure while the others wait, then each of them copies the program
    (:func:`copy_built_program`) instead of compiling it again."""
    with open(Path(slot).parent / "build.lock", "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def copy_built_program(slot: Path) -> bool:
    """Fill the empty ``slot`` with the sources, objects and program of another slot of
    its structure whose program is whole (its checksum holds); True if one was copied.
    Time stamps are kept, so the compiler then finds nothing to redo."""
    slot = Path(slot)
    return not (slot / "main").exists() and _copy_whole(slot.parent.glob("slot*/"), slot)


def seed_from_sibling(slot: Path, structure: Any, root: Path | None = None) -> bool:
    """Fill the empty ``slot`` with the built program of a structure that differs from
    ``structure`` in its profile only; True if one was copied. The profile's numbers are
    run arguments, so the generated sources are the same (the relational network's are
    byte for byte on dynapse1, dynapse1_mm10 and ideal) and the compiler redoes only
    those that differ. A sibling that another process is building is passed over."""
    slot = Path(slot)
    if (slot / "main").exists():
        return False
    root = Path(root or cache_dir())
    for folder in sorted(p for p in root.iterdir() if p.is_dir() and p != slot.parent):
        if not _same_but_profile(folder / "structure.json", structure):
            continue
        with open(folder / "build.lock", "a") as handle:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                continue
            if _copy_whole(folder.glob("slot*/"), slot):
                return True
    return False


def _same_but_profile(meta: Path, structure: Any) -> bool:
    try:
        other = json.loads(meta.read_text())
    except (OSError, ValueError):
        return False
    ours = json.loads(json.dumps(structure.__dict__, default=list))
    return ({k: v for k, v in other.items() if k not in _PROFILE_FIELDS}
            == {k: v for k, v in ours.items() if k not in _PROFILE_FIELDS})


#: The fields of a :class:`Structure` that name its profile.
_PROFILE_FIELDS = ("profile", "profile_digest")


def _copy_whole(slots: Iterable[Path], slot: Path) -> bool:
    """Copy into ``slot`` the first of ``slots`` whose program is whole (its checksum
    holds), time stamps kept; True if one was copied."""
    for other in sorted(slots):
        program = other / "main"
        if other == slot or not program.exists() or not stamp(program).exists():
            continue
        if stamp(program).read_text() != digest(program):
            continue
        try:
            shutil.copytree(other, slot, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns("results*"))
        except (OSError, shutil.Error):
            shutil.rmtree(slot, ignore_errors=True)    # compile instead
            return False
        return True
    return False


def stamp(program: Path) -> Path:
    """The file holding the checksum ``program`` was built with."""
    return program.with_name(program.name + ".sha256")


def digest(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _in_use(folder: Path) -> bool:
    """True if a process holds a slot lock of ``folder``."""
    for lock in folder.glob("slot*.lock"):
        with open(lock, "w") as handle:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                return True
            fcntl.flock(handle, fcntl.LOCK_UN)
    return False


def programs(root: Path | None = None) -> list[dict[str, Any]]:
    """The cached programs, most recently used first: ``[{"key", "path", "bytes",
    "last_used", "in_use", "structure"}]``."""
    root = Path(root or cache_dir())
    if not root.is_dir():
        return []
    rows = []
    for folder in root.iterdir():
        if not folder.is_dir():
            continue
        meta = folder / "structure.json"
        try:
            structure = json.loads(meta.read_text()) if meta.exists() else None
        except (OSError, ValueError):
            structure = None
        size = sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())
        used = (meta if meta.exists() else folder).stat().st_mtime
        rows.append({"key": folder.name, "path": str(folder), "bytes": size,
                     "last_used": used, "in_use": _in_use(folder),
                     "structure": structure})
    return sorted(rows, key=lambda r: -r["last_used"])


def prune(root: Path | None = None, keep: int = MAX_PROGRAMS) -> list[str]:
    """Remove the least recently used programs beyond ``keep`` (never one in use);
    return the removed folders' keys."""
    if not isinstance(keep, int) or keep < 0:
        raise UsageError(f"keep {keep!r}: a whole number >= 0")
    removed = []
    for row in programs(root)[keep:]:
        if not row["in_use"]:
            shutil.rmtree(row["path"], ignore_errors=True)
            removed.append(row["key"])
    return removed
