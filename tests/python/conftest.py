"""Test the installed pycsph, not the source tree.

``python -m pytest`` puts the working directory first on sys.path; run from
the repository root, ``import pycsph`` would then find the source package,
which has no compiled extension. The tests need the package installed
(``pip install ".[test]"``): the repository root is taken off the path and
the installed package is imported once here, before any test module.
"""

import importlib
import os
import sys

import pytest

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _is_root(entry):
    return os.path.abspath(entry or os.curdir) == _ROOT


sys.path[:] = [entry for entry in sys.path if not _is_root(entry)]

# Threads that sleep instead of spinning while they wait: on a shared 2-core machine a spinning
# OpenMP team makes small scenes many times slower. Must be set before libgomp loads.
os.environ.setdefault("OMP_WAIT_POLICY", "passive")

try:
    importlib.import_module("pycsph")  # cached in sys.modules for every test module
except ImportError as err:
    raise ImportError(f"pycsph is not installed ({err}); run: pip install \".[test]\"") from err


@pytest.fixture
def unsealed(tmp_path):
    """A copy of a checkpoint without its integrity block (pycsph.io.integrity): a file as
    checkpoints were written before the block, with the same attributes and fields."""
    h5py = pytest.importorskip("h5py")

    def copy(path):
        out = tmp_path / f"unsealed-{path.name}"
        with h5py.File(path, "r") as src, h5py.File(out, "w") as dst:
            for key, value in src.attrs.items():
                dst.attrs[key] = value
            src.copy("fields", dst)
        return out

    return copy
