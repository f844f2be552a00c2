"""Work-precision against PySPH: wall time against L1(rho) on Sod 1D and cylindrical Sod 2D.

Runs, one after the other on this machine: csph's schemes (csph_sod.py,
csph_sod_cylindrical.py) and PySPH's (pysph_sod.py, pysph_sod_cylindrical.py),
each serial at its largest stable time step, then writes

    benchmarks/results/work_precision_sod1d.csv
    benchmarks/results/work_precision_sod2d.csv
    benchmarks/results/work_precision.png         (wall time vs L1(rho), log-log)
    benchmarks/results/work_precision_summary.txt (environment, compile times, speed-ups)

and prints the speed-up of csph's best scheme over each PySPH scheme at equal
L1(rho): log wall time is interpolated linearly in log L1 along each curve.

Run with the Python of the benchmark environment (setup_env.sh):
    .bench-venv/bin/python benchmarks/peers/work_precision.py [--quick]
"""

import argparse
import math
import pathlib
import platform
import shutil
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import _common as common  # noqa: E402
import csph_sod  # noqa: E402
import csph_sod_cylindrical  # noqa: E402
import pysph_sod  # noqa: E402
import pysph_sod_cylindrical  # noqa: E402

FULL = dict(
    csph_1d=(50, 100, 200, 400, 800, 1600, 3200, 6400),
    pysph_1d=(100, 200, 400, 800, 1600),
    pysph_1d_schemes=("gsph", "mpm", "adke"),
    csph_2d=(20, 28, 40, 56, 80, 113, 160),
    pysph_2d=(40, 56, 80, 113),
    pysph_2d_schemes=("gsph", "mpm"),
)
QUICK = dict(
    csph_1d=(100, 200, 400),
    pysph_1d=(100, 200),
    pysph_1d_schemes=("gsph", "mpm"),
    csph_2d=(40, 56),
    pysph_2d=(40,),
    pysph_2d_schemes=("gsph",),
)


# ---------------------------------------------------------------- equal-L1 comparison
def curves(rows, key="wall_s"):
    """{(code, scheme): (log L1 ascending, log time)} from CSV-like rows; time = rows[key]."""
    out = {}
    for r in rows:
        l1, wall = float(r["L1_rho"]), float(r[key])
        if math.isfinite(l1) and l1 > 0 and wall > 0:
            out.setdefault((r["code"], r["scheme"]), []).append((math.log(l1), math.log(wall)))
    return {k: tuple(np.array(a) for a in zip(*sorted(v))) for k, v in out.items()}


def wall_at(curve, l1):
    """Wall time of a curve at L1 = l1 by log-log interpolation, and how it was had:
    "interp" inside the curve's L1 range; "bound" when l1 is above it (the curve's
    least accurate run is already more accurate, so its time bounds the time from
    above); None below it."""
    x, y = curve
    lx = math.log(l1)
    if x[0] <= lx <= x[-1]:
        return math.exp(float(np.interp(lx, x, y))), "interp"
    if lx > x[-1]:
        return math.exp(float(y[np.argmax(x)])), "bound"
    return None, None


def speedups(rows, key="wall_s"):
    """Per PySPH run: csph's best (fastest at that L1) scheme and the speed-up in rows[key]."""
    cv = curves(rows, key)
    csph = {k[1]: c for k, c in cv.items() if k[0] == "csph"}
    table = []
    for r in rows:
        if r["code"] != "pysph":
            continue
        l1, wall = float(r["L1_rho"]), float(r[key])
        if not (math.isfinite(l1) and l1 > 0):
            continue
        best = None
        for name, c in csph.items():
            w, how = wall_at(c, l1)
            if w is not None and (best is None or w < best[1]):
                best = (name, w, how)
        if best:
            table.append(dict(pysph_scheme=r["scheme"], n_total=int(r["n_total"]), L1_rho=l1,
                              pysph_wall=wall, csph_scheme=best[0], csph_wall=best[1],
                              how=best[2], speedup=wall / best[1]))
        else:
            table.append(dict(pysph_scheme=r["scheme"], n_total=int(r["n_total"]), L1_rho=l1,
                              pysph_wall=wall, csph_scheme="-", csph_wall=math.nan, how="beyond",
                              speedup=math.nan))
    return table


def speedup_text(title, table, key="wall_s"):
    lines = [title, f"pysph_scheme  n_total  L1(rho)    pysph_{key:6s}  csph_best   csph_{key:6s}  "
             "speed-up"]
    for t in table:
        mark = {"interp": "", "bound": " (>=, csph coarsest run more accurate)",
                "beyond": " (n/a: more accurate than csph's finest run)"}[t["how"]]
        lines.append(f"{t['pysph_scheme']:12s}  {t['n_total']:7d}  {t['L1_rho']:.3e}  "
                     f"{t['pysph_wall']:12.4f}  {t['csph_scheme']:10s}  {t['csph_wall']:11.5f}  "
                     f"{t['speedup']:8.1f}{mark}")
    for scheme in sorted({t["pysph_scheme"] for t in table}):
        vals = [t["speedup"] for t in table if t["pysph_scheme"] == scheme and t["how"] == "interp"]
        if vals:
            lines.append(f"csph best vs pysph {scheme}: speed-up in {key} at equal L1(rho) "
                         f"{min(vals):.1f} to {max(vals):.1f} (geometric mean "
                         f"{math.exp(np.mean(np.log(vals))):.1f}, {len(vals)} interpolated points)")
        else:
            lines.append(f"csph best vs pysph {scheme}: no PySPH point inside csph's L1 range")
    return "\n".join(lines)


def runs_text(title, rows):
    """The runs of one problem, one line each."""
    lines = [title, "code   scheme     n_total  n_left  steps   dt          wall_s     cpu_s      "
             "us/particle-step(wall)  L1(rho)    L2(p)      setting"]
    for r in rows:
        lines.append(f"{r['code']:5s}  {r['scheme']:9s}  {int(r['n_total']):7d}  "
                     f"{int(r['n_left']):6d}  "
                     f"{int(r['steps']):5d}  {float(r['dt']):.3e}  {float(r['wall_s']):9.4f}  "
                     f"{float(r['cpu_s']):9.4f}  {float(r['us_per_particle_step']):10.3f}  "
                     f"{float(r['L1_rho']):.3e}  {float(r['L2_p']):.3e}  {r['setting']}")
    return "\n".join(lines)


# ---------------------------------------------------------------- plot
COLOURS = {("csph", "euler"): "tab:blue", ("csph", "muscl"): "tab:orange",
           ("csph", "tkc-muscl"): "tab:green", ("pysph", "gsph"): "tab:red",
           ("pysph", "mpm"): "tab:purple", ("pysph", "adke"): "tab:brown",
           ("pysph", "crk"): "tab:gray"}


def plot(panels, path):
    """Wall time (top row) and CPU time (bottom row) against L1(rho); points joined in
    order of resolution."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = (("wall_s", "wall time of the time loop (s)"),
            ("cpu_s", "CPU time of the time loop (s)"))
    fig, axes = plt.subplots(len(keys), len(panels), figsize=(6.5 * len(panels), 5.0 * len(keys)),
                             squeeze=False)
    for col, (title, rows) in enumerate(panels):
        for row_i, (key, label) in enumerate(keys):
            ax = axes[row_i, col]
            for code, scheme in sorted({(r["code"], r["scheme"]) for r in rows}):
                pts = sorted((int(r["n_total"]), float(r["L1_rho"]), float(r[key])) for r in rows
                             if (r["code"], r["scheme"]) == (code, scheme))
                style = "-o" if code == "csph" else "--s"
                ax.plot([p[1] for p in pts], [p[2] for p in pts], style, ms=4,
                        color=COLOURS.get((code, scheme)), label=f"{code} {scheme}")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("L1(rho), volume-weighted")
            ax.set_ylabel(label + ", serial")
            ax.set_title(title)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------- environment
def environment():
    import pycsph
    lines = [f"date: {time.strftime('%Y-%m-%d %H:%M:%S %Z')}",
             f"python: {platform.python_version()}, {platform.machine()}"]
    try:
        with open("/proc/cpuinfo") as f:
            model = next((ln.split(":", 1)[1].strip() for ln in f
                          if ln.startswith("model name")), "?")
        lines.append(f"cpu: {model}")
    except OSError:
        pass
    try:
        import subprocess
        head = subprocess.run(["git", "-C", str(common.REPO), "describe", "--always", "--dirty"],
                              capture_output=True, text=True, timeout=10).stdout.strip()
        lines.append(f"benchmark scripts at commit {head or '?'}")
    except (OSError, subprocess.SubprocessError):
        pass
    info = pycsph.build_info()
    lines.append(f"pycsph {pycsph.__version__}: openmp={info.get('openmp')} "
                 f"precision={info.get('precision')} dispatch={info.get('dispatch', 'none')} "
                 f"flags: {info.get('flags')}")
    try:
        from importlib.metadata import version
        lines.append("pysph " + ", ".join(f"{p} {version(p)}" for p in
                                         ("pysph", "compyle", "cython", "numpy", "mako")))
    except Exception as err:  # noqa: BLE001
        lines.append(f"pysph versions unknown: {err}")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="few small resolutions (a smoke run)")
    parser.add_argument("--out", default=str(common.RESULTS), help="folder of the results")
    parser.add_argument("--no-2d", action="store_true", help="Sod 1D only")
    parser.add_argument("--plot-only", action="store_true",
                        help="only redraw the PNG from the CSV files in --out")
    args = parser.parse_args()
    if args.plot_only:
        out = pathlib.Path(args.out)
        panels = [(title, common.read_csv(out / name)) for title, name in
                  (("Sod 1D, t = 0.2", "work_precision_sod1d.csv"),
                   ("cylindrical Sod 2D, t = 0.25", "work_precision_sod2d.csv"))
                  if (out / name).exists()]
        plot(panels, out / "work_precision.png")
        return
    conf = QUICK if args.quick else FULL
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log = lambda msg: print(msg, flush=True)  # noqa: E731
    t_start = time.perf_counter()
    env = environment()
    for line in env:
        log(line)
    summary = list(env)
    cache_home = tempfile.mkdtemp(prefix="pysph-home-")
    try:
        log("== Sod 1D: csph")
        rows1 = csph_sod.benchmark(list(csph_sod.SCHEMES), list(conf["csph_1d"]),
                                   csph_sod.LARGEST_STABLE_CFL, log)
        log("== Sod 1D: PySPH")
        rows1 += pysph_sod.benchmark(list(conf["pysph_1d_schemes"]), list(conf["pysph_1d"]),
                                     pysph_sod.LARGEST_STABLE_C, cache_home, log)
        common.write_csv(rows1, out / "work_precision_sod1d.csv")
        panels = [("Sod 1D, t = 0.2", rows1)]
        if not args.no_2d:
            log("== cylindrical Sod 2D: csph")
            rows2 = csph_sod_cylindrical.benchmark(
                list(csph_sod.SCHEMES), list(conf["csph_2d"]),
                csph_sod_cylindrical.LARGEST_STABLE_CFL_2D, log)
            log("== cylindrical Sod 2D: PySPH")
            rows2 += pysph_sod_cylindrical.benchmark(
                list(conf["pysph_2d_schemes"]), list(conf["pysph_2d"]),
                pysph_sod_cylindrical.LARGEST_STABLE_C_2D, cache_home, log, budget_s=240.0)
            common.write_csv(rows2, out / "work_precision_sod2d.csv")
            panels.append(("cylindrical Sod 2D, t = 0.25", rows2))
    finally:
        shutil.rmtree(cache_home, ignore_errors=True)
    plot(panels, out / "work_precision.png")

    compile_lines = ["PySPH one-off code generation + compilation (s, excluded from wall times):"]
    for title, rows in panels:
        seen = {}
        for r in rows:
            if r["code"] == "pysph":
                seen.setdefault(r["scheme"], (r["compile_s"], r["compile_cpu_s"]))
        compile_lines += [f"  {title}: {s} {float(w):.1f} s wall, {float(c):.1f} s CPU "
                          "(Python + compiler processes)" for s, (w, c) in seen.items()]
    summary += [""] + compile_lines
    for title, rows in panels:
        summary.append(runs_text(f"\n== {title}: runs", rows))
        for key in ("wall_s", "cpu_s"):
            summary.append(speedup_text(
                f"\n== {title}: csph's best scheme at equal L1(rho) vs each PySPH run ({key})",
                speedups(rows, key), key))
    summary.append(f"\ntotal benchmark time {time.perf_counter() - t_start:.0f} s")
    text = "\n".join(summary)
    log(text)
    (out / "work_precision_summary.txt").write_text(text + "\n")
    log(f"wrote {out / 'work_precision_sod1d.csv'}, "
        f"{'' if args.no_2d else str(out / 'work_precision_sod2d.csv') + ', '}"
        f"{out / 'work_precision.png'}, {out / 'work_precision_summary.txt'}")


if __name__ == "__main__":
    main()
