"""CPU cost of one time step per particle for each scheme option, on the verification scenes.

Wall times of the studies come from a shared, loaded machine and vary by a
factor of two between repeats; the step counts are deterministic. This
script measures the other factor of the cost: CPU seconds (process time, one
thread) per particle and step, on the initial scenes of the Sod 1D tube
(n = 800), the 2D cylindrical Sod (n = 50) and the 3D slab (n = 30, quarter
domain), each advanced by 200, 20 and 8 steps after a warm-up step, best of five. A
run's cost is then about (us per particle-step) x particles x steps.

Writes benchmarks/results/verification_step_cost.csv.
Usage: python benchmarks/verification/step_cost.py
"""

import sys
import time

import pycsph as cs
from pycsph import cases

from _common import RESULTS, Table, environment, load_case

CSV = RESULTS / "verification_step_cost.csv"
FIELDS = ("problem", "scheme", "particles", "steps", "us_per_particle_step", "relative")
SCHEMES = ("csph", "csph-rk2", "tkc", "muscl", "tkc-muscl", "tkc-muscl-minmod")


def scenes():
    sod = load_case("sod_1d")
    cyl2 = load_case("sod_cylindrical_2d")
    cyl3 = load_case("sod_cylindrical_3d")
    return (("Sod 1D (n = 800)", lambda s: sod.SOD.scene(800, s), 200),
            ("cyl. Sod 2D (n = 50)", lambda s: cyl2.scene(50, s), 20),
            ("cyl. Sod 3D slab (n = 30)", lambda s: cyl3.scene(30, s)[0], 8))


def cost(make, scheme, steps, repeat=5):
    best = float("inf")
    for _ in range(repeat):
        sim = cs.Simulation(make(cases.scheme(scheme)), threads=1, progress=False)
        sim.run(1.0, max_steps=1)  # neighbour build and first allocation
        start = time.process_time()
        sim.run(1.0, max_steps=steps)
        best = min(best, time.process_time() - start)
    return best / (steps * sim.n), sim.n


def main():
    table = Table(CSV, FIELDS)
    print(environment(), flush=True)
    for problem, make, steps in scenes():
        base = None
        for scheme in SCHEMES:
            per, n = cost(make, scheme, steps)
            base = per if base is None else base
            row = dict(problem=problem, scheme=scheme, particles=n, steps=steps,
                       us_per_particle_step=f"{1e6 * per:.3f}", relative=f"{per / base:.2f}")
            table.record(row)
    return 0


if __name__ == "__main__":
    sys.exit(main())
