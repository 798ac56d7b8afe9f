# Tests of the observables (src/observe; included from tests/local.mk).
check_PROGRAMS += tests/check_observe
TESTS += tests/check_observe

tests_check_observe_SOURCES = tests/check_observe.c
tests_check_observe_LDADD = src/libcouette.a $(CHECK_LIBS) $(COUETTE_LIBS)
tests_check_observe_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
