"""The I/O room imports nothing of ``post``: it reads and writes files, the figures are made above it.

Read from the source (every ``import``, inside functions too). Before, ``io/campaign.py`` imported
``post.envelope`` for the campaign envelope and ``io/junit.py`` for the failing statuses.
"""

import ast
from pathlib import Path

import dlcrunner

IO = Path(dlcrunner.__file__).parent / "io"


def imported_modules(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_no_io_module_imports_post():
    offending = {
        str(path.relative_to(IO)): sorted(name for name in imported_modules(path) if name.startswith("dlcrunner.post"))
        for path in sorted(IO.rglob("*.py"))
    }
    assert {path: names for path, names in offending.items() if names} == {}
