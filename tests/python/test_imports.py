"""The vfo_py package has no import cycle: every ``import`` and ``from ... import`` in every module,
at module level or inside a function, read from the sources (ast), makes an edge of the graph,
and the graph must have no strongly connected component of more than one module. A cycle through
function-level imports works at run time but ties two modules into one: neither can be read,
tested or moved without the other.

Not edges: imports under ``if TYPE_CHECKING:`` (annotations only, never run) and the implicit import
of a submodule's parent package (a package's ``__init__`` importing its own submodules is no
cycle). ``importlib.import_module`` with a computed name cannot be read and is not an edge. The
compiled ``_core`` is a module without imports (a leaf).
"""

from __future__ import annotations

import ast
import textwrap
from pathlib import Path

import vfo_py

PACKAGE = Path(vfo_py.__file__).resolve().parent


def _modules(root: Path) -> dict[str, Path]:
    """Module name → source file of every .py file of the package at ``root``."""
    out = {}
    for path in sorted(root.rglob("*.py")):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(tree: ast.AST) -> list[tuple[int, str, list[str]]]:
    """(line, module, names) of every import statement, at any depth, outside TYPE_CHECKING blocks;
    relative imports are left with their dots for :func:`_edges` to resolve."""
    found: list[tuple[int, str, list[str]]] = []

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.Import):
            found.extend((node.lineno, alias.name, []) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            found.append((node.lineno, "." * node.level + (node.module or ""), [a.name for a in node.names]))
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return found


def _extensions(root: Path) -> set[str]:
    """Compiled modules of the package (``_core*.so``, or its ``.pyi`` stub): imported, no source."""
    return {".".join([*p.parent.relative_to(root.parent).parts, p.name.split(".")[0]])
            for pattern in ("*.so", "*.pyi") for p in root.rglob(pattern)}


def _edges(root: Path) -> dict[str, dict[str, int]]:
    """Module → {imported module of the package: line of the first such import}."""
    modules = _modules(root)
    known = set(modules) | _extensions(root)
    package = root.name
    graph: dict[str, dict[str, int]] = {name: {} for name in modules}
    for name, path in modules.items():
        here = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for line, module, names in _imports(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
            if module.startswith("."):
                level = len(module) - len(module.lstrip("."))
                base = here.split(".")[: len(here.split(".")) - (level - 1)]
                module = ".".join([*base, module.lstrip(".")]).rstrip(".")
            if module != package and not module.startswith(package + "."):
                continue
            # `from a import b`: b is the module a.b when there is one, else a name of a.
            targets = [f"{module}.{n}" if f"{module}.{n}" in known else module for n in names] or [module]
            for target in targets:
                if target in modules and target != name:
                    graph[name].setdefault(target, line)
    return graph


def find_cycles(root: Path) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    graph = _edges(root)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def connect(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in graph:
        if v not in index:
            connect(v)
    return sorted(cycles)


def _describe(root: Path, cycle: list[str]) -> str:
    graph = _edges(root)
    members = set(cycle)
    return "; ".join(f"{a} imports {b} (line {line})" for a in cycle for b, line in graph[a].items() if b in members)


def test_the_package_has_no_import_cycle() -> None:
    assert len(_modules(PACKAGE)) > 20  # the walk found the package's modules
    assert "vfo_py._core" in _extensions(PACKAGE)
    cycles = find_cycles(PACKAGE)
    assert not cycles, "import cycles: " + " | ".join(_describe(PACKAGE, c) for c in cycles)


def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "pkg"
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text), encoding="utf-8")
    return root


def test_a_cycle_through_a_function_level_import_is_found(tmp_path: Path) -> None:
    # The shape the package had: cli imports demo inside a function, demo imports cli at the top.
    root = _package(tmp_path, {
        "__init__.py": "",
        "cli.py": "def paper():\n    from pkg.demo import check\n    return check()\n",
        "demo.py": "from pkg.cli import paper\n\ndef check():\n    return 0\n",
        "plain.py": "import pkg.cli\n",
    })
    assert find_cycles(root) == [["pkg.cli", "pkg.demo"]]
    assert "pkg.cli imports pkg.demo (line 2)" in _describe(root, ["pkg.cli", "pkg.demo"])


def test_a_compiled_module_is_a_leaf_not_the_package(tmp_path: Path) -> None:
    # `from pkg import _core` names the extension, not pkg/__init__.py (which imports a module here).
    root = _package(tmp_path, {
        "__init__.py": "from pkg._core import *\nfrom pkg import tools\n",
        "_core.pyi": "def f() -> int: ...\n",
        "tools.py": "from pkg import _core\n",
    })
    assert find_cycles(root) == []
    assert _edges(root) == {"pkg": {"pkg.tools": 2}, "pkg.tools": {}}


def test_cycles_through_relative_imports_and_subpackages_are_found(tmp_path: Path) -> None:
    root = _package(tmp_path, {
        "__init__.py": "",
        "a.py": "from . import b\n",
        "b.py": "import pkg.sub.c\n",
        "sub/__init__.py": "from pkg.sub import c\n",  # a package importing its submodule: no cycle
        "sub/c.py": "from ..a import name\n",
    })
    assert find_cycles(root) == [["pkg.a", "pkg.b", "pkg.sub.c"]]


def test_annotation_only_imports_are_not_edges(tmp_path: Path) -> None:
    root = _package(tmp_path, {
        "__init__.py": "",
        "plots.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from pkg.trace import Trace\n",
        "trace.py": "def write():\n    from pkg import plots\n",
    })
    assert find_cycles(root) == []
