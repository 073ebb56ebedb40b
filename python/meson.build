# SPDX-License-Identifier: MIT
# The splinekit Python package: a pybind11 extension (splinekit._core) over the C++ headers of
# this repository (../include by default) and the pure-Python package around it.
project('splinekit', 'cpp',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['cpp_std=c++20', 'buildtype=release', 'b_ndebug=if-release',
                     'warning_level=2'])

py = import('python').find_installation(pure : false)
pybind11_dep = dependency('pybind11')

# The library's headers: the repository's include/ (the package is built from the repository
# checkout), or another copy given with -Dsplinekit_include=DIR.
inc_dir = get_option('splinekit_include')
if inc_dir == ''
  inc_dir = meson.current_source_dir() / '..' / 'include'
endif
if not import('fs').exists(inc_dir / 'splinekit' / 'splinekit.hpp')
  error('splinekit headers not found in ' + inc_dir + ': build from the repository checkout or pass -Dsplinekit_include=DIR')
endif
splinekit_inc = declare_dependency(compile_args : ['-I' + inc_dir])

# A portable x86-64 target, as a wheel must be: the compiler's default (SSE2); the kernels
# dispatch to AVX2 or AVX-512 at run time (docs/dispatch.md). A -march with AVX2 + FMA here
# would fix the level at build time instead (no dispatch). Pass
# -Dnative=true for a -march=native build of this machine only (docs/python.md gives the gap).
cpp_args = []
if get_option('native')
  cpp_args += ['-march=native']
endif

py.extension_module('_core',
  'src/module.cpp', 'src/forms.cpp', 'src/constructors.cpp', 'src/geometry.cpp',
  'src/exact.cpp', 'src/fitting.cpp', 'src/smoothing.cpp', 'src/calculus.cpp',
  'src/exchange.cpp',
  'src/rotation.cpp', 'src/cad.cpp',
  'src/surfaces.cpp', 'src/grids.cpp',
  dependencies : [pybind11_dep, splinekit_inc],
  cpp_args : cpp_args,
  override_options : ['unity=off'],
  install : true,
  subdir : 'splinekit')

py.install_sources(
  'splinekit/__init__.py', 'splinekit/_forms.py', 'splinekit/_interp.py',
  'splinekit/_families.py', 'splinekit/_json.py', 'splinekit/_scipy.py',
  'splinekit/dask.py', 'splinekit/exact.py', 'splinekit/_smoothing.py', 'splinekit/_calculus.py',
  'splinekit/__init__.pyi', 'splinekit/py.typed',
  subdir : 'splinekit')
py.install_sources('splinekit/_fitting.py', subdir : 'splinekit')  # fitting with automatic knots
py.install_sources('splinekit/_exchange.py', subdir : 'splinekit')  # CAD exchange (docs/exchange.md)
py.install_sources('splinekit/_rotation.py', 'splinekit/_gltf.py', 'splinekit/_cad.py',
                   subdir : 'splinekit')  # rotations, glTF, CAD tools
py.install_sources('splinekit/_surfaces.py', 'splinekit/surfaces.py', 'splinekit/_grids.py',
                   subdir : 'splinekit')  # surfaces and gridded data (docs/python.md)
