"""Checks of output paths before any work (stdlib only): a command that will write a file or fill a
folder finds out first whether it can, and says so in one line naming the path. And ``finite``, for
the strict JSON the commands write (no Infinity/NaN)."""
from __future__ import annotations

import math
import tempfile
from pathlib import Path


def finite(x) -> float | None:
    """x as a float, or None if it is None or not finite (strict JSON has no Infinity/NaN)."""
    return float(x) if x is not None and math.isfinite(x) else None


class OutputError(ValueError):
    """An output path cannot be written; the message names it and says why."""


def _writable(folder: Path) -> str:
    """"" if a file can be created in ``folder`` (tried, then removed: permission bits do not stop
    root, a read-only file system does), else why not."""
    try:
        with tempfile.TemporaryFile(dir=folder):
            return ""
    except OSError as exc:
        return exc.strerror or str(exc)


def _creatable(path: Path, what: str) -> None:
    """``path`` does not exist: its nearest existing ancestor must be a writable folder."""
    parent = path.parent
    while not parent.exists():
        if parent == parent.parent:
            break
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(f"{what} {path}: cannot be created, {parent} is not a folder")
    why = _writable(parent)
    if why:
        raise OutputError(f"{what} {path}: cannot be created in {parent} ({why})")


def check_file(path: str | Path, what: str, suffix: str = "") -> Path:
    """A file that will be (over)written: not a folder, its folder writable or creatable."""
    p = Path(path)
    if suffix and p.suffix != suffix:
        raise OutputError(f"{what} {p}: must be a {suffix} file name")
    if p.is_dir():
        raise OutputError(f"{what} {p}: is a folder")
    if p.exists():
        why = _writable(p.parent)
        if why:
            raise OutputError(f"{what} {p}: its folder is not writable ({why})")
    else:
        _creatable(p, what)
    return p


def check_new_file(path: str | Path, what: str, force: bool, suffix: str = "") -> Path:
    """A file a verb writes, under the one policy for existing outputs (docs/commands.md, "Existing
    outputs"): an existing file is refused unless ``force``; otherwise as ``check_file``."""
    p = check_file(path, what, suffix)
    if p.exists() and not force:
        raise OutputError(f"{what} {p}: exists; give another name, or --force to replace it")
    return p


def check_outputs(path: str | Path, what: str, names, force: bool) -> Path:
    """A folder a verb writes the files ``names`` into, under the same policy: refused if one of them
    is there already unless ``force`` (which replaces those and touches nothing else in the folder)."""
    p = check_dir(path, what)
    clash = sorted(n for n in names if (p / n).exists()) if p.is_dir() else []
    if clash and not force:
        more = f" and {len(clash) - 1} more of its outputs" if len(clash) > 1 else ""
        raise OutputError(f"{what} {p}: holds {clash[0]}{more} from an earlier run; give another folder, "
                          "or --force to replace them")
    return p


def check_dir(path: str | Path, what: str, empty: bool = False) -> Path:
    """A folder that will be filled: an existing writable folder (empty, if ``empty``), or a path
    that can be created."""
    p = Path(path)
    if p.exists():
        if not p.is_dir():
            raise OutputError(f"{what} {p}: exists and is not a folder")
        why = _writable(p)
        if why:
            raise OutputError(f"{what} {p}: not writable ({why})")
        if empty and any(p.iterdir()):
            raise OutputError(f"{what} {p}: exists and is not empty; give a new or empty folder")
    else:
        _creatable(p, what)
    return p
