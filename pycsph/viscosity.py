"""The numerical (scheme) viscosity of first-order CSPH (METHOD 6.2, Appendix B;
docs/theory/viscosity.md).

The dissipative part of the fluid contact solver, Z_a Z_b / (Z_a + Z_b) times the normal velocity
jump, acts in smooth flow like a Newtonian viscosity (METHOD Appendix B)

    eta_num = c_d Zbar h,   Zbar = 2 Z_a Z_b / (Z_a + Z_b)  (rho c for one state),

with c_d = I / (2 d (d + 2) h) in the continuum, I = int F(s) s^2 d^d s = (d + 1) mu_1 h (mu_1
the first absolute moment of the kernel). On a square (cubic) lattice of spacing dx the
isotropic fourth moment of n becomes a lattice sum; for a shear flow along a lattice axis
(u_x(y), the channel flows) Appendix B's expansion gives

    c_d = (1 / 2h) dx^d sum_b F(r_b) r_b^2 n_x^2 n_y^2,

which reproduces the lattice columns of METHOD 6.2's table (cubic spline, 2D: 0.1208 at
h = 1.2 dx, 0.1339 at 1.5 dx; measured there with the decaying shear wave) and tends to the
continuum value for h >> dx. In 1D (no shear) the continuum value I / (6 h) is returned. This
is the estimate for first-order CSPH; MUSCL lowers it by a limiter-dependent amount (METHOD 6.4:
measure). Solids (shear impedance) are not covered.
"""

import math

import numpy as np

__all__ = ["lattice_coefficient", "numerical_viscosity", "estimates", "viscosity_lines"]


def _kernel_dw(kernel, dim, q):
    """dW/dq of the library's kernels (libcsph/src/kernel.h) with their normalisation, at h = 1."""
    q = np.asarray(q, dtype=float)
    a = np.clip(2.0 - q, 0.0, None)
    if kernel == "wendland-c2":
        sigma = {1: 5.0 / 8.0, 2: 7.0 / (4.0 * math.pi), 3: 21.0 / (16.0 * math.pi)}[dim]
        b = 0.5 * a
        return sigma * (-3.0 * q * b * b if dim == 1 else -5.0 * q * b ** 3)
    sigma = {1: 2.0 / 3.0, 2: 10.0 / (7.0 * math.pi), 3: 1.0 / math.pi}[dim]
    return sigma * np.where(q < 1.0, q * (-3.0 + 2.25 * q), -0.75 * a * a)


def lattice_coefficient(dim, k_h, kernel="cubic-spline"):
    """c_d = eta_num / (Zbar h) of first-order CSPH for a shear flow along an axis of a square
    (cubic) lattice with h = k_h dx (in 1D: the continuum value)."""
    if dim not in (1, 2, 3) or not k_h > 0:
        raise ValueError(f"lattice_coefficient: needs dim in 1, 2, 3 and k_h > 0, got {dim!r}, {k_h!r}")
    if dim == 1:
        q = np.linspace(0.0, 2.0, 20001)
        # I / h = 2 int_0^2 F q^2 dq with F = -W'(q) at h = 1
        return float(np.trapezoid(-_kernel_dw(kernel, 1, q) * q * q, q)) * 2.0 / 6.0
    reach = int(math.ceil(2.0 * k_h))
    axis = np.arange(-reach, reach + 1, dtype=float)
    grid = [g.ravel() for g in np.meshgrid(*([axis] * dim), indexing="ij")]
    s = np.sqrt(sum(g * g for g in grid))
    inside = s > 0.0
    r, nx, ny = s[inside] / k_h, grid[0][inside] / s[inside], grid[1][inside] / s[inside]
    # in units h = 1: V_b = (dx/h)^d = k_h^-d, F = -W'(q)
    return float(np.sum(-_kernel_dw(kernel, dim, r) * r * r * nx * nx * ny * ny)) / k_h ** dim / 2.0


def numerical_viscosity(rho, c, h, dim, k_h, kernel="cubic-spline"):
    """eta_num = c_d rho c h (Pa s) of a fluid state rho, c with smoothing length h."""
    return lattice_coefficient(dim, k_h, kernel) * rho * c * h


def estimates(sim):
    """Per free fluid material of a :class:`~pycsph.Simulation`: a dict (material id: dict) with
    the medians of rho, the sound speed and h over its particles, the estimate eta_num, the
    physical viscosity and their ratio (inf for an inviscid material)."""
    config = sim.core.config()
    k_h, kernel = float(config["k_h"]), config["kernel"]
    out = {}
    for k in range(sim.core.material_count):
        params = sim.core.material(k)
        mine = sim.mat == k
        if params.get("motion") == "prescribed" or params.get("shear_modulus", 0.0) > 0 or not mine.any():
            continue
        rho, c, h = (float(np.median(a[mine])) for a in (sim.rho, sim.field("cs"), sim.h))
        eta_num = numerical_viscosity(rho, c, h, sim.dim, k_h, kernel)
        eta = float(params.get("viscosity", 0.0))
        out[k] = dict(rho=rho, c=c, h=h, c_d=lattice_coefficient(sim.dim, k_h, kernel), eta_num=eta_num,
                      viscosity=eta, ratio=eta_num / eta if eta > 0 else math.inf)
    return out


def viscosity_lines(sim):
    """The run-start lines of the estimates (one per free fluid material), and whether a material
    is viscous: "material 0 (water): numerical viscosity estimate eta_num = ... Pa s (first-order
    CSPH, c_d ..., rho ..., c ..., h ...); physical viscosity ... Pa s, eta_num / eta = ..."."""
    lines, viscous = [], False
    for k, e in estimates(sim).items():
        label = f"material {k} ({sim.materials[k].label})"
        physical = (f"physical viscosity {e['viscosity']:.4g} Pa s, eta_num / eta = {e['ratio']:.4g}"
                    if e["viscosity"] > 0 else "inviscid")
        viscous |= e["viscosity"] > 0
        lines.append(f"{label}: numerical viscosity estimate eta_num = {e['eta_num']:.4g} Pa s (first-order CSPH, "
                     f"METHOD 6.2: c_d {e['c_d']:.4f} x rho {e['rho']:.4g} x c {e['c']:.4g} x h {e['h']:.4g}; "
                     f"MUSCL lowers it); {physical}")
    return lines, viscous
