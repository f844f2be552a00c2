"""First bending mode of a free-free elastic beam in plane strain: references for cases/beam_2d.

Three independent estimates of the angular frequency of the lowest flexural mode of a beam of
length L and thickness H (unit depth, plane strain), free at both ends:

- :func:`euler_bernoulli`: omega = (beta L)^2 sqrt(E' I / (rho A)) / L^2 with beta L = 4.7300
  (the first root of cos(x) cosh(x) = 1), E' = E / (1 - nu^2), I = H^3 / 12, A = H.
- :func:`timoshenko`: the lowest symmetric root of Timoshenko's frequency equation for a free-free
  beam with shear coefficient kappa (default 5/6) and E', G = E / (2 (1 + nu)); rotary inertia
  and shear deformation lower the frequency by a few percent at L/H = 10.
- :func:`fe_mode`: a plane-strain finite-element modal solve (9-node Lagrange quadrilaterals,
  3 x 3 Gauss points, consistent mass) of the full 2D elasticity problem, lowest non-rigid
  eigenpair by shifted inverse iteration with the rigid-body modes deflated. By default a quarter
  of the beam (x >= 0, y >= 0 about its centre) with the symmetry of the mode (u_x = 0 on x = 0
  and on y = 0); ``model="full"`` solves the whole beam with the three rigid modes deflated.
  The eigenvalue error of quadratic elements falls as h^4 (``fe_mode(...).omega`` under
  refinement, tests/python/test_analytic_beam.py).

Dense linear algebra (numpy only): the quarter model with 40 x 4 elements (converged to 6e-7 in
omega) has 1458 unknowns and takes a second; 80 x 8 has 5474, about 15 s and 1.4 GB.
"""

from dataclasses import dataclass
import math

import numpy as np

__all__ = ["BETA_L", "plane_strain_modulus", "euler_bernoulli", "timoshenko", "BeamMode",
           "fe_mode"]

#: First root of cos(x) cosh(x) = 1: the free-free beam's first flexural mode, beta L.
BETA_L = 4.730040744862704


def plane_strain_modulus(young, poisson):
    """E' = E / (1 - nu^2), the bending modulus of a plate in plane strain."""
    return young / (1.0 - poisson ** 2)


def _check(length, thickness, young, poisson, rho):
    for name, v in (("length", length), ("thickness", thickness), ("young", young), ("rho", rho)):
        if not (math.isfinite(v) and v > 0.0):
            raise ValueError(f"beam: {name} = {v!r} must be finite and > 0")
    if not -1.0 < poisson < 0.5:
        raise ValueError(f"beam: poisson = {poisson!r} must be in (-1, 0.5)")


def euler_bernoulli(length, thickness, young, poisson, rho):
    """Angular frequency of the first free-free flexural mode, Euler-Bernoulli, plane strain."""
    _check(length, thickness, young, poisson, rho)
    ei = plane_strain_modulus(young, poisson) * thickness ** 3 / 12.0
    return BETA_L ** 2 * math.sqrt(ei / (rho * thickness)) / length ** 2


def _timoshenko_det(omega, length, thickness, young, poisson, rho, kappa):
    """The 2 x 2 determinant of the free-end conditions (moment E'I psi' = 0 and shear
    kappa G A (w' - psi) = 0 at x = L/2) for the symmetric solutions w = cosh(a x), cos(b x)."""
    area, inertia = thickness, thickness ** 3 / 12.0
    ei = plane_strain_modulus(young, poisson) * inertia
    kga = kappa * young / (2.0 * (1.0 + poisson)) * area
    w2 = omega ** 2
    # kGA EI mu^2 + w2 (kGA rho I + rho A EI) mu + rho A w2 (rho I w2 - kGA) = 0, mu = lambda^2
    qa, qb, qc = kga * ei, w2 * (kga * rho * inertia + rho * area * ei), \
        rho * area * w2 * (rho * inertia * w2 - kga)
    disc = math.sqrt(qb * qb - 4.0 * qa * qc)
    a = math.sqrt((-qb + disc) / (2.0 * qa))
    b = math.sqrt((qb + disc) / (2.0 * qa))
    q = rho * area * w2 / kga
    x = 0.5 * length
    # w = cosh(a x): psi = (a^2 + q)/a sinh(a x);  w = cos(b x): psi = (q - b^2)/b sin(b x)
    pa, pb = (a * a + q) / a, (q - b * b) / b
    moment = (pa * a * math.cosh(a * x), pb * b * math.cos(b * x))
    shear = (a * math.sinh(a * x) - pa * math.sinh(a * x), -b * math.sin(b * x) - pb * math.sin(b * x))
    scale = math.cosh(a * x)
    return (moment[0] * shear[1] - moment[1] * shear[0]) / scale


def timoshenko(length, thickness, young, poisson, rho, kappa=5.0 / 6.0):
    """Angular frequency of the first free-free flexural mode from Timoshenko's frequency
    equation (shear coefficient kappa, bending modulus E' = E/(1 - nu^2), plane strain): the
    lowest root above the rigid translation, bracketed below the Euler-Bernoulli value."""
    _check(length, thickness, young, poisson, rho)
    if not 0.0 < kappa <= 1.0:
        raise ValueError(f"beam: kappa = {kappa!r} must be in (0, 1]")
    omega_eb = euler_bernoulli(length, thickness, young, poisson, rho)
    args = (length, thickness, young, poisson, rho, kappa)
    grid = np.linspace(0.2, 1.0, 161) * omega_eb
    values = [_timoshenko_det(w, *args) for w in grid]
    for k in range(len(grid) - 1):
        if values[k] == 0.0:
            return float(grid[k])
        if values[k] * values[k + 1] < 0.0:
            lo, hi, flo = grid[k], grid[k + 1], values[k]
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                fm = _timoshenko_det(mid, *args)
                if fm * flo > 0.0:
                    lo, flo = mid, fm
                else:
                    hi = mid
                if hi - lo < 1e-15 * hi:
                    break
            return float(0.5 * (lo + hi))
    raise ValueError("beam: no Timoshenko root below the Euler-Bernoulli frequency (beam too "
                     "thick for the first mode to lie below the shear cut-off?)")


# 9-node Lagrange quadrilateral: nodes at xi, eta in {-1, 0, 1}, node (a, b) = 3 a + b
_NODES_1D = np.array([-1.0, 0.0, 1.0])


def _lagrange(s):
    """1D quadratic Lagrange functions on -1, 0, 1 and their derivatives at points s."""
    s = np.asarray(s, dtype=float)
    n = np.stack([0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)], axis=-1)
    d = np.stack([s - 0.5, -2.0 * s, s + 0.5], axis=-1)
    return n, d


def _shape(xi, eta):
    """Q9 shape functions (..., 9) and their xi- and eta-derivatives."""
    nx, dx = _lagrange(xi)
    ny, dy = _lagrange(eta)
    n = (nx[..., :, None] * ny[..., None, :]).reshape(*nx.shape[:-1], 9)
    dn_xi = (dx[..., :, None] * ny[..., None, :]).reshape(*nx.shape[:-1], 9)
    dn_eta = (nx[..., :, None] * dy[..., None, :]).reshape(*nx.shape[:-1], 9)
    return n, dn_xi, dn_eta


def _elasticity(young, poisson):
    """Plane-strain elasticity matrix for (e_xx, e_yy, 2 e_xy)."""
    c = young / ((1.0 + poisson) * (1.0 - 2.0 * poisson))
    return c * np.array([[1.0 - poisson, poisson, 0.0], [poisson, 1.0 - poisson, 0.0],
                         [0.0, 0.0, 0.5 - poisson]])


def _element_matrices(ex, ey, young, poisson, rho):
    """Stiffness and consistent mass (18 x 18, dofs 2 node + component) of one ex x ey element."""
    g, w = np.polynomial.legendre.leggauss(3)
    d = _elasticity(young, poisson)
    k = np.zeros((18, 18))
    m = np.zeros((18, 18))
    jac = 0.25 * ex * ey
    for i, xi in enumerate(g):
        for j, eta in enumerate(g):
            n, dxi, deta = _shape(xi, eta)
            dndx, dndy = dxi * 2.0 / ex, deta * 2.0 / ey
            b = np.zeros((3, 18))
            b[0, 0::2], b[1, 1::2] = dndx, dndy
            b[2, 0::2], b[2, 1::2] = dndy, dndx
            nn = np.zeros((2, 18))
            nn[0, 0::2], nn[1, 1::2] = n, n
            k += w[i] * w[j] * jac * b.T @ d @ b
            m += w[i] * w[j] * jac * rho * nn.T @ nn
    return k, m


@dataclass(frozen=True)
class BeamMode:
    """A finite-element bending mode of the beam centred at the origin (x along its length, y
    across), normalised so that the neutral axis at the ends moves by u_y = +1.

    Attributes: omega (angular frequency), period, the beam's length, thickness, young,
    poisson, rho, the mesh (nx, ny elements on the quarter x >= 0, y >= 0, or on the whole beam),
    model ("quarter" or "full") and the nodal displacements ``u`` of shape (2 nx + 1, 2 ny + 1, 2).
    """

    omega: float
    length: float
    thickness: float
    young: float
    poisson: float
    rho: float
    nx: int
    ny: int
    model: str
    u: np.ndarray

    @property
    def period(self):
        return 2.0 * math.pi / self.omega

    def _box(self):
        if self.model == "quarter":
            return 0.0, 0.0, 0.5 * self.length, 0.5 * self.thickness
        return -0.5 * self.length, -0.5 * self.thickness, 0.5 * self.length, 0.5 * self.thickness

    def _locate(self, points):
        """Element indices, local coordinates and mirror signs of points (n, 2)."""
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        sx, sy = np.ones(len(p)), np.ones(len(p))
        if self.model == "quarter":
            sx, sy = np.where(p[:, 0] < 0.0, -1.0, 1.0), np.where(p[:, 1] < 0.0, -1.0, 1.0)
            p = np.abs(p)
        x0, y0, x1, y1 = self._box()
        ex, ey = (x1 - x0) / self.nx, (y1 - y0) / self.ny
        fx, fy = (p[:, 0] - x0) / ex, (p[:, 1] - y0) / ey
        if np.any(fx < -1e-9) or np.any(fx > self.nx + 1e-9) or np.any(fy < -1e-9) \
                or np.any(fy > self.ny + 1e-9):
            raise ValueError("beam: a point lies outside the beam")
        i = np.clip(np.floor(fx).astype(int), 0, self.nx - 1)
        j = np.clip(np.floor(fy).astype(int), 0, self.ny - 1)
        return i, j, 2.0 * (fx - i) - 1.0, 2.0 * (fy - j) - 1.0, sx, sy, ex, ey

    def _element_u(self, i, j):
        """Nodal displacements (n, 9, 2) of elements (i, j)."""
        a = 2 * i[:, None] + np.repeat(np.arange(3), 3)[None, :]
        b = 2 * j[:, None] + np.tile(np.arange(3), 3)[None, :]
        return self.u[a, b]

    def displacement(self, points):
        """Mode displacement (n, 2) at points (n, 2) inside the beam."""
        i, j, xi, eta, sx, sy, _, _ = self._locate(points)
        n, _, _ = _shape(xi, eta)
        u = np.einsum("pk,pkc->pc", n, self._element_u(i, j))
        # the mode: u_x odd in x and in y, u_y even in both
        return np.c_[u[:, 0] * sx * sy, u[:, 1]]

    def stress(self, points):
        """Mode stress (n, 3): sigma_xx, sigma_yy, sigma_xy (plane strain, tension positive)."""
        i, j, xi, eta, sx, sy, ex, ey = self._locate(points)
        _, dxi, deta = _shape(xi, eta)
        ue = self._element_u(i, j)
        dudx = np.einsum("pk,pkc->pc", dxi * 2.0 / ex, ue)
        dudy = np.einsum("pk,pkc->pc", deta * 2.0 / ey, ue)
        strain = np.c_[dudx[:, 0], dudy[:, 1], dudy[:, 0] + dudx[:, 1]]
        sig = strain @ _elasticity(self.young, self.poisson).T
        # sigma_xx, sigma_yy odd in y and even in x; sigma_xy odd in x, even in y
        return np.c_[sig[:, 0] * sy, sig[:, 1] * sy, sig[:, 2] * sx]

    def moment(self, x=0.0, points=16):
        """Bending moment -int sigma_xx y dy over the section at x (per unit depth), Gauss."""
        g, w = np.polynomial.legendre.leggauss(points)
        half = 0.5 * self.thickness
        y = half * g
        sig = self.stress(np.c_[np.full_like(y, x), y])[:, 0]
        return float(-np.sum(w * half * sig * y))


def fe_mode(length, thickness, young, poisson, rho, nx, ny=None, model="quarter", tol=1e-12,
            max_iter=200):
    """First free-free bending mode by plane-strain finite elements (module docstring).

    nx, ny: elements along and across the quarter (``model="quarter"``, x in [0, L/2], y in
    [0, H/2]) or the whole beam (``"full"``); ny defaults to keeping the elements square.
    Returns a :class:`BeamMode`."""
    _check(length, thickness, young, poisson, rho)
    if model not in ("quarter", "full"):
        raise ValueError(f"beam: model = {model!r}: choose 'quarter' or 'full'")
    lx, ly = (0.5 * length, 0.5 * thickness) if model == "quarter" else (length, thickness)
    nx = int(nx)
    ny = max(1, int(round(nx * ly / lx))) if ny is None else int(ny)
    if nx < 1 or ny < 1:
        raise ValueError(f"beam: nx = {nx}, ny = {ny} must be >= 1")
    ke, me = _element_matrices(lx / nx, ly / ny, young, poisson, rho)
    cols = 2 * ny + 1
    nodes = (2 * nx + 1) * cols
    ndof = 2 * nodes
    k = np.zeros((ndof, ndof))
    m = np.zeros((ndof, ndof))
    local = np.repeat(np.arange(3), 3) * cols + np.tile(np.arange(3), 3)
    for i in range(nx):
        for j in range(ny):
            node = 2 * i * cols + 2 * j + local
            dof = np.ravel(np.c_[2 * node, 2 * node + 1])
            k[np.ix_(dof, dof)] += ke
            m[np.ix_(dof, dof)] += me
    x0, y0 = (0.0, 0.0) if model == "quarter" else (-0.5 * length, -0.5 * thickness)
    gx = x0 + np.arange(2 * nx + 1) * lx / (2 * nx)
    gy = y0 + np.arange(2 * ny + 1) * ly / (2 * ny)
    xn, yn = np.meshgrid(gx, gy, indexing="ij")
    xn, yn = xn.ravel(), yn.ravel()
    if model == "quarter":  # u_x = 0 on the planes x = 0 and y = 0
        fixed = 2 * np.flatnonzero((xn == 0.0) | (yn == 0.0))
        free = np.setdiff1d(np.arange(ndof), fixed)
        rigid = [np.tile([0.0, 1.0], nodes)[free]]
    else:
        free = np.arange(ndof)
        rigid = [np.tile([1.0, 0.0], nodes), np.tile([0.0, 1.0], nodes),
                 np.ravel(np.c_[-yn, xn])]
    k, m = k[np.ix_(free, free)], m[np.ix_(free, free)]
    # M-orthonormal basis of the rigid modes, projected out of every iterate
    basis = []
    for r in rigid:
        for q in basis:
            r = r - (q @ m @ r) * q
        basis.append(r / math.sqrt(r @ m @ r))

    def deflate(v):
        for q in basis:
            v = v - (q @ m @ v) * q
        return v

    shift = -0.01 * euler_bernoulli(length, thickness, young, poisson, rho) ** 2
    inverse = np.linalg.inv(k - shift * m)
    rng = np.random.default_rng(1)
    v = deflate(rng.standard_normal(len(free)))
    lam = None
    for _ in range(max_iter):
        v = deflate(inverse @ (m @ v))
        v /= math.sqrt(v @ m @ v)
        new = float(v @ k @ v)
        if lam is not None and abs(new - lam) <= tol * new:
            lam = new
            break
        lam = new
    else:
        raise ValueError(f"beam: inverse iteration did not converge in {max_iter} iterations")
    u = np.zeros(ndof)
    u[free] = v
    u = u.reshape(2 * nx + 1, 2 * ny + 1, 2)
    tip = u[-1, 0 if model == "quarter" else ny, 1]
    return BeamMode(math.sqrt(lam), float(length), float(thickness), float(young),
                    float(poisson), float(rho), nx, ny, model, u / tip)
