# reproduce targets for the simulation figures:
# Figs. 1-3 of the paper and the simulation's bifurcation diagram
# (reproduce/asymmetry), each with its measured claims.
REPRODUCE_RUNS += fig01 fig02 fig03 asymmetry
EXTRA_DIST += reproduce/fig01/run reproduce/fig01/fig01.gp \
  reproduce/fig01/snapshot.gp reproduce/fig01/en070.ini \
  reproduce/fig01/en080.ini reproduce/fig01/en090.ini \
  reproduce/fig02/run reproduce/fig02/fig02.gp reproduce/fig02/vdneg.ini \
  reproduce/fig02/vdpos.ini \
  reproduce/fig03/run reproduce/fig03/fig03.gp reproduce/fig03/en090.ini \
  reproduce/asymmetry/run reproduce/asymmetry/asymmetry.gp \
  reproduce/asymmetry/base.ini reproduce/asymmetry/spacing4.ini \
  reproduce/asymmetry/smooth.ini reproduce/asymmetry/elastic-walls.ini \
  doc/results-symmetry.md
