"""Shared helpers of the verification studies: case loading, CSV rows, environment line,
figures."""

import csv
import os
import pathlib
import platform
import subprocess

import pycsph as cs
from pycsph import cases

ROOT = pathlib.Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
RESULTS = ROOT / "benchmarks" / "results"


def load_case(name):
    """A case module from this checkout's cases/ directory."""
    return cases.load(name, CASES)


def add_scheme(name, **settings):
    """Register a named scheme for this process (e.g. TKC-MUSCL with minmod), so the
    cases' run(scheme=name) can use it; the cases resolve names through pycsph.cases."""
    cases.SCHEMES.setdefault(name, settings)


add_scheme("tkc-muscl-minmod", integrator="rk2", reconstruction="muscl", limiter="minmod",
           correction="tkc")
add_scheme("muscl-minmod", integrator="rk2", reconstruction="muscl", limiter="minmod")


def commit():
    """Short hash of the checkout's HEAD commit."""
    try:
        head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head


def environment():
    """One line describing the machine, the library build and the thread count."""
    info = cs.build_info()
    return (f"commit {commit()}, pycsph {cs.__version__}, {platform.machine()}, "
            f"{os.cpu_count()} cores, OpenMP {info['openmp']}, flags {info['flags']}")


class Table:
    """Rows appended to a CSV file as they are measured (a long study keeps what it did)."""

    def __init__(self, path, fields, append=False):
        self.path = pathlib.Path(path)
        self.fields = list(fields)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if not (append and self.path.exists()):
            with self.path.open("w", newline="") as f:
                csv.DictWriter(f, self.fields).writeheader()

    def add(self, row):
        with self.path.open("a", newline="") as f:
            csv.DictWriter(f, self.fields).writerow({k: row.get(k, "") for k in self.fields})

    def record(self, row):
        """Add a row and print it as ``key=value`` pairs (the study's progress)."""
        self.add(row)
        print(" ".join(f"{k}={v}" for k, v in row.items()), flush=True)

    def rows(self):
        with self.path.open(newline="") as f:
            return list(csv.DictReader(f))


def pyplot():
    """matplotlib.pyplot on the Agg backend (files, no display)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def finish_axes(ax, xlabel, ylabel, title, legend="small"):
    """Axis labels, title, grid (log axes: every decade) and legend of a study's panel."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend)


def save(fig, path):
    """Lay out, write (PNG, 110 dpi, creating the directory) and close a study's figure;
    returns the path."""
    import matplotlib.pyplot as plt
    path = pathlib.Path(path)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
