"""The campaign room has no import circle: no module imports one that imports it back, at any depth.

Read from the source (every ``import`` statement, inside functions too), not from ``sys.modules``:
a circle hidden in a function body still ties the two modules together.
"""

import ast
from pathlib import Path

import dlcrunner

PACKAGE = Path(dlcrunner.__file__).parent


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """Every dlcrunner module and the dlcrunner modules it imports."""
    modules = {module_name(path): path for path in PACKAGE.rglob("*.py")}
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        imported = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                imported |= {alias.name for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parent = package.split(".")[: len(package.split(".")) - node.level + 1]
                    base = ".".join([*parent, base] if base else parent)
                imported |= {f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names}
        graph[name] = {module for module in imported if module in modules and module != name}
    return graph


def reachable(graph: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        for module in graph[todo.pop()] - seen:
            seen.add(module)
            todo.append(module)
    return seen


def test_the_graph_sees_imports_inside_functions():
    graph = import_graph()
    assert "dlcrunner.campaign.dask_backend" in graph["dlcrunner.campaign.runner"]  # imported in _records only


def test_no_campaign_module_is_in_an_import_circle():
    graph = import_graph()
    circles = [
        name for name in sorted(graph) if name.startswith("dlcrunner.campaign.") and name in reachable(graph, name)
    ]
    assert circles == []
