# Tests of the statistics module and couette stats (included from
# tests/local.mk).
# check_verdicts: the comparisons and plateau statistics behind the
# scripts' verdicts.
check_PROGRAMS += tests/check_stats tests/check_verdicts
TESTS += tests/check_stats tests/check_verdicts
tests_check_stats_CFLAGS = $(TESTS_CFLAGS)
tests_check_verdicts_CFLAGS = $(TESTS_CFLAGS)

# couette stats on files of known statistics.
check_PROGRAMS += tests/make_stats_h5
tests_make_stats_h5_LDADD = src/libcouette.a $(COUETTE_LIBS)
TESTS += tests/stats-cli.sh
EXTRA_DIST += tests/stats-cli.sh

# reproduce/lib.sh's checks fail on empty and non-finite input.
TESTS += tests/reproduce-lib.sh
EXTRA_DIST += tests/reproduce-lib.sh

# Reference values that can tell: the hard-disk equation of state against
# Luding's, and T_rot / T_tr with sliding collisions against a Monte
# Carlo average of the collision rule.
check_PROGRAMS += tests/check_reference
TESTS += tests/check_reference
tests_check_reference_CFLAGS = $(TESTS_CFLAGS)

# The onset of a lasting departure from zero (the time a band forms).
check_PROGRAMS += tests/check_onset
TESTS += tests/check_onset
tests_check_onset_SOURCES = tests/check_onset.c
tests_check_onset_LDADD = $(TESTS_LDADD)
tests_check_onset_CFLAGS = $(TESTS_CFLAGS)

# Decay to zero against decay to a plateau (the lifetime of the band).
check_PROGRAMS += tests/check_lifetime
TESTS += tests/check_lifetime
tests_check_lifetime_SOURCES = tests/check_lifetime.c
tests_check_lifetime_LDADD = $(TESTS_LDADD)
tests_check_lifetime_CFLAGS = $(TESTS_CFLAGS)
