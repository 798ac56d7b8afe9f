# reproduce-fig04 .. reproduce-fig09: the stability of the JR state (Figs
# 4-9 of Sasvari, Kertesz, Wolf).  Each target makes its data with
# `couette stability`, draws figNN.pdf and figNN.png when gnuplot is
# configured, and runs reproduce/figNN/checks.  All six take well under a
# second; REPRODUCE_MODE does not change them.
KINETIC_FIGS = fig04 fig05 fig06 fig07 fig08 fig09
REPRODUCE_FIGS += $(KINETIC_FIGS:%=reproduce-%)

$(KINETIC_FIGS:%=reproduce-%): reproduce-%: src/couette$(EXEEXT)
	@$(MKDIR_P) $(REPRODUCE_OUT)
	$(AM_V_GEN)$(REPRODUCE_ENV) $(SHELL) $(srcdir)/reproduce/$*/checks

EXTRA_DIST += reproduce/kinetic.sh \
  $(KINETIC_FIGS:%=reproduce/%/scene.ini) \
  $(KINETIC_FIGS:%=reproduce/%/checks) \
  reproduce/fig04/fig04.gp reproduce/fig05/fig05.gp reproduce/fig06/fig06.gp \
  reproduce/fig07/fig07.gp reproduce/fig08/fig08.gp reproduce/fig09/fig09.gp
