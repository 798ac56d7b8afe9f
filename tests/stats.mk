# Tests of the statistics module and couette stats (included from
# tests/local.mk).
check_PROGRAMS += tests/check_stats
TESTS += tests/check_stats
tests_check_stats_SOURCES = tests/check_stats.c
tests_check_stats_LDADD = src/libcouette.a $(CHECK_LIBS) $(COUETTE_LIBS)
tests_check_stats_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
