"""The task library on disk: a saved task is one `.ig` file that holds its name, written atomically.

A name maps to a file name that is safe on every file system and never shared by two names:
"patrol" is `patrol.ig`, while "café", "日本語" and "咖啡" (whose letters a plain slug would lose)
get a short digest of the name as written (`cafe-3f2a9c1d.ig`, `task-8b1e…`).  The name itself is
the file's first line, a comment the language ignores (`# task: café`), so the task and its name
cannot drift apart the way a `.ig` and a side file can, and the file still runs on its own.
Writes go to a temporary file in the same folder and are renamed over the old one, so a reader
sees the old task or the new one, never half of either.  Every change is a compare-and-swap: it
happens only while the file still holds what the session last saw (`swap_task`), under the
library's lock file, and a new name is claimed with a hard link that fails if the name is taken.
So two sessions saving one name at once never both think they wrote first, and an undo never
deletes or overwrites a task another session saved since.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import re
import tempfile
import unicodedata
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from interpreter.datafile import NotAFile, TooLarge, read_bounded
from interpreter.files import make_folder

HEADER = "# task: "
MAX_NAME = 60  # a name is something to say; a longer one is a paste
MAX_TASK_BYTES = 4 * 2**20  # a taught task is a few KB; a 3,000-step one 200 KB; more is not a task file

LOCK = ".lock"  # the library's lock file: every compare-and-swap of a task file holds it


class Changed(Exception):
    """The task file no longer holds what the session last saw: another session wrote or removed it since."""


@dataclass(frozen=True)
class SavedTask:
    name: str
    path: Path
    text: str  # the program, without its name line
    first_line: int = 1  # the line of the file the program starts on (2 after the name line)


def name_problem(name: str) -> str | None:
    """Why `name` cannot name a task, or None."""
    if not re.search(r"\w", name):
        return "a task's name needs a letter or a digit"
    if len(name) > MAX_NAME:
        return f"that name is {len(name)} characters; keep it under {MAX_NAME}"
    return None


def tidy_name(name: str) -> str:
    """The name as it will be kept: one line, single spaces, no control characters."""
    return " ".join("".join(ch if ch.isprintable() else " " for ch in name).split())


def file_for(library: Path, name: str) -> Path:
    folded = unicodedata.normalize("NFKD", name).encode("ascii", "ignore").decode().lower()
    slug = re.sub(r"[^a-z0-9]+", "_", folded).strip("_")
    if slug.replace("_", " ") != " ".join(name.lower().split()):  # letters lost: the digest keeps names apart
        slug = f"{slug or 'task'}-{hashlib.sha256(name.casefold().encode()).hexdigest()[:8]}"
    return library / f"{slug}.ig"


def task_text(name: str, program: str) -> str:
    """The whole file of a saved task: its name line, then the program."""
    return f"{HEADER}{name}\n{program}"


def current_text(path: Path) -> str | None:
    """What the task file holds now, byte for byte (as text), or None when there is no file."""
    try:
        return path.read_bytes().decode("utf-8", errors="surrogateescape")
    except FileNotFoundError:
        return None


@contextlib.contextmanager
def library_lock(library: Path) -> Iterator[None]:
    """The library's lock, held while a task file is compared and swapped (released when the process dies)."""
    make_folder(library)
    handle = os.open(library / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield
    finally:
        os.close(handle)


def swap_task(path: Path, expected: str | None, text: str | None) -> None:
    """Make the file hold `text` (None: no file), if it still holds `expected` (None: no file); else `Changed`.

    The new text goes to a temporary file beside the task and is renamed (or, for a name nobody
    holds yet, hard-linked) into place, so a reader never sees half a task, and a session that
    does not take the lock still cannot claim a name another session claimed first.
    """
    with library_lock(path.parent):
        if current_text(path) != expected:
            raise Changed(path)
        if text is None:
            with contextlib.suppress(FileNotFoundError):
                path.unlink()
            return
        handle, scratch = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}-", suffix=".tmp")
        try:
            with os.fdopen(handle, "w", encoding="utf-8", errors="surrogateescape") as out:
                out.write(text)
                out.flush()
                os.fsync(out.fileno())
            if expected is None:
                _claim(scratch, path)
            else:
                os.replace(scratch, path)
        finally:
            with contextlib.suppress(OSError):
                os.unlink(scratch)
    with contextlib.suppress(OSError):
        path.with_suffix(".json").unlink()  # an older library's side file: the name now lives in the task


def load_task(path: Path) -> SavedTask | str:
    """The task in `path`, or why it cannot be read (a line naming the file).

    Only a regular file of at most `MAX_TASK_BYTES` is read: a library is a folder anyone can drop
    things in, and a pipe, a link to `/dev/zero` or a 1 GB file there must cost nothing each turn.
    """
    try:
        data = read_bounded(path, MAX_TASK_BYTES, regular=True)
    except (TooLarge, NotAFile) as err:
        return f"{err}; skipped"
    except OSError as err:
        return f"{path}: cannot read it ({err.strerror or err}); skipped"
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return f"{path}: not readable UTF-8 text, skipped"
    return saved_task_of(path, text)


def _claim(scratch: str, path: Path) -> None:
    """Put a new task in place only if the name is free (a hard link fails if it is taken)."""
    try:
        os.link(scratch, path)
    except FileExistsError:
        raise Changed(path) from None
    except OSError as err:
        if err.errno not in (errno.EPERM, errno.EOPNOTSUPP, errno.ENOTSUP, errno.EMLINK, errno.EXDEV):
            raise
        os.replace(scratch, path)  # a file system without hard links: the lock alone keeps the name


def write_task(path: Path, name: str, program: str, expected: str | None) -> str:
    """Save the task over what the file held when the session looked (`expected`); the text written.

    Raises `Changed` when another session wrote the file meanwhile, `OSError` when it cannot be written.
    """
    text = task_text(name, program)
    swap_task(path, expected, text)
    return text


def cannot_write(path: Path, err: OSError) -> str:
    """ "cannot write …/tasks/a.ig: …/tasks is a file, not a folder": the task's path and what stopped it."""
    where = Path(err.filename) if err.filename else path
    if isinstance(err, FileExistsError | NotADirectoryError):
        blocking = next((p for p in path.parents if p.exists() and not p.is_dir()), None)
        if blocking is not None:
            return f"cannot write {path}: {blocking} is a file, not a folder"
    reason = err.strerror or str(err)
    return f"cannot write {path}: {reason}" + (f" ({where})" if where != path else "")


def saved_task_of(path: Path, text: str) -> SavedTask:
    """The task a file's text holds: its name line, else an older library's side file, else the file name."""
    name = path.stem.replace("_", " ")
    first, _, rest = text.partition("\n")
    if first.startswith(HEADER):
        return SavedTask(first[len(HEADER):].strip(), path, rest, first_line=2)
    side = path.with_suffix(".json")  # a task saved before names moved into the file
    with contextlib.suppress(OSError, ValueError, KeyError, TypeError, UnicodeDecodeError, TooLarge, NotAFile):
        name = str(json.loads(read_bounded(side, MAX_TASK_BYTES, regular=True).decode("utf-8"))["name"])
    return SavedTask(name, path, text)


def read_task(path: Path) -> SavedTask | None:
    """The task in `path`, or None when it is not a readable text file."""
    task = load_task(path)
    return task if isinstance(task, SavedTask) else None


def read_library(library: Path) -> tuple[list[SavedTask], list[str]]:
    """Every task that can be read, and a line for each file that cannot (the rest are not lost for it)."""
    if not library.is_dir():
        return [], []
    tasks: list[SavedTask] = []
    problems: list[str] = []
    for path in sorted(library.glob("*.ig")):
        task = load_task(path)
        if isinstance(task, str):
            problems.append(task)
        elif name_problem(task.name) is None:
            tasks.append(task)
    return tasks, problems


def by_name(library: Path, tasks: list[SavedTask]) -> tuple[dict[str, SavedTask], list[str]]:
    """Each name (lower case) with the one file that holds it, and a line for each name two files claim.

    A file is found by the name it holds, so two files can claim one name (one copied by hand, say).
    Then the file that name would be saved to wins, else the first by file name: saving and using
    always agree on the file, and the other one is named, never silently read instead.
    """
    claims: dict[str, list[SavedTask]] = {}
    for task in tasks:
        claims.setdefault(task.name.lower(), []).append(task)
    chosen: dict[str, SavedTask] = {}
    clashes: list[str] = []
    for key, holders in claims.items():
        own = [t for t in holders if t.path == file_for(library, t.name)]
        chosen[key] = (own or holders)[0]
        if len(holders) > 1:
            others = ", ".join(str(t.path) for t in holders if t is not chosen[key])
            clashes.append(f"{others} also hold{'s' if len(holders) == 2 else ''} the task {chosen[key].name!r}; "
                           f"I use {chosen[key].path}")
    return chosen, clashes
