# Tests of the ensemble protocol (src/ensemble.c) and the end-to-end
# transport checks (included from tests/local.mk).
check_PROGRAMS += tests/check_ensemble
TESTS += tests/check_ensemble
tests_check_ensemble_CFLAGS = $(TESTS_CFLAGS)

# End to end: an elastic fluid's MSD slope equals its VACF integral
# through couette simulate (ensemble, workers) and couette diffusion.
TESTS += tests/elastic-vacf.sh
EXTRA_DIST += tests/elastic-vacf.sh

# Job arrays: parts of an ensemble (--members) merged equal the whole run.
TESTS += tests/members.sh
EXTRA_DIST += tests/members.sh

# MPI ranks: ensembles and sweeps under mpirun (skipped without MPI).
AM_TESTS_ENVIRONMENT += MPIRUN='$(MPIRUN)'; export MPIRUN;
TESTS += tests/mpi.sh
EXTRA_DIST += tests/mpi.sh m4/ax_prog_cc_mpi.m4
