# tests of the dem module (the soft-sphere engine)
check_PROGRAMS += tests/check_dem
TESTS += tests/check_dem
tests_check_dem_CFLAGS = $(TESTS_CFLAGS)
