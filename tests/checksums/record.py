"""Record the reference states of tests/checksums/runs.py (reference.npz) and their digests
(reference.json). Re-record only in a commit of its own that says which numbers changed and why;
tests/python/test_checksums.py holds every later build to these bits.

Usage: python tests/checksums/record.py [RUN ...]   (default: every run)
"""

import hashlib
import json
import pathlib
import sys

import numpy as np

import pycsph
from pycsph import _core

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import runs  # noqa: E402

HERE = pathlib.Path(__file__).parent


def digest(array):
    return hashlib.sha256(np.ascontiguousarray(array, dtype="<f8").tobytes()).hexdigest()


def main(names):
    npz_path, json_path = HERE / "reference.npz", HERE / "reference.json"
    arrays = dict(np.load(npz_path)) if npz_path.exists() else {}
    meta = json.loads(json_path.read_text()) if json_path.exists() else {"runs": {}}
    for name in names:
        result = runs.run(name)
        meta["runs"][name] = {}
        for when, fields in result.items():
            for field, data in fields.items():
                key = f"{name}/{when}/{field}"
                arrays[key] = data
                meta["runs"][name][f"{when}/{field}"] = digest(data)
        print(f"recorded {name}", flush=True)
    meta["build"] = _core.build_info()
    meta["clone"] = runs.CLONE
    meta["pycsph"] = pycsph.__version__
    np.savez_compressed(npz_path, **arrays)
    json_path.write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:] or list(runs.RUNS))
