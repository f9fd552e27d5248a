"""The shape of the house: no import circles, sims never imports analysis, analysis uses
only sims' documented public API, no module imports another's private name, short functions.

Imports are read from the source (``ast``), module-level and function-level alike, so a lazy
import inside a function counts as a dependency too.
"""

import ast
from pathlib import Path

import pytest

import sims

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("sims", "analysis")
MAX_FUNCTION_LINES = 60


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _sources(*folders: str) -> dict[str, Path]:
    return {_module_name(p): p for folder in folders for p in sorted((ROOT / folder).rglob("*.py"))}


def _imports(path: Path) -> list[tuple[str, str | None]]:
    """(module, name) for every import in the file; name is None for ``import module``."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out += [(node.module, alias.name) for alias in node.names]
        elif isinstance(node, ast.Import):
            out += [(alias.name, None) for alias in node.names]
    return out


def _resolve(module: str, name: str | None, known: set[str]) -> str | None:
    """The known module an import refers to (``from sims import log`` → ``sims.log``)."""
    if name and f"{module}.{name}" in known:
        return f"{module}.{name}"
    return module if module in known else None


def _graph(folder: str) -> dict[str, set[str]]:
    sources = _sources(folder)
    known = set(sources)
    graph = {m: set() for m in known}
    for module, path in sources.items():
        for imported, name in _imports(path):
            target = _resolve(imported, name, known)
            if target and target != module and target != folder:
                graph[module].add(target)
    return graph


@pytest.mark.parametrize("folder", PACKAGES)
def test_no_import_circle(folder):
    graph = _graph(folder)
    state: dict[str, int] = {}
    path: list[str] = []

    def visit(node):
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                raise AssertionError("import circle: " + " → ".join([*path, nxt]))
            if nxt not in state:
                visit(nxt)
        path.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node)


def test_sims_never_imports_analysis():
    offenders = [
        f"{m}: {imported}"
        for m, path in _sources("sims").items()
        for imported, _ in _imports(path)
        if imported == "analysis" or imported.startswith("analysis.")
    ]
    assert offenders == []


def test_analysis_uses_only_the_public_api_of_sims():
    allowed = sims.PUBLIC_FOR_ANALYSIS
    offenders = []
    for m, path in _sources("analysis").items():
        for imported, name in _imports(path):
            is_sims = imported == "sims" or imported.startswith("sims.")
            if is_sims and name not in allowed.get(imported, set()):
                offenders.append(f"{m}: from {imported} import {name}")
    assert offenders == [], "see sims.PUBLIC_FOR_ANALYSIS"


def test_no_private_name_is_imported_across_modules():
    files = {**_sources("sims", "analysis", "tests"), **_sources("workflow")}
    offenders = [
        f"{m}: from {imported} import {name}"
        for m, path in files.items()
        for imported, name in _imports(path)
        if name and name.startswith("_") and not name.startswith("__")
    ]
    assert offenders == []


def test_no_function_longer_than_sixty_lines():
    long = []
    for m, path in _sources(*PACKAGES).items():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                lines = node.end_lineno - node.lineno + 1
                if lines > MAX_FUNCTION_LINES:
                    long.append(f"{m}.{node.name}: {lines} lines")
    assert long == []


def test_the_cli_offers_what_the_package_has():
    """The CLI's choices come from one place each (the registry of cases, the builders)."""
    from sims.__main__ import EXPERIMENTS as CLI_EXPERIMENTS
    from sims.__main__ import SETUPS as CLI_SETUPS
    from sims.experiment import SETUPS
    from sims.sessions import EXPERIMENTS

    assert tuple(CLI_SETUPS) == tuple(SETUPS)
    assert tuple(CLI_EXPERIMENTS) == tuple(EXPERIMENTS)


def test_every_logged_field_is_named_once_in_the_loop():
    """sims.loop.LOGGED names every field the log's schema has (but the plan's /hand), once."""
    from sims.log import TOPICS
    from sims.loop import LOGGED

    expected = [(t, f) for t, (_, fields) in TOPICS.items() if t != "/hand" for f, _ in fields]
    assert sorted(LOGGED.values()) == sorted(expected)
    assert len(set(LOGGED.values())) == len(LOGGED)


def test_the_loop_packs_its_fields_in_the_order_logged_names_them():
    """sims.loop's record is built in LOGGED's order: each argument and compensator attribute a
    distinct value, read back from the flat record at LOGGED's place."""
    from types import SimpleNamespace

    from sims.loop import LOGGED, TICK_VALUES, tick_fields, tick_record

    names = list(LOGGED)
    comp = SimpleNamespace(**{n[5:]: (n,) for n in names if n.startswith("comp.")})
    args = {a: comp if a == "comp" else (a,) for a in TICK_VALUES}
    assert [g[0] for g in tick_fields(**args)] == names
    assert list(tick_record(**args)) == names


def test_nothing_but_the_benchmarks_starts_snakemake():
    """One workflow: no module, script or rule starts a nested Snakemake; the studies'
    configurations are wildcards of the paper's rules. sims.bench times the workflow as a user
    runs it, and is the one exception."""
    offenders = []
    files = {**_sources("sims", "analysis"), **_sources("workflow")}
    for m, path in files.items():
        if m == "sims.bench":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and node.value == "snakemake":
                offenders.append(f"{m}: line {node.lineno}")
    for rules in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        for i, line in enumerate(rules.read_text().splitlines(), 1):
            if "snakemake " in line and ("shell" in line or line.strip().startswith('"')):
                offenders.append(f"{rules.name}: line {i}")
    assert offenders == []


#: The folders each package's code digests leave out of what the sessions (sims) and a
#: configuration's claims (analysis) run (workflow/rules/common.smk).
NOT_IN_THE_RUNS = {"sims": ("studies",), "analysis": ("studies", "figures", "docs")}


@pytest.mark.parametrize("package", PACKAGES)
def test_what_a_run_digests_imports_no_study(package):
    """The code digests leave the studies/ folders out of what the sessions and a configuration's
    claims run, which is sound only if none of that code imports a study: a study derives
    configurations and reads outcomes, and is never a part of a session or of a claims job."""
    left_out = tuple(f"{package}.{f}" for f in NOT_IN_THE_RUNS[package])
    studies = f"{package}.studies"

    def inside(m: str, folders: tuple[str, ...]) -> bool:
        return any(m == f or m.startswith(f + ".") for f in folders)

    offenders = [
        f"{m}: {imported}"
        for m, path in _sources(package).items()
        if not inside(m, left_out)
        for imported, name in _imports(path)
        if inside(imported, (studies,)) or (imported == package and name == "studies")
    ]
    assert offenders == []


#: The plants' engine adapters and the module that picks one: the only plant modules that may
#: import an engine.
ENGINE_MODULES = {"sims.plants.bullet_engine", "sims.plants.mujoco_engine", "sims.plants.engines"}


def test_the_plant_models_import_no_engine():
    """Each setup's model (springs, friction bounds, load shares, truth, advance) is
    engine-neutral: only the adapters talk to PyBullet or MuJoCo."""
    engines = ("pybullet", "mujoco", *ENGINE_MODULES - {"sims.plants.engines"})
    offenders = [
        f"{m}: {imported}"
        for m, path in _sources("sims/plants").items()
        if m not in ENGINE_MODULES
        for imported, _ in _imports(path)
        if any(imported == e or imported.startswith(e + ".") for e in engines)
    ]
    assert offenders == []


def test_the_plants_and_the_identification_import_no_algorithm():
    """Eq. (1)'s law is its own module: the devices and the identification model friction without
    the compensators (sims.compensator), which are the thing under test."""
    offenders = [
        f"{m}: {imported}"
        for m, path in _sources("sims").items()
        if m.startswith("sims.plants") or m in ("sims.identify", "sims.friction_law")
        for imported, _ in _imports(path)
        if imported in ("sims.compensator", "sims.baselines")
    ]
    assert offenders == []


def test_the_algorithms_import_the_standard_library_only():
    """sims.compensator, the baselines and the law they assume can be lifted onto a real
    controller as they are: nothing but the standard library and each other."""
    import sys

    offenders = [
        f"{m}: {imported}"
        for m in ("sims.compensator", "sims.baselines", "sims.friction_law")
        for imported, _ in _imports(_sources("sims")[m])
        if imported.split(".")[0] not in sys.stdlib_module_names
        and imported not in ("sims.friction_law", "__future__")
    ]
    assert offenders == []


def test_no_code_is_built_from_strings():
    """No eval or exec in the packages or the workflow's scripts: code is read where it is."""
    files = {**_sources(*PACKAGES), **_sources("workflow")}
    offenders = [
        f"{m}: line {node.lineno}"
        for m, path in files.items()
        for node in ast.walk(ast.parse(path.read_text()))
        if isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id in ("eval", "exec")
    ]
    assert offenders == []


def test_the_wheel_ships_the_files_the_config_reads():
    """sims.config reads the default config and its schema from the clone, or from a wheel's
    package data: pyproject.toml force-includes exactly those two files where it looks."""
    import tomllib

    from sims import config

    shipped = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["hatch"]["build"]
    shipped = shipped["targets"]["wheel"]["force-include"]
    in_clone = {config.DEFAULT_CONFIG, config.SCHEMA}
    assert {ROOT / source for source in shipped} == in_clone
    assert all(target == f"sims/_data/{Path(source).name}" for source, target in shipped.items())


#: The longest a module may grow (issue 39: past it, a module holds more than one idea).
MAX_MODULE_LINES = 400


def test_no_module_longer_than_four_hundred_lines():
    files = {**_sources(*PACKAGES, "tests", "workflow"), ".ci": ROOT / ".ci" / "recheck_studies.py"}
    long = [
        f"{m}: {n} lines"
        for m, p in files.items()
        if (n := len(p.read_text().splitlines())) > MAX_MODULE_LINES
    ]
    assert long == []
