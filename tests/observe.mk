# Tests of the observables (src/observe; included from tests/local.mk).
check_PROGRAMS += tests/check_observe
TESTS += tests/check_observe

tests_check_observe_SOURCES = tests/check_observe.c
tests_check_observe_LDADD = $(TESTS_LDADD)
tests_check_observe_CFLAGS = $(TESTS_CFLAGS)
