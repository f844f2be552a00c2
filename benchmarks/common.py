"""What the ceiling and neighbour benchmarks share: the throughput scenes' lattice
(benchmarks/throughput/run.py) and the brute-force count of the pairs inside the support
(benchmarks/neighbours/support.py), loaded from their files (the benchmark directories are not
packages). Import with the benchmarks directory on sys.path: `from common import lattice_scene`."""
import importlib.util
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


lattice_scene = _load("throughput", HERE / "throughput" / "run.py").lattice_scene
support_pairs = _load("support", HERE / "neighbours" / "support.py").support_pairs
