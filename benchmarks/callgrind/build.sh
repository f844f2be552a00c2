# Sourced by the callgrind scripts: build_bench TREE DIR builds TREE's libcsph the default way
# (`pip install .` options: release, run-time dispatch) without MPI (the benchmark links
# libcsph.a alone; a run without a communicator takes the one-rank path either way,
# docs/parallel.md), MESON_ARGS added, and links bench_scene.c against it as DIR/bench.
build_bench() {
  local tree=$1 dir=$2 here
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  # shellcheck disable=SC2086
  meson setup "$dir" "$tree" -Dpython=false --buildtype=release -Dmpi=disabled ${MESON_ARGS:-} >/dev/null
  ninja -C "$dir" libcsph/libcsph.a >/dev/null
  cc -O2 -std=c99 -I"$here/../../tests/c" -I"$tree/libcsph/include" -I"$dir/libcsph" \
     "$here/bench_scene.c" "$dir/libcsph/libcsph.a" -lm -fopenmp -o "$dir/bench"
}
