#!/usr/bin/env bash
# Benchmark environment of the peer comparison: a venv with PySPH from PyPI and
# csph built from this repository.
#
#   bash benchmarks/peers/setup_env.sh            # venv in ./.bench-venv
#   CSPH_BENCH_VENV=/some/dir bash benchmarks/peers/setup_env.sh
#
# PySPH 1.0b2 is published as a source distribution only. Its build needs
# Cython, numpy, mako, compyle, cyarray, beaker and pytools at build time, and
# pip's isolated build fails to resolve them here, so they are installed first
# (pinned below, a set that builds and runs on Python 3.11) and PySPH is built
# with --no-build-isolation. PySPH's run-time code generation also needs a C++
# compiler (g++) and the Python headers.
#
# Cost, measured on the project's 2-core machine: about 4 min in all when
# nothing is cached (PySPH's build about 3.5 min of it, csph's about 20 s), a
# few seconds more when the PySPH wheel is already in pip's cache; about 290 MB
# of disk in the venv (matplotlib included).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
venv="${CSPH_BENCH_VENV:-.bench-venv}"
python="${PYTHON:-python3}"

start=$(date +%s)
if [ ! -x "$venv/bin/python" ]; then
    "$python" -m venv "$venv"
fi
venv="$(cd "$venv" && pwd)"  # absolute: the check below runs from /
# Keep the venv out of git wherever it is made (as Python 3.13's venv does itself).
[ -f "$venv/.gitignore" ] || echo '*' > "$venv/.gitignore"
pip=("$venv/bin/python" -m pip)
"${pip[@]}" install --quiet --upgrade pip

# Build and run-time dependencies of PySPH, and the plotting of the benchmark.
"${pip[@]}" install --quiet \
    "setuptools==65.5.0" "wheel==0.48.0" \
    "numpy==2.4.6" "cython==3.3.2" "mako==1.4.3" "compyle==0.9.1" "cyarray==1.2" \
    "beaker==1.14.1" "pytools==2026.1.1" "matplotlib==3.11.2"

"${pip[@]}" install --quiet --no-build-isolation "pysph==1.0b2"

# csph from this repository (its own build isolation: meson-python, meson, cython, numpy).
"${pip[@]}" install --quiet "$repo"

# (from /, so that the repository's pycsph/ source folder does not shadow the installed package)
(cd / && "$venv/bin/python" - <<'EOF'
import importlib.metadata as md
import pycsph
import pysph
print("pysph", pysph.__version__, "| compyle", md.version("compyle"), "| cython",
      md.version("cython"), "| numpy", md.version("numpy"))
print("pycsph", pycsph.__version__, pycsph.build_info())
EOF
)
end=$(date +%s)
echo "benchmark environment ready in $venv ($((end - start)) s, $(du -sh "$venv" | cut -f1))"
