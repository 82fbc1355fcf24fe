"""File-system checks that never raise: a name too long for the file system, a path into
/proc or a broken link is simply not a file (the caller then reports a one-line error)."""

from __future__ import annotations

from pathlib import Path


def is_file(path: str | Path) -> bool:
    """Whether path names a readable regular file."""
    try:
        return Path(path).is_file()
    except (OSError, ValueError):  # ValueError: a NUL byte in the name
        return False


def is_dir(path: str | Path) -> bool:
    """Whether path names a folder."""
    try:
        return Path(path).is_dir()
    except (OSError, ValueError):
        return False


def exists(path: str | Path) -> bool:
    """Whether anything exists at path."""
    try:
        return Path(path).exists()
    except (OSError, ValueError):
        return False
