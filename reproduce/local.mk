# `make reproduce-figNN` regenerates one figure of the paper from the
# package's own output and checks it; `make reproduce` does them all.
# REPRODUCE_MODE=quick (default: minutes on 2 cores, tolerances widened by
# their statistical error) or full (paper-length runs).
REPRODUCE_MODE = quick
REPRODUCE_OUT = $(abs_top_builddir)/reproduce/out
COUETTE = $(abs_top_builddir)/src/couette$(EXEEXT)
REPRODUCE_ENV = COUETTE='$(COUETTE)' GNUPLOT='$(GNUPLOT)' \
  REPRODUCE_MODE='$(REPRODUCE_MODE)' REPRODUCE_OUT='$(REPRODUCE_OUT)' \
  srcdir='$(abs_top_srcdir)'
REPRODUCE_FIGS =

include reproduce/kinetic.mk
include reproduce/simulation.mk
include reproduce/transport.mk
include reproduce/speed-error/rules.mk
include reproduce/instability.mk
# after the simulations: its bifurcation diagram draws their measured |A|
include reproduce/global.mk

reproduce: $(REPRODUCE_FIGS)
	@echo "reproduce ($(REPRODUCE_MODE)): $(REPRODUCE_FIGS): done; figures in $(REPRODUCE_OUT)"

.PHONY: reproduce $(REPRODUCE_FIGS)
clean-local: clean-reproduce
clean-reproduce:
	-rm -rf $(REPRODUCE_OUT)
EXTRA_DIST += reproduce/lib.sh
