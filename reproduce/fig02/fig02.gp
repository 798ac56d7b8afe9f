# Fig. 2: e_n = 0.7 started with v_d < 0 (a) and v_d > 0 (b): steady-state
# snapshots; (c) the asymmetry A(t) = <y>/(Ly/2) of every run of the
# ensemble, blue for v_d < 0, red for v_d > 0.  Given by
# reproduce/fig02/run: outbase, outdir, couette, fneg, fpos (the runs
# drawn), snap, spacing, negs, poss (space-separated lists of run files).
lx = 40.0; ly = 40.0; vscale = 0.25
here = ARG0[1:strstrt(ARG0, "fig02.gp") - 1]
series(f) = sprintf("< %s export %s /timeseries/t /timeseries/asymmetry", couette, f)
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 10in,3.8in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 1500,570 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot layout 1,3
  file = fneg; title_text = "(a) e_n = 0.7, v_d < 0"; load here . "../fig01/snapshot.gp"
  file = fpos; title_text = "(b) e_n = 0.7, v_d > 0"; load here . "../fig01/snapshot.gp"
  set title "(c) A(t) = <y>/(L_y/2), every seed"
  set size noratio
  set autoscale x
  set yrange [-0.4:0.4]
  set ytics 0.1
  set xtics autofreq
  set xlabel "t"
  set ylabel "A"
  set key top left
  plot for [i = 1:words(negs)] series(word(negs, i)) using 1:2 with lines lw 0.7 lc rgb "#1f4e9c" title (i == 1 ? "v_d < 0" : ""), \
       for [i = 1:words(poss)] series(word(poss, i)) using 1:2 with lines lw 0.7 lc rgb "#b22222" title (i == 1 ? "v_d > 0" : ""), \
       0 with lines lc rgb "black" dt 2 notitle
  unset multiplot
  unset output
}
