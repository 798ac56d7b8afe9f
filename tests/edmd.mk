# Tests of the event-driven engine (src/edmd), its initial conditions and
# `couette simulate`.
check_PROGRAMS += tests/check_collide tests/check_edmd tests/check_edmd_physics \
  tests/check_edmd_init
TESTS += tests/check_collide tests/check_edmd tests/check_edmd_physics \
  tests/check_edmd_init
EXTRA_DIST += tests/edmd_testlib.h

tests_check_collide_CFLAGS = $(TESTS_CFLAGS)
tests_check_edmd_CFLAGS = $(TESTS_CFLAGS)
tests_check_edmd_physics_CFLAGS = $(TESTS_CFLAGS)
tests_check_edmd_init_CFLAGS = $(TESTS_CFLAGS)

# `couette simulate`: the command line, collapse, and bit-for-bit resume.
TESTS += tests/simulate.sh tests/resume.sh
EXTRA_DIST += tests/simulate.sh tests/resume.sh reproduce/scenes/paper-cell.ini
# SIGTERM and SIGINT checkpoint at a safe instant; the resumed run is exact.
TESTS += tests/signals.sh
EXTRA_DIST += tests/signals.sh
