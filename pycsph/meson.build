# The Python package: the Cython extension pycsph._core (libcsph linked statically) and the
# pure-Python modules on top of it.
add_languages('cython', native : false)
fs = import('fs')
py = import('python').find_installation(pure : false)

numpy_inc = run_command(py, ['-c', 'import numpy; print(numpy.get_include())'],
  check : true).stdout().strip()

py.extension_module('_core', '_core.pyx',
  dependencies : [csph_dep, py.dependency()],
  include_directories : include_directories(numpy_inc),
  c_args : ['-DNPY_NO_DEPRECATED_API=NPY_1_7_API_VERSION'],
  install : true,
  subdir : 'pycsph')

py.install_sources(
  '__init__.py', 'errors.py', 'materials.py', 'material_library.py', 'scheme.py', 'lattice.py', 'clipping.py',
  'scene.py', 'blocks.py',
  'simulation.py', 'progress.py', 'busy.py', 'memory.py', 'viscosity.py', '_views.py', 'parallel.py',
  subdir : 'pycsph')

# Modules of the package that are developed separately (command line, cases); installed when present.
foreach f : ['cli.py', 'cases.py', 'shocktube.py', 'norms.py', 'plot.py']
  if fs.exists(f)
    py.install_sources(f, subdir : 'pycsph')
  endif
endforeach

# Subpackages are installed whole, so that new modules in them need no change here.
foreach sub : ['analytic', 'io']
  if fs.is_dir(sub)
    install_subdir(sub, install_dir : py.get_install_dir() / 'pycsph',
      exclude_directories : ['__pycache__'])
  endif
endforeach

# The verification cases (cases/<name>/run.py), found by `pycsph run CASE` (pycsph.cases).
if fs.is_dir('../cases')
  install_subdir('../cases', install_dir : py.get_install_dir() / 'pycsph' / '_cases',
    strip_directory : true, exclude_directories : ['__pycache__'])
endif
