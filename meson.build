project('gmss', 'c',
  version : '0.1.0',
  license : 'BSD-3-Clause',
  meson_version : '>=1.0.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=debugoptimized',
                     'b_ndebug=if-release'])

cc = meson.get_compiler('c')
fs = import('fs')

add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_FILE_OFFSET_BITS=64',
                      language : 'c')
# Messages and names go into fixed-size buffers through snprintf on purpose:
# truncating an over-long message is the intended behaviour, not a bug.
add_project_arguments(cc.get_supported_arguments('-Wno-format-truncation'),
                      language : 'c')

# ---- dependencies (Debian 12 packages; one clear error each) --------------
m_dep = cc.find_library('m', required : true)
dl_dep = cc.find_library('dl', required : false)
thread_dep = dependency('threads')

blas_choice = get_option('blas')
lapack_deps = []
if blas_choice == 'openblas' or blas_choice == 'auto'
  openblas = dependency('openblas', required : blas_choice == 'openblas')
  if openblas.found()
    lapack_deps = [openblas]
    # Debian's openblas.pc carries BLAS only: LAPACK comes from lapack.pc
    # (which the alternatives system points at OpenBLAS's LAPACK).
    lapack_deps += dependency('lapack', required : false)
  endif
endif
if lapack_deps.length() == 0
  lapack = dependency(blas_choice == 'netlib' ? 'lapack-netlib' : 'lapack', required : false)
  blas = dependency(blas_choice == 'netlib' ? 'blas-netlib' : 'blas', required : false)
  if not lapack.found() or not blas.found()
    error('LAPACK/BLAS not found: apt-get install libopenblas-dev liblapack-dev')
  endif
  lapack_deps = [lapack, blas]
endif

hdf5_dep = dependency('hdf5', language : 'c', required : false)
if not hdf5_dep.found()
  error('HDF5 not found: apt-get install libhdf5-dev')
endif
inih_dep = dependency('inih', required : false)
if not inih_dep.found()
  error('libinih not found: apt-get install libinih-dev')
endif
# SHA-256 of every input in the report's provenance (io/report.c): GnuTLS's
# nettle, a small Debian library (libnettle8 is on every system with GnuTLS)
nettle_dep = dependency('nettle', required : false)
if not nettle_dep.found()
  error('nettle not found: apt-get install nettle-dev')
endif
# SuiteSparse 5.12 on Debian 12 ships no pkg-config file.
cholmod_lib = cc.find_library('cholmod', required : false)
if not cholmod_lib.found() or not cc.has_header('suitesparse/cholmod.h')
  error('CHOLMOD not found: apt-get install libsuitesparse-dev')
endif
cholmod_dep = declare_dependency(dependencies : cholmod_lib,
  compile_args : ['-I/usr/include/suitesparse'])
openmp_dep = dependency('openmp', required : false)
# zlib (brought by HDF5): test_isolate provokes a crash inside it, and
# io/history.c inflates compressed .mat v5 variables to check their sizes
zlib_dep = dependency('zlib', required : false)
if not zlib_dep.found()
  error('zlib not found: apt-get install zlib1g-dev')
endif
# MATLAB .mat histories (v5 and v7.3) in io/history.c (issue 17): Debian's
# libmatio, the reference C reader of the format (its v7.3 files are HDF5,
# through the same libhdf5)
matio_dep = dependency('matio', required : false)
if not matio_dep.found()
  error('libmatio not found: apt-get install libmatio-dev')
endif

deps = [m_dep, thread_dep, dl_dep, hdf5_dep, inih_dep, nettle_dep, cholmod_dep, matio_dep, zlib_dep, openmp_dep] + lapack_deps

inc = include_directories('plugin/include', 'core', 'io', 'plugin')

# ---- sources ---------------------------------------------------------------
# Modules are listed by name; a module is one .c with one .h.
core_modules = ['error', 'modeset', 'srs', 'recover', 'pair', 'stick',
                'transient', 'sample', 'scmodal', 'bound', 'cgw', 'v0fit', 'cb', 'massive', 'trunc',
                'resample', 'sample_mp', 'iface', 'peakscreen']
io_modules = ['bytes', 'isolate', 'detect', 'outfile', 'op2', 'punch', 'h5msc', 'op4', 'csv',
              'punch_write', 'csv_write', 'sample_write', 'sample_mp_write', 'op2_write',
              'h5msc_write', 'h5run_write', 'job', 'report', 'cbread',
              'history', 'meff', 'dti', 'elemsrc']
# The job runner is run.c (the driver) and one file per stage, sharing the
# private header plugin/run_priv.h (doc/layout.md).
plugin_modules = ['gmss', 'run', 'run_summary', 'run_inputs', 'run_event',
                  'run_recover', 'run_srs', 'run_spacecraft', 'run_ltm',
                  'run_bound', 'run_verify', 'run_outputs', 'run_report',
                  'run_report_tables', 'stages']

lib_sources = []
foreach m : core_modules
  if fs.exists('core' / m + '.c')
    lib_sources += files('core' / m + '.c')
  endif
endforeach
foreach m : io_modules
  if fs.exists('io' / m + '.c')
    lib_sources += files('io' / m + '.c')
  endif
endforeach

# Everything, as a static archive: unit tests link it to reach internals.
gmss_internal = static_library('gmss_internal', lib_sources,
  include_directories : inc, dependencies : deps,
  gnu_symbol_visibility : 'hidden', pic : true)

plugin_sources = []
foreach m : plugin_modules
  if fs.exists('plugin' / m + '.c')
    plugin_sources += files('plugin' / m + '.c')
  endif
endforeach

# samples/sample.ini built into the library (gmss demo writes it out).
python3 = find_program('python3')
sample_ini_h = custom_target('sample_ini_h',
  input : ['samples/sample.ini', 'plugin/embed.py'], output : 'sample_ini.h',
  command : [python3, '@INPUT1@', '@INPUT0@', '@OUTPUT@', 'gm_sample_ini'])
# samples/sample_seed.ini: the sample with the seed's rules (issue 16)
sample_seed_ini_h = custom_target('sample_seed_ini_h',
  input : ['samples/sample_seed.ini', 'plugin/embed.py'],
  output : 'sample_seed_ini.h',
  command : [python3, '@INPUT1@', '@INPUT0@', '@OUTPUT@', 'gm_sample_seed_ini'])

version_script = meson.current_source_dir() / 'plugin' / 'gmss.map'
lib_link_args = ['-Wl,--version-script=' + version_script,
  # The numerics use OpenMP: libgomp keeps idle worker threads, and
  # unloading it under them crashes the host.  A host's dlclose() therefore
  # leaves libgmss (and with it libgomp) mapped.
  '-Wl,-z,nodelete']
# Every symbol resolved at link time, except in sanitizer builds (their
# runtime is provided by the executable that loads the library).
if get_option('b_sanitize') == 'none'
  lib_link_args += ['-Wl,--no-undefined']
endif
# The run summary is JSON built with libjansson (plugin/run_summary.c,
# issue 18), and the command reads it with libjansson (issue 19: the
# summary it prints for people): never by hand.
jansson_dep = dependency('jansson', required : false)
if not jansson_dep.found()
  error('libjansson not found: apt-get install libjansson-dev')
endif
libgmss = shared_library('gmss', plugin_sources + [sample_ini_h, sample_seed_ini_h],
  include_directories : inc, dependencies : deps + [jansson_dep],
  link_whole : gmss_internal,
  version : '1.0.0', soversion : '1',
  gnu_symbol_visibility : 'hidden',
  link_args : lib_link_args,
  link_depends : files('plugin/gmss.map'),
  install : true)
install_headers('plugin/include/gmss.h')

gmss_exe = executable('gmss', files('plugin/cli/gmss_cli.c'),
  include_directories : include_directories('plugin/include'),
  link_with : libgmss, dependencies : [m_dep, thread_dep, jansson_dep],
  install : true)

# ---- tests -----------------------------------------------------------------
shared_dir = meson.project_source_root() / '..' / 'shared'
test_env = environment()
test_env.set('GMSS_SHARED', shared_dir)
test_env.set('GMSS_SOURCE_ROOT', meson.project_source_root())
test_env.set('GMSS_BUILD_ROOT', meson.project_build_root())
test_env.set('GMSS_PLUGIN', libgmss.full_path())
test_env.set('GMSS_EXE', gmss_exe.full_path())
test_env.set('OMP_NUM_THREADS', '2')
# OpenBLAS on one thread in the tests: its idle worker threads spin
# (sched_yield) between calls, and with two tests at a time on two cores
# that spinning took half the CPU of every gmss run (sample run 0.83 s user
# with 1 thread, 1.8-2.0 s with 2, load 15).  Numerical results do not
# depend on it beyond rounding; test_cli's demo_threads_checks runs the
# demo with OPENBLAS_NUM_THREADS=1 and =2 explicitly and compares them.
# gmss's own OpenMP loops keep 2 threads; OMP_WAIT_POLICY=passive stops
# their idle spinning too.
test_env.set('OPENBLAS_NUM_THREADS', '1')
test_env.set('OMP_WAIT_POLICY', 'passive')

# Fixture writers the tests own (small OP2 / punch / HDF5 / OP4 files).
fixture_sources = []
foreach f : ['fixture_op2', 'fixture_punch', 'fixture_h5msc', 'fixture_op4']
  if fs.exists('tests' / f + '.c')
    fixture_sources += files('tests' / f + '.c')
  endif
endforeach
# compiled once for every test and bench (as sources of each executable
# they were 189 of the build's 291 compilations)
gmss_fixtures = static_library('gmss_fixtures', fixture_sources,
  include_directories : inc, dependencies : deps)

unit_tests = core_modules + io_modules + ['cli', 'run', 'abi_host', 'peer_data',
  'multipoint', 'concurrency', 'fds', 'limits', 'conservatism', 'physref']
# The longest tests start first (meson runs higher priorities first), so
# the two test slots are not left waiting on one long test at the end of a
# stage.  Order from the CI of 778c453: plain cli 137 s, outfile 41,
# concurrency 38, conservatism 27, history 24; under valgrind bound 117,
# multipoint 103, recover 79, h5msc 63, sample 62, history 61, v0fit 54.
long_tests = {'cli' : 20, 'bound' : 12, 'multipoint' : 12, 'recover' : 10,
  'outfile' : 10, 'concurrency' : 9, 'conservatism' : 9, 'h5msc' : 8,
  'history' : 8, 'sample' : 8, 'v0fit' : 7, 'cb' : 6, 'cgw' : 5, 'meff' : 5}
have_op2_test = false
foreach t : unit_tests
  src = 'tests' / 'test_' + t + '.c'
  if fs.exists(src)
    exe = executable('test_' + t, files(src),
      include_directories : inc, dependencies : deps + [dl_dep, zlib_dep],
      link_with : [gmss_fixtures, gmss_internal])
    # the end-to-end command test runs the whole chain dozens of times
    # (244 s before issue 19's checks, 301-308 s after, on the shared
    # 2-core machine at load 12-17)
    test(t, exe, env : test_env, protocol : 'tap',
      timeout : t == 'cli' ? 900 : 300, priority : long_tests.get(t, 0),
      workdir : meson.project_build_root())
    if t == 'op2'
      op2_test_exe = exe
      have_op2_test = true
    endif
  endif
endforeach

# The OP2 reader again with its portable eigenvector loop (the default is
# the AVX2 one wherever the CPU has it), and with the streaming stores of
# large reads at every size: each must read every fixture.
if have_op2_test
  foreach v : [['op2_scalar', 'GMSS_OP2_SCALAR'], ['op2_stream', 'GMSS_OP2_STREAM']]
    venv = environment()
    venv.set('GMSS_SHARED', shared_dir)
    venv.set('GMSS_SOURCE_ROOT', meson.project_source_root())
    venv.set(v[1], '1')
    test(v[0], op2_test_exe, env : venv, protocol : 'tap',
      timeout : 300, workdir : meson.project_build_root())
  endforeach
endif

# The analysis as stages (issue 18) through the public ABI only, against
# gmss_run_job on the sample (tests/test_stages.c; doc/stages.md).
if fs.exists('tests/test_stages.c')
  # gmss_fixtures for the OP4 writer of its CB files (fixture_op4)
  stages_exe = executable('test_stages', files('tests/test_stages.c'),
    include_directories : inc, dependencies : deps + [jansson_dep],
    link_with : [gmss_fixtures, libgmss])
  test('stages', stages_exe, env : test_env, protocol : 'tap',
    timeout : 300, priority : 9, workdir : meson.project_build_root())
endif

# A host built against the FIRST release's header (tests/abi_v1/gmss.h)
# drives today's plugin through dlopen() only: no link to gmss at all.
if fs.exists('tests/test_abi_v1.c')
  abi_v1_exe = executable('test_abi_v1',
    files('tests/test_abi_v1.c', 'tests/fixture_punch.c'),
    c_args : ['-D_DEFAULT_SOURCE'], dependencies : [m_dep, dl_dep])
  test('abi_v1', abi_v1_exe, env : test_env, protocol : 'tap',
    timeout : 120, workdir : meson.project_build_root())
endif

# The Python package (python/gmss, ctypes over libgmss.so.1; doc/python.md)
# for Debian's /usr/bin/python3, installed where that interpreter finds it,
# and its test under that interpreter (it skips, exit 77, without
# python3-numpy).  Plain files: nothing is compiled.
pymod = import('python')
py3_debian = pymod.find_installation('/usr/bin/python3', required : false)
if py3_debian.found()
  # The first of the interpreter's own sys.path entries under the prefix
  # (Debian: /usr -> /usr/lib/python3/dist-packages, /usr/local ->
  # /usr/local/lib/python3.11/dist-packages; meson's default for
  # /usr/local, lib/python3/dist-packages, is not on Debian's path); for
  # another prefix lib/python3/dist-packages, to be put on PYTHONPATH.
  py_site = run_command(py3_debian, '-c',
    'import sys; p = sys.argv[1].rstrip("/") + "/"; ' +
    'c = [d for d in sys.path if d.startswith(p) and d.endswith("-packages")]; ' +
    'print(c[0] if c else p + "lib/python3/dist-packages")',
    get_option('prefix'), check : true).stdout().strip()
  install_data(files('python/gmss/__init__.py',
      'python/gmss/_lib.py', 'python/gmss/errors.py',
      'python/gmss/session.py', 'python/gmss/file.py',
      'python/gmss/analysis.py', 'python/gmss/campaign.py',
      'python/gmss/stages.py'),
    install_dir : py_site / 'gmss')
  py_env = environment()
  py_env.set('GMSS_SHARED', shared_dir)
  py_env.set('GMSS_SOURCE_ROOT', meson.project_source_root())
  py_env.set('GMSS_EXE', gmss_exe.full_path())
  py_env.set('OMP_NUM_THREADS', '2')
  py_env.set('OPENBLAS_NUM_THREADS', '1') # as test_env, above
  py_env.set('OMP_WAIT_POLICY', 'passive')
  py_env.set('GMSS_LIBRARY', libgmss.full_path())
  py_env.set('PYTHONPATH', meson.project_source_root() / 'python')
  # A sanitizer build's library needs its runtime loaded first: preloaded
  # into the (uninstrumented) interpreter.  Leak checking is off for this
  # test only: it would report the interpreter's and numpy's own
  # allocations kept until exit; memory errors in gmss are still caught.
  sanitize = get_option('b_sanitize')
  if sanitize != 'none'
    preload = []
    foreach rt : [['address', 'libasan.so'], ['undefined', 'libubsan.so'],
                  ['thread', 'libtsan.so']]
      if sanitize.contains(rt[0])
        rtp = run_command(cc, '-print-file-name=' + rt[1],
                          check : false).stdout().strip()
        if rtp != rt[1] and fs.exists(rtp)
          preload += rtp
        endif
      endif
    endforeach
    py_env.set('LD_PRELOAD', ':'.join(preload))
    py_env.set('ASAN_OPTIONS', 'detect_leaks=0:abort_on_error=0')
  endif
  test('python', py3_debian, args : [files('tests/test_python.py')],
    env : py_env, timeout : 300, workdir : meson.project_build_root(),
    depends : [libgmss, gmss_exe])
  # issue 16: the interface force bounds in OP2 (OQG1) / punch ($SPCF) =
  # the HDF5 ones, by gmss's readers and pyNastran (skipped when absent)
  test('iface_results', py3_debian,
    args : [files('tests/test_iface_results.py')], env : py_env,
    timeout : 300, workdir : meson.project_build_root(), protocol : 'tap',
    depends : [libgmss, gmss_exe])
  # campaigns (doc/campaign.md): 6 sample jobs serially, on a Dask
  # LocalCluster of 2 workers (skipped without python3-distributed) and as
  # a Slurm array (a private local Slurm when it starts, else the tasks as
  # the array runs them)
  test('campaign', py3_debian, args : [files('tests/test_campaign.py')],
    env : py_env, timeout : 900, priority : 15,
    workdir : meson.project_build_root(), depends : [libgmss, gmss_exe])
endif

# The HTML report as headless Chromium renders it (tests/report_render.sh,
# TAP): suite 'render'; it skips itself when chromium is absent and under
# a valgrind wrapper (memcheck over a shell and a browser checks nothing of
# gmss).  Measured on the shared 2-core machine at load average ~30: 152 s
# wall plain, 174 s ASan (gmss demo + one tuned run, two Chromium launches
# of 30-50 s each), skipped in 4 s under the valgrind wrapper.
test('report_render', find_program('sh'),
  args : [files('tests/report_render.sh')],
  env : test_env, protocol : 'tap', timeout : 900, suite : 'render',
  priority : 8,
  workdir : meson.project_build_root(), depends : [gmss_exe])

# ---- benchmarks (not run by `meson test`) ---------------------------------
foreach b : ['bench_op2', 'bench_srs', 'bench_recover', 'bench_pair',
             'bench_transient', 'bench_bound', 'bench_modes', 'bench_history',
             'bench_cb']
  if fs.exists('bench' / b + '.c')
    executable(b, files('bench' / b + '.c'),
      include_directories : inc, dependencies : deps,
      link_with : [gmss_fixtures, gmss_internal])
  endif
endforeach

# the bulk getters through the public ABI (bench/bench_bulk.py drives it)
if fs.exists('bench/bench_bulk.c')
  executable('bench_bulk', files('bench/bench_bulk.c'),
    include_directories : inc, dependencies : deps,
    link_with : [gmss_fixtures, libgmss, gmss_internal])
endif

# gmss's reading of a result file as JSON, for tests/sweep/op2_sweep.py
# (the comparison with pyNastran over a folder of real OP2 files; not a test)
executable('op2_dump', files('tests/sweep/op2_dump.c'),
  include_directories : inc, dependencies : deps, link_with : gmss_internal)

# ---- fuzz harnesses (clang + libFuzzer): meson setup build-fuzz -Dfuzz=true
#      with CC=clang; each tests/fuzz/fuzz_<name>.c becomes fuzz_<name>.
if get_option('fuzz')
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang (CC=clang meson setup ...): apt-get install clang')
  endif
  fuzz_args = ['-fsanitize=fuzzer,address,undefined', '-fno-sanitize-recover=undefined']
  fuzz_lib = static_library('gmss_fuzz_internal', lib_sources,
    include_directories : inc, dependencies : deps,
    # FUZZING_BUILD_MODE_...: io/isolate.c hands gmss's own crashes in the
    # HDF5 checking child on to the sanitizer, so the fuzzer reports them.
    c_args : ['-fsanitize=fuzzer-no-link,address,undefined',
              '-DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION'])
  foreach h : ['op2', 'punch', 'h5msc', 'op4', 'csv', 'job', 'cbread',
                'history']
    src = 'tests' / 'fuzz' / 'fuzz_' + h + '.c'
    if fs.exists(src)
      # the structured modes of fuzz_h5msc / fuzz_op4 write their files
      # with the fixture writers (tests/fuzz/README.md)
      fx = h in ['h5msc', 'op4'] ? files('tests' / 'fixture_' + h + '.c') : []
      fx += h == 'cbread' ? files('tests' / 'fixture_op4.c') : []
      executable('fuzz_' + h, files(src) + fx,
        include_directories : [inc, include_directories('tests')],
        dependencies : deps, link_with : fuzz_lib,
        c_args : fuzz_args, link_args : fuzz_args)
    endif
  endforeach
endif
