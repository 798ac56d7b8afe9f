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
# The figures whose script is reproduce/NAME/run, each the target
# reproduce-NAME (the rule below).
REPRODUCE_RUNS =

include reproduce/examples.mk
include reproduce/kinetic.mk
include reproduce/simulation.mk
include reproduce/transport.mk
include reproduce/speed-error/rules.mk
include reproduce/theory-md.mk
include reproduce/instability.mk
REPRODUCE_FIGS += $(REPRODUCE_RUNS:%=reproduce-%)
$(REPRODUCE_RUNS:%=reproduce-%): reproduce-%: all
	$(REPRODUCE_ENV) $(SHELL) $(srcdir)/reproduce/$*/run
# after the simulations: its bifurcation diagram draws their measured |A|
include reproduce/global.mk

reproduce: $(REPRODUCE_FIGS)
	@echo "reproduce ($(REPRODUCE_MODE)): $(REPRODUCE_FIGS): done; figures in $(REPRODUCE_OUT)"

.PHONY: reproduce $(REPRODUCE_FIGS)
clean-local: clean-reproduce
clean-reproduce:
	-rm -rf $(REPRODUCE_OUT)
EXTRA_DIST += reproduce/lib.sh

# The tarball holds every file the reproduction scripts read (make
# distcheck does not run them): reproduce/dist-files.sh.
EXTRA_DIST += reproduce/dist-files.sh
dist-hook: dist-reproduce-files
dist-reproduce-files:
	$(AM_V_GEN)$(SHELL) $(srcdir)/reproduce/dist-files.sh $(srcdir) "$$(cd $(distdir) && pwd)"
.PHONY: dist-reproduce-files
