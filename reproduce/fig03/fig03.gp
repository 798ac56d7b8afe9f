# Fig. 3: T_x(y) and T_y(y) at e_n = 0.9 in stripes of width 4 (a), and
# the area fraction (b), each point with its block-averaged standard
# error (blocks of one run: an ensemble mean would average the two walls
# away).  Points: t = 1000..2000 (file); dashed: t = 15000.. (late), after
# the asymmetric state has decayed.  Given by reproduce/fig03/run:
# outbase, outdir, couette, file, late (run files).
prof(f) = sprintf("< %s export %s /profiles/y /profiles/T_x /profiles/T_x_err /profiles/T_y /profiles/T_y_err /profiles/area_fraction /profiles/area_fraction_err", couette, f)
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 8in,3.6in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 1200,540 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot layout 1,2
  set xrange [-20:20]
  set xtics 5
  set xlabel "y / r"
  set key top center
  set title "(a) granular temperature, e_n = 0.9, stripes of width 4"
  set ylabel "T"
  set autoscale y
  plot prof(file) using 1:2:3 with yerrorlines pt 7 ps 0.6 lc rgb "#1f4e9c" title "T_x, t = 1000-2000", \
       prof(file) using 1:4:5 with yerrorlines pt 5 ps 0.6 lc rgb "#b22222" title "T_y, t = 1000-2000", \
       prof(late) using 1:2:3 with yerrorlines pt 6 ps 0.6 dt 2 lc rgb "#1f4e9c" title "T_x, t > 15000", \
       prof(late) using 1:4:5 with yerrorlines pt 4 ps 0.6 dt 2 lc rgb "#b22222" title "T_y, t > 15000"
  set title "(b) area fraction"
  set ylabel "{/Symbol n}"
  plot prof(file) using 1:6:7 with yerrorlines pt 7 ps 0.6 lc rgb "black" title "t = 1000-2000", \
       prof(late) using 1:6:7 with yerrorlines pt 6 ps 0.6 dt 2 lc rgb "black" title "t > 15000"
  unset multiplot
  unset output
}
