# reproduce-theory-md (issue 15): the kinetic theories' base state against
# the simulation of the gas each describes, field by field, with the
# checks and claims of reproduce/theory-md/run.  REPRODUCE_MODE=quick:
# e_n = 0.99, smooth and rough disks, 3 short seeds (about 40 s on 2
# cores); full: 4 e_n, 2 channel widths, 5 seeds (minutes).
REPRODUCE_RUNS += theory-md

EXTRA_DIST += reproduce/theory-md/run reproduce/theory-md/cell.ini \
  reproduce/theory-md/profiles.gp \
  doc/results-theory-md.md
