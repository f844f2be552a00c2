# C tests (suite 'c'), run by `meson test`. They link the static library and, where they check
# internals (variant equality), its private header.
c_tests = ['test_conservation', 'test_kernel', 'test_variants', 'test_errors', 'test_bad_input', 'test_split',
  'test_contact', 'test_pair_symmetry', 'test_particles', 'test_params', 'test_prescribed', 'test_admissible', 'test_viscosity']
foreach t : c_tests
  exe = executable(t, t + '.c', dependencies : csph_dep,
    include_directories : include_directories('../../libcsph/src'), c_args : ['-Wno-unknown-pragmas'])
  test(t, exe, suite : 'c', timeout : 300)
endforeach
