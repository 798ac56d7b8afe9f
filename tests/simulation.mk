# The quick mode of the simulation figures' checks (reproduce/fig01 ..
# fig03), run from make check.
TESTS += tests/reproduce-simulation.sh
EXTRA_DIST += tests/reproduce-simulation.sh
