"""Replace a generated block of a markdown file: the text between a begin and an end marker."""

from __future__ import annotations

from pathlib import Path


def replaced_block(doc: str, begin: str, end: str, text: str) -> str:
    """``doc`` with ``text`` between the markers ``begin`` and ``end`` (the markers stay;
    ValueError when either is missing)."""
    if begin not in doc or end not in doc:
        raise ValueError(f"markers {begin!r} / {end!r} not found")
    head, rest = doc.split(begin, 1)
    _, tail = rest.split(end, 1)
    return f"{head}{begin}\n{text}\n{end}{tail}"


def replace_block(path: str | Path, begin: str, end: str, text: str) -> None:
    """Write ``text`` between the markers ``begin`` and ``end`` of the file at ``path``
    (the markers stay; ValueError naming the file when either is missing)."""
    path = Path(path)
    try:
        path.write_text(replaced_block(path.read_text(), begin, end, text))
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
