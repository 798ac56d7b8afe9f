# couette: one non-recursive Makefile; each part of the tree adds itself
# through a local.mk fragment (the coreutils pattern).
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/src -I$(top_builddir) \
  $(GSL_CFLAGS) $(FFTW3_CFLAGS) $(HDF5_CFLAGS) $(LAPACKE_CFLAGS) $(INIH_CFLAGS)
AM_CFLAGS = -Wall -Wextra -Wno-unused-parameter -std=gnu11
COUETTE_LIBS = $(INIH_LIBS) $(HDF5_LIBS) $(LAPACKE_LIBS) $(FFTW3_LIBS) $(GSL_LIBS)

# Variables the fragments append to.
bin_PROGRAMS =
noinst_LIBRARIES =
check_PROGRAMS =
TESTS =
EXTRA_DIST =
CLEANFILES =
DISTCLEANFILES =
MOSTLYCLEANFILES =
dist_noinst_DATA =
noinst_DATA =
man_MANS =
dist_doc_DATA =

EXTRA_DIST += README.md HACKING.md NEWS bootstrap install-deps .ci/run \
  debian/control debian/rules debian/changelog debian/copyright \
  debian/source/format
EXTRA_DIST += debian/tests/control debian/tests/installed-example \
  debian/upstream/metadata
ARFLAGS = cr

include src/local.mk
include tests/local.mk
include doc/local.mk
include reproduce/local.mk

# Benchmarks: speed against error, printed, never asserted in a test.
bench: all
	$(top_builddir)/src/couette$(EXEEXT) bench
	$(top_builddir)/src/couette$(EXEEXT) bench --kinetic
	$(top_builddir)/src/couette$(EXEEXT) bench --dem
.PHONY: bench
