# Tests of the diffusion library (src/diffusion: correlations, fits) and
# of `couette diffusion` (included from tests/local.mk).
check_PROGRAMS += tests/check_corr tests/check_fits
TESTS += tests/check_corr tests/check_fits

tests_check_corr_CFLAGS = $(TESTS_CFLAGS)
tests_check_fits_CFLAGS = $(TESTS_CFLAGS)

# couette diffusion, on a file of known MSD and VACF.
check_PROGRAMS += tests/make_transport_h5
tests_make_transport_h5_LDADD = src/libcouette.a $(COUETTE_LIBS)
TESTS += tests/diffusion.sh
EXTRA_DIST += tests/diffusion.sh
