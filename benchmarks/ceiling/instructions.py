"""Where csph's plain step loses against the pair-loop ceiling, in instructions (valgrind callgrind:
repeatable on a shared machine): per neighbour inside the support in the pair loop, and per
particle in the passes around it (csph: ghosts, EOS and state, refresh, update, time step, checks;
the ceiling: its update).

The ceiling program (--limit, as run.py) is built for x86-64-v3 (valgrind has no AVX-512) and csph
runs its v3 clone (CSPH_ISA=v3); both on the throughput lattice (jittered by 0.1 of the spacing,
h/dx = csph's k_h), explicit Euler, one thread. csph: the steps of Simulation.run (callgrind
collects inside csph_sim_advance only: 2 warm-up steps and --steps more; the lists are built
before); the ceiling: its -s steps plus its warm-up step. Per neighbour divides by the pairs
inside the support (csph: the brute-force count; the ceiling's lists hold exactly those).

    python benchmarks/ceiling/instructions.py [--limit ../shared/limit] [--side2 120] [--side3 24] [--steps 4] [--passes]

--passes adds, below each row, csph's passes per particle-step by function (those above 1 instruction
per particle; the OpenMP outlined bodies, `._omp_fn.N`, under their function).
"""
import argparse
import os
import pathlib
import re
import shutil
import site
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
LINE = re.compile(r"^\s*([\d,]+)\s+\([\s\d.]+%\)\s+(\S+)")
PAIR = re.compile(r"flux_range_|rhs_(hydro|elastic)")
K_H = {2: 1.55, 3: 1.3}


def callgrind(cmd, out, extra=(), rest_only=None):
    """(pair-loop instructions, the rest's, stdout, the rest by function) of cmd under callgrind;
    rest_only: a pattern the functions of the rest must match (the ceiling: its update, not its
    setup)."""
    env = dict(os.environ, OMP_NUM_THREADS="1", CSPH_ISA="v3")
    res = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--trace-children=yes",
                          *extra, *cmd], check=True, capture_output=True, text=True, env=env)
    listing = subprocess.run(["callgrind_annotate", "--threshold=100", str(out)], check=True, capture_output=True,
                             text=True).stdout
    pair = rest = 0.0
    by_function = {}
    for line in listing.splitlines():
        m = LINE.match(line)
        if not m or "PROGRAM" in m.group(2):
            continue
        ir = float(m.group(1).replace(",", ""))
        if PAIR.search(m.group(2)):
            pair += ir
        elif rest_only is None or rest_only in m.group(2):
            rest += ir
            name = m.group(2).split(":")[-1].split("._omp_fn")[0]
            by_function[name] = by_function.get(name, 0.0) + ir
    return pair, rest, res.stdout, by_function


def ceiling(binary, dim, side, solid, steps, work):
    """(pair, rest) instructions per particle-step and the neighbours per particle of the ceiling."""
    cmd = [str(binary), "-d", str(dim), "-n", str(side), "-v", "b" if solid else "a", "-T", "0", "-b", "1",
           "-s", str(steps), "-p", "0.1", "-hf", str(K_H[dim]), "-V", "0"]
    pair, rest, out, _ = callgrind(cmd, work / "ceiling.out", rest_only="update")
    kv = dict(item.split("=", 1) for item in next(l for l in out.splitlines() if l.startswith("RESULT")).split()[1:])
    calls = int(kv["N"]) * (steps + 1)  # -s steps and the warm-up; minsteps (5) > steps runs them all
    return pair / calls, rest / calls, float(kv["nbr"])


def csph(dim, side, solid, steps, work):
    cmd = [sys.executable, __file__, "--child", str(dim), str(side), "elastic" if solid else "gas", str(steps)]
    pair, rest, out, by_function = callgrind(cmd, work / "csph.out",
                                             ["--collect-atstart=no", "--toggle-collect=csph_sim_advance"])
    n, entries, inside = (float(v) for v in out.split()[-3:])
    calls = n * (steps + 2)
    return pair / calls, rest / calls, entries, inside, {k: v / calls for k, v in by_function.items()}


def child(dim, side, material, steps):
    """The csph run (under valgrind, where the venv's site directory must be added by hand)."""
    for d in os.environ.get("CSPH_SITE", "").split(os.pathsep):
        if d:
            site.addsitedir(d)
    import numpy as np
    import pycsph as cs
    sys.path.insert(0, str(HERE.parent))
    from common import lattice_scene, support_pairs
    scheme = cs.Scheme(integrator="euler", correction="none", reconstruction="none")
    sim = cs.Simulation(lattice_scene(dim, side, scheme, material == "elastic"), threads=1, progress=False, log=None)
    sim.run(1e30, max_steps=2)
    sim.run(1e30, max_steps=steps)
    print(sim.n, sim.stats()["pairs"] / sim.n, support_pairs(np.asarray(sim.x).T, sim.h) / sim.n)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--limit", default=os.environ.get("CSPH_LIMIT", "../shared/limit"))
    ap.add_argument("--side2", type=int, default=120)
    ap.add_argument("--side3", type=int, default=24)
    ap.add_argument("--steps", type=int, default=4)
    ap.add_argument("--passes", action="store_true", help="csph's passes by function below each row")
    ap.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        dim, side, material, steps = args.child
        return child(int(dim), int(side), material, int(steps))
    os.environ["CSPH_SITE"] = os.pathsep.join(site.getsitepackages())
    work = pathlib.Path(tempfile.mkdtemp(prefix="csph-ceiling-ir-"))
    for item in pathlib.Path(args.limit).iterdir():
        if item.is_file():
            shutil.copy(item, work / item.name)
    makefile = work / "Makefile"
    makefile.write_text(makefile.read_text().replace("-march=native", "-march=x86-64-v3"))
    subprocess.run(["make", "-C", str(work)], check=True, capture_output=True, text=True)
    binary = work / "bin" / "csph_best"
    print("| scene | list entries / inside support | pair loop, per neighbour: csph / ceiling | ratio | "
          "passes, per particle: csph / ceiling | step per neighbour: csph / ceiling | ratio |")
    print("|---|---|---|---:|---|---|---:|")
    for dim, side in ((3, args.side3), (2, args.side2)):
        for solid in (False, True):
            lp, lr, lnbr = ceiling(binary, dim, side, solid, args.steps, work)
            cp, cr, entries, inside, passes = csph(dim, side, solid, args.steps, work)
            step_c, step_l = (cp + cr) / inside, (lp + lr) / lnbr
            print(f"| {dim}D {'elastic' if solid else 'gas'} | {entries:.1f} / {inside:.1f} | "
                  f"{cp / inside:.1f} / {lp / lnbr:.1f} | {cp / inside / (lp / lnbr):.2f} | {cr:.0f} / {lr:.0f} | "
                  f"{step_c:.1f} / {step_l:.1f} | {step_c / step_l:.2f} |", flush=True)
            if args.passes:
                print("    passes: " + ", ".join(f"{name} {ir:.0f}" for name, ir in
                                             sorted(passes.items(), key=lambda item: -item[1]) if ir >= 1.0))
    print("\ninstructions (valgrind callgrind, csph's v3 clone, the ceiling built for x86-64-v3); one thread, Euler")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
