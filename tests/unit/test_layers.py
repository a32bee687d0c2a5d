"""The package's dependencies point one way (docs/architecture.md): a test of the import graph.

Each sub-package sits in a layer; a module may import from its own sub-package and from
lower layers only. Two sub-packages of one layer (the solver and the analysis) import
neither each other. Imports inside functions count as much as those at the top of a file.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import sphtank

PACKAGE = Path(sphtank.__file__).parent

# Lowest first. A sub-package may use any in an earlier layer.
LAYERS = (
    {"theory", "provenance"},
    {"scenes"},
    {"solver", "analysis"},
    {"output"},
    {"simulation"},
    {"benchmarks"},
    {"reproduction"},
    {"cli"},
)


def layer_of(part: str) -> int:
    for index, members in enumerate(LAYERS):
        if part in members:
            return index
    raise KeyError(part)


def imported_parts(source: str) -> set[str]:
    """The sphtank sub-packages a module's source imports (sphtank.X.y -> X; `from sphtank import X` -> X)."""
    parts = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = node.module.split(".")
            if names[0] != "sphtank":
                continue
            if len(names) > 1:
                parts.add(names[1])
            else:
                parts.update(alias.name for alias in node.names if alias.name != "__version__")
        elif isinstance(node, ast.Import):
            for alias in node.names:
                names = alias.name.split(".")
                if names[0] == "sphtank" and len(names) > 1:
                    parts.add(names[1])
    return parts


def violations(package: Path) -> list[str]:
    """Every import of a higher layer, or of a sibling of the same layer, as 'module imports part'."""
    found = []
    for path in sorted(package.rglob("*.py")):
        relative = path.relative_to(package)
        if relative.parts == ("__init__.py",):
            continue
        own = relative.parts[0].removesuffix(".py")
        own_layer = layer_of(own)
        for part in sorted(imported_parts(path.read_text())):
            if part == own:
                continue
            if layer_of(part) >= own_layer:
                found.append(f"{relative} (layer {own_layer}, {own}) imports {part} (layer {layer_of(part)})")
    return found


def test_every_subpackage_has_a_layer():
    parts = {p.name.removesuffix(".py") for p in PACKAGE.iterdir() if (p.is_dir() and (p / "__init__.py").exists()) or p.suffix == ".py"}
    parts.discard("__init__")
    assert sorted(parts - set().union(*LAYERS)) == []


def test_no_module_imports_a_higher_layer():
    assert violations(PACKAGE) == []


@pytest.mark.parametrize(
    ("where", "source", "expected"),
    [
        ("solver/kinds.py", "from sphtank.simulation import Simulation\n", "imports simulation"),
        ("scenes/load.py", "def f():\n    import sphtank.solver.model\n", "imports solver"),
        ("analysis/x.py", "from sphtank.solver import kinds\n", "imports solver"),
        ("theory/x.py", "from sphtank import scenes\n", "imports scenes"),
    ],
)
def test_the_check_finds_a_lower_layer_importing_a_higher_one(tmp_path, where, source, expected):
    for part in set().union(*LAYERS):
        (tmp_path / part).mkdir()
        (tmp_path / part / "__init__.py").write_text("")
    target = tmp_path / where
    target.write_text(source)
    found = violations(tmp_path)
    assert len(found) == 1 and expected in found[0]


def test_the_check_allows_a_higher_layer_importing_a_lower_one(tmp_path):
    for part in set().union(*LAYERS):
        (tmp_path / part).mkdir()
        (tmp_path / part / "__init__.py").write_text("")
    (tmp_path / "simulation" / "x.py").write_text("from sphtank.solver import model\nfrom sphtank import theory\n")
    assert violations(tmp_path) == []
