"""The package's imports: every module imports on its own, there is no import cycle, no private name is imported
from another module.

The import graph is read from the source: every ``import`` and ``from ... import`` of a tyrekit module, at module
level or inside a function (a function-level import hides a cycle, it does not remove it), except those under
``if TYPE_CHECKING:``, which never run. Modules whose names start with an underscore (``tyrekit._core``, the
compiled core, and ``tyrekit._arrays``) are the package's own: any module of tyrekit may import them. Private
attributes (``x._name`` on anything but ``self`` or ``cls``) are ruff's rule SLF001 (pyproject.toml).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path
from typing import Dict, Iterator, List, Set

import pytest

PACKAGE = Path(__file__).parents[1] / "python" / "tyrekit"
OPTIONAL = ("matplotlib", "scipy", "h5py")
"""Optional dependencies: a module may fail to import without them, and only then."""


def module_names() -> Dict[str, Path]:
    """Every module of the package by dotted name (a package by its own name)."""
    names = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        names[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return names


MODULES = module_names()


def is_module(name: str) -> bool:
    return name in MODULES or any(
        (PACKAGE.parent / name.replace(".", "/")).with_suffix(s).exists() for s in (".pyi", ".abi3.so")
    )


def imports(path: Path, name: str) -> Iterator[ast.ImportFrom | ast.Import]:
    """The import statements of a module that run, at any depth (not those under ``if TYPE_CHECKING:``)."""

    def walk(node: ast.AST) -> Iterator[ast.ImportFrom | ast.Import]:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and "TYPE_CHECKING" in ast.unparse(child.test):
                yield from (n for part in child.orelse for n in walk_one(part))
                continue
            yield from walk_one(child)

    def walk_one(node: ast.AST) -> Iterator[ast.ImportFrom | ast.Import]:
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        yield from walk(node)

    yield from walk(ast.parse(path.read_text(), str(path)))


def edges(name: str, path: Path) -> Set[str]:
    """The tyrekit modules ``name`` imports."""
    targets = set()
    for node in imports(path, name):
        if isinstance(node, ast.Import):
            targets |= {a.name for a in node.names if a.name.startswith("tyrekit")}
        elif node.module and node.module.startswith("tyrekit"):
            for alias in node.names:
                full = f"{node.module}.{alias.name}"
                targets.add(full if is_module(full) else node.module)
    return targets - {name}


def test_there_is_no_import_cycle() -> None:
    graph = {name: edges(name, path) for name, path in MODULES.items()}
    cycles: List[List[str]] = []
    state: Dict[str, int] = {}  # 1: on the current path, 2: done
    path: List[str] = []

    def visit(node: str) -> None:
        state[node] = 1
        path.append(node)
        for target in sorted(graph.get(node, ())):
            if state.get(target) == 1:
                cycles.append(path[path.index(target) :] + [target])
            elif target not in state:
                visit(target)
        path.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node)
    assert not cycles, "\n".join(" -> ".join(c) for c in cycles)


def test_no_private_name_is_imported_from_another_module() -> None:
    found = []
    for name, path in MODULES.items():
        for node in imports(path, name):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("tyrekit"):
                found += [
                    f"{name}: from {node.module} import {a.name}"
                    for a in node.names
                    if a.name.startswith("_")
                    and not a.name.startswith("__")
                    and not is_module(f"{node.module}.{a.name}")
                ]
    assert not found, "\n".join(found)


@pytest.mark.parametrize("name", sorted(set(MODULES) - {"tyrekit.__main__"}))
def test_every_module_imports_first_in_a_fresh_interpreter(name: str) -> None:
    # a cycle through a package's __init__ (a.b imports a.c, whose package a imports a.b) shows only here
    code = f"import warnings; warnings.simplefilter('ignore', DeprecationWarning); import {name}"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    missing = [d for d in OPTIONAL if f"No module named '{d}'" in result.stderr]
    if missing:
        pytest.skip(f"{name} needs {missing[0]}")
    assert result.returncode == 0, result.stderr


def test_fitting_does_not_import_the_views() -> None:
    """The views draw fits (tyrekit.views.fit_report imports tyrekit.fit), so no arrow goes from fit up to
    views; tyrekit.programme, which uses both, stands above them."""
    upward = [
        f"{name} -> {target}"
        for name, path in MODULES.items()
        if name.startswith("tyrekit.fit")
        for target in edges(name, path)
        if target.startswith("tyrekit.views")
    ]
    assert not upward, "\n".join(upward)
