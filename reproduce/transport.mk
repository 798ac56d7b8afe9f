# reproduce targets for the transport figures (Sec. IV): Fig. 10 (the
# velocity autocorrelation c_x and, in the inset, c_x^i at the walls) and
# Fig. 11 (D against e_n from the MSD and the VACF, and the transition).
REPRODUCE_RUNS += fig10 fig11
EXTRA_DIST += reproduce/fig10/run reproduce/fig10/fig10.gp \
  reproduce/fig10/cell.ini reproduce/fig10/long.ini \
  reproduce/fig11/run reproduce/fig11/fig11.gp reproduce/fig11/cell.ini \
  doc/results-transport.md
