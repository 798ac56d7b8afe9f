# tests of the dem module (the soft-sphere engine)
check_PROGRAMS += tests/check_dem
TESTS += tests/check_dem
tests_check_dem_SOURCES = tests/check_dem.c
tests_check_dem_LDADD = src/libcouette.a $(CHECK_LIBS) $(COUETTE_LIBS)
tests_check_dem_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
