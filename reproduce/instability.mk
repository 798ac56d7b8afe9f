# reproduce targets of issue 16 (the instability in the simulation), for
# reproduce/local.mk to include:
#   reproduce-tc           the TC model against the soft-sphere engine
#   reproduce-symstart     the paper's symmetric start: when a band forms
#   reproduce-instability  decay rates of an odd perturbation against theory
#   reproduce-lifetime     the band at e_n <= 0.7: decay to zero or a plateau
REPRODUCE_RUNS += tc symstart instability lifetime
EXTRA_DIST += reproduce/instability.mk reproduce/tc/run reproduce/symstart/run \
  reproduce/instability/run reproduce/instability/instability.gp \
  reproduce/lifetime/run \
  doc/results-instability.md
