"""The house: one-way layers, no import circles, no private names across modules, a lazy front door,
old module paths that warn and still work, algorithms that never call the façade, public names in pickles.

Each assertion fails on the layout before issue 23 (the flat package had two circles, seven private
names from ``walk`` in ``program``, ``chain.jacobian()`` called back from four algorithms, a Jacobian
pickle naming eleven internal modules and ``import symkin`` loading 31 modules).
"""

import ast
import pickle
import subprocess
import sys
import warnings
from pathlib import Path

import grimp
import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.model.chain_model import ChainModel
from symkin.model.store import store_of
from symkin.moved_modules import MOVED
from support import ROOT

pytestmark = pytest.mark.symbolic

SOURCE = Path(symkin.__file__).parent


def _graph():
    return grimp.build_graph("symkin", cache_dir=None)


def test_no_import_circle_at_any_depth():
    """Tarjan's strongly connected components of the module graph (imports inside functions count)."""
    g = _graph()
    edges = {m: set(g.find_modules_directly_imported_by(m)) for m in g.modules}
    index, low, on, stack, circles = {}, {}, set(), [], []

    def visit(v, counter=[0]):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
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
                circles.append(sorted(comp))

    for m in sorted(g.modules):
        if m not in index:
            visit(m)
    assert circles == []


def test_the_layers_contract_holds():
    """``lint-imports`` (import-linter, the contract in pyproject.toml) as ``make test`` runs it."""
    exe = Path(sys.executable).with_name("lint-imports")
    p = subprocess.run([str(exe)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stdout[-3000:]
    assert "1 kept, 0 broken" in p.stdout


def test_the_contract_names_every_subpackage():
    """A new subpackage must take its place in the layers (else import-linter would not check it)."""
    import tomllib

    layers = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"][0]["layers"]
    named = {m.strip() for layer in layers for m in layer.split("|")}
    present = {f"symkin.{p.stem}" for p in SOURCE.glob("*.py") if p.stem not in ("__init__", "__main__", "moved_modules")}
    present |= {f"symkin.{p.parent.name}" for p in SOURCE.glob("*/__init__.py")}
    assert present - named == set()


def _private_imports(path: Path):
    tree = ast.parse(path.read_text())
    modules = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.level or (node.module or "").startswith("symkin")):
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    yield f"{path.relative_to(SOURCE)}:{node.lineno}: imports {a.name}"
                modules.add(a.asname or a.name)
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in modules \
                and node.attr.startswith("_") and not node.attr.startswith("__"):
            yield f"{path.relative_to(SOURCE)}:{node.lineno}: uses {node.value.id}.{node.attr}"


def test_no_private_name_crosses_a_module():
    found = [hit for p in sorted(SOURCE.rglob("*.py")) for hit in _private_imports(p)]
    assert found == []


def test_no_module_past_the_size_a_reader_keeps_in_view():
    big = {str(p.relative_to(SOURCE)): n for p in SOURCE.rglob("*.py")
           if (n := len(p.read_text().splitlines())) > 620}
    assert big == {}


def test_import_symkin_is_lazy():
    code = ("import sys, symkin; "
            "print(sorted(m for m in sys.modules if m.startswith('symkin')), 'sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "['symkin', 'symkin.lazy', 'symkin.moved_modules', 'symkin.version'] False"


def test_every_public_name_resolves_and_dir_lists_it():
    for name in symkin.__all__:
        assert getattr(symkin, name) is not None, name
    assert set(symkin.__all__) <= set(dir(symkin))
    with pytest.raises(AttributeError, match="has no attribute 'nothing'"):
        symkin.nothing


@pytest.mark.parametrize("old", sorted(MOVED))
def test_old_module_paths_warn_and_still_work(old):
    sys.modules.pop(f"symkin.{old}", None)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        module = __import__(f"symkin.{old}", fromlist=["*"])
    assert [w.category for w in caught] == [DeprecationWarning]
    assert f"symkin.{MOVED[old][0]}" in str(caught[0].message)
    for target in MOVED[old]:
        real = __import__(f"symkin.{target}", fromlist=["*"])
        for name in getattr(real, "__all__", ()):
            assert getattr(module, name) is getattr(real, name), (old, name)


def test_old_names_of_the_split_modules_still_import():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from symkin.jacobians import TASKS, compact_jacobian, jacobian  # noqa: F401
        from symkin.program import PROGRAM_DOF, Program, jacobian_program, resolve_form  # noqa: F401
    assert PROGRAM_DOF == 9 and TASKS["planar"] == ("v_x", "v_y", "omega_z")


def _bare(chain):
    """The same chain as a plain model: no façade methods at all."""
    return ChainModel(chain.steps, chain.name, chain.parameters, chain.simplifier)


def test_algorithms_take_the_model_never_the_facade():
    """Every derivation runs on a bare ChainModel (it has none of SerialChain's methods) and gives what the
    façade gives: no algorithm calls a façade method."""
    from symkin.kinematics import (accelerations, analytical, inverse, jacobian, jacobian_derivatives, singular_chain,
                                   statics, velocities)

    arm = robots.planar_3r()
    bare = _bare(arm)
    assert not hasattr(bare, "jacobian")
    f = sp.symbols("f_1:4", real=True)
    pairs = [
        (jacobian.jacobian(bare), arm.jacobian()),
        (singular_chain.singularities(bare).conditions, arm.singularities().conditions),
        (jacobian_derivatives.hessian(bare).array, arm.hessian().array),
        (jacobian_derivatives.jacobian_dot_rates(bare), arm.jacobian_dot_rates()),
        (inverse.inverse_jacobian(bare), arm.inverse_jacobian()),
        (statics.joint_forces(bare, f, (0, 0, 0)), arm.joint_forces(f, (0, 0, 0))),
        (statics.joint_forces(bare, f, (0, 0, 0), method="propagation"),
         arm.joint_forces(f, (0, 0, 0), method="propagation")),
        (velocities.link_velocities(bare)[3].v, arm.link_velocities()[3].v),
        (accelerations.link_accelerations(bare)[3].v_dot, arm.link_accelerations()[3].v_dot),
        (analytical.analytical_jacobian(bare, "ZYX"), arm.analytical_jacobian("ZYX")),
        (jacobian.jacobian(bare, form="program").outputs, arm.jacobian(form="program").outputs),
        (jacobian_derivatives.hessian(bare, form="program").outputs, arm.hessian(form="program").outputs),
    ]
    for got, want in pairs:
        assert got == want
    q = np.array([0.3, 1.1, -0.4])
    iv = inverse.InverseVelocity(bare, backend="numpy")
    np.testing.assert_allclose(iv.jacobian(q), arm.inverse_velocity(backend="numpy").jacobian(q), atol=1e-14)
    rates = inverse.joint_rates(bare, [0.1, 0.2, 0.3], at=dict(zip(bare.coordinates, q)))
    np.testing.assert_allclose(rates, arm.joint_rates([0.1, 0.2, 0.3], at=dict(zip(arm.coordinates, q))))


def test_the_facade_and_the_free_functions_share_one_store():
    arm = robots.planar_2r()
    assert arm.jacobian() is symkin.jacobian(arm, form="auto") is symkin.jacobian(arm)
    assert arm.hessian() is symkin.hessian(arm)
    assert arm.inverse_jacobian() is symkin.inverse_jacobian(arm)
    assert "_jacobians" not in vars(arm) and "_velocities" not in vars(arm)  # nothing derived in the model


def test_public_classes_and_pickles_name_symkin_only():
    arm = robots.planar_2r()
    arm.link_accelerations(), arm.hessian(), arm.jacobian(frame=1)   # the chain computes more first
    J = arm.jacobian()
    data = pickle.dumps(J)
    modules = {m.decode() for m in __import__("re").findall(rb"symkin[\w.]*", data)}
    assert modules == {"symkin"}, modules
    assert pickle.loads(data) == J and pickle.loads(data).frame == 0
    for name in ("Jacobian", "SerialChain", "Program", "Hessian", "Coordinate", "Step", "ChainModel",
                 "NumericFunction", "InverseVelocity", "LinkAccelerations", "SymkinError"):
        assert getattr(symkin, name).__module__ == "symkin", name
    assert repr(symkin.SerialChain).startswith("<class 'symkin.SerialChain'")


def test_a_pickled_numeric_function_carries_its_recipe_version():
    from symkin.numeric.functions import RECIPE_VERSION, from_recipe

    f = robots.planar_2r(numeric=True).jacobian().lambdify(backend="numpy")
    reduce, (version, recipe) = f.__reduce__()
    assert reduce is from_recipe and version == RECIPE_VERSION
    g = pickle.loads(pickle.dumps(f))
    np.testing.assert_allclose(g([0.2, 0.3]), f([0.2, 0.3]))
    with pytest.raises(symkin.InputError, match="recipe version 0"):
        from_recipe(0, recipe)


def test_no_joint_type_is_compared_by_name_in_an_algorithm():
    """kinematics/, model/form and the program engine ask the joint's hooks, never ``kind == "R"``."""
    pattern = __import__("re").compile(r"""(kind|kinds\[[^\]]*\])\s*(==|!=|in)\s*\(?["']""")
    hits = []
    for p in sorted((SOURCE / "kinematics").glob("*.py")) + [SOURCE / "model" / "form.py"]:
        for n, line in enumerate(p.read_text().splitlines(), 1):
            if pattern.search(line) or 'moves == "' in line:
                hits.append(f"{p.name}:{n}: {line.strip()}")
    assert hits == []


def test_a_chain_and_its_store_go_away_together():
    """The store's results name their chain; the chain holds its store: a cycle the collector frees."""
    import gc
    import weakref

    arm = robots.planar_2r()
    alive = weakref.ref(arm)
    arm.jacobian(), arm.hessian(), arm.link_velocities()
    del arm
    gc.collect()
    assert alive() is None


def test_the_store_is_never_pickled_or_copied():
    import copy

    arm = robots.planar_2r()
    arm.jacobian()
    for other in (pickle.loads(pickle.dumps(arm)), copy.copy(arm), copy.deepcopy(arm)):
        assert other.steps == arm.steps and len(store_of(other)) == 0


def test_pickles_of_symkin_0_1_still_load():
    """Written by the flat layout (symkin.jacobians.Jacobian, symkin.result._rebuild, a chain's `links` field)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        data = pickle.loads((ROOT / "tests" / "data" / "pickles_0.1" / "results.pkl").read_bytes())
    assert type(data["jacobian"]) is symkin.Jacobian and data["jacobian"] == robots.planar_2r().jacobian()
    assert data["chain"].steps == robots.puma560().steps
    assert data["chain"].jacobian(frame=3).det() == robots.puma560().jacobian(frame=3).det()
    assert data["velocities"] == robots.planar_2r().link_velocities()[2].v


def test_store_keys_are_the_checked_arguments():
    arm = robots.planar_2r()
    assert arm.jacobian(frame=-1) is arm.jacobian(frame=3)
    arm.jacobian(frame=1)
    for bad in (True, 1.0):
        with pytest.raises(symkin.FrameIndexError):
            arm.jacobian(frame=bad)


def test_simplify_with_a_program_form_is_refused_not_ignored():
    arm = robots.planar_2r()
    with pytest.raises(symkin.InputError, match="program form is not simplified"):
        symkin.jacobian(arm, simplify=sp.trigsimp, form="program")
    with pytest.raises(symkin.InputError, match="program form is not simplified"):
        symkin.link_velocities(arm, simplify=None, form="program")


def test_uncached_velocities_know_their_simplifier():
    vel = symkin.link_velocities(robots.planar_2r(), max_ops=None)   # not the store's: another max_ops
    assert vel.in_frame(0)[3].omega == robots.planar_2r().link_velocities().in_frame(0)[3].omega


def test_step_and_steps_keep_their_old_names():
    from symkin.model.joints import Link, Step

    arm = robots.planar_2r()
    assert Link is Step and arm.links is arm.steps
    again = symkin.SerialChain(links=arm.steps, name="again")          # symkin 0.1's keyword
    assert again.jacobian().det() == arm.jacobian().det()
    with pytest.raises(symkin.DHError, match="not both"):
        symkin.SerialChain(arm.steps, links=arm.steps)
