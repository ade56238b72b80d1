"""The bundled load-case tables (``dlcrunner/examples/*.csv``), copied out for a user to run and edit.

They are package data read through :mod:`importlib.resources`, so ``dlc examples -o DIR`` works
from a wheel as from a source checkout (where ``dlc_tables/`` is a link to the same folder).
"""

from __future__ import annotations

from importlib.resources import files
from importlib.resources.abc import Traversable
from pathlib import Path

from dlcrunner.errors import InputError
from dlcrunner.io.atomic import replacing

EXAMPLE_DIR: Traversable = files("dlcrunner") / "examples"
"""Folder of the bundled tables inside the installed package (package data)."""


def available_examples() -> list[str]:
    """File names of the bundled tables (``smoke.csv``, …), sorted; none when the package data is missing."""
    if not EXAMPLE_DIR.is_dir():
        return []
    return sorted(entry.name for entry in EXAMPLE_DIR.iterdir() if entry.name.endswith(".csv") and entry.is_file())


def write_examples(folder: Path, overwrite: bool = False) -> list[Path]:
    """Copy every bundled table into ``folder`` (created when missing); return the files written.

    Parameters
    ----------
    folder : Path
        Destination folder [-].
    overwrite : bool
        Replace a file of the same name whose content differs [-]; an identical one is left as it is.

    Raises
    ------
    InputError
        A file of the same name with other content is there and ``overwrite`` is false, a file is where
        the folder goes or a folder where a table goes (nothing is written), or the folder cannot be
        made or written.
    """
    folder = Path(folder)
    names = available_examples()
    if not names:
        raise InputError("dlcrunner/examples", "", "the bundled tables are missing from this installation")
    contents = {name: (EXAMPLE_DIR / name).read_bytes() for name in names}
    targets = {name: folder / name for name in names}
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise InputError(str(folder), "", "a file is in the way: give the name of a folder") from None
    except OSError as error:
        raise InputError(str(folder), "", f"cannot make the folder: {error.strerror}") from None
    for name, target in targets.items():
        if target.is_dir() or (target.exists() and not target.is_file()):
            raise InputError(str(target), "", "a folder or other non-file is in the way of the table; nothing written")
        if not overwrite and target.exists() and target.read_bytes() != contents[name]:
            raise InputError(str(target), "", "exists with other content; use --force to replace it")
    written = []
    for name, target in targets.items():
        if target.exists() and target.read_bytes() == contents[name]:
            continue
        try:
            with replacing(target) as temporary:
                temporary.write_bytes(contents[name])
        except OSError as error:
            raise InputError(str(target), "", f"cannot write the table: {error.strerror}") from None
        written.append(target)
    return written
