# The quick mode of the simulation figures' checks (reproduce/fig01 ..
# fig03), run from make check.
TESTS += tests/reproduce-simulation.sh
EXTRA_DIST += tests/reproduce-simulation.sh
# ... and of the symmetric start and the perturbation rates (issue 16).
TESTS += tests/reproduce-instability.sh
EXTRA_DIST += tests/reproduce-instability.sh
