# reproduce-global: the global stability of the whole channel and its
# steady branches (issue 17): the spectrum, the growth rate against k_x,
# the least stable eigenfunction, the critical e_n against L/sigma
# (global and local) and the bifurcation diagram (global-*.pdf and .png
# when gnuplot is configured), with the checks of reproduce/global/checks.
# REPRODUCE_MODE=quick: 33 Chebyshev points, about 1-2 minutes on 2 cores;
# full: 65 points and finer grids.
REPRODUCE_FIGS += reproduce-global

reproduce-global: src/couette$(EXEEXT)
	@$(MKDIR_P) $(REPRODUCE_OUT)
	$(AM_V_GEN)$(REPRODUCE_ENV) $(SHELL) $(srcdir)/reproduce/global/checks

EXTRA_DIST += reproduce/global/checks reproduce/global/global.sh \
  reproduce/global/spectrum.gp reproduce/global/growth.gp \
  reproduce/global/eigenfunction.gp reproduce/global/critical.gp \
  reproduce/global/bifurcation.gp
