"""The package's shape: no import cycle between its parts, no library -> app edge, short functions."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MAX_LINES = 80
LONG_OK = "# long function:"
"""A function may exceed MAX_LINES only with a comment starting with this on its ``def`` line or the next."""


def _modules(package: str) -> dict[str, Path]:
    base = ROOT / package
    found = {}
    for path in sorted(base.rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        found[".".join(parts)] = path
    return found


MODULES = {**_modules("machagrasp"), **_modules("app")}


def _imports(name: str, path: Path) -> set[str]:
    """Every module ``name`` imports, at the top or inside functions (lazy imports count too)."""
    is_package = path.name == "__init__.py"
    here = name.split(".") if is_package else name.split(".")[:-1]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[: len(here) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            out.add(target)
            out.update(f"{target}.{alias.name}" for alias in node.names)  # `from . import sub`
    return {m for m in out if m in MODULES}


def _component(module: str) -> str:
    """``machagrasp.hand._model`` -> ``machagrasp.hand``; top-level modules stand for themselves."""
    parts = module.split(".")
    if parts[0] == "app":
        return "app"
    if len(parts) >= 2 and (ROOT / "machagrasp" / parts[1]).is_dir():
        return ".".join(parts[:2])
    return module


def _component_graph() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {}
    for name, path in MODULES.items():
        src = _component(name)
        graph.setdefault(src, set())
        for target in _imports(name, path):
            dst = _component(target)
            if dst != src:
                graph[src].add(dst)
    return graph


def _find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return [*stack[stack.index(nxt) :], nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def test_the_import_walker_sees_edges_and_cycles() -> None:
    graph = _component_graph()
    assert "machagrasp.hand" in graph["machagrasp.sim"]  # sim builds scenes from hands
    assert "machagrasp.errors" in graph["machagrasp.hand"]
    assert _find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycle_between_the_packages_parts() -> None:
    cycle = _find_cycle(_component_graph())
    assert cycle is None, " -> ".join(cycle or [])


def test_the_library_never_imports_the_app() -> None:
    bad = sorted(
        (name, target)
        for name, path in MODULES.items()
        if not name.startswith("app")
        for target in _imports(name, path)
        if target.startswith("app")
    )
    assert not bad, bad
    for name, path in MODULES.items():  # nor through importlib
        if not name.startswith("app"):
            assert 'import_module("app' not in path.read_text(), name


def test_the_model_depends_only_on_errors() -> None:
    graph = _component_graph()
    assert graph["machagrasp.model"] <= {"machagrasp.errors"}, graph["machagrasp.model"]


def _long_functions() -> list[str]:
    found = []
    for folder in ("machagrasp", "app", "examples"):
        for path in sorted((ROOT / folder).rglob("*.py")):
            lines = path.read_text().splitlines()
            for node in ast.walk(ast.parse("\n".join(lines))):
                if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                    continue
                length = (node.end_lineno or node.lineno) - node.lineno + 1
                head = " ".join(lines[node.lineno - 1 : node.lineno + 1])
                if length > MAX_LINES and LONG_OK not in head:
                    found.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name} ({length} lines)")
    return found


@pytest.mark.parametrize("limit", [MAX_LINES])
def test_no_function_is_longer_than_80_lines_without_a_reason(limit: int) -> None:
    assert limit == MAX_LINES
    assert not _long_functions(), "\n".join(_long_functions())
