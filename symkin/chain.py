"""SerialChain: the chain model with the derivations as methods -- the front class of symkin.

:class:`SerialChain` is a :class:`~symkin.model.chain_model.ChainModel`
(steps, constants, forward kinematics, parameters) whose methods are one
line each, calling the free functions of :mod:`symkin.kinematics` with the
chain as their model. No algorithm calls these methods or knows this class
(the layers in ``pyproject.toml`` keep it so): what they compute is kept in
the model's store (:mod:`symkin.model.store`), so ``chain.jacobian()`` and
``symkin.jacobian(chain)`` give the same object, derived once.

References
----------
Ghosal, lecture 19, eqs. 13–18.

Examples
--------
>>> from symkin import SerialChain, coordinates
>>> from sympy import symbols
>>> t1, t2 = coordinates("theta_1 theta_2")
>>> l1, l2 = symbols("l_1 l_2", positive=True)
>>> arm = SerialChain.from_dh([{"theta": t1}, {"a": l1, "theta": t2}, {"a": l2}])
>>> arm.coordinates
(theta_1, theta_2)
>>> arm.origin(3).T
Matrix([[l_1*cos(theta_1) + l_2*cos(theta_1 + theta_2), l_1*sin(theta_1) + l_2*sin(theta_1 + theta_2), 0]])
>>> arm.jacobian() is __import__("symkin").jacobian(arm, form="auto")
True
"""

from __future__ import annotations

from dataclasses import dataclass

from .core.simplification import CHAIN
from .lazy import public
from .dynamics import equations
from .kinematics import (accelerations, analytical, inverse, jacobian, jacobian_derivatives, singular_chain, statics,
                         velocities)
from .model.chain_model import ChainModel
from .model.dh import DH_KEYS
from .model.joints import Fixed, Joint, Link, Prismatic, Revolute, Step, transform

__all__ = ["SerialChain", "Joint", "Revolute", "Prismatic", "Fixed", "Step", "Link", "transform", "DH_KEYS"]


@dataclass(frozen=True, eq=False, repr=False, init=False)   # the model's fields, __init__, eq and repr
class SerialChain(ChainModel):
    """An open kinematic chain of links, frames {0} … {N}: the model and its derivations.

    The fields are :class:`~symkin.model.chain_model.ChainModel`'s
    (``steps``, ``name``, ``parameters``, ``simplifier``); use
    :meth:`~symkin.model.chain_model.ChainModel.from_dh` to build one from
    a DH table. Each method below calls the free function of
    :mod:`symkin.kinematics` it names, with this chain as the model.

    A frame (``frame=``, ``link=``) is an index ``0 … N`` (negative from the
    end) or a frame's name: its link's name (a URDF chain's ``"tool0"``),
    resolved by :meth:`~symkin.model.chain_model.ChainModel.check_index`.
    """

    def with_tool(self, rotation=None, offset=None, name: str = "Tool") -> "SerialChain":
        """A new chain with a fixed tool frame {Tool} appended; see :func:`symkin.model.tool.with_tool`.

        ``rotation`` (3×3, checked) and ``offset`` (3-vector) place the tool
        in the last frame; the tail costs the closed forms nothing.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> arm = planar_2r().with_tool(offset=(1, 0, 0))
        >>> arm.frame_label(-1), arm.jacobian().shape
        ('Tool', (6, 2))
        """
        from .model.tool import with_tool

        return with_tool(self, rotation, offset, name)

    def link_velocities(self, simplify=CHAIN, progress=None, form: str = "closed"):
        """Velocities of every frame by outward propagation (eqs. 13–16).

        ``simplify`` defaults to the chain's own simplifier; the default
        result is kept in the chain's store. See
        :func:`symkin.kinematics.velocities.link_velocities` for the parameters.

        Parameters
        ----------
        form : {"closed", "program", "auto"}
            ``"closed"`` (the default): simplified closed forms, one
            :class:`symkin.kinematics.velocities.FrameVelocity` per frame;
            ``"program"``: every link's ``[V; ω]`` as the columns of a
            :class:`symkin.core.program.Program` of named intermediates (linear
            in the number of axes; :func:`symkin.kinematics.program_builders.velocities_program`);
            ``"auto"``: the program from :data:`symkin.model.form.PROGRAM_DOF`
            joints on, or for inexact (decimal) angles
            (:func:`symkin.model.form.prefers_program`).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().link_velocities()[2].v.T
        Matrix([[l_1*sin(theta_2)*theta_1_dot, l_1*cos(theta_2)*theta_1_dot, 0]])
        >>> planar_2r().link_velocities(form="program").shape   # [V; ω] of frames 1, 2, 3
        (6, 3)
        """
        return velocities.link_velocities(self, simplify, progress, form=form)

    def link_accelerations(self, simplify=CHAIN, progress=None):
        """Angular and linear accelerations of every frame, outward from the base (eqs. 13–16 differentiated).

        The default result is kept in the chain's store; see
        :func:`symkin.kinematics.accelerations.link_accelerations`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().link_accelerations()[2].omega_dot.T
        Matrix([[0, 0, theta_1_ddot + theta_2_ddot]])
        """
        return accelerations.link_accelerations(self, simplify, progress)

    def jacobian(self, frame: int | str = 0, point=None, link: int | str | None = None, task=None, form: str = "auto",
                 progress=None):
        """Geometric Jacobian ``[V; ω] = J q̇``; see :func:`symkin.kinematics.jacobian.jacobian`.

        Parameters
        ----------
        form : {"auto", "closed", "program"}
            ``"closed"``: simplified closed-form entries (a :class:`symkin.Jacobian`);
            ``"program"``: a :class:`symkin.core.program.Program` of named
            intermediates, built link by link, linear in the number of axes;
            ``"auto"``: the program for inexact (decimal) angles, else
            closed below :data:`symkin.model.form.PROGRAM_DOF` joints (a
            tilted constant rotation counting as two: Baxter's arm),
            program from there on (:func:`symkin.model.form.prefers_program`).
            The result's ``form`` says which.
        progress : callable, optional
            ``progress(i, n)`` while a program is built.

        Examples
        --------
        >>> from symkin.robots import planar_3r
        >>> J = planar_3r().jacobian()
        >>> J.det(), J.task, J.form
        (l_1*l_2*sin(theta_2), ('v_x', 'v_y', 'omega_z'), 'closed')
        >>> planar_3r().jacobian(form="program").form
        'program'
        """
        return jacobian.jacobian(self, frame, point, link, task=task, form=form, progress=progress)

    def jacobian_dot(self, frame: int | str = 0, point=None, link: int | str | None = None, task=None, form: str = "auto",
                     progress=None):
        """``J̇``, the time derivative of :meth:`jacobian` (same arguments); see :func:`symkin.kinematics.jacobian_derivatives.jacobian_dot`.

        ``form`` as for :meth:`jacobian` (the program form: the last frame's
        origin, all six rows, :func:`symkin.kinematics.derivative_programs.jacobian_dot_program`).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().jacobian_dot().shape
        (6, 2)
        """
        return jacobian_derivatives.jacobian_dot(self, frame, point, link, task, form=form, progress=progress)

    def jacobian_dot_rates(self, frame: int | str = 0, point=None, link: int | str | None = None, task=None, form: str = "auto",
                           progress=None):
        """``J̇ q̇``, the velocity-product term of ``V̇ = J q̈ + J̇ q̇``; see :func:`symkin.kinematics.jacobian_derivatives.jacobian_dot_rates`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().jacobian_dot_rates().shape
        (6, 1)
        """
        return jacobian_derivatives.jacobian_dot_rates(self, frame, point, link, task, form=form, progress=progress)

    def hessian(self, frame: int | str = 0, point=None, link: int | str | None = None, task=None, form: str = "auto",
                progress=None):
        """The kinematic Hessian ``∂J/∂q`` (``n × rows × n``); see :func:`symkin.kinematics.jacobian_derivatives.hessian`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().hessian().shape
        (2, 6, 2)
        """
        return jacobian_derivatives.hessian(self, frame, point, link, task, form=form, progress=progress)

    def inverse_jacobian(self, frame: int | str | None = None, task=None):
        """Closed-form ``J⁻¹`` of a square Jacobian, with its singular set; see :func:`symkin.kinematics.inverse.inverse_jacobian`.

        Derived once per ``(frame, task)`` and kept in the chain's store; so is the
        ``ValueError`` where there is none (not square, not compact), raised
        again at once on the next call.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().inverse_jacobian().shape
        (2, 2)
        """
        return inverse.inverse_jacobian(self, frame, task)

    def joint_rates(self, twist, frame: int | str | None = None, task=None, at=None, angles: str = "radians"):
        """``q̇ = J⁻¹ V`` for a desired twist; see :func:`symkin.kinematics.inverse.joint_rates`.

        The inverse is this chain's :meth:`inverse_jacobian` (derived on the
        first call, then reused), so calls at many configurations only
        evaluate it. ``angles`` is the unit of the revolute values in ``at``:
        in radians one past 2π is refused as degrees, ``"degrees"`` converts.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().joint_rates([0, 1], at={"theta_1": 0, "theta_2": 1.2}).shape
        (2,)
        """
        return inverse.joint_rates(self, twist, frame, task, at, angles=angles)

    def inverse_velocity(self, frame: int | str = 0, point=None, task=None, backend: str = "c-or-numpy", params=None):
        """Numeric pseudo-inverse, damped least squares, null space, manipulability; see :class:`symkin.kinematics.inverse.InverseVelocity`.

        Examples
        --------
        >>> from symkin.robots import panda
        >>> panda(numeric=True).inverse_velocity(backend="numpy").dof
        7
        """
        return inverse.InverseVelocity(self, frame, point, task, backend, params)

    def analytical_jacobian(self, euler: str = "ZYX", frame: int | str = 0, intrinsic: bool = True, angles=None):
        """Analytical Jacobian of the pose of {N} relative to ``frame``; see :func:`symkin.kinematics.analytical.analytical_jacobian`."""
        return analytical.analytical_jacobian(self, euler, frame, intrinsic, angles)

    def singularities(self, task=None, rows=None, gram: bool = False):
        """Singular set of the chain's Jacobian; see :func:`symkin.kinematics.singular_chain.singularities`.

        Examples
        --------
        >>> from symkin.robots import scara
        >>> s = scara().singularities()
        >>> s.task, [str(c) for c in s]
        (('v_x', 'v_y', 'v_z', 'omega_z'), ['sin(theta_2) = 0  (theta_2 = 0, pi)'])
        """
        return singular_chain.singularities(self, task=task, rows=rows, gram=gram)

    def point_velocity(self, link: int | str, point=None, frame: int | str = 0):
        """``[V; ω]`` of a point fixed in ``link``; see :func:`symkin.kinematics.jacobian.point_velocity`."""
        return jacobian.point_velocity(self, link, point, frame)

    def joint_forces(self, force, moment, frame: int | str | None = None, method: str = "jacobian", form: str = "auto"):
        """Joint torques/forces for a tip wrench; see :func:`symkin.kinematics.statics.joint_forces`."""
        return statics.joint_forces(self, force, moment, frame, method, form)

    # -- dynamics (a chain with inertial parameters: with_inertia, a URDF's <inertial>) --------------------
    def inverse_dynamics(self, form: str = "auto", method: str = "newton-euler", friction: bool = True,
                         progress=None):
        """``τ(q, q̇, q̈)`` by the recursive Newton–Euler algorithm; see :func:`symkin.dynamics.equations.inverse_dynamics`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").inverse_dynamics().shape
        (2, 1)
        """
        return equations.inverse_dynamics(self, form, method, friction, progress)

    def mass_matrix(self, method: str = "newton-euler", form: str = "auto", progress=None):
        """``M(q)``; see :func:`symkin.dynamics.equations.mass_matrix`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").mass_matrix()[1, 1]
        ZZ_2
        """
        return equations.mass_matrix(self, method, form, progress)

    def coriolis_matrix(self, method: str = "newton-euler", form: str = "auto", progress=None):
        """``C(q, q̇)`` from the Christoffel symbols (``Ṁ − 2C`` skew); see :func:`symkin.dynamics.equations.coriolis_matrix`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").coriolis_matrix().shape
        (2, 2)
        """
        return equations.coriolis_matrix(self, method, form, progress)

    def gravity_torques(self, method: str = "newton-euler", form: str = "auto", progress=None):
        """``g(q)``; see :func:`symkin.dynamics.equations.gravity_torques`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").gravity_torques().shape
        (2, 1)
        """
        return equations.gravity_torques(self, method, form, progress)

    def nonlinear_effects(self, form: str = "auto", progress=None):
        """``C(q, q̇) q̇ + g(q)``; see :func:`symkin.dynamics.equations.nonlinear_effects`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").nonlinear_effects().shape
        (2, 1)
        """
        return equations.nonlinear_effects(self, form, progress)

    def friction_torques(self):
        """``τ_f`` of the drives; see :func:`symkin.dynamics.equations.friction_torques`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").friction_torques().T
        Matrix([[0, 0]])
        """
        return equations.friction_torques(self)

    def kinetic_energy(self):
        """``T = ½ q̇ᵀ M q̇`` (1 × 1); see :func:`symkin.dynamics.equations.kinetic_energy`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").kinetic_energy().shape
        (1, 1)
        """
        return equations.kinetic_energy(self)

    def equations_of_motion(self, method: str = "newton-euler"):
        """``M``, ``C``, ``g``, ``τ_f`` together; see :func:`symkin.dynamics.equations.equations_of_motion`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").equations_of_motion().tau().shape
        (2, 1)
        """
        return equations.equations_of_motion(self, method)

    def potential_energy(self):
        """``U(q)`` (1 × 1); see :func:`symkin.dynamics.equations.potential_energy`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").potential_energy().shape
        (1, 1)
        """
        return equations.potential_energy(self)

    def forward_dynamics(self, backend: str = "numpy", form: str = "auto", params=None, friction: bool = True,
                         method: str = "cholesky"):
        """``q̈ = M⁻¹ (τ − C q̇ − g − τ_f)`` as a numeric function; see :func:`symkin.dynamics.forward.forward_dynamics`.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2).forward_dynamics()
        ForwardDynamics(planar-2r, n=2, form='closed', backend='numpy')
        """
        from .dynamics.forward import forward_dynamics

        return forward_dynamics(self, backend, form, params, friction, method)


    def inverse_dynamics_derivatives(self, form: str = "auto", friction: bool = True, progress=None):
        """``[∂τ/∂q | ∂τ/∂q̇]`` (n × 2n); see :func:`symkin.dynamics.derivatives.inverse_dynamics_derivatives`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").inverse_dynamics_derivatives().shape
        (2, 4)
        """
        from .dynamics.derivatives import inverse_dynamics_derivatives

        return inverse_dynamics_derivatives(self, form, friction, progress)

    def forward_dynamics_derivatives(self, backend: str = "numpy", params=None, friction: bool = True,
                                     form: str = "auto"):
        """``(q, q̇, τ) ↦ (∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)``; see
        :func:`symkin.dynamics.derivatives.forward_dynamics_derivatives`.

        Examples
        --------
        >>> from symkin.robots import planar_2r, with_published_inertia
        >>> with_published_inertia(planar_2r()).forward_dynamics_derivatives().dof
        2
        """
        from .dynamics.derivatives import forward_dynamics_derivatives

        return forward_dynamics_derivatives(self, backend, params, friction, form)

    # -- identification (issue 27): the regressor, base parameters -----------------------------------------
    def regressor(self, form: str = "auto", order: str = "khalil", friction=False, armature: bool = False,
                  symbolic_inertia: bool = False, progress=None):
        """The regressor ``Y(q, q̇, q̈)`` with ``τ = Y π``; see :func:`symkin.dynamics.regressor.regressor`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").regressor().shape
        (2, 20)
        """
        from .dynamics.regressor import regressor

        return regressor(self, form, order, friction, armature, symbolic_inertia, progress)

    def standard_parameters(self, order: str = "khalil", friction=False, armature: bool = False,
                            symbolic_inertia: bool = False):
        """The parameters ``π`` of :meth:`regressor` and their names; see
        :func:`symkin.dynamics.regressor.standard_parameters`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_inertia("symbolic").standard_parameters().names[:3]
        ('XX_1', 'XY_1', 'XZ_1')
        """
        from .dynamics.regressor import standard_parameters

        return standard_parameters(self, order, friction, armature, symbolic_inertia)

    def base_parameters(self, method: str = "auto", samples=None, tol=None, seed: int = 0, friction: bool = False,
                        armature: bool = False):
        """The base inertial parameters ``π_b = K π``, ``Y_b = Y B``; see
        :func:`symkin.dynamics.base_parameters.base_parameters`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().base_parameters().rank
        4
        """
        from .dynamics.base_parameters import base_parameters

        return base_parameters(self, method, samples, tol, seed, friction, armature)

public(SerialChain)  # symkin.SerialChain: reprs and pickles name no internal module
