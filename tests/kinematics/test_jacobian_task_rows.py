"""The Jacobian's task rows as public methods: ``task_matrix``, ``generic_rank``, ``describe_task``, ``independent_task``.

What :mod:`symkin.kinematics.singular_matrix` reads from a Jacobian (issue 25
made these public; they were private methods called from that module).

* tier 1: the rows and names ``task_matrix`` gives are those of the
  Jacobian; bad arguments are refused with a clear error; the messages of
  dependent rows read as before the methods were public; a Jacobian of a
  bare :class:`~symkin.ChainModel` (no façade methods) names a working
  task instead of failing with ``AttributeError``;
* tier 2: ``generic_rank`` is numpy's rank of the rows at seeded random
  configurations; ``describe_task`` names the frame exactly where the task
  determinant differs from ⁰J's (lambdified, random configurations);
* tier 3: ``task_matrix`` rows and ``generic_rank`` against Pinocchio's
  ``computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)`` on models built from the
  same DH numbers (``support.pinocchio_models``).
"""

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.errors import DependentRowsError, InputError, ShapeError
from symkin.kinematics.jacobian import jacobian
from symkin.kinematics.tasks import ROW_NAMES, TASKS
from symkin.model.chain_model import ChainModel

pytestmark = pytest.mark.symbolic

TASK_CASES = (None, "full", "position", "orientation", "planar", ("omega_z", "v_x"), ("v_z", "omega_x", "omega_y"))


def _function(chain, M):
    return symkin.lambdify([chain.coordinates], sp.Matrix(M), params=chain.parameters, backend="numpy")


@pytest.mark.parametrize("name", ["planar-3r", "puma560", "scara"])
def test_task_matrix_is_the_jacobians_rows(name):
    arm = robots.CATALOGUE[name]()
    J = arm.jacobian()
    for task in TASK_CASES:
        A, names = J.task_matrix(task)
        want = J.task if task is None else tuple(r for r in ROW_NAMES if r in (TASKS.get(task, task)))
        assert names == want
        assert A == J.matrix.extract([ROW_NAMES.index(r) for r in names], list(range(J.cols)))
        assert J.task_matrix(rows=[ROW_NAMES.index(r) for r in reversed(names)]) == (A, names)   # row order


def test_the_determinant_is_of_the_task_matrix():
    J = robots.planar_3r().jacobian()
    A, names = J.task_matrix()
    assert names == ("v_x", "v_y", "omega_z")
    assert symkin.core.simplification.is_trig_zero(sp.expand(A.det() - J.det()))
    assert J.determinant()[0] == J.det() and J.determinant(task=names) == J.determinant()


def test_task_matrix_refuses_bad_arguments():
    J = robots.planar_2r().jacobian()
    with pytest.raises(InputError, match="give task= or rows=, not both"):
        J.task_matrix("position", [0, 1])
    with pytest.raises(ShapeError, match="row index 6 out of range"):
        J.task_matrix(rows=[0, 6])
    with pytest.raises(InputError, match="unknown row name 'v_w'"):
        J.generic_rank(("v_x", "v_w"))
    with pytest.raises(InputError, match="repeat a row"):
        J.describe_task(rows=[1, 1])


def test_describe_task_names_the_frame_only_where_it_matters():
    J2 = robots.planar_2r().jacobian(frame=2)
    assert J2.describe_task() == "rows v_x, v_y"             # z_2 parallel to z_0: the plane's rows
    assert J2.describe_task(("v_x", "v_z")) == "rows v_x, v_z in frame 2"
    assert robots.planar_2r().jacobian().describe_task(("v_x", "v_z")) == "rows v_x, v_z"   # frame 0
    assert robots.puma560().jacobian(frame=3).describe_task("full") == \
        "full rows (v_x, v_y, v_z, omega_x, omega_y, omega_z)"


def test_independent_task():
    assert robots.planar_2r().jacobian().independent_task() == (("v_x", "v_y"), False)
    J = robots.planar_2r().jacobian(task=("v_z", "omega_x"))    # both rows zero for a planar arm
    assert J.task == () and J.independent_task() == (("v_x", "v_y"), True)
    # three position rows of six joints: the working task is of all six rows, not within these
    assert robots.puma560().jacobian(task="position").independent_task() == (ROW_NAMES, True)


def test_dependent_rows_read_as_before():
    """The messages singular_matrix builds from the public methods (as they read with the private ones)."""
    J = robots.planar_2r().jacobian()
    with pytest.raises(DependentRowsError) as err:
        J.singularities(task=("v_z", "omega_x"))
    assert str(err.value) == ("det J of the rows v_z, omega_x: these rows are dependent everywhere; choose "
                              "task=('v_x', 'v_y'), whose rows are independent (rank 0 < 2 in every configuration, "
                              "so the determinant is identically zero and names no singular set)")
    d, how = J.determinant(("v_z", "omega_x"))
    assert d == 0 and how.endswith(": identically zero, these rows are dependent everywhere; choose "
                                   "task=('v_x', 'v_y'), whose rows are independent")
    assert J.determinant()[1] == "det J of the rows v_x, v_y"


def test_a_bare_model_names_a_working_task():
    """``independent_task`` derives the full Jacobian with the free function: a bare model has no ``.jacobian``."""
    arm = robots.planar_2r()
    bare = ChainModel(arm.steps, arm.name, arm.parameters, arm.simplifier)
    assert not hasattr(bare, "jacobian")
    J = jacobian(bare, task=("v_z", "omega_x"))
    assert J.independent_task() == (("v_x", "v_y"), True)
    with pytest.raises(DependentRowsError) as bare_err:
        J.singularities(task=("v_z", "omega_x"))
    with pytest.raises(DependentRowsError) as facade_err:
        arm.jacobian(task=("v_z", "omega_x")).singularities(task=("v_z", "omega_x"))
    assert str(bare_err.value) == str(facade_err.value)
    assert "choose task=('v_x', 'v_y') of all six rows" in str(bare_err.value)


@pytest.mark.numeric
@pytest.mark.parametrize("name", ["planar-2r", "planar-3r", "puma560", "scara", "stanford", "spherical-wrist"])
def test_generic_rank_is_numpys_rank_at_random_configurations(name, rng):
    arm = robots.CATALOGUE[name]()
    J = arm.jacobian()
    for task in TASK_CASES:
        A, names = J.task_matrix(task)
        f = _function(arm, A)
        ranks = {int(np.linalg.matrix_rank(np.asarray(f(q), dtype=float).reshape(A.shape), tol=1e-9))
                 for q in rng.uniform(-np.pi, np.pi, (8, arm.dof))}
        assert ranks == {J.generic_rank(task)}, (name, names, ranks)


@pytest.mark.numeric
@pytest.mark.parametrize("name", ["cylindrical", "spherical-wrist", "planar-3r"])
def test_describe_task_names_the_frame_where_the_determinant_may_change(name, rng):
    """Square task rows: where the text names no frame, ``|det|`` of ``{}^jJ``'s rows is ``{}^0J``'s (lambdified,
    random configurations); where it names frame j, the determinant does change for some task (not every mix of
    axes changes it, so only the first direction holds for each)."""
    from itertools import combinations

    arm = robots.CATALOGUE[name]()
    J0 = arm.jacobian()
    Q = rng.uniform(-np.pi, np.pi, (5, arm.dof))
    changed = []
    for j in range(1, arm.n_frames + 1):
        Jj = arm.jacobian(frame=j)
        for task in combinations(ROW_NAMES, arm.dof):
            if J0.generic_rank(task) < arm.dof or Jj.generic_rank(task) < arm.dof:
                continue
            d0, dj = ([abs(np.linalg.det(np.asarray(f(q), dtype=float).reshape(arm.dof, arm.dof))) for q in Q]
                      for f in (_function(arm, J0.task_matrix(task)[0]), _function(arm, Jj.task_matrix(task)[0])))
            same = np.allclose(d0, dj, rtol=1e-9, atol=1e-12)
            if not Jj.describe_task(task).endswith(f" in frame {j}"):
                assert same, (j, task, Jj.describe_task(task))
            elif not same:
                changed.append((j, task))
    assert changed or name == "planar-3r"   # the planar arm's frames all share z: no row of a task is mixed


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("name", ["planar-3r", "puma560", "ur5", "stanford", "scara"])
def test_task_rows_and_rank_match_pinocchio(name, rng):
    import pinocchio as pin  # test extra: a hard requirement, never skipped
    from support.pinocchio_models import build_model

    arm = robots.CATALOGUE[name]()
    numeric = arm.subs()
    model, frame_ids = build_model(numeric)
    data, tip = model.createData(), frame_ids[numeric.n_frames - 1]
    J = arm.jacobian()
    Q = rng.uniform(-np.pi, np.pi, (6, arm.dof))
    peer = [pin.computeFrameJacobian(model, data, q, tip, pin.LOCAL_WORLD_ALIGNED) for q in Q]
    for task in TASK_CASES:
        A, names = J.task_matrix(task)
        idx = [ROW_NAMES.index(r) for r in names]
        f = _function(arm, A)
        for q, P in zip(Q, peer):
            np.testing.assert_allclose(np.asarray(f(q), dtype=float).reshape(A.shape), P[idx, :], atol=1e-12)
        ranks = {int(np.linalg.matrix_rank(P[idx, :], tol=1e-9)) for P in peer}
        assert ranks == {J.generic_rank(task)}, (name, names, ranks)
