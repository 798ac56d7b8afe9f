# The quick mode of the simulation figures' checks (reproduce/fig01 ..
# fig03), run from make check.
TESTS += tests/reproduce-simulation.sh
EXTRA_DIST += tests/reproduce-simulation.sh

# couette sweep: products of values, skipping, slices, stop and go on.
TESTS += tests/sweep.sh
EXTRA_DIST += tests/sweep.sh
