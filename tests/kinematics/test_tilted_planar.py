"""Tier 2: planar arms whose plane is tilted in their frames (issue 22, point 2).

A planar 2R or 3R described in frames whose z axes are not normal to its
plane -- modified DH ``α₀ = 0.3`` or ``π/2``, a URDF base ``rpy="0.3 0 0"``,
URDF joint axes ``"0 0.6 0.8"`` in every link frame -- has more non-zero
twist rows than joints, and some sets of as many rows as joints (its two
ω rows, its three position rows) are dependent everywhere. Required:

* the default task's rows have full generic rank (the numeric rank of the
  lambdified rows at seeded random configurations), its determinant is the
  planar one times a non-zero constant, and the singular set is the planar
  arm's (``sin θ₂ = 0``, lengths dropped);
* the frame of the rows is stated when it is not {0}'s (``in frame 2``);
* ``inverse_jacobian()`` has no ``zoo``, lambdifies, and equals numpy's
  inverse of the task rows and reproduces the rates through numpy's
  pseudo-inverse of the whole twist; ``joint_rates(..., at=)`` works at a
  regular configuration;
* an explicitly chosen dependent task is refused by
  :class:`symkin.DependentRowsError` naming a task that works.

References
----------
Ghosal, lecture 19: the planar 2R and 3R (eqs. 17–18) and their singular
set ``sin θ₂ = 0``.
"""

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import DependentRowsError, SerialChain, coordinates
from symkin.io.urdf import from_urdf

pytestmark = pytest.mark.numeric

#: σ_min/σ_max of rows counted as independent at a random configuration (they are O(1) here).
INDEPENDENT = 1e-6
#: Agreement of the closed-form inverse with numpy's (both double precision, well-conditioned points).
INV_TOL = 1e-9

t1, t2, t3 = coordinates("theta_1:4")
l1, l2, l3 = sp.symbols("l_1:4", positive=True)
LENGTHS = {l1: 1.0, l2: 0.7, l3: 0.4}


def _dh(alpha, n):
    rows = [{"alpha": alpha, "theta": t1}, {"a": l1, "theta": t2}]
    if n == 3:
        rows += [{"a": l2, "theta": t3}, {"a": l3, "name": "Tool"}]
    else:
        rows += [{"a": l2, "name": "Tool"}]
    return SerialChain.from_dh(rows, name=f"tilted-{n}r", parameters={k: v for k, v in LENGTHS.items()
                                                                      if k in (l1, l2, l3)[:n]})


def _urdf(n, rpy="0 0 0", axis="0 0 1"):
    """n revolute joints about ``axis``, links of length 1 along x (normal to the axes), a fixed tool."""
    links = "".join(f'<link name="L{i}"/>' for i in range(n + 1)) + '<link name="tool"/>'
    joints = "".join(
        f'<joint name="j{i + 1}" type="revolute"><parent link="L{i}"/><child link="L{i + 1}"/>'
        f'<origin xyz="{"0 0 0" if i == 0 else "1 0 0"}" rpy="{rpy if i == 0 else "0 0 0"}"/>'
        f'<axis xyz="{axis}"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>' for i in range(n))
    tool = '<joint name="tip" type="fixed"><parent link="L%d"/><child link="tool"/><origin xyz="1 0 0"/></joint>' % n
    return from_urdf(f'<robot name="tilted">{links}{joints}{tool}</robot>')


#: name -> (builder, dof, the default task of ⁰J, the planar determinant up to a constant)
CASES = {
    "dh-alpha0.3-2r": (lambda: _dh(sp.Rational(3, 10), 2), 2, ("v_x", "v_y"), l1 * l2 * sp.sin(t2)),
    "dh-alpha-pi/2-2r": (lambda: _dh(sp.pi / 2, 2), 2, ("v_x", "v_z"), l1 * l2 * sp.sin(t2)),
    "dh-alpha0.3-3r": (lambda: _dh(sp.Rational(3, 10), 3), 3, ("v_x", "v_y", "omega_z"), l1 * l2 * sp.sin(t2)),
    "urdf-rpy0.3-2r": (lambda: _urdf(2, rpy="0.3 0 0"), 2, ("v_x", "v_y"), sp.sin(t2)),
    "urdf-axes-2r": (lambda: _urdf(2, axis="0 0.6 0.8"), 2, ("v_x", "v_y"), sp.sin(t2)),
    "urdf-axes-3r": (lambda: _urdf(3, axis="0 0.6 0.8"), 3, ("v_x", "v_y", "omega_z"), sp.sin(t2)),
}


@lru_cache(maxsize=None)
def _chain(name):
    return CASES[name][0]()


def _configs(ch, rng, k=20):
    return rng.uniform(-np.pi, np.pi, (k, ch.dof))


def _regular(q):
    """Well away from sin θ₂ = 0 (the planar singular set)."""
    return abs(np.sin(q[1])) > 0.2


@pytest.mark.parametrize("name", CASES)
def test_default_task_rows_have_full_generic_rank(name, rng):
    ch = _chain(name)
    _, dof, expected, _ = CASES[name]
    J = ch.jacobian(form="closed")
    assert J.task == expected
    f = J.lambdify()
    rows = [J.row_names.index(r) for r in J.task]
    ratios = []
    for q in _configs(ch, rng):
        sv = np.linalg.svd(np.asarray(f(q), dtype=float)[rows], compute_uv=False)
        ratios.append(sv[-1] / sv[0])
    assert len(rows) == dof and np.median(ratios) > INDEPENDENT


@pytest.mark.parametrize("name", CASES)
def test_det_is_the_planar_determinant_times_a_constant(name):
    ch = _chain(name)
    planar = CASES[name][3]
    d = ch.jacobian(form="closed").det()
    assert d != 0
    ratio = sp.simplify(d / planar)
    assert not ratio.free_symbols & set(ch.coordinates) and ratio != 0
    assert not ratio.free_symbols  # lengths cancel: the constant is the tilt's


@pytest.mark.parametrize("name", CASES)
def test_singular_set_is_the_planar_one(name):
    ch = _chain(name)
    symbolic = name.startswith("dh")
    for s in (ch.jacobian(form="closed").singularities(), ch.singularities()):
        assert [str(c) for c in s] == ["sin(theta_2) = 0  (theta_2 = 0, pi)"], s
        assert "0 = 0" not in str(s)
        if symbolic:
            assert set(s.dropped) >= {l1, l2}
    s0 = ch.jacobian(form="closed").singularities()
    assert s0.frame == 0 and s0.task == CASES[name][2] and " in frame" not in s0.description


@pytest.mark.parametrize("name", CASES)
def test_chain_singular_set_states_the_frame_of_its_rows(name):
    """The chain's set is taken where J is most compact; its rows are that frame's, and the text says so."""
    ch = _chain(name)
    s = ch.singularities()
    C = symkin.kinematics.jacobian.compact_jacobian(ch)
    assert s.frame == C.frame != 0
    assert s.description.endswith(f" in frame {C.frame}")
    rows = [C.row_names.index(r) for r in s.task]
    assert all(any(e != 0 for e in C.matrix.row(i)) for i in rows)  # rows that frame's J has


def test_the_pi_half_tilt_names_rows_of_the_stated_frame():
    """⁰J of the π/2 tilt has non-zero rows v_x, v_z (and ω_y); the rows of frame 2 are v_x, v_y."""
    ch = _chain("dh-alpha-pi/2-2r")
    J0 = ch.jacobian(form="closed")
    assert [r for r, i in zip(J0.row_names, range(6)) if any(e != 0 for e in J0.matrix.row(i))] == \
        ["v_x", "v_z", "omega_y"]
    s = ch.singularities()
    assert s.task == ("v_x", "v_y") and s.description == "det J of the rows v_x, v_y in frame 2"


@pytest.mark.parametrize("name", CASES)
def test_inverse_jacobian_lambdifies_and_matches_numpy(name, rng):
    ch = _chain(name)
    inv = ch.inverse_jacobian()
    assert not inv.matrix.has(sp.zoo, sp.nan, sp.oo, -sp.oo)
    assert [str(c) for c in inv.singular] == ["sin(theta_2) = 0  (theta_2 = 0, pi)"]
    J = ch.jacobian(frame=inv.frame, form="closed")
    rows = [J.row_names.index(r) for r in inv.row_names]
    f_inv, f_J = inv.lambdify(), J.lambdify()
    checked = 0
    for q in _configs(ch, rng):
        if not _regular(q):
            continue
        Jq = np.asarray(f_J(q), dtype=float)
        Iq = np.asarray(f_inv(q), dtype=float)
        np.testing.assert_allclose(Iq, np.linalg.inv(Jq[rows]), rtol=INV_TOL, atol=INV_TOL)
        qd = rng.normal(size=ch.dof)
        V = Jq @ qd   # a twist the arm can make
        np.testing.assert_allclose(Iq @ V[rows], qd, atol=INV_TOL)
        np.testing.assert_allclose(np.linalg.pinv(Jq) @ V, qd, atol=INV_TOL)
        checked += 1
    assert checked >= 10


@pytest.mark.parametrize("name", CASES)
def test_joint_rates_at_a_regular_point(name, rng):
    ch = _chain(name)
    inv = ch.inverse_jacobian()
    J = ch.jacobian(frame=inv.frame, form="closed")
    rows = [J.row_names.index(r) for r in inv.row_names]
    q = np.array([0.4, 1.1, -0.7][:ch.dof])
    qd = rng.normal(size=ch.dof)
    V = np.asarray(J.lambdify()(q), dtype=float) @ qd
    got = ch.joint_rates(V[rows], at=dict(zip(ch.coordinates, q)))
    np.testing.assert_allclose(got, qd, atol=INV_TOL)
    with pytest.raises(symkin.kinematics.inverse.SingularConfigurationError, match="sin"):
        ch.joint_rates(V[rows], at=dict(zip(ch.coordinates, [0.4, 0.0, -0.7][:ch.dof])))


#: name -> a task dependent everywhere there, and the task the error must name
DEPENDENT = {
    "dh-alpha0.3-2r": (("omega_y", "omega_z"), ("v_x", "v_y")),
    "urdf-rpy0.3-2r": (("omega_y", "omega_z"), ("v_x", "v_y")),
    "urdf-axes-2r": (("omega_y", "omega_z"), ("v_x", "v_y")),
    "dh-alpha0.3-3r": ("position", ("v_x", "v_y", "omega_z")),
    "urdf-axes-3r": ("position", ("v_x", "v_y", "omega_z")),
}


@pytest.mark.parametrize("name", DEPENDENT)
def test_a_dependent_task_is_refused_naming_one_that_works(name):
    ch = _chain(name)
    task, works = DEPENDENT[name]
    J = ch.jacobian(form="closed")
    with pytest.raises(DependentRowsError, match="dependent everywhere") as exc:
        J.singularities(task=task)
    assert isinstance(exc.value, ValueError) and f"task={works!r}" in str(exc.value)
    assert [str(c) for c in J.singularities(task=works)] == ["sin(theta_2) = 0  (theta_2 = 0, pi)"]
    assert J.det(task=task) == 0
    d, how = J.determinant(task=task)
    assert d == 0 and "identically zero" in how and f"task={works!r}" in how
    with pytest.raises(DependentRowsError, match=r"task=\("):
        ch.singularities(task=task)
    with pytest.raises(DependentRowsError, match="dependent everywhere"):
        ch.inverse_jacobian(task=task)
    with pytest.raises(DependentRowsError, match="dependent everywhere"):  # not a least-squares answer
        ch.joint_rates([0.1, 0.2], task=task, at={"theta_1": 0.3, "theta_2": 0.9})


def test_a_jacobian_of_dependent_rows_only_names_a_task_of_all_six():
    """``jacobian(task=...)`` keeps only the dependent rows: the error names the full twist's task."""
    ch = _chain("dh-alpha0.3-2r")
    J = ch.jacobian(task=("omega_y", "omega_z"), form="closed")
    with pytest.raises(DependentRowsError, match=r"choose task=\('v_x', 'v_y'\) of all six rows") as exc:
        J.singularities(task=("omega_y", "omega_z"))
    assert "0 = 0" not in str(exc.value)


def test_untilted_planar_arm_orientation_rows_are_refused():
    """The catalogue's planar 2R asked about its orientation rows (rank one): refused, not '0 = 0'."""
    arm = symkin.robots.planar_2r()
    with pytest.raises(DependentRowsError, match=r"choose task=\('v_x', 'v_y'\)"):
        arm.singularities(task="orientation")
    assert [str(c) for c in arm.singularities()] == ["sin(theta_2) = 0  (theta_2 = 0, pi)"]
