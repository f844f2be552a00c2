cc = meson.get_compiler('c')
m_dep = cc.find_library('m', required : false)

omp_dep = dependency('openmp', required : get_option('openmp'))
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
gsl_dep = dependency('gsl', required : get_option('gsl'))

# Floating-point flags of the pair loops (PERFORMANCE.md): FMA contraction, no errno or traps,
# reassociation of sums over neighbours so that gcc vectorises them. Finite-math is NOT assumed:
# the run-time guards test for NaN and Inf.
hot_flags = cc.get_supported_arguments(
  '-ffp-contract=fast', '-fno-math-errno', '-fno-trapping-math',
  '-fassociative-math', '-fno-signed-zeros', '-Wno-unknown-pragmas')
if get_option('native')
  hot_flags += cc.get_supported_arguments('-march=native')
endif

# Instruction-set clones (x86-64, not with -Dnative): the pair loops and the gradient pre-pass are
# compiled once per clone, generic (the x86-64 baseline, SSE2, no FMA), v3 (x86-64-v3: AVX2, FMA)
# and v4 (x86-64-v4: AVX-512, FMA, 512-bit vectors preferred; gcc 12 runs the lane loops at 256
# bits, sized by their 32-bit list entries: docs/performance.md), and
# src/isa.c picks the widest one the CPU has at run time (CSPH_ISA or csph_ctx_set_isa override).
# The generic clone is the reference arithmetic (no contraction); v3 and v4 contract a*b+c into
# FMA, which rounds once instead of twice (docs/architecture.md, "Instruction-set clones").
dispatch = false
if not get_option('native') and host_machine.cpu_family() == 'x86_64' and not get_option('dispatch').disabled()
  dispatch = cc.has_argument('-march=x86-64-v4') and cc.links('''int main(void) {
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3") + __builtin_cpu_supports("x86-64-v4") < 0; }''',
    name : '-march=x86-64-v4 and __builtin_cpu_supports("x86-64-v4")')
endif
if get_option('dispatch').enabled() and not dispatch
  error('-Ddispatch=enabled needs x86-64, a gcc or clang that knows -march=x86-64-v4, and -Dnative=false')
endif

vs = meson.project_version().split('.')
conf = configuration_data()
conf.set('VERSION', meson.project_version())
conf.set('VERSION_MAJOR', vs[0])
conf.set('VERSION_MINOR', vs[1])
conf.set('VERSION_PATCH', vs[2])
conf.set('CSPH_HAVE_OPENMP', omp_dep.found())
conf.set('CSPH_HAVE_MPI', mpi_dep.found())
conf.set('CSPH_HAVE_GSL', gsl_dep.found())
config_h = configure_file(input : 'include/csph_config.h.in', output : 'csph_config.h', configuration : conf)

csph_inc = include_directories('include', '.')
csph_sources = files(
  'src/ctx.c', 'src/memory.c', 'src/fields.c', 'src/params.c', 'src/options.c', 'src/eos.c', 'src/sim.c', 'src/init.c',
  'src/parts.c', 'src/boundaries.c', 'src/grid.c', 'src/neighbors.c', 'src/neighbor_lists.c',
  'src/step.c', 'src/integrate.c', 'src/prescribed.c', 'src/writes.c', 'src/admissible.c', 'src/scales.c', 'src/estimate.c',
  'src/pass_strength.c', 'src/flux_dispatch.c', 'src/isa.c', 'src/terms.c')
# The parallel boundary (src/comm.h): on an MPI communicator when MPI is found, else one rank.
csph_sources += files(mpi_dep.found() ? 'src/comm_mpi.c' : 'src/comm_serial.c')
# The pair loops: -O3 for the loop vectoriser's full cost model. Their neighbour sums are
# fixed-order lane sums (src/lanes.h) that vectorise without reassociation, so reassociation is
# off here: every compiled variant then equals the generic loop bit for bit. The strength+MUSCL
# pair body has more small loops than gcc unrolls by default; without complete unrolling the lane
# loop is not vectorised ("two or more consecutive inner loops"), so the unrolling limits are
# raised (gcc only; other compilers drop the flags).
flux_sources = files('src/flux_1d.c', 'src/flux_2d.c', 'src/flux_3d.c', 'src/flux_rz.c')
# The term masks that get a compiled pair loop and gradient pre-pass, generated at build time
# from the one rule of src/terms.h (csph_terms_compiled) by a program built for the build machine.
gen_variants = executable('csph_gen_variants', 'src/gen_variants.c', native : true, install : false)
variants_h = custom_target('csph_variants.h', output : 'csph_variants.h', command : [gen_variants], capture : true)
flux_flags = cc.get_supported_arguments('-O3', '-fno-associative-math',
  '--param=max-completely-peeled-insns=2000', '--param=max-completely-peel-times=64')
# In 2D and 3D, register allocation by priority colouring: gcc's default (Chow-Briggs) spills more
# in the larger pair bodies there (2-4 % more instructions in the 2D TKC-MUSCL gas and 3D elastic
# loops, all of it stack moves), and less in the small 1D ones (benchmarks/callgrind/run.sh,
# docs/performance.md).
flux_multi_d_flags = cc.get_supported_arguments('-fira-algorithm=priority')

# The build's optimisation level and sanitizers are part of its arithmetic (a debug build does
# not contract or vectorise as a release build does): csph_build_info reports them.
csph_c_args = hot_flags + ['-DCSPH_BUILD_FLAGS="' + ' '.join(hot_flags) + '"',
  '-DCSPH_BUILD_OPT="optimization=' + get_option('optimization') + ' sanitize=' + get_option('b_sanitize') + '"']
if dispatch
  csph_c_args += ['-DCSPH_DISPATCH']
else
  only_clone = get_option('native') ? 'native' : 'generic'
  csph_c_args += ['-DCSPH_ISA_ONLY=' + only_clone]
endif
csph_deps = [m_dep, omp_dep, mpi_dep]

# One pair of static libraries per clone: 1D, and 2D + 3D + r-z (flux_multi_d_flags). The clone's
# name is the suffix of the loop tables it exports (flux_common.h, CSPH_ISA).
if dispatch
  isa_clones = {'generic' : ['-ffp-contract=off'],
                'v3' : ['-march=x86-64-v3'],
                'v4' : ['-march=x86-64-v4', '-mprefer-vector-width=512']}
else
  isa_clones = {only_clone : []}
endif
flux_libs = []
foreach isa, isa_flags : isa_clones
  isa_args = csph_c_args + flux_flags + cc.get_supported_arguments(isa_flags) + ['-DCSPH_ISA=' + isa]
  flux_lib_1d = static_library('csph_flux_1d_' + isa, flux_sources[0], config_h, variants_h,
    include_directories : csph_inc, c_args : isa_args, dependencies : csph_deps,
    gnu_symbol_visibility : 'hidden', pic : true, install : false)
  flux_libs += static_library('csph_flux_' + isa, flux_sources[1], flux_sources[2], flux_sources[3], config_h,
    variants_h, link_whole : flux_lib_1d,
    include_directories : csph_inc, c_args : isa_args + flux_multi_d_flags, dependencies : csph_deps,
    gnu_symbol_visibility : 'hidden', pic : true, install : false)
endforeach

# Static library: linked into the Python extension and the C tests.
csph_static = static_library('csph', csph_sources, config_h, variants_h, link_whole : flux_libs,
  include_directories : csph_inc, c_args : csph_c_args, dependencies : csph_deps,
  gnu_symbol_visibility : 'hidden', pic : true, install : false)
csph_dep = declare_dependency(link_with : csph_static, include_directories : csph_inc,
  dependencies : csph_deps, sources : variants_h)

# Shared library + pkg-config for embedding in other C or Fortran codes (not part of the wheel).
if not get_option('python')
  csph_shared = shared_library('csph', csph_sources, config_h, variants_h, link_whole : flux_libs,
    include_directories : csph_inc, c_args : csph_c_args, dependencies : csph_deps,
    gnu_symbol_visibility : 'hidden', version : meson.project_version(), install : true)
  install_headers('include/csph.h', config_h)
  pkg = import('pkgconfig')
  pkg.generate(csph_shared, name : 'csph', description : 'contact SPH (CSPH) library',
    version : meson.project_version())
endif
