"""Shared pieces of the peer benchmarks: problem data, error norms, CSV rows, child runs.

Imported by the scripts of this folder; it needs numpy and, for the exact
Riemann solution, pycsph (installed into the benchmark environment by
setup_env.sh).
"""

import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
RESULTS = REPO / "benchmarks" / "results"

# Sod 1D: x in [-0.5, 0.5], interface at 0, walls at both ends.
SOD1D = dict(x_lo=-0.5, x_hi=0.5, x0=0.0, t_end=0.2, gamma=1.4,
             left=(1.0, 0.0, 1.0), right=(0.125, 0.0, 0.1))

# Cylindrical Sod 2D: square [-1, 1]^2, r < 0.4 dense, walls on all sides.
SOD2D = dict(lo=-1.0, hi=1.0, r0=0.4, t_end=0.25, gamma=1.4,
             inner=(1.0, 1.0), outer=(0.125, 0.1))
SOD2D_REFERENCE = REPO / "cases" / "sod_cylindrical_2d" / "reference.csv"

FIELDS = ["code", "scheme", "n_total", "n_left", "dt", "steps", "wall_s",
          "us_per_particle_step", "L1_rho", "compile_s", "L2_p", "cpu_s", "compile_cpu_s",
          "setting"]


def sod1d_errors(x, rho, m, p):
    """Errors of a 1D Sod state at SOD1D's end time against the exact solution.

    Volume-weighted with V = m/rho: L1(rho) = sum V|rho - rho_exact| / sum V and
    L2(p) = sqrt(sum V (p - p_exact)^2 / sum V); also the total variation of rho
    along x (the exact profile is monotone, TV = 0.875), which grows with
    spurious oscillations.
    """
    from pycsph.analytic import riemann
    x, rho, m, p = (np.asarray(a, dtype=float).ravel() for a in (x, rho, m, p))
    exact = riemann.sample(SOD1D["left"], SOD1D["right"], SOD1D["gamma"], x,
                           SOD1D["t_end"], x0=SOD1D["x0"])
    vol = m / rho
    order = np.argsort(x)
    return dict(L1_rho=float(np.sum(vol * np.abs(rho - exact.rho)) / np.sum(vol)),
                L2_p=float(np.sqrt(np.sum(vol * (p - exact.p) ** 2) / np.sum(vol))),
                tv_rho=float(np.sum(np.abs(np.diff(rho[order])))),
                rho_max=float(np.max(rho)))


def sod2d_reference():
    """(r, rho, p) columns of the cylindrical Sod reference at t = 0.25."""
    data = np.loadtxt(SOD2D_REFERENCE, delimiter=",", comments="#")
    return data[:, 0], data[:, 1], data[:, 3]


def sod2d_errors(x, y, rho, m, p):
    """Volume-weighted L1(rho) and L2(p) of a 2D state against the reference, by radius."""
    r_ref, rho_ref, p_ref = sod2d_reference()
    x, y, rho, m, p = (np.asarray(a, dtype=float).ravel() for a in (x, y, rho, m, p))
    r = np.hypot(x, y)
    vol = m / rho
    rho_e = np.interp(r, r_ref, rho_ref)
    p_e = np.interp(r, r_ref, p_ref)
    return dict(L1_rho=float(np.sum(vol * np.abs(rho - rho_e)) / np.sum(vol)),
                L2_p=float(np.sqrt(np.sum(vol * (p - p_e) ** 2) / np.sum(vol))),
                rho_max=float(np.max(rho)))


def stable(res, ref, t_end, keys, tol=0.10):
    """A step size is stable when its run finished, its measures ``keys`` are finite and none
    exceeds the reference run's (the smallest step) by more than tol."""
    if "error" in res or res["t"] < t_end * (1 - 1e-9):
        return False
    if not all(math.isfinite(res[k]) for k in keys):
        return False
    return all(res[k] <= (1 + tol) * ref[k] for k in keys)


def scan_steps(code, schemes, sizes, values, run, keys, t_end, log=print,
               size_key="nl", value_key="cfl", prepare=None):
    """The largest stable step per scheme and resolution: run(scheme, size, value) for the
    step settings ``values`` from the smallest (the reference) up, stopping at the first run
    that is not :func:`stable`. ``prepare(scheme)`` runs once per scheme first (PySPH's
    compilation). Returns (rows, best): one row per run, and per scheme the largest stable
    value of each size (None when even the reference failed)."""
    rows, best = [], {}
    for scheme in schemes:
        if prepare is not None:
            prepare(scheme)
        for size in sizes:
            ref, keep = None, None
            where = f"{code} {scheme} {size_key}={size}"
            for value in values:
                res = run(scheme, size, value)
                if ref is None:
                    if "error" in res or not math.isfinite(res.get(keys[0], math.nan)):
                        log(f"{where}: reference {value_key}={value} failed: "
                            f"{res.get('error', res)}")
                        break
                    ref = res
                ok = stable(res, ref, t_end, keys)
                if "error" in res:
                    log(f"{where} {value_key}={value}: {res['error']}")
                    res = dict(res, steps=0, wall_s=math.nan, rho_max=math.nan,
                               **{k: math.nan for k in keys})
                else:
                    log(f"{where} {value_key}={value:<5g} dt={res['dt']:.3e} "
                        f"steps={res['steps']:6d} wall={res['wall_s']:7.2f} "
                        + " ".join(f"{k}={res[k]:.4e}" for k in keys)
                        + f" rho_max={res['rho_max']:.4f} {'ok' if ok else 'REJECTED'}")
                rows.append(dict(code=code, scheme=scheme, **{size_key: size, value_key: value},
                                 dt=res.get("dt", math.nan), steps=res["steps"],
                                 wall_s=res["wall_s"], **{k: res[k] for k in keys},
                                 rho_max=res["rho_max"], accepted=ok))
                if not ok:
                    break
                keep = value
            best.setdefault(scheme, []).append(keep)
    for scheme, kept in best.items():
        log(f"{code} {scheme}: largest stable {value_key} per resolution {kept}")
    return rows, best


def write_scan(rows, path=None):
    """The rows of :func:`scan_steps` as CSV, to a file or stdout."""
    keys = list(rows[0]) if rows else []
    out = open(path, "w") if path else sys.stdout
    try:
        print(",".join(keys), file=out)
        for r in rows:
            print(",".join(fmt(r[k]) for k in keys), file=out)
    finally:
        if path:
            out.close()


def overrides(text, defaults):
    """``defaults`` (name: step setting) with the items of "name=value,..." replacing theirs
    (the --cfl / --c options of the scripts)."""
    out = dict(defaults)
    for item in filter(None, text.split(",")):
        key, value = item.split("=")
        out[key] = float(value)
    return out


def csph_run(sim, t_end, result):
    """``sim.run(t_end)`` timed (wall and CPU): a copy of result with steps, t, wall_s,
    cpu_s and the mean dt, or with the error of a run that stopped."""
    import pycsph as cs
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        stats = sim.run(t_end)
    except cs.PhysicsError as err:
        return dict(result, error=str(err))
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    steps, t = int(stats["step"]), float(stats["t"])
    return dict(result, steps=steps, t=t, wall_s=wall, cpu_s=cpu, dt=t / max(steps, 1))


def csph_row(res, setting):
    """The result row of a csph run (:func:`csph_run`; nothing to compile)."""
    return row(code="csph", scheme=res["scheme"], n_total=res["n_total"], n_left=res["n_left"],
               dt=res["dt"], steps=res["steps"], wall_s=res["wall_s"],
               us_per_particle_step=1e6 * res["wall_s"] / (res["steps"] * res["n_total"]),
               L1_rho=res["L1_rho"], compile_s=0.0, L2_p=res["L2_p"], cpu_s=res["cpu_s"],
               compile_cpu_s=0.0, setting=setting)


def finite(*arrays):
    return all(np.all(np.isfinite(np.asarray(a))) for a in arrays)


def row(**values):
    """A result row with every FIELDS key (missing ones empty)."""
    return {k: values.get(k, "") for k in FIELDS}


def fmt(value):
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.6g}"
    return str(value)


def write_csv(rows, path=None, append=False):
    """Rows to a CSV file (header unless appending to an existing file) or stdout."""
    if path is None:
        out, close = sys.stdout, False
    else:
        path = pathlib.Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        header = not (append and path.exists() and path.stat().st_size > 0)
        out, close = open(path, "a" if append else "w", newline=""), True
    try:
        w = csv.DictWriter(out, fieldnames=FIELDS, lineterminator="\n")
        if path is None or header:
            w.writeheader()
        for r in rows:
            w.writerow({k: fmt(r.get(k, "")) for k in FIELDS})
    finally:
        if close:
            out.close()


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def float_list(text):
    return [float(v) for v in text.split(",") if v.strip()]


def int_list(text):
    return [int(v) for v in text.split(",") if v.strip()]


RESULT_TAG = "RESULT "


def emit(result):
    """Print a child run's result as one tagged JSON line on stdout."""
    print(RESULT_TAG + json.dumps(result), flush=True)


def run_child(script, args, env=None, timeout=None):
    """Run `python script args` in a fresh process and return its tagged result (dict).

    A failed or crashed child gives {"error": ...} instead.
    """
    cmd = [sys.executable, str(script)] + [str(a) for a in args]
    full_env = dict(os.environ)
    full_env.update(env or {})
    try:
        proc = subprocess.run(cmd, env=full_env, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"error": f"timed out after {timeout} s"}
    for line in reversed(proc.stdout.splitlines()):
        if line.startswith(RESULT_TAG):
            return json.loads(line[len(RESULT_TAG):])
    tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
    return {"error": f"exit {proc.returncode}: " + " | ".join(tail)}


def cpu_seconds():
    """CPU time of this process and its finished children (compilers), in s."""
    import resource
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def compile_cost(cold, warm):
    """(wall, CPU) s of PySPH's one-off code generation and compilation: the setup of
    the first (cold-cache) run less the setup of a run that loads the cached module."""
    return (max(cold["setup_s"] - warm["setup_s"], 0.0),
            max(cold["setup_cpu_s"] - warm["setup_cpu_s"], 0.0))


def serial_env():
    """Environment of a serial run: one OpenMP thread (and one BLAS thread)."""
    return {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
