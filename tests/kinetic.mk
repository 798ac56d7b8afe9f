# Tests of the kinetic module: the JR state, the stability matrix, and the
# quick checks of the paper's Figs 4-9.
check_PROGRAMS += tests/check_jr tests/check_stability \
  tests/check_constitutive tests/check_cheb_steady tests/check_global \
  tests/check_branch tests/check_rough tests/check_wall
TESTS += tests/check_jr tests/check_stability tests/check_constitutive \
  tests/check_cheb_steady tests/check_global tests/check_branch \
  tests/check_rough tests/check_wall tests/reproduce-kinetic.sh \
  tests/reproduce-global.sh tests/kinetic-cli.sh
tests_check_jr_CFLAGS = $(TESTS_CFLAGS)
tests_check_stability_CFLAGS = $(TESTS_CFLAGS)
tests_check_constitutive_CFLAGS = $(TESTS_CFLAGS)
tests_check_cheb_steady_CFLAGS = $(TESTS_CFLAGS)
tests_check_global_CFLAGS = $(TESTS_CFLAGS)
tests_check_branch_CFLAGS = $(TESTS_CFLAGS)
tests_check_rough_SOURCES = tests/check_rough.c
tests_check_rough_LDADD = $(TESTS_LDADD)
tests_check_rough_CFLAGS = $(TESTS_CFLAGS)
tests_check_wall_SOURCES = tests/check_wall.c
tests_check_wall_LDADD = $(TESTS_LDADD)
tests_check_wall_CFLAGS = $(TESTS_CFLAGS)
EXTRA_DIST += tests/reproduce-kinetic.sh tests/reproduce-global.sh \
  tests/kinetic-cli.sh
