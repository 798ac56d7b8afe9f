# Tests: Check unit tests (TAP through automake's tap-driver.sh) and shell
# tests (*.sh, plain exit status: 0 pass, 77 skip, other fail).
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = \
  CK_TAP_LOG_FILE_NAME=-; export CK_TAP_LOG_FILE_NAME; \
  CK_VERBOSITY=silent; export CK_VERBOSITY; \
  COUETTE='$(abs_top_builddir)/src/couette'; export COUETTE; \
  srcdir='$(srcdir)'; export srcdir; \
  top_srcdir='$(top_srcdir)'; export top_srcdir; \
  top_builddir_tests='$(abs_top_builddir)/tests'; export top_builddir_tests;

TESTS_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
EXTRA_DIST += tests/check_main.h tests/scene_testlib.h tests/kinetic_testlib.h
TESTS_LDADD = src/libcouette.a $(CHECK_LIBS) $(COUETTE_LIBS)
# A test program is tests/NAME.c (automake's default source) linked with
# the library and Check (LDADD, the default of programs that name none);
# only its compiler flags must be named per program.
LDADD = $(TESTS_LDADD)

check_PROGRAMS += tests/check_scene tests/check_h5 tests/make_sample_h5
tests_make_sample_h5_LDADD = src/libcouette.a $(COUETTE_LIBS)
TESTS += tests/check_scene tests/check_h5
tests_check_scene_CFLAGS = $(TESTS_CFLAGS)
tests_check_h5_CFLAGS = $(TESTS_CFLAGS)

# The program as a user meets it: bad scenes, help, info and export.
TESTS += tests/cli-basics.sh tests/bad-scenes.sh tests/scene-set.sh \
  tests/cli-consistency.sh tests/tutorial.sh
EXTRA_DIST += tests/cli-basics.sh tests/bad-scenes.sh tests/scene-set.sh \
  tests/cli-consistency.sh tests/tutorial.sh \
  tests/testlib.sh tests/scenes

include tests/kinetic.mk
include tests/edmd.mk
include tests/observe.mk
include tests/dem.mk
include tests/simulation.mk
include tests/ensemble.mk
include tests/diffusion.mk
include tests/stats.mk

# The engine conformance test: every row of the engine table (engine.h)
# against one contract.
check_PROGRAMS += tests/check_engines
TESTS += tests/check_engines
tests_check_engines_CFLAGS = $(TESTS_CFLAGS)

# Statistics over runs from independent seeds (src/seeds.c).
check_PROGRAMS += tests/check_seeds
TESTS += tests/check_seeds
tests_check_seeds_CFLAGS = $(TESTS_CFLAGS)

# One key of a scene set from outside its file (src/scene_override.h).
check_PROGRAMS += tests/check_scene_override
TESTS += tests/check_scene_override
tests_check_scene_override_CFLAGS = $(TESTS_CFLAGS)

# init.placement = lattice (src/init_lattice.h).
check_PROGRAMS += tests/check_lattice
TESTS += tests/check_lattice
tests_check_lattice_CFLAGS = $(TESTS_CFLAGS)

# The tarball's completeness check (reproduce/dist-files.sh) detects.
TESTS += tests/dist-files.sh
EXTRA_DIST += tests/dist-files.sh

# Files as a colleague meets them: their mode, their listing, their units
# and scales through h5py, and the manual's file layout against the
# tables the files are written from.
# Scalar results as 0-D datasets, and the format 2 files (attributes)
# still read.
check_PROGRAMS += tests/print_layout tests/attribute_scalars tests/make_format2_h5
tests_print_layout_LDADD = src/libcouette.a $(COUETTE_LIBS)
tests_attribute_scalars_LDADD = $(COUETTE_LIBS)
tests_make_format2_h5_LDADD = $(COUETTE_LIBS)
TESTS += tests/umask.sh tests/ls.sh tests/h5py.sh tests/file-layout.sh tests/format2.sh
EXTRA_DIST += tests/umask.sh tests/ls.sh tests/h5py.sh tests/file-layout.sh \
  tests/format2.sh

# Sweeps over scene keys (src/sweep.h).
check_PROGRAMS += tests/check_sweep
TESTS += tests/check_sweep
tests_check_sweep_CFLAGS = $(TESTS_CFLAGS)
# Run lists (src/run_list.h): couette sweep --runs.
check_PROGRAMS += tests/check_run_list
TESTS += tests/check_run_list
tests_check_run_list_CFLAGS = $(TESTS_CFLAGS)
