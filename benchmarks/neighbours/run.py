"""Neighbour work against the list skin: list entries per particle against the pairs inside the
support, rebuilds per step, the cost of a rebuild and of a step, for the lattice and for an
evolved disordered state.

The lists hold the pairs closer than (2 + skin) h_ab (METHOD 13) and are rebuilt when a particle
has moved far enough to bring a new pair inside the support; a wider skin means more entries
(work in every pair loop: the pair body runs for every entry, out-of-support entries add zero)
and fewer rebuilds. States: the throughput lattice (benchmarks/throughput/run.py: jittered by 0.1
of the spacing, nearly at rest), and a disordered state, the same box after --evolve steps of a
shear flow at 0.3 of the sound speed with a pressure bump, taken as the initial state of every
skin's run. The runs of all skins step in turn, one step each per round, --steps rounds (so the
load of other jobs hits all alike): the CPU time of a step that rebuilt minus the median of those
that did not is the rebuild's cost (median over rebuilds); entries and the count inside the
support are taken at the end of the run.

    python benchmarks/neighbours/run.py [--dim 3] [--side 32] [--skins 0.1,0.15,0.2,0.25,0.35] [--scheme plain]
"""
import argparse
import pathlib
import statistics
import sys
import time

import numpy as np

import pycsph as cs

HERE = pathlib.Path(__file__).resolve().parent


sys.path.insert(0, str(HERE.parent))
from common import lattice_scene, support_pairs  # noqa: E402


#: --scheme: the default (TKC-MUSCL, RK2), or plain CSPH with explicit Euler (the ceiling's scenes)
SCHEMES = {"default": {}, "plain": dict(integrator="euler", correction="none", reconstruction="none")}
SCHEME = {}  # the options of --scheme (main)


def scheme(skin):
    return cs.Scheme(skin=skin, **SCHEME)


def disordered_state(dim, side, steps):
    """State (x, v, rho, p, m) of the lattice after `steps` steps of a shear flow with a bump."""
    scene = lattice_scene(dim, side, scheme(0.25), False)
    sim = cs.Simulation(scene, threads=1, progress=False, log=None)
    x = np.array(sim.x).T
    v = np.zeros_like(x)
    v[:, 0] = 0.3 * np.sqrt(1.4) * np.sin(2 * np.pi * x[:, 1])  # 0.3 of the sound speed (p = rho = 1)
    v[:, 1] = 0.1 * np.sqrt(1.4) * np.cos(2 * np.pi * x[:, 0])
    r2 = np.sum((x - 0.5) ** 2, axis=1)
    scene = cs.Scene(dim=dim, scheme=scheme(0.25))
    scene.add_particles(cs.IdealGas(gamma=1.4), x=x, m=np.array(sim.m), rho=np.ones(len(x)),
                        p=1.0 + 0.5 * np.exp(-30 * r2), v=v)
    for k in range(dim):
        scene.set_boundary(axis=k, lo="periodic", hi="periodic", bounds=(0.0, 1.0))
    sim = cs.Simulation(scene, threads=1, progress=False, log=None)
    sim.run(1e30, max_steps=steps)
    state = {f: np.array(getattr(sim, f)) for f in ("x", "v", "rho", "p", "m")}
    state["x"], state["v"] = state["x"].T % 1.0, state["v"].T
    return state


def scene_of(dim, state, skin):
    scene = cs.Scene(dim=dim, scheme=scheme(skin))
    scene.add_particles(cs.IdealGas(gamma=1.4), **state)
    for k in range(dim):
        scene.set_boundary(axis=k, lo="periodic", hi="periodic", bounds=(0.0, 1.0))
    return scene


def measure(scenes, steps):
    """Entries, pairs inside the support, rebuilds and CPU times of each scene's run, the runs
    stepped in turn (one step each per round), so that the load of other jobs hits all alike."""
    sims = [cs.Simulation(scene, threads=1, progress=False, log=None) for scene in scenes]
    for sim in sims:
        sim.run(1e30, max_steps=1)
    plain, rebuilt = [[] for _ in sims], [[] for _ in sims]
    for _ in range(steps):
        for k, sim in enumerate(sims):
            before = sim.stats()["rebuilds"]
            t0 = time.process_time()
            sim.run(1e30, max_steps=1)
            (rebuilt if sim.stats()["rebuilds"] > before else plain)[k].append(time.process_time() - t0)
    rows = []
    for sim, p, r in zip(sims, plain, rebuilt):
        us = 1e6 / sim.n
        step = statistics.median(p) * us if p else float("nan")
        rebuild = statistics.median(r) * us - step if r and p else float("nan")
        rows.append(dict(entries=sim.stats()["pairs"] / sim.n, inside=support_pairs(np.asarray(sim.x).T, sim.h) / sim.n,
                         rebuilds_per_step=len(r) / steps, step_us=step, rebuild_us=rebuild,
                         mean_step_us=(sum(p) + sum(r)) / steps * us))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dim", type=int, default=3)
    ap.add_argument("--side", type=int, default=32)
    ap.add_argument("--skins", default="0.1,0.15,0.2,0.25,0.35")
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--evolve", type=int, default=60)
    ap.add_argument("--scheme", choices=sorted(SCHEMES), default="default",
                    help="default: TKC-MUSCL, RK2; plain: plain CSPH, explicit Euler")
    args = ap.parse_args()
    SCHEME.update(SCHEMES[args.scheme])
    skins = [float(s) for s in args.skins.split(",")]
    states = {"lattice": None, "disordered": disordered_state(args.dim, args.side, args.evolve)}
    print(f"# {args.dim}D gas, {args.side ** args.dim} particles, {args.scheme} scheme, one thread, "
          f"{args.steps} steps per skin; us of CPU per particle")
    print("| state | skin | list entries | inside support | share inside | rebuilds/step | step | rebuild | "
          "mean step |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, state in states.items():
        scenes = [lattice_scene(args.dim, args.side, scheme(skin), False) if state is None
                  else scene_of(args.dim, state, skin) for skin in skins]
        for skin, r in zip(skins, measure(scenes, args.steps)):
            print(f"| {name} | {skin:g} | {r['entries']:.1f} | {r['inside']:.1f} | {r['inside'] / r['entries']:.0%} | "
                  f"{r['rebuilds_per_step']:.3f} | {r['step_us']:.3f} | {r['rebuild_us']:.3f} | "
                  f"{r['mean_step_us']:.3f} |", flush=True)

if __name__ == "__main__":
    main()
