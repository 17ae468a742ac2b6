"""The tree shows the architecture: where ROS may be imported, that nothing imports upward, that the
code's citations of docs/model.md resolve, and that the sources are lint-clean (pyflakes).

Static checks of the source files (ast): no ROS, no DDS, no build needed.
"""
from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "fwuav_ws" / "src"
PACKAGES = {"fwuav_sim": SRC / "fwuav_sim" / "fwuav_sim", "fwuav_mpc": SRC / "fwuav_mpc" / "fwuav_mpc"}
#: The ROS client library and the generated message packages. (ament_index_python, a plain lookup
#: of installed share folders that scenario.py tries when present, is not among them.)
ROS_MODULES = re.compile(r"^(rclpy|rcl_interfaces|builtin_interfaces|rosgraph_msgs|[a-z_]+_msgs)(\.|$)")
#: fwuav_sim's layers, bottom to top; a module may import only its own layer or those below.
SIM_LAYERS = ["model", "core", "studies", "ros", "verb"]


def _modules(package: str) -> list[Path]:
    return sorted(p for p in PACKAGES[package].rglob("*.py"))


def _dotted(path: Path) -> str:
    for name, root in PACKAGES.items():
        if root in path.parents:
            return ".".join([name, *path.relative_to(root).with_suffix("").parts]).removesuffix(".__init__")
    raise ValueError(path)


def _imports(path: Path) -> set[str]:
    """Every module imported anywhere in the file (also inside functions), absolute."""
    tree = ast.parse(path.read_text(), str(path))
    here = _dotted(path).split(".")
    if path.name != "__init__.py":
        here = here[:-1]  # the package of a module
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join(here[: len(here) - node.level + 1] + ([base] if base else []))
            out.add(base)
            out.update(f"{base}.{a.name}" for a in node.names)  # 'from pkg import module'
    return out


#: Each package's layers, bottom to top; a module may import only its own layer or those below, and
#: only the layers of the other package that the table allows (fwuav_mpc builds on fwuav_sim).
LAYERS = {"fwuav_sim": ["model", "core", "studies", "ros", "verb"],
          "fwuav_mpc": ["control", "envs", "studies", "ros", "verb"]}
#: The fwuav_sim layers that each fwuav_mpc layer may use: the controller core only the flight model
#: and the core (session, scenario), the studies also fwuav_sim's studies, the ROS layer its ROS layer.
MPC_USES_SIM = {"control": {"model", "core"}, "envs": {"model", "core"}, "studies": {"model", "core", "studies"},
                "ros": {"model", "core", "studies", "ros"}, "verb": set(LAYERS["fwuav_sim"])}
#: The layers in which rclpy and the message packages may be imported.
ROS_LAYERS = {"ros"}


def _layer(dotted: str) -> str:
    """The layer of a module of either package ('fwuav_sim.scenario' -> 'core')."""
    package, *parts = dotted.split(".")
    sub = parts[0] if parts else ""
    if package == "fwuav_sim":
        return sub if sub in ("model", "studies", "ros", "verb") else "core"
    if sub not in LAYERS["fwuav_mpc"]:
        raise ValueError(f"{dotted}: every fwuav_mpc module belongs to one of {LAYERS['fwuav_mpc']}")
    return sub


def _rel(p: Path) -> str:
    return str(p.relative_to(ROOT))


def _all_modules() -> list[Path]:
    return _modules("fwuav_sim") + _modules("fwuav_mpc")


def _ros_users() -> list[Path]:
    """The modules that import rclpy or a message package themselves."""
    return [p for p in _all_modules() if any(ROS_MODULES.match(m) for m in _imports(p))]


def _outside_ros() -> list[Path]:
    return [p for p in _all_modules() if _dotted(p).count(".") == 0 or _layer(_dotted(p)) not in ROS_LAYERS]


@pytest.mark.parametrize("path", _outside_ros(), ids=_rel)
def test_ros_is_imported_only_in_the_ros_layers(path):
    """rclpy and the messages only in fwuav_sim/ros/ and fwuav_mpc/ros/. Below them (model, core,
    control, studies) not even through a module that imports them (fwuav_sim.ros.messages); a verb,
    above them, starts a node by importing it inside its main."""
    users = {_dotted(p) for p in _ros_users()}
    dotted = _dotted(path)
    verb = dotted.count(".") > 0 and _layer(dotted) == "verb"
    ros = sorted(m for m in _imports(path) if ROS_MODULES.match(m) or (m in users and not verb))
    assert not ros, f"{_rel(path)} imports {ros}: ROS belongs in a ros/ folder"


def test_the_ros_users_are_the_nodes_and_their_adapters():
    """The check above sees the modules that really import ROS (it fails if it misses them)."""
    users = {_dotted(p) for p in _ros_users()}
    assert {"fwuav_sim.ros.sim_node", "fwuav_sim.ros.messages", "fwuav_mpc.ros.controller_node"} <= users


#: The learning library and its helpers: imported by the training alone (docs/learned.md).
LEARNING_MODULES = re.compile(r"^(sklearn|threadpoolctl|joblib|torch)(\.|$)")
LEARNING_USERS = {"fwuav_mpc.studies.train"}


@pytest.mark.parametrize("path", _all_modules(), ids=_rel)
def test_the_learning_library_is_imported_by_the_training_alone(path):
    """The learned controller evaluates its network in numpy: no controller, node or campaign imports
    scikit-learn; ./fwuav train does (studies/train.py)."""
    found = sorted(m for m in _imports(path) if LEARNING_MODULES.match(m))
    if _dotted(path) in LEARNING_USERS:
        assert found, "the training no longer imports the learning library: update LEARNING_USERS"
    else:
        assert not found, f"{_rel(path)} imports {found}: only {', '.join(LEARNING_USERS)} may"


def _upward(path: Path) -> list[str]:
    """The modules ``path`` imports from a layer above its own (or not allowed to it)."""
    here = _dotted(path)
    package = here.split(".")[0]
    layer = LAYERS[package].index(_layer(here)) if here.count(".") else len(LAYERS[package]) - 1
    out = []
    for m in _imports(path):
        other = m.split(".")[0]
        if other not in PACKAGES or m.count(".") == 0:
            continue
        if other == package and LAYERS[package].index(_layer(m)) > layer:
            out.append(m)
        elif other != package and (package == "fwuav_sim"
                                   or _layer(m) not in MPC_USES_SIM[LAYERS[package][layer]]):
            out.append(m)
    return sorted(out)


@pytest.mark.parametrize("path", [p for p in _all_modules() if _dotted(p).count(".")], ids=_rel)
def test_nothing_imports_upward(path):
    upward = _upward(path)
    assert not upward, f"{_rel(path)} (layer {_layer(_dotted(path))}) imports {upward}"


def test_the_layer_check_can_fail():
    """The checker sees a function-level import of a higher layer (how the old bench hid one), and
    classifies the layers of both packages."""
    assert _layer("fwuav_sim.ros.launch") == "ros" and _layer("fwuav_sim.scenario") == "core"
    assert _layer("fwuav_mpc.control.solver") == "control"
    assert "fwuav_sim.ros.bench_node" in _imports(PACKAGES["fwuav_mpc"] / "verb" / "bench.py")
    assert _upward(PACKAGES["fwuav_mpc"] / "ros" / "demo.py") == []
    with pytest.raises(ValueError):
        _layer("fwuav_mpc.campaign")


def _graph() -> dict[str, set[str]]:
    """Module -> the package modules it imports (anywhere in the file, so a function-level import
    that closes a cycle counts)."""
    names = {_dotted(p) for p in _all_modules()}
    return {_dotted(p): {m for m in _imports(p) if m in names and m != _dotted(p)} for p in _all_modules()}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every strongly connected component of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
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

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycle():
    """No two modules import each other, directly or through others (a package's __init__ that
    imports nothing is not an edge)."""
    assert _cycles(_graph()) == []


def test_the_cycle_check_can_fail():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def _verbs() -> list[Path]:
    return [p for p in _all_modules() if "verb" in p.relative_to(SRC).parts and p.name != "__init__.py"]


@pytest.mark.parametrize("path", _verbs(), ids=_rel)
def test_verbs_import_only_the_standard_library_at_the_top(path):
    """./fwuav --help works before the environment exists: a verb's top level is stdlib only."""
    tree = ast.parse(path.read_text())
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    names = [a.name for n in top if isinstance(n, ast.Import) for a in n.names]
    names += [n.module for n in top if isinstance(n, ast.ImportFrom) and n.module]
    third_party = [m for m in names if m.split(".")[0] not in sys.stdlib_module_names
                   and m not in ("__future__", "fwuav_sim.verb")]
    assert not third_party, f"{_rel(path)} imports {third_party} at the top"


# -- citations of docs/model.md --------------------------------------------------------------------
CITATION = re.compile(r"docs/model\.md §\s?(\d+(?:\.\d+)?)(?:\s?[-–]\s?(\d+))?")


def _headings() -> set[str]:
    text = (ROOT / "docs" / "model.md").read_text()
    return {m.group(1) for m in re.finditer(r"^#{2,4} (\d+(?:\.\d+)?)[. ]", text, re.M)}


def _cited() -> list[tuple[str, str]]:
    files = [p for pkg in PACKAGES for p in _modules(pkg)] + sorted((SRC).glob("*/test/*.py")) \
        + sorted((ROOT / "tests").rglob("*.py")) + [ROOT / "README.md"] \
        + sorted(p for p in (ROOT / "docs").glob("*.md") if p.name != "model.md")
    out = []
    for f in files:
        for m in CITATION.finditer(f.read_text()):
            first = m.group(1)
            out.append((_rel(f), first))
            if m.group(2):  # a range §5-6
                out += [(_rel(f), str(n)) for n in range(int(first) + 1, int(m.group(2)) + 1)]
    return out


def test_the_code_cites_docs_model_md():
    assert len(_cited()) > 20


@pytest.mark.parametrize("where, section", sorted(set(_cited())))
def test_every_citation_resolves_to_a_heading(where, section):
    assert section in _headings(), f"{where} cites docs/model.md §{section}, which has no heading"


# -- lint -------------------------------------------------------------------------------------------
def test_sources_are_pyflakes_clean():
    paths = [str(SRC / "fwuav_sim"), str(SRC / "fwuav_mpc"), str(ROOT / "cli"), str(ROOT / "tests")]
    r = subprocess.run([sys.executable, "-m", "pyflakes", *paths], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
