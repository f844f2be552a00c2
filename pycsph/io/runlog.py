"""The run log: a plain-text file in the output directory telling what a run did.

Each call of ``Simulation.run`` appends a section: versions and build, the
particles, scheme, materials and boundaries, the outputs, progress lines at
a fixed wall-time interval, every file written, the final stats and drift,
and the error if the run failed. Lines start with the UTC time.
"""

import datetime
import json
import pathlib

__all__ = ["RunLog", "LOG_NAME"]

#: File name of the log in a run directory.
LOG_NAME = "run.log"


class RunLog:
    """Append-only log file of a simulation's runs.

    Parameters
    ----------
    path : str or Path
        The log file (parent directories are created); opened for appending,
        so a restarted run continues the log of the run it continues.
    """

    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(self.path, "a", encoding="utf-8", buffering=1)

    def write(self, text):
        """Append one or more lines, each stamped with the UTC time."""
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S")
        for line in str(text).splitlines() or [""]:
            self._file.write(f"{stamp}  {line}\n")

    def header(self, sim, t_end, max_steps, outputs, restarted_from=None):
        """The description of a run about to start."""
        from .. import __version__, _core
        config = sim.core.config()
        self.write("=" * 72)
        self.write(f"pycsph {__version__}: run to t = {t_end:.9g}"
                   + (f" or {max_steps} steps" if max_steps else "")
                   + f" from t = {sim.t:.9g}, step {sim.step}")
        if restarted_from:
            self.write(f"restarted from checkpoint {restarted_from}")
        self.write(f"build: {_core.build_info()}")
        self.write(f"particles: {sim.n} in {sim.dim}D, threads {sim.core.context.threads}")
        scheme = {k: config[k] for k in ("kernel", "integrator", "reconstruction", "limiter",
                                         "correction", "h_mode", "interfaces", "k_h", "cfl", "dt_growth",
                                         "dt_min", "skin", "artificial_stress", "conduction")}
        self.write("scheme: " + ", ".join(f"{k}={v}" for k, v in scheme.items()))
        loop = sim.core.pair_loop()
        self.write(f"pair loop: {'compiled' if loop['compiled'] else 'GENERIC (no compiled variant: slower)'}"
                   f" for terms [{loop['terms']}], clone {sim.core.context.isa}")
        for k in range(sim.dim):
            lo, hi = config["bc_lo"][k], config["bc_hi"][k]
            box = "" if lo == hi == "free" else f" on [{config['box_lo'][k]:.9g}, {config['box_hi'][k]:.9g}]"
            self.write(f"axis {k}: {lo} / {hi}{box}")
        if any(config["gravity"]):
            self.write(f"gravity: {config['gravity']}")
        for k in range(sim.core.material_count):
            self.write(f"material {k}: {json.dumps(sim.core.material(k))}")
        if sim.metadata:
            self.write(f"metadata: {json.dumps(sim.metadata, sort_keys=True)}")
        for out in outputs:
            self.write(f"output: {out!r}")

    def close(self):
        """Close the file (further writes are an error)."""
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
