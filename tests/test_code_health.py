"""The package's shape: no import cycle between its parts or its modules, no library -> app edge, no import of
another package's private module, short functions. Each rule is also run on a planted violation, so that a
checker that sees nothing cannot pass."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MAX_LINES = 80
LONG_OK = "# long function:"
"""A function may exceed MAX_LINES only with a comment starting with this on its ``def`` line or the next."""


def _modules(package: str, root: Path = ROOT) -> dict[str, Path]:
    base = root / package
    found = {}
    for path in sorted(base.rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        found[".".join(parts)] = path
    return found


MODULES = {**_modules("machagrasp"), **_modules("app")}


def _imports(name: str, path: Path, modules: dict[str, Path] | None = None) -> set[str]:
    """Every module ``name`` imports, at the top, inside functions or under ``TYPE_CHECKING`` (all count)."""
    known = MODULES if modules is None else modules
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
    return {m for m in out if m in known}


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


def _module_graph(modules: dict[str, Path]) -> dict[str, set[str]]:
    """Module -> the modules it imports (a package stands for its ``__init__``)."""
    return {n: {t for t in _imports(n, p, modules) if t != n} for n, p in modules.items()}


def _module_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def _private_imports(modules: dict[str, Path]) -> list[str]:
    """``module -> target`` where ``target`` is a private module (``_name``) of a package ``module`` is not in.
    A package's private modules are its own and its subpackages'."""
    bad = []
    for name, path in modules.items():
        for target in _imports(name, path, modules):
            parts = target.split(".")
            private = next(
                (i for i, p in enumerate(parts) if p.startswith("_") and not p.startswith("__")), None
            )
            if private is None:
                continue
            owner = ".".join(parts[:private])
            if not (name == owner or name.startswith(owner + ".")):
                bad.append(f"{name} -> {'.'.join(parts[: private + 1])}")
    return sorted(set(bad))


def _plant(tmp_path: Path, files: dict[str, str]) -> dict[str, Path]:
    for rel, text in files.items():
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(text)
    return {**_modules("pkg", tmp_path), **_modules("other", tmp_path)}


def test_the_module_rules_see_planted_violations(tmp_path: Path) -> None:
    modules = _plant(
        tmp_path,
        {
            "pkg/__init__.py": "from ._a import f as f\n",
            "pkg/_a.py": "def f():\n    from ._b import g\n",
            "pkg/_b.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from ._a import f\ng = 1\n",
            "pkg/sub/__init__.py": "",
            "pkg/sub/_c.py": "from .._a import f\n",  # a subpackage may use its parent's private modules
            "other/__init__.py": "",
            "other/m.py": "from pkg._b import g\nfrom pkg import f\n",
        },
    )
    assert _module_cycles(_module_graph(modules)) == [["pkg._a", "pkg._b"]]
    assert _private_imports(modules) == ["other.m -> pkg._b"]


def test_no_import_cycle_between_modules() -> None:
    cycles = _module_cycles(_module_graph(MODULES))
    assert not cycles, cycles


def test_no_module_imports_another_packages_private_module() -> None:
    bad = _private_imports(MODULES)
    assert not bad, "\n".join(bad)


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


def _long_functions(folders: list[Path]) -> list[str]:
    found = []
    for folder in folders:
        for path in sorted(folder.rglob("*.py")):
            lines = path.read_text().splitlines()
            for node in ast.walk(ast.parse("\n".join(lines))):
                if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                    continue
                length = (node.end_lineno or node.lineno) - node.lineno + 1
                head = " ".join(lines[node.lineno - 1 : node.lineno + 1])
                if length > MAX_LINES and LONG_OK not in head:
                    found.append(
                        f"{path.relative_to(folder.parent)}:{node.lineno} {node.name} ({length} lines)"
                    )
    return found


def test_the_long_function_rule_sees_a_planted_one(tmp_path: Path) -> None:
    body = "".join(f"    x{i} = {i}\n" for i in range(MAX_LINES))
    (tmp_path / "m.py").write_text(f"def long():\n{body}\n\ndef excused():  {LONG_OK} a table\n{body}")
    assert _long_functions([tmp_path]) == [f"{tmp_path.name}/m.py:1 long ({MAX_LINES + 1} lines)"]


def test_no_function_is_longer_than_80_lines_without_a_reason() -> None:
    long = _long_functions([ROOT / f for f in ("machagrasp", "app", "examples")])
    assert not long, "\n".join(long)
