# C tests (suite 'c'), run by `meson test`. They link the static library and, where they check
# internals (variant equality), its private header.
c_tests = ['test_conservation', 'test_kernel', 'test_variants', 'test_errors', 'test_bad_input', 'test_split',
  'test_contact', 'test_pair_symmetry', 'test_particles', 'test_params', 'test_prescribed', 'test_admissible', 'test_viscosity']
foreach t : c_tests
  exe = executable(t, t + '.c', dependencies : csph_dep,
    include_directories : include_directories('../../libcsph/src'), c_args : ['-Wno-unknown-pragmas'])
  test(t, exe, suite : 'c', timeout : 300)
endforeach

# The lane loop of every pair-loop variant vectorised in the x86-64-v3 clone (gcc; skipped otherwise)
python3 = find_program('python3', 'python', required : false)
if python3.found()
  test('check_vectorised', python3, args : [files('check_vectorised.py'), meson.project_build_root(),
    meson.project_source_root()], suite : 'c', timeout : 900)
endif

# The MPI decomposition (suite 'mpi'): the same test on 2, 3 (an odd count) and 4 ranks (more ranks
# than cores need --oversubscribe). As root, Open MPI also wants OMPI_ALLOW_RUN_AS_ROOT=1 and
# OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 in the environment (docs/parallel.md).
mpiexec = find_program('mpiexec', 'mpirun', required : false)
if mpi_dep.found() and mpiexec.found()
  test_mpi = executable('test_mpi', 'test_mpi.c', dependencies : [csph_dep, mpi_dep],
    include_directories : include_directories('../../libcsph/src'), c_args : ['-Wno-unknown-pragmas'])
  foreach ranks : [2, 3, 4]
    test('test_mpi_@0@'.format(ranks), mpiexec, args : ['-n', ranks.to_string(), '--oversubscribe', test_mpi],
      suite : 'mpi', timeout : 300, is_parallel : false)
  endforeach
endif
