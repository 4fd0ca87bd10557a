"""Joints whose value is not the coordinate itself (θ = c q + o, d = c q + o, URDF mimic joints).

Issue 22, point 1: the program form read every joint as ``θ = q`` and gave
``J``, ``J̇``, ``J̇ q̇``, the Hessian, statics and the inverse velocity wrong by
the coefficient ``∂θ/∂q``. Every form is checked here against finite
differences of the chain's own forward kinematics (tests/_fd.py) and against
the other form, on chains outside the catalogue: random α, fixed frames,
tilted axes, decimal angles, mimic joints on and off the chain.

References
----------
Ghosal, lecture 19, eqs. 13-16 (the relative rates θ̇ ẑ and ḋ ẑ).
"""

import numpy as np
import pytest
import sympy as sp

import symkin
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symkin import SerialChain, coordinates
from symkin.io.urdf import from_urdf
from symkin.model.joints import Fixed, Link, Mimic, Prismatic, Revolute, transform
from symkin.core.program import Program
from symkin.kinematics.program_builders import statics_program
from symkin.spatial.rotations import rot

from support import FD_ATOL, fd_along, fd_jacobian, fk_function, slow_when

pytestmark = pytest.mark.numeric

q1, q2, q3 = coordinates("q_1 q_2 q_3")
d2, = coordinates("d_2")

#: DH chains with one joint of each affine kind the issue names (modified DH, numeric lengths).
AFFINE = {
    "theta=-q": [{"theta": -q1}, {"alpha": sp.Rational(3, 10), "a": 1, "theta": q2}, {"a": 1}],
    "theta=2q": [{"theta": q1}, {"alpha": sp.Rational(7, 10), "a": sp.Rational(1, 2), "theta": 2 * q2},
                 {"alpha": -sp.pi / 2, "a": sp.Rational(1, 3), "d": sp.Rational(1, 5), "theta": q3}, {"a": 1}],
    "theta=q/2+pi/3": [{"theta": q1 / 2 + sp.pi / 3}, {"alpha": sp.pi / 2, "a": sp.Rational(2, 5), "theta": q2},
                       {"alpha": sp.Rational(-4, 5), "a": 1, "theta": -3 * q3 + 1}, {"a": sp.Rational(1, 2)}],
    "d=-q": [{"theta": q1}, {"alpha": sp.Rational(2, 5), "a": sp.Rational(1, 2), "d": -d2},
             {"alpha": sp.pi / 2, "a": 1, "theta": q3}, {"a": sp.Rational(1, 4)}],
    "d=2q+1": [{"theta": q1}, {"alpha": sp.Rational(-1, 2), "a": sp.Rational(1, 2), "d": 2 * d2 + 1},
               {"alpha": sp.Rational(3, 10), "a": 1, "theta": q3 / 2}, {"a": sp.Rational(1, 4)}],
}

#: A mimic joint whose mimicked joint is on another branch (multiplier 2, a decimal rpy), and one
#: that follows a joint of the chain itself (multiplier -0.5, offset 0.3).
MIMIC_URDF = """<robot name="mimic_{case}">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="side"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="side_j" type="revolute"><parent link="base"/><child link="side"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0.1" rpy="0.3 0.2 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
    {mimic2}</joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.35 0.05 0" rpy="0 0 0.7"/><axis xyz="0 0.6 0.8"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
    {mimic3}</joint>
  <joint name="tool" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.2 0 0.05" rpy="0 1.5708 0"/></joint>
</robot>"""


def _mimic_chains():
    other = MIMIC_URDF.format(case="other", mimic2='<mimic joint="side_j" multiplier="2" offset="0.1"/>', mimic3="")
    same = MIMIC_URDF.format(case="same", mimic2="", mimic3='<mimic joint="j1" multiplier="-0.5" offset="0.3"/>')
    return {"mimic-other-branch": from_urdf(other, snap=False, tip="tip"),
            "mimic-same-chain": from_urdf(same, snap=False, tip="tip")}


CHAINS = {**{k: SerialChain.from_dh(rows, name=k) for k, rows in AFFINE.items()}, **_mimic_chains()}
#: The mimic chains: their closed forms are differentiated (no cross products), seconds a case: the slow tier.
MIMIC = frozenset(n for n in CHAINS if n.startswith("mimic"))


def _states(chain, k=4, seed=22):
    rng = np.random.default_rng(seed)
    return [(rng.uniform(-np.pi, np.pi, chain.dof), rng.normal(size=chain.dof)) for _ in range(k)]


@pytest.mark.parametrize("form", ["program", "closed"])
@pytest.mark.parametrize("name", slow_when(list(CHAINS), MIMIC))
def test_jacobian_is_finite_differences_of_fk(name, form):
    chain = CHAINS[name]
    J = chain.jacobian(form=form)
    assert J.form == form
    f, fk = J.lambdify(), fk_function(chain)
    for q, _ in _states(chain):
        np.testing.assert_allclose(f(q), fd_jacobian(fk, q), atol=FD_ATOL)


def test_the_issue_reproducer_gives_the_sign_of_theta_equals_minus_q():
    arm = SerialChain.from_dh(AFFINE["theta=-q"])
    x = np.array([0.3, 0.5])
    program, closed = arm.jacobian(form="program").lambdify()(x), arm.jacobian(form="closed").lambdify()(x)
    np.testing.assert_allclose(program[:, 0], [-0.11730733, -1.92907514, 0, 0, 0, -1], atol=1e-8)
    np.testing.assert_allclose(program, closed, atol=1e-13)


@pytest.mark.parametrize("name", slow_when(list(CHAINS), MIMIC))
def test_jacobian_dot_rates_and_hessian_are_derivatives_of_j(name):
    chain = CHAINS[name]
    # J (held to differences of FK above) is the oracle; the URDF chains' decimal closed forms of J-dot and
    # H take a minute, so there only the program form (what form="auto" takes for them) is checked
    urdf = name.startswith("mimic")
    oracle = chain.jacobian(form="program" if urdf else "closed").lambdify()
    forms = {form: (oracle, chain.jacobian_dot(form=form).lambdify(),
                    chain.jacobian_dot_rates(form=form).lambdify(), chain.hessian(form=form).lambdify())
             for form in (("program",) if urdf else ("program", "closed"))}
    assert isinstance(chain.hessian(form="program"), Program)
    for q, qd in _states(chain):
        for form, (J, Jd, Jdqd, H) in forms.items():
            np.testing.assert_allclose(Jd(q, qd), fd_along(J, q, qd), atol=FD_ATOL, err_msg=form)
            np.testing.assert_allclose(Jdqd(q, qd), Jd(q, qd) @ qd, atol=1e-12, err_msg=form)
            Hq = H(q)
            for j in range(chain.dof):
                e = np.zeros(chain.dof)
                e[j] = 1
                np.testing.assert_allclose(Hq[j], fd_along(J, q, e), atol=FD_ATOL, err_msg=f"{form} dJ/dq_{j + 1}")


@pytest.mark.parametrize("frame", [1, 2])
@pytest.mark.parametrize("name", slow_when(["theta=2q", "d=2q+1", "mimic-same-chain"], MIMIC))
def test_program_forms_in_another_frame_equal_the_closed_ones(name, frame):
    chain = CHAINS[name]
    pairs = [(chain.jacobian(frame=frame, form=f).lambdify() for f in ("program", "closed")),
             (chain.jacobian_dot(frame=frame, form=f).lambdify() for f in ("program", "closed")),
             (chain.hessian(frame=frame, form=f).lambdify() for f in ("program", "closed"))]
    pairs = [tuple(p) for p in pairs]
    for q, qd in _states(chain, 3):
        np.testing.assert_allclose(pairs[0][0](q), pairs[0][1](q), atol=1e-12)
        np.testing.assert_allclose(pairs[1][0](q, qd), pairs[1][1](q, qd), atol=1e-12)
        np.testing.assert_allclose(pairs[2][0](q), pairs[2][1](q), atol=1e-12)


@pytest.mark.parametrize("name", slow_when(list(CHAINS), MIMIC))
def test_link_twists_program_equal_the_closed_ones_and_differences_of_fk(name):
    chain = CHAINS[name]
    prog = chain.link_velocities(form="program")
    assert isinstance(prog, Program)
    f = prog.lambdify()
    closed = chain.link_velocities()
    args = [chain.coordinates, chain.rates]
    g = [symkin.lambdify(args, closed[i].twist) for i in range(1, chain.n_frames + 1)]
    fk = fk_function(chain)
    for q, qd in _states(chain, 3):
        V = f(q, qd)
        for i in range(chain.n_frames):
            np.testing.assert_allclose(V[:, i], g[i](q, qd), atol=1e-12, err_msg=f"frame {i + 1}")
        Rt = fk(q)[:3, :3].T  # the tip's twist described in its own frame: diag(Rᵀ, Rᵀ) ⁰J q̇
        tip = fd_jacobian(fk, q) @ qd
        np.testing.assert_allclose(V[:, -1], np.concatenate([Rt @ tip[:3], Rt @ tip[3:]]), atol=FD_ATOL)


@pytest.mark.parametrize("name", slow_when(list(CHAINS), MIMIC))
def test_statics_program_and_closed_torques_are_j_transpose_f(name):
    chain = CHAINS[name]
    f, n = sp.Matrix(sp.symbols("F_x F_y F_z")), sp.Matrix(sp.symbols("N_x N_y N_z"))
    prog = statics_program(chain, f, n)
    J = fd_jacobian
    fk = fk_function(chain)
    tau_p = prog.lambdify(args=[chain.coordinates, list(f) + list(n)])
    tau_a = chain.joint_forces(f, n, frame=0).lambdify()  # form="auto": the program for decimal angles
    tau_c = chain.joint_forces(f, n, frame=0, form="closed")
    tau_c = symkin.lambdify([chain.coordinates, list(f) + list(n)], sp.Matrix(tau_c))
    rng = np.random.default_rng(5)
    for q, _ in _states(chain, 3):
        w = rng.normal(size=6)
        expect = J(fk, q).T @ w
        np.testing.assert_allclose(np.ravel(tau_p(q, w)), expect, atol=FD_ATOL)
        np.testing.assert_allclose(np.ravel(tau_c(q, w)), expect, atol=FD_ATOL)
        np.testing.assert_allclose(np.ravel(tau_a(q, w)), expect, atol=FD_ATOL)


@pytest.mark.parametrize("name", slow_when(list(CHAINS), MIMIC))
def test_inverse_velocity_inverts_the_true_jacobian(name):
    chain = CHAINS[name]
    iv = chain.inverse_velocity(backend="numpy")
    fk = fk_function(chain)
    for q, qd in _states(chain, 3):
        Jfd = fd_jacobian(fk, q)
        np.testing.assert_allclose(iv.pinv(q), np.linalg.pinv(Jfd), atol=1e-5)


# ---------------------------------------------------------------------------
# Property: random chains outside every catalogue
# ---------------------------------------------------------------------------

def _random_rotation(rng):
    """A decimal rotation, as a URDF's rpy gives one (exact axes with radicals are folded the same way)."""
    axis = rng.normal(size=3)
    if rng.random() < 0.3:
        return rot(sp.Matrix([sp.Rational(round(x * 1000), 1000) for x in axis]), sp.Float(rng.uniform(-3, 3), 15))
    return rot(sp.Matrix((axis / np.linalg.norm(axis)).tolist()), sp.Float(rng.uniform(-3, 3), 15))


@st.composite
def random_chains(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    n = draw(st.integers(1, 4))
    rng = np.random.default_rng(seed)
    qs = coordinates(" ".join(f"q_{i}" for i in range(1, n + 1)))
    qs = qs if isinstance(qs, tuple) else (qs,)
    links = []
    for i in range(n):
        c = sp.Rational(int(rng.choice([-3, -2, -1, 1, 2, 3])), int(rng.choice([1, 2, 4])))
        o = sp.Float(rng.uniform(-1, 1), 15)
        axis = [1, 0, 0] if rng.random() < 0.2 else rng.normal(size=3).round(3).tolist()
        pre = transform(_random_rotation(rng), rng.uniform(-0.5, 0.5, 3).round(4).tolist())
        joint = (Prismatic if rng.random() < 0.25 else Revolute)(c * qs[i] + o, axis)
        links.append(Link(joint, pre))
        if rng.random() < 0.3:  # a fixed frame in between
            links.append(Link(Fixed(), transform(_random_rotation(rng), rng.uniform(-0.5, 0.5, 3).round(4).tolist())))
    if rng.random() < 0.4 and n >= 1:  # a mimic of a random earlier joint
        k = int(rng.integers(n))
        src = links[[i for i, l in enumerate(links) if l.joint.variable == qs[k]][0]].joint
        kind = Revolute if rng.random() < 0.7 else Prismatic
        links.append(Link(Mimic(kind(sp.Rational(-3, 2) * src.variable + sp.Rational(1, 5), [0, 0.6, 0.8])),
                          transform(p=[0.1, 0.2, 0.0])))
    links.append(Link(Fixed(), transform(_random_rotation(rng), [0.3, -0.1, 0.2])))
    return SerialChain(tuple(links), f"random-{seed}-{n}")


def _as(f, shape):
    return lambda *a: np.reshape(f(*a), shape)


@pytest.mark.slow  # about a minute: 20 random chains, each derived in two forms
@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_chains())
def test_property_program_and_closed_forms_are_finite_differences(chain):
    fk, n = fk_function(chain), chain.dof
    # (a 6 x 1 matrix lambdifies to shape (..., 6), the numeric layer's column-vector rule: reshape)
    Jp = _as(chain.jacobian(form="program").lambdify(), (6, n))
    Jdp = _as(chain.jacobian_dot(form="program").lambdify(), (6, n))
    Hp = _as(chain.hessian(form="program").lambdify(), (n, 6, n))
    Jc = _as(chain.jacobian(form="closed").lambdify(), (6, n)) if n <= 2 else None  # closed forms: seconds at 3+
    for q, qd in _states(chain, 2, seed=len(chain.links)):
        Jfd = fd_jacobian(fk, q)
        np.testing.assert_allclose(Jp(q), Jfd, atol=FD_ATOL)
        if Jc is not None:
            np.testing.assert_allclose(Jc(q), Jfd, atol=FD_ATOL)
        Jdot = fd_along(Jp, q, qd)  # J itself is held to differences of FK just above
        np.testing.assert_allclose(Jdp(q, qd), Jdot, atol=FD_ATOL)
        np.testing.assert_allclose(np.tensordot(qd, Hp(q), axes=1), Jdot, atol=FD_ATOL)


@pytest.mark.parametrize("name", slow_when(["theta=-q", "d=2q+1", "theta=q/2+pi/3", "mimic-other-branch"], MIMIC))
def test_inward_statics_counts_the_coefficient(name):
    chain = CHAINS[name]
    f, n = sp.Matrix(sp.symbols("F_x F_y F_z")), sp.Matrix(sp.symbols("N_x N_y N_z"))
    tau = chain.joint_forces(f, n, frame=0, method="propagation")
    g = symkin.lambdify([chain.coordinates, list(f) + list(n)], sp.Matrix(tau))
    fk = fk_function(chain)
    rng = np.random.default_rng(7)
    for q, _ in _states(chain, 3):
        w = rng.normal(size=6)
        np.testing.assert_allclose(np.ravel(g(q, w)), fd_jacobian(fk, q).T @ w, atol=FD_ATOL)
