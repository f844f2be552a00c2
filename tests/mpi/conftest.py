"""Like tests/python, the split-run tests import the installed pycsph: the checkout is kept off
``sys.path`` (see tests/python/conftest.py)."""

import os
import sys

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:] = [entry for entry in sys.path if os.path.abspath(entry or os.curdir) != _ROOT]
os.environ.setdefault("OMP_WAIT_POLICY", "passive")
