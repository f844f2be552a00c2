"""Lattice sums of CSPH on uniform 2D lattices: the linear stability of a gas at rest (Bloch waves)
and the r-z hoop factor of the columns next to the axis.

A gas at rest on a lattice (spacing 1, one particle of volume V = 1 per cell) is an equilibrium of
CSPH (METHOD 3.5). Linearised about it, with displacements xi, velocities u and the volumetric
strain eps of each particle (rho = rho_0 e^(-eps), isentropic, p' = -rho c^2 eps), a Bloch wave
q_b = q^ e^(i k.x_b) of first-order CSPH with the acoustic solver of METHOD 3.3 obeys

    d xi/dt  = u
    d u/dt   = (2 p / rho) K xi  - c B u  + i [(c^2 - 2 p / rho) g - (p h / (2 rho)) g_h] eps
    d eps/dt = i g.u - c a eps

with the lattice sums over the neighbours b of a particle (x = x_b - x_a, n = x / |x|, F, F_r, F_h
the kernel gradient F_ab = -dW/dr and its derivatives in r and h, METHOD 2.2):

    K   = sum_b (F_r n n + (F / r)(I - n n)) (1 - cos k.x)   the uniform pressure's lattice term
    B   = sum_b F n n (1 - cos k.x),  a = sum_b F (1 - cos k.x)      the solver's dissipation
    g   = sum_b F n sin k.x,          g_h = sum_b F_h n sin k.x      the discrete gradient; h(rho)

K is the stiffness of the force -(2 p / rho) sum_b V F n_ab that a uniform pressure p exerts on a
displaced particle: the gradient of the pair potential (2 p V / rho) sum W_ab, whose lattice is
stable only if K is negative semi-definite for every k. Its transverse part (F / r)(I - n n) is always
destabilising, and for a shear wave (xi perpendicular to k along a lattice diagonal, eps = 0: no
pressure restores it) nothing else acts but the dissipation, so a gas at rest is unstable where K
has a positive eigenvalue (docs/theory/smoothing-length.md, 'A gas lattice at rest').

`hoop_factor` is the other lattice sum of this page, for the r-z geometry: k_a r_a of the lattice
columns next to the axis (the hoop 1/r of docs/theory/axisymmetric.md), split into the real
neighbours' part and the axis images'.

`growth_rate` returns the largest real part of the eigenvalues of this system (continuous time,
the integrator left out), per unit time for spacing 1 and the given p, rho (a lattice of spacing
dx has the rate divided by dx), also with TKC (the C and C2 normals, L and its changes); not
modelled: a shear modulus, MUSCL (its limiters are not linear about a state at rest), walls, r-z.
"""

import numpy as np

__all__ = ["growth_rate", "hoop_factor", "largest_growth", "pressure_stiffness"]

_SIGMA = {"cubic": 10.0 / (7.0 * np.pi), "wendland": 7.0 / (4.0 * np.pi)}


def _dw(kernel, q):
    """w'(q) and w''(q) of the 2D kernel (METHOD 2.1), support q < 2."""
    if kernel == "cubic":
        d1 = np.where(q < 1, -3 * q + 2.25 * q**2, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
        d2 = np.where(q < 1, -3 + 4.5 * q, np.where(q < 2, 1.5 * (2 - q), 0.0))
    elif kernel == "wendland":
        s = np.clip(1 - q / 2, 0.0, None)
        d1 = -5 * q * s**3
        d2 = -5 * s**3 + 7.5 * q * s**2
    else:
        raise ValueError(f"kernel must be 'cubic' or 'wendland', got {kernel!r}")
    return d1, d2


def _neighbours(lattice, reach, stretch):
    """Lattice vectors x_b - x_a of length in (0, reach), one particle per unit area, the lattice
    stretched by the factor stretch in x and compressed by it in y."""
    n = int(np.ceil(reach * stretch)) + 2
    i, j = (a.ravel() for a in np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1), indexing="ij"))
    if lattice == "square":
        x = np.stack([i, j], axis=1).astype(float)
    elif lattice == "hexagonal":
        s = np.sqrt(2.0 / np.sqrt(3.0))
        x = np.stack([s * (i + 0.5 * j), s * np.sqrt(3.0) / 2 * j], axis=1)
    else:
        raise ValueError(f"lattice must be 'square' or 'hexagonal', got {lattice!r}")
    x = x * np.array([stretch, 1.0 / stretch])
    r = np.hypot(x[:, 0], x[:, 1])
    keep = (r > 0) & (r < reach)
    return x[keep], r[keep]


def _sums(k, k_h, lattice, kernel, stretch):
    h = float(k_h)
    x, r = _neighbours(lattice, 2 * h, stretch)
    n = x / r[:, None]
    q = r / h
    d1, d2 = _dw(kernel, q)
    sig = _SIGMA[kernel]
    F = -sig / h**3 * d1
    F_r = -sig / h**4 * d2
    F_h = sig / h**4 * (3 * d1 + q * d2)
    kx = x @ np.asarray(k, dtype=float)
    s, cm = np.sin(kx), 1 - np.cos(kx)
    nn = n[:, :, None] * n[:, None, :]
    J = F_r[:, None, None] * nn + (F / r)[:, None, None] * (np.eye(2) - nn)
    # TKC (METHOD 5.1): L = sum F r n n, and its changes with the positions (T = d(F r n n)/dx, an
    # odd function: S = sum T sin k.x) and with eps (the volumes V_c = e^eps_c and h_ac: Lam)
    G_r = F_r / r - F / r**2  # d(F / r)/dr
    T = (G_r / r)[:, None, None, None] * np.einsum("bi,bl,bm->bilm", x, x, x) + (F / r)[:, None, None, None] * (
        np.einsum("im,bl->bilm", np.eye(2), x) + np.einsum("lm,bi->bilm", np.eye(2), x))
    return dict(h=h, K=np.einsum("b,bij->ij", cm, J), B=np.einsum("b,b,bij->ij", F, cm, nn),
                g=np.einsum("b,b,bi->i", F, s, n), g_h=np.einsum("b,b,bi->i", F_h, s, n), a=np.sum(F * cm),
                L=np.einsum("b,bij->ij", F * r, nn), S=np.einsum("b,bilm->ilm", s, T),
                Lam=np.einsum("b,bij->ij", (F * (1 - cm) + F_h * h * (2 - cm) / 4) * r, nn), F=F, cm=cm, n=n)


def pressure_stiffness(k, k_h, lattice="square", kernel="cubic", stretch=1.0):
    """The 2 x 2 lattice sum K(k) of the module docstring (spacing 1): the uniform pressure's
    force on a Bloch wave of displacements is (2 p / rho) K xi."""
    return _sums(k, k_h, lattice, kernel, stretch)["K"]


def growth_rate(k, k_h, lattice="square", kernel="cubic", correction="none", stretch=1.0, p=1.0, rho=1.0,
                gamma=1.4, background=0.0):
    """Largest real part of the eigenvalues of the linearised first-order CSPH at wavevector k
    (spacing 1); positive: the lattice at rest is unstable to that wave. correction "tkc": the C
    normal L^-1 n in continuity and the C2 normal in the tractions (METHOD 5.2-5.3), with the
    changes of L with the positions and the volumes. stretch: the lattice stretched by that factor
    in x and compressed by it in y (a uniform strain at constant volume). background: the scheme's
    background_pressure p_ref, which the momentum equation's pair tractions take as zero
    (T* + p_ref n~): the uniform pressure's terms (K, the volume and h changes of its pair sum) then
    carry p - p_ref, the sound speed stays that of p."""
    S = _sums(k, k_h, lattice, kernel, stretch)
    c = np.sqrt(gamma * p / rho)
    p = p - background  # the uniform pressure the pair force of the momentum equation sees
    if correction not in ("none", "tkc"):
        raise ValueError(f"correction must be 'none' or 'tkc', got {correction!r}")
    C0 = np.linalg.inv(S["L"]) if correction == "tkc" else np.eye(2)
    g = C0 @ S["g"]
    mu = np.einsum("bi,ij,bj->b", S["n"], C0, S["n"])  # n.C n: the solver's pressure jump (c2_pressure_contact)
    A = np.zeros((5, 5), dtype=complex)  # state: xi (2), u (2), eps
    A[0:2, 2:4] = np.eye(2)
    A[2:4, 0:2] = 2 * p / rho * C0 @ S["K"]
    A[2:4, 2:4] = -c * S["B"]
    A[2:4, 4] = 1j * ((c**2 - 2 * p / rho) * g - p * S["h"] / (2 * rho) * C0 @ S["g_h"])
    A[4, 2:4] = 1j * g
    A[4, 4] = -c * np.sum(S["F"] * mu * (mu if correction == "tkc" else 1.0) * S["cm"])
    if correction == "tkc":  # the uniform pressure times the change of C2 = (C_a + C_b) / 2
        A[2:4, 0:2] -= p / rho * C0 @ np.einsum("ilm,l->im", S["S"], C0 @ S["g"])
        A[2:4, 4] += 1j * p / rho * C0 @ S["Lam"] @ C0 @ S["g"]
    return float(np.linalg.eigvals(A).real.max())


def largest_growth(k_h, lattice="square", kernel="cubic", m=32, **state):
    """(rate, k) of the most unstable wave over an m x m grid of wavevectors in [0, pi]^2 (the
    square lattice's symmetric quarter, also when stretched; for the hexagonal lattice a sample of
    its zone); state: the keywords of growth_rate."""
    best = (-np.inf, None)
    for kx in np.linspace(0.0, np.pi, m + 1):
        for ky in np.linspace(0.0, np.pi, m + 1):
            rate = growth_rate((kx, ky), k_h, lattice, kernel, **state)
            if rate > best[0]:
                best = (rate, np.array([kx, ky]))
    return best


def hoop_factor(column, k_h=1.55, kernel="cubic", images="abs"):
    """k_a r_a = sum_b F_ab A_b (r_b - r_a) n^r_ab (first order, docs/theory/axisymmetric.md) of
    a particle in lattice column `column` (1: r_a = dx / 2) of the r-z square lattice (spacing 1,
    h = k_h) with its mirror images across the axis; returns (real part, images' part). images
    "abs": an image's r_b is its owner's |r| (the code, METHOD 7.5 item 1); "signed": the image's
    own, negative r (the geometric radius of its position: the sum is then the planar L^rr)."""
    if images not in ("abs", "signed"):
        raise ValueError(f"images must be 'abs' or 'signed', got {images!r}")
    h, r_a = float(k_h), column - 0.5
    reach = int(np.ceil(2 * h)) + 1
    i, j = (a.ravel() for a in np.meshgrid(np.arange(0, column + reach), np.arange(-reach, reach + 1),
                                          indexing="ij"))
    r_b, z_b = i + 0.5, j.astype(float)
    parts = []
    for position, radius in ((r_b, r_b), (-r_b, r_b if images == "abs" else -r_b)):
        d = np.hypot(position - r_a, z_b)
        near = (d > 0) & (d < 2 * h)
        F = -_SIGMA[kernel] / h**3 * _dw(kernel, d[near] / h)[0]
        parts.append(float(np.sum(F * (radius[near] - r_a) * (position[near] - r_a) / d[near])))
    return tuple(parts)
