# Tests of the observables (src/observe; included from tests/local.mk).
check_PROGRAMS += tests/check_observe
TESTS += tests/check_observe

tests_check_observe_CFLAGS = $(TESTS_CFLAGS)
