"""The import graph of the tamp package: layered, and free of cycles.

The graph is built from the source (``ast``), not by importing, so it sees every import
statement: module-level ones and the lazy ones inside functions (kept there so a heavy
stack loads only when used). Lazy imports count like any other: a lower layer that imports
a higher one inside a function still depends on it. Only imports under
``if TYPE_CHECKING:`` are left out (they never run). A lower layer reaches a higher one
only through a registry: a name declared with :meth:`tamp.registry.Registry.register_lazy`
or an entry point, imported by ``importlib`` on first use.

An import of ``pkg.sub`` is an arrow to ``pkg.sub`` only: that Python initialises ``pkg``
first is not counted, so a submodule may import a sibling through its package.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "tamp"

# Lowest first. A module belongs to the layer of the longest prefix it equals or starts
# with plus "."; "tamp" alone is the package's public facade (tamp/__init__.py).
LAYERS: list[tuple[str, tuple[str, ...]]] = [
    ("base", ("tamp.errors", "tamp.cores", "tamp.manifests", "tamp.registry", "tamp.progress", "tamp.deadline", "tamp.jsonable", "tamp.version",
              "tamp.cli_parser")),  # fmt: skip
    ("model", ("tamp.model", "tamp.plan", "tamp.stats")),
    ("geometry", ("tamp.geometry",)),  # scenes and kinematics: the language reads scene specs
    ("lang", ("tamp.lang", "tamp.cli_files")),
    ("grounding", ("tamp.grounding", "tamp.validate")),
    ("search", ("tamp.search",)),
    ("verify", ("tamp.verify",)),
    ("planning", ("tamp.planning", "tamp.plan_json", "tamp.sim")),
    ("api", ("tamp",)),
    ("llm", ("tamp.llm", "tamp.llm.backends", "tamp.llm.server")),  # the wing's facade re-exports the backend interface
    ("llmplan", ("tamp.llm.planners",)),
    ("apps", ("tamp.compare", "tamp.llm.train", "tamp.execute", "tamp.learned")),
    ("cli", ("tamp.cli", "tamp.__main__")),
]


def modules() -> dict[str, Path]:
    out = {}
    for path in ROOT.rglob("*.py"):
        parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def layer_of(module: str) -> int:
    """The layer of the longest prefix ``module`` equals or starts with (plus ".")."""
    found = [(len(prefix), index) for index, (_, prefixes) in enumerate(LAYERS) for prefix in prefixes
             if module == prefix or (prefix != "tamp" and module.startswith(prefix + "."))]  # fmt: skip
    if not found:
        raise AssertionError(f"{module} is in no layer: add it to LAYERS")
    return max(found)[1]


def _is_type_checking(node: ast.AST) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def imports(module: str, path: Path, known: dict[str, Path]) -> dict[str, int]:
    """Modules of the package that ``module`` imports -> the first line that does."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found: dict[str, int] = {}

    def resolve(name: str) -> str | None:
        while name and name not in known:
            name = name.rpartition(".")[0]
        return name or None

    def visit(node: ast.AST) -> None:
        for child in ast.iter_child_nodes(node):
            if _is_type_checking(child):
                continue
            names: list[str] = []
            if isinstance(child, ast.Import):
                names = [alias.name for alias in child.names]
            elif isinstance(child, ast.ImportFrom):
                base = child.module or ""
                if child.level:
                    up = package.split(".")[: len(package.split(".")) - child.level + 1]
                    base = ".".join(up + ([base] if base else []))
                # `from pkg import sub` names the submodule; `from pkg import name` the package
                names = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in child.names]
            for name in names:
                if name == "tamp" or name.startswith("tamp."):
                    target = resolve(name)
                    if target is not None and target != module:
                        found.setdefault(target, child.lineno)
            visit(child)

    visit(ast.parse(path.read_text(), str(path)))
    return found


def graph() -> dict[str, dict[str, int]]:
    known = modules()
    return {m: imports(m, p, known) for m, p in known.items()}


def cycles(edges: dict[str, dict[str, int]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    counter = 0
    for root in sorted(edges):
        if root in index:
            continue
        work = [(root, iter(sorted(edges.get(root, {}))))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(edges.get(child, {})))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    top = stack.pop()
                    on_stack.discard(top)
                    component.append(top)
                    if top == node:
                        break
                if len(component) > 1:
                    out.append(sorted(component))
    return out


def test_every_module_has_a_layer():
    for module in modules():
        layer_of(module)


def test_every_import_goes_to_the_same_or_a_lower_layer():
    known = modules()
    upward = []
    for module, targets in graph().items():
        for target, line in targets.items():
            if layer_of(target) > layer_of(module):
                where = f"{known[module].relative_to(ROOT.parent)}:{line}"
                upward.append(f"{where}: {module} ({LAYERS[layer_of(module)][0]}) imports "
                              f"{target} ({LAYERS[layer_of(target)][0]})")  # fmt: skip
    assert upward == [], "imports from a lower layer to a higher one:\n" + "\n".join(upward)


def test_no_import_cycles():
    assert cycles(graph()) == []


def test_the_checks_can_fail():
    """The graph builder sees lazy imports and the cycle finder finds cycles."""
    edges = graph()
    assert "tamp.verify.planner" in edges["tamp.planning"]  # a lazy (in-function) import
    assert "tamp.geometry.scene" not in edges["tamp.model.problem"]  # under TYPE_CHECKING
    assert cycles({"a": {"b": 1}, "b": {"c": 1}, "c": {"a": 1}, "d": {"a": 1}}) == [["a", "b", "c"]]


def test_the_engine_names_no_implementation_package():
    """Skills and predicates plug in through entry points (``tamp.skills``,
    ``tamp.predicates``): no module of the engine imports the ``skills`` or ``predicates``
    packages, lazily or not."""
    offenders = []
    for module, path in modules().items():
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else [])  # fmt: skip
            offenders += [f"{module}:{node.lineno} imports {n}" for n in names
                          if n.split(".")[0] in ("skills", "predicates")]  # fmt: skip
    assert not offenders, offenders
