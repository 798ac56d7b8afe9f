# The quick mode of the simulation figures' checks (reproduce/fig01 ..
# fig03), run from make check.
TESTS += tests/reproduce-simulation.sh
EXTRA_DIST += tests/reproduce-simulation.sh
# The quick mode of the theory-against-simulation checks (reproduce/theory-md).
TESTS += tests/reproduce-theory-md.sh
EXTRA_DIST += tests/reproduce-theory-md.sh

# couette sweep: products of values, skipping, slices, stop and go on.
TESTS += tests/sweep.sh
EXTRA_DIST += tests/sweep.sh
