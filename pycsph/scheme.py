"""Numerical scheme: the settings of the CSPH discretisation and time stepping."""

import numbers
from dataclasses import dataclass, fields
from typing import Optional

from . import _core

__all__ = ["Scheme"]

_OR_NONE = " (or None for the default)"


def _real(name, value):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"Scheme: {name} must be a number, got {value!r}")
    return float(value)


@dataclass
class Scheme:
    """Settings of the CSPH scheme.

    Parameters
    ----------
    integrator : {"rk2", "euler"}
        SSP-RK2 (Heun, default) or symplectic Euler time stepping.
    reconstruction : {"muscl", "none"}
        Limited linear reconstruction of the states fed to the pair Riemann
        solvers (default; METHOD 4), or first-order CSPH.
    limiter : {None, "vanleer", "minmod", "vanleer-shock"}
        Slope limiter of the MUSCL reconstruction. Default None: van Leer for
        fluid scenes, minmod when a material has strength (van Leer's plateau bias
        in the copper impact does not converge away; docs/verification.md sec. 6),
        with plastic_limiter's default in yielded pairs.
        "vanleer-shock" is van Leer with minmod for the normal velocity of
        approaching pairs, the compressive side of a shock (fluid scenes only;
        docs/theory/sod-oscillation.md).
    plastic_limiter : {None, "same", "minmod", "vanleer", "mc", "superbee"}
        The limiter of the pairs of a scene with strength in which a particle has
        yielded (eps_p > 0): "same" takes the limiter's; the others are minmod,
        van Leer, the monotonized central (MC) and superbee limiters there.
        Default None: with strength and the default limiter, "superbee" (on the
        tangential components, below: the rod of cases/copper_rod_rz loses 12 %
        of its impact energy to the scheme at 6 per radius instead of 17 %, and
        nothing that does not yield changes), else "same" (docs/theory/bending.md,
        "The limiter of yielded pairs").
    plastic_limiter_parts : {None, "all", "tangential"}
        The components of a yielded pair that take the plastic_limiter: all, or
        only the tangential ones (shear traction and tangential velocity; the
        normal velocity, pressure and normal traction keep the limiter's).
        Default None: with strength and the default limiter "tangential", else
        "all".
    correction : {"none", "tkc"}
        Total kernel-gradient correction (default; METHOD 5) or none. The default
        scheme, TKC-MUSCL with van Leer and RK2, is the most accurate one that runs
        every case and stress test (docs/verification.md).
    kernel : {"cubic", "wendland"}
        Cubic B-spline (default) or Wendland C2, support 2h.
    k_h : float or None
        Smoothing length factor, h = k_h (m/rho)^(1/dim), in [0.8, 3]. Default
        None: the library's per-dimension value, 1.45 (1D), 1.55 (2D), 1.3 (3D),
        where the lattice first-moment sum of the cubic spline is closest to 1
        (docs/theory/smoothing-length.md).
    cfl : float or None
        Courant number in (0, 1]; None (default) takes the integrator's
        default, 0.5 for RK2 and 0.3 for Euler.
    h_mode : {"evolve", "constant"}
        Smoothing length recomputed from the density each step (default) or fixed.
    interfaces : {"open", "bonded"}
        Where particles of two different materials meet in a scene with strength:
        "open" (default) lets the interface open, so a pair whose contact solution
        is tensile exchanges nothing and bodies can separate; "bonded" carries
        tension across it. Two bodies of one material that must be able to part
        need two material objects (docs/theory/contact.md).
    skin : float or None
        Neighbour-list skin in units of the pair's smoothing length h_ab, in
        (0, 2]: the lists hold the pairs closer than (2 + skin) h_ab and are
        rebuilt once a particle has moved skin h / 2. None (default) takes the
        library's 1.0 in 1D (short lists, fewer rebuilds), 0.25 in 2D and 0.15 in
        3D (chosen by measurement, docs/performance.md).
        A periodic axis must be longer than twice the list reach (2 + skin) h_max.
    dt_growth : float
        Largest ratio of consecutive time steps, >= 1. Default 1.1.
    dt_min : float
        Run-time guard in s: the run stops with PhysicsError when dt falls
        below it. Default 0 (off).
    artificial_stress : float
        Factor eps in [0, 5] of Monaghan's artificial stress against the
        tensile instability in scenes with strength (Gray, Monaghan & Swift
        2001): a pair repulsion f^4 (R_a + R_b)/2 from the tensile principal
        stresses, R = -eps sigma_tensile, f = W(r)/W(dp). Default 0 (off); the
        colliding rings need about 1 (docs/theory/artificial-stress.md).
    conduction : float
        Coefficient alpha_u in [0, 2] of an artificial heat conduction between
        particles of one material (Price 2008), alpha_u (m_b / rho-bar) v_sig
        (e_b - e_a) F_ab with v_sig = sqrt(|p_a - p_b| / rho-bar): it removes the
        start-up entropy error at contact discontinuities and conserves total
        energy exactly. Fluid scenes only. Default 0 (off).
    conduction_pairs : {"all", "approaching"}
        The pairs the conduction acts in: all (default), or only those that do
        not separate (u_a.n >= u_b.n), so that it acts in shocks and in the gas
        at rest of the first step, but neither in rarefactions nor across a
        moving contact (docs/theory/strong-shocks.md: tkc-muscl-strong's Sod
        error at 400 falls from 3.37e-3 to 2.80e-3).
    solver : {"acoustic", "two-shock"}
        Contact solver of the pairs: the thesis' acoustic one, with the impedances
        rho c of the two particles (default; METHOD 3.3), or "two-shock", with the
        impedances of the shocks the pair drives into its sides (Dukowicz 1985;
        rho (a w + sqrt(a^2 w^2 + c^2)), a = (gamma + 1)/4 for a gas, w the side's
        compression), which keeps the contact pressure right where the gas ahead is
        cold (docs/theory/strong-shocks.md). Fluid scenes only.
    continuity_blend : float
        Share theta in [0, 1] of the step from a pair's contact velocity u* to
        the mean of its face velocities, (u_L + u_R)/2 + (p_L - p_R)/(W_L + W_R),
        that the continuity equation takes instead of u* (the momentum and energy
        equations keep u*, so conservation is untouched). The impedance-weighted
        u* of a strong shock leaves the evolved density behind the shock below
        what the particles' spacing gives (Noh's plateau -2.7 % at k_h 1.2); a
        share of the mean removes it. Needs solver="two-shock". Default 0 (off;
        docs/theory/strong-shocks.md, "The continuity blend").
    continuity_blend_mach : float
        The approach Mach number (u_a - u_b).n / ((c_a + c_b)/2) of a pair at
        which the blend reaches continuity_blend; below it the share falls
        linearly to 0, so smooth flow, contacts and expanding pairs keep u*.
        Default 0: the blend in every pair.
    kernel_core : {"none", "peak"}
        The pair weight F(q) as r -> 0: the kernel's (default), which vanishes,
        so two particles that come close feel no force and can pass each other,
        or "peak": F held at its maximum inside the q of the maximum (2/3 for the
        cubic spline), in the pair loop and the gradients alike
        (docs/theory/strong-shocks.md).
    viscosity_control : {"off", "on"}
        The numerical viscosity control (METHOD 6.3): each viscous pair of one
        fluid loses the shear part of its own solver dissipation, estimated from
        the smooth particle gradients (with MUSCL scaled by the share of the
        first-order jump the solver is fed), so that the effective viscosity is
        the physical one. Off in pairs of two materials, in pairs approaching
        faster than a third of the sound speed (shocks) and on the two outer rows
        at a free surface. Only with a viscous material. Default "off"
        (docs/theory/viscosity.md).
    viscosity_control_kappa : float
        kappa_c of METHOD 6.3 in [0, 2]: the share of that dissipation the
        control removes. Default 1 (all of it).
    background_pressure : float
        A pressure p_ref >= 0 that the momentum equation takes as zero: its pair
        tractions are T* + p_ref n (and the r-z hoop force that of sigma + p_ref I),
        while continuity, the contact velocity and the energy keep p. A constant
        stress has no divergence, so the equations are unchanged and momentum and
        energy stay exact; a uniform pressure p = p_ref then exerts no force on any
        arrangement of the particles, which removes the round-off growth of a gas
        at rest on the lattice (its rate falls with p - p_ref). Keep it at or below
        the lowest pressure of the flow: where p < p_ref the pair force is tensile
        and the lattice unstable. For states near rest at a known ambient
        pressure (a gas at rest, static drops and bubbles, slow flows), not for
        shocks: where the particle volumes jump the discrete sum of the normals
        is not zero and p_ref times it is an error (spherical Sod in r-z at
        p_ref = 0.1, its ambient pressure: L1(rho) +17 % at dx = 1/50, +1 % at
        1/100; the 1D Sod tube's L1(e) doubles). Runs the generic
        pair loop. Default 0 (off; docs/theory/axisymmetric.md, "Round-off
        growth").
    """

    integrator: str = "rk2"
    reconstruction: str = "muscl"
    limiter: Optional[str] = None
    plastic_limiter: Optional[str] = None
    plastic_limiter_parts: Optional[str] = None
    correction: str = "tkc"
    kernel: str = "cubic"
    k_h: Optional[float] = None
    cfl: Optional[float] = None
    h_mode: str = "evolve"
    interfaces: str = "open"
    skin: Optional[float] = None
    dt_growth: float = 1.1
    dt_min: float = 0.0
    artificial_stress: float = 0.0
    conduction: float = 0.0
    conduction_pairs: str = "all"
    solver: str = "acoustic"
    continuity_blend: float = 0.0
    continuity_blend_mach: float = 0.0
    kernel_core: str = "none"
    viscosity_control: str = "off"
    viscosity_control_kappa: float = 1.0
    background_pressure: float = 0.0

    def __post_init__(self):
        self.validate()

    def validate(self):
        """Check every setting with the library (``csph_config_check``); raise ValueError
        (or TypeError for a non-number) naming the bad one."""
        problem = _core.check_settings(self._given())
        if problem:
            name, message = problem
            raise ValueError(f"Scheme: {message}{_OR_NONE if name in _OPTIONAL else ''}")

    def _given(self):
        """The settings but those None that may be (they take the library's default, the
        limiter one by the materials), reals as floats. An explicit 0 that the library
        would read as "its default" is refused: None asks for that."""
        out = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None and f.name in _OPTIONAL:
                continue
            row = _core.SETTINGS[f.name]
            if row["kind"] == "real":
                value = _real(f.name, value)
                if value == 0.0 and row["automatic"]:
                    raise ValueError(f"Scheme: {f.name} = {value!r} {row['rule']}{_OR_NONE}")
            out[f.name] = value
        return out

    def settings(self, has_strength=False):
        """The scheme as library settings (a dict for ``pycsph._core.Simulation``);
        has_strength picks the default limiters."""
        self.validate()
        out = self._given()
        if "limiter" not in out and has_strength:
            # the solids' default: minmod, and superbee on the tangential components of the pairs
            # with a yielded particle (docs/theory/bending.md, "The limiter of yielded pairs")
            out["limiter"] = "minmod"
            out.setdefault("plastic_limiter", "superbee")
            out.setdefault("plastic_limiter_parts", "tangential")
        out.setdefault("limiter", "vanleer")
        return out


#: The settings of a Scheme that may be None.
_OPTIONAL = {f.name for f in fields(Scheme) if f.default is None}
