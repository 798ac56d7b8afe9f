# reproduce targets of issue 16 (the instability in the simulation), for
# reproduce/local.mk to include:
#   reproduce-tc           the TC model against the soft-sphere engine
#   reproduce-symstart     the paper's symmetric start: when a band forms
#   reproduce-instability  decay rates of an odd perturbation against theory
REPRODUCE_RUNS += tc symstart instability
EXTRA_DIST += reproduce/instability.mk reproduce/tc/run reproduce/symstart/run \
  reproduce/instability/run reproduce/instability/instability.gp \
  doc/results-instability.md
