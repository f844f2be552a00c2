"""Tables of docs/verification.md and the error-against-run-time plot, from the study CSVs.

Reads benchmarks/results/verification_*.csv (written by sod_1d.py,
sod_cylindrical_2d.py, sod_cylindrical_3d.py, conservation.py and
default_scheme.py), prints the Markdown tables and writes
benchmarks/results/verification_cost.png (error against the CPU time
estimated from step_cost.py, one panel per problem). Usage: python benchmarks/verification/report.py
"""

import csv
import json
import sys

from _common import RESULTS, finish_axes, pyplot, save

COST_PNG = RESULTS / "verification_cost.png"


def rows(name):
    path = RESULTS / f"verification_{name}.csv"
    if not path.exists():
        return []
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def pct(x):
    return f"{100 * float(x):+.2f}%"


def sod_1d(data):
    print("| scheme | setup | n | particles | L1(rho) | order | L1(p) | oscillation rho | "
          "oscillation p | steps | run time (s) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in data:
        print(f"| {r['scheme']} | {r['setup']} | {r['n']} | {r['particles']} | {float(r['L1_rho']):.3e} | "
              f"{r['order_rho']} | {float(r['L1_p']):.3e} | {100 * float(r['oscillation_rho']):.2f}% | "
              f"{100 * float(r['oscillation_p']):.2f}% | {r['steps']} | {float(r['wall_s']):.2f} |")


def cyl_2d(data):
    print("| scheme | n | particles | L2(p) | L1(p) | L1(rho) | shock radius (error) | steps | "
          "run time (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in data:
        print(f"| {r['scheme']} | {r['n']} | {r['particles']} | {float(r['L2_p']):.3e} | "
              f"{float(r['L1_p']):.3e} | {float(r['L1_rho']):.3e} | {float(r['shock_radius']):.4f} "
              f"({pct(r['shock_radius_error'])}) | {r['steps']} | {float(r['wall_s']):.1f} |")


def cyl_3d(data):
    print("| scheme | layout | n | particles | L2(p) | L1(p) | L1(rho) | shock radius (error) | "
          "min p | steps | run time (s) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    key = lambda r: (r["scheme"], r["layout"], int(r["n"]))  # noqa: E731
    for r in sorted(data, key=key):
        print(f"| {r['scheme']} | {r['layout']} | {r['n']} | {r['particles']} | "
              f"{float(r['L2_p']):.3e} | {float(r['L1_p']):.3e} | {float(r['L1_rho']):.3e} | "
              f"{float(r['shock_radius']):.4f} ({pct(r['shock_radius_error'])}) | "
              f"{float(r['min_p']):.4f} | {r['steps']} | {float(r['wall_s']):.1f} |")


def conservation(data):
    print("| dim | scheme | momentum | total energy | volume sum m/rho | angular momentum |")
    print("|---:|---|---:|---:|---:|---:|")
    for r in data:
        print(f"| {r['dim']} | {r['scheme']} | {r['momentum']} | {r['energy']} | {r['volume']} | "
              f"{r['angular_momentum']} |")


def default_scheme(data):
    print("| case | variant | scheme | limiter | status | errors | run time (s) |")
    print("|---|---|---|---|---|---|---:|")
    for r in data:
        errors = json.loads(r["errors"]) if r["errors"] else {}
        text = ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}"
                         for k, v in errors.items())
        print(f"| {r['case']} | {r['variant']} | {r['scheme']} | {r['limiter']} | "
              f"{r['status'][:60]} | {text} | {r['wall_s']} |")


def step_costs():
    """{(dim, scheme): CPU us per particle-step} from step_cost.py's CSV."""
    dims = {"Sod 1D": 1, "cyl. Sod 2D": 2, "cyl. Sod 3D": 3}
    out = {}
    for r in rows("step_cost"):
        dim = next(d for k, d in dims.items() if r["problem"].startswith(k))
        out[dim, r["scheme"]] = float(r["us_per_particle_step"])
    return out


COMPACT = {"Sod 1D, equal spacing": (400,), "Sod 1D, equal mass": (400,), "cyl. Sod 2D": (50, 100),
           "cyl. Sod 3D, lattice": (40, 80), "cyl. Sod 3D, jittered": (40, 80)}


def cost_table(s1, s2, s3, compact=False):
    """Error, steps, wall time and the CPU time estimated from the per-step cost of
    step_cost.py (us per particle-step x particles x steps), per problem and resolution."""
    per_step = step_costs()
    print("| problem | n | scheme | particles | error | steps | run time (s) | CPU estimate (s) | "
          "CPU relative to csph |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|")
    problems = (
        ("Sod 1D, equal spacing", 1, [r for r in s1 if r["setup"] == "equal spacing"], "L1_rho", "L1(rho)"),
        ("Sod 1D, equal mass", 1, [r for r in s1 if r["setup"] == "equal mass"], "L1_rho", "L1(rho)"),
        ("cyl. Sod 2D", 2, s2, "L2_p", "L2(p)"),
        ("cyl. Sod 3D, lattice", 3, [r for r in s3 if r["layout"] == "lattice"], "L2_p", "L2(p)"),
        ("cyl. Sod 3D, jittered", 3, [r for r in s3 if r["layout"] == "jittered"], "L2_p", "L2(p)"),
    )
    order = ["csph", "csph-rk2", "tkc", "muscl", "tkc-muscl", "tkc-muscl-minmod"]
    for title, dim, data, key, label in problems:
        for n in sorted({int(r["n"]) for r in data}):
            if compact and n not in COMPACT[title]:
                continue
            sel = sorted((r for r in data if int(r["n"]) == n), key=lambda r: order.index(r["scheme"]))
            cpu = {r["scheme"]: 1e-6 * per_step.get((dim, r["scheme"]), float("nan"))
                   * int(r["particles"]) * int(r["steps"]) for r in sel}
            base = cpu.get("csph")
            for r in sel:
                rel = f"{cpu[r['scheme']] / base:.2f}" if base else ""
                print(f"| {title} | {n} | {r['scheme']} | {r['particles']} | {label} {float(r[key]):.3e} | "
                      f"{r['steps']} | {float(r['wall_s']):.2f} | {cpu[r['scheme']]:.3g} | {rel} |")


def cost_plot(s1, s2, s3, path=COST_PNG):
    """Error against the CPU estimate (step_cost.py per-step cost x particles x steps)."""
    per_step = step_costs()
    colours = {name: f"C{k}" for k, name in enumerate(
        ["csph", "csph-rk2", "tkc", "muscl", "tkc-muscl", "tkc-muscl-minmod"])}
    fig, axes = pyplot().subplots(1, 3, figsize=(15, 4.3))
    panels = (
        (axes[0], 1, [r for r in s1 if r["setup"] == "equal spacing"], "L1_rho",
         "Sod 1D (equal spacing), n = 200-800", "L1(rho)"),
        (axes[1], 2, s2, "L2_p", "cylindrical Sod 2D, n = 25-100", "L2(p)"),
        (axes[2], 3, s3, "L2_p", "cylindrical Sod 3D slab, n = 20-80", "L2(p)"),
    )
    for ax, dim, data, err, title, ylabel in panels:
        groups = {}
        for r in data:
            groups.setdefault((r["scheme"], r.get("layout", "")), []).append(r)
        for (scheme, layout), sel in groups.items():
            sel = sorted(sel, key=lambda r: int(r["n"]))
            cpu = [1e-6 * per_step[dim, scheme] * int(r["particles"]) * int(r["steps"]) for r in sel]
            label = f"{scheme}, {layout}" if layout else scheme
            ax.loglog(cpu, [float(r[err]) for r in sel], "--" if layout == "jittered" else "-",
                      marker="o", color=colours[scheme], label=label)
        finish_axes(ax, "CPU time (s): us per particle-step x particles x steps", ylabel, title,
                    legend="x-small")
    return save(fig, path)


def main():
    s1, s2, s3 = rows("sod_1d"), rows("sod_cylindrical_2d"), rows("sod_cylindrical_3d")
    for title, fn, data in (("Sod 1D", sod_1d, s1), ("Cylindrical Sod 2D", cyl_2d, s2),
                            ("Cylindrical Sod 3D", cyl_3d, s3),
                            ("Conservation", conservation, rows("conservation")),
                            ("Default-scheme candidates", default_scheme, rows("default_scheme"))):
        print(f"\n### {title}\n")
        if data:
            fn(data)
        else:
            print("(no data)")
    if s1 and s2 and s3:
        print("\n### Error against run time (compact)\n")
        cost_table(s1, s2, s3, compact=True)
        print("\n### Error against run time (all runs)\n")
        cost_table(s1, s2, s3)
        print(f"\nwrote {cost_plot(s1, s2, s3)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
