"""Pictures of snapshots (PNG, needs matplotlib): 1D profiles, 2D and 3D scatter maps.

1D snapshots are drawn as four profiles (density, velocity, pressure,
specific internal energy) against x; when the run's metadata holds a
``"riemann"`` entry (:func:`pycsph.io.metadata.riemann_metadata`) the exact
solution of that Riemann problem at the snapshot's time is drawn too. 2D
snapshots are scatter maps of the particles coloured by a field (the
magnitude for vectors, component 0 for matrices and tensors unless one is
chosen); 3D snapshots are shown projected on the x-y plane.

Figures use matplotlib's object interface (no pyplot state), so plotting
works without a display.
"""

import numpy as np

from ..plot import figure as _figure
from ..plot import save as _save

__all__ = ["plot_snapshot", "profiles", "scatter_map", "field_values"]

_PROFILE = (("rho", "density"), ("u", "velocity"), ("p", "pressure"),
            ("e", "specific internal energy"))


def _title(snap):
    case = snap.metadata.get("case")
    head = f"{case}: " if case else ""
    return f"{head}{snap.path.name}, t = {snap.t:.6g}, step {snap.step}, {snap.n} particles"


def exact_profile(snap, x):
    """The exact Riemann solution at positions x and the snapshot's time, as a dict
    of rho, u, p, e; None if the run is not marked as a shock tube or t = 0."""
    rec = snap.metadata.get("riemann")
    if not rec or not snap.t > 0.0:
        return None
    from ..analytic import riemann
    sol = riemann.sample(rec["left"], rec["right"], rec["gamma"], x, snap.t, x0=rec.get("x0", 0.0))
    return {"rho": sol.rho, "u": sol.u, "p": sol.p, "e": sol.e}


def profiles(snap, path):
    """Four 1D profiles of a snapshot, with the exact solution of a shock tube.

    Parameters
    ----------
    snap : pycsph.io.Snapshot
        A 1D snapshot with rho, v, p, e.
    path : str or Path
        PNG file to write (parent directories are created).

    Returns
    -------
    Path
    """
    if snap.dim != 1:
        raise ValueError(f"{snap.path}: profiles need a 1D snapshot, this one is {snap.dim}D")
    x = snap["x"][0]
    order = np.argsort(x)
    values = {"rho": snap["rho"], "u": snap["v"][0], "p": snap["p"], "e": snap["e"]}
    rec = snap.metadata.get("riemann") or {}
    lo, hi = rec.get("view", (x.min(), x.max()))
    fine = np.linspace(lo, hi, 2001)
    exact = exact_profile(snap, fine)
    fig, axes = _figure(2, 2, 10.0, 7.0)
    for ax, (key, label) in zip(axes.flat, _PROFILE):
        if exact is not None:
            ax.plot(fine, exact[key], "k-", lw=1.0, label="exact")
        ax.plot(x[order], values[key][order], ".", ms=3.0, color="tab:red", label="CSPH")
        ax.set_xlabel("x (m)")
        ax.set_ylabel(label)
    axes[0, 0].legend(loc="best", fontsize="small")
    fig.suptitle(_title(snap))
    return _save(fig, path)


def field_values(snap, field, component=None):
    """The scalar values drawn for a field: itself, the magnitude of a vector, or one
    component (``component``; default 0) of a matrix or tensor. Returns (values, label)."""
    data = snap[field]
    unit = snap.units.get(field, "")
    suffix = f" ({unit})" if unit and unit != "1" else ""
    if data.ndim == 1:
        return data, field + suffix
    if component is None and data.shape[0] == snap.dim:
        return np.sqrt(np.sum(data * data, axis=0)), f"|{field}|{suffix}"
    k = 0 if component is None else int(component)
    if not 0 <= k < data.shape[0]:
        raise ValueError(f"{field} has {data.shape[0]} components; component {k} is not one")
    return data[k], f"{field}[{k}]{suffix}"


def scatter_map(snap, path, field="rho", component=None, size=None, cmap="viridis"):
    """A map of the particles (x-y plane) coloured by a field.

    Parameters
    ----------
    snap : pycsph.io.Snapshot
        A 2D (or 3D, projected on x-y) snapshot.
    path : str or Path
        PNG file to write.
    field : str
        Field to colour by (default density).
    component : int, optional
        Component of a vector, matrix or tensor field (default: the
        magnitude of vectors, component 0 otherwise).
    size : float, optional
        Marker area in points^2; default scaled to the particle count.
    cmap : str
        Matplotlib colour map.

    Returns
    -------
    Path
    """
    if snap.dim < 2:
        raise ValueError(f"{snap.path}: a scatter map needs a 2D or 3D snapshot")
    values, label = field_values(snap, field, component)
    x, y = snap["x"][0], snap["x"][1]
    fig, axes = _figure(1, 1, 7.0, 6.0)
    ax = axes[0, 0]
    if size is None:
        size = float(np.clip(4.0e4 / snap.n, 0.05, 20.0))
    art = ax.scatter(x, y, c=values, s=size, cmap=cmap, linewidths=0, rasterized=True)
    ax.set_aspect("equal")
    a, b = snap.meta.get("coordinates", "x y").split()[:2]  # "r z" in r-z
    ax.set_xlabel(f"{a} (m)")
    ax.set_ylabel(f"{b} (m)")
    fig.colorbar(art, ax=ax, label=label)
    ax.set_title(_title(snap) + (" (projected on x-y)" if snap.dim == 3 else ""), fontsize="small")
    return _save(fig, path)


def plot_snapshot(snap, path, field="rho", component=None):
    """Profiles of a 1D snapshot or a scatter map of a 2D/3D one (PNG); returns the path."""
    if snap.dim == 1:
        return profiles(snap, path)
    return scatter_map(snap, path, field, component)
