"""The package's shape: imports go down the data path, no import cycles, lazy imports only at the
heavy boundaries, studies never import the orchestrator, one registry for columns."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from sbeh_yield import bounds, columns
from sbeh_yield.paths import repo_dir

PACKAGE = Path(columns.__file__).resolve().parent


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _import_graph() -> dict[str, set[str]]:
    """Every module of the package -> the package modules it imports (at any level of the file)."""
    top, inner, _, typing = _imports_by_place()
    return {m: top[m] | inner[m] | typing[m] for m in top}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


#: The data path, bottom to top (README, Architecture): a module may import its own layer and the
#: layers below it, never one above.
LAYERS = ("ground", "inputs", "traffic", "harvest", "budgets", "chain", "output", "studies", "results",
          "batch", "api", "cli")
#: Modules of the ground layer: errors, files, hashes, the cache, bounds and the column registry.
GROUND = {"errors", "paths", "hashing", "io", "folders", "cache", "lifeline", "bounds", "columns", "sumo"}
#: Libraries worth loading only where they are used (compile or start-up cost, optional extras).
HEAVY = ("numba", "libsumo", "traci", "matplotlib", "scipy", "dask", "distributed", "pvlib")
#: The start-up boundary: ``sbeh-yield``'s parser and ``import sbeh_yield`` load no pandas
#: (tests/test_cli.py), so the command modules, the API facade and the OSM import whose defaults
#: the parser shows import their work where it runs.
STARTUP = ("sbeh_yield", "sbeh_yield.api", "sbeh_yield.inputs.osm")


def _layer(module: str) -> int | None:
    parts = module.split(".")
    if len(parts) == 1 or parts[1] == "__main__":
        return None  # the package's facade (__init__: the version and the API) and ``python -m``
    return 0 if parts[1] in GROUND else LAYERS.index(parts[1])


def _imports_by_place() -> tuple[dict[str, set[str]], dict[str, set[str]], set[str], dict[str, set[str]]]:
    """Module -> package modules imported at its top; module -> those imported inside functions;
    the modules that load a heavy library at their top (or through a module that does); module ->
    those imported for annotations only (``if TYPE_CHECKING:``)."""
    modules = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    top = {m: set() for m in modules}
    inner = {m: set() for m in modules}
    typing = {m: set() for m in modules}
    heavy = set()

    def targets(node, name, path):
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1] + ([base] if base else []))
            found = [f"{base}.{a.name}" for a in node.names if f"{base}.{a.name}" in modules]
            names = found + ([base] if len(found) < len(node.names) else [])
            external = [] if node.level else [(node.module or "").split(".")[0]]
        else:
            names = [a.name for a in node.names]
            external = [a.name.split(".")[0] for a in node.names]
        out = set()
        for t in names:
            while t and t not in modules:
                t = t.rsplit(".", 1)[0] if "." in t else ""
            if t and t != name:
                out.add(t)
        return out, external

    for name, path in modules.items():
        def walk(node, in_function):
            for child in ast.iter_child_nodes(node):
                if isinstance(child, (ast.Import, ast.ImportFrom)):
                    found, external = targets(child, name, path)
                    if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.dump(node.test):
                        typing[name].update(found)
                        continue
                    (inner if in_function else top)[name].update(found)
                    if not in_function and any(e in HEAVY for e in external):
                        heavy.add(name)
                walk(child, in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))
        walk(ast.parse(path.read_text()), False)
    grew = True
    while grew:
        grew = False
        for m, deps in top.items():
            if m not in heavy and deps & heavy:
                heavy.add(m)
                grew = True
    return top, inner, heavy, typing


def test_imports_go_down_the_data_path():
    top, inner, _, _ = _imports_by_place()
    upward = sorted(f"{m} -> {d}" for m in top for d in top[m] | inner[m]
                    if _layer(m) is not None and _layer(d) is not None and _layer(d) > _layer(m))
    assert upward == []


def test_every_subpackage_has_a_layer():
    subpackages = {p.parent.name for p in PACKAGE.glob("*/__init__.py")}
    assert subpackages == set(LAYERS) - {"ground", "chain", "results", "api"}
    assert {p.stem for p in PACKAGE.glob("*.py")} - {"__init__", "__main__"} == GROUND | {"chain", "results", "api"}


def test_lazy_imports_only_at_the_heavy_boundaries():
    _, inner, heavy, _ = _imports_by_place()
    light = sorted(f"{m} -> {d}" for m, deps in inner.items() for d in deps
                   if d not in heavy and m not in STARTUP and not m.startswith("sbeh_yield.cli"))
    assert light == [], "import these at the top of the module: they load nothing heavy"


def test_only_the_version_is_taken_from_the_package_itself():
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module == "sbeh_yield" and not node.level:
                names = {a.name for a in node.names} - {"__version__"}
                assert all((PACKAGE / n).is_dir() or (PACKAGE / f"{n}.py").is_file() for n in names), path


def test_the_import_graph_has_no_cycle():
    graph = _import_graph()
    # ``from sbeh_yield import __version__`` reaches the package's __init__, which re-exports the API
    # (lazily: api.py imports inside its functions); the version is the only name taken from it.
    for name, deps in graph.items():
        deps.discard("sbeh_yield")
    assert _cycles(graph) == []


@pytest.mark.parametrize("study", ["sbeh_yield.studies.siting", "sbeh_yield.studies.costs",
                                   "sbeh_yield.studies.sweep"])
def test_studies_never_import_the_orchestrator(study):
    graph = _import_graph()
    for deps in graph.values():
        deps.discard("sbeh_yield")  # __version__ only (see above)
    seen, todo = set(), [study]
    while todo:
        m = todo.pop()
        for d in graph.get(m, ()):
            if d not in seen:
                seen.add(d)
                todo.append(d)
    assert not {m for m in seen if m.startswith("sbeh_yield.batch") or m.startswith("sbeh_yield.cli")}


def test_every_kernel_output_is_registered_with_its_unit():
    from sbeh_yield.harvest import kernel

    for name, unit in zip(kernel.OUTPUT_NAMES, kernel.OUTPUT_UNITS):
        assert (columns.VARIABLES[name].unit or "") == unit, name
    assert set(kernel.OUTPUT_NAMES) <= set(columns.table("axles").columns)


def test_every_table_lists_only_registered_columns_once():
    for t in columns.TABLES.values():
        assert len(set(t.columns)) == len(t.columns), t.name
        assert set(t.columns) <= set(columns.VARIABLES), t.name
        assert t.row and all(columns.VARIABLES[c].meaning for c in t.columns)


def test_the_column_reference_is_the_registry():
    text = (repo_dir() / "docs" / "columns.md").read_text()
    assert columns.readme_block() in text, "run: python -m sbeh_yield.columns --docs"


def test_the_bounds_page_is_the_registry():
    text = (repo_dir() / "docs" / "bounds.md").read_text()
    assert bounds.table_markdown() in text, "paste sbeh_yield.bounds.table_markdown() into docs/bounds.md"


def test_an_unregistered_report_column_is_refused(tmp_path):
    import pandas as pd

    from sbeh_yield.output.parquet import UnregisteredColumn, write_parquet

    with pytest.raises(UnregisteredColumn, match="energy_kwh"):
        write_parquet(pd.DataFrame({"bump_id": ["b1"], "energy_kwh": [1.0]}), tmp_path / "daily.parquet",
                      table="daily")
    assert not any(tmp_path.iterdir())


def test_units_reach_every_reader(tmp_path):
    import pandas as pd
    import pyarrow.parquet as pq

    from sbeh_yield.output.parquet import read_table, write_parquet

    path = write_parquet(pd.DataFrame({"bump_id": ["b1"], "energy_wh": [1.0], "vehicles": [3]}),
                         tmp_path / "daily.parquet", table="daily")
    meta = pq.read_schema(path).metadata
    import json

    assert json.loads(meta[b"units"]) == {"energy_wh": "Wh", "vehicles": "1"}
    assert read_table(path).attrs["units"] == {"energy_wh": "Wh", "vehicles": "1"}
