# The base state of one case (cell, gas, e_n) stripe by stripe: the
# simulation's mean per stripe with its error over the seeds (points),
# each theory row's steady state (lines).  Panels: (a) area fraction,
# (b) u_x, (c) T (and T_rot for rough disks: open points, the rough
# row's T_rot/T times its T dashed), (d) the stresses P_yy and -P_xy.
# Given by reproduce/theory-md/run: outbase, outdir, label (the case, for
# the titles), stripes (a `couette stats --profiles --table` file: the
# MD columns and, per stripe, the theory's constant stresses of every
# row), rows (the rows drawn, words, - written _: dense, enskog,
# enskog_balance, rough, rough_balance; rough third when there), and for
# each row R in rows the
# files curve_R (its /steady/y nu u T on the Chebyshev points) and
# table_R (its --table file); rough = 1 draws T_rot.
array rc[5] = ["#b22222", "#1f4e9c", "#2e8b57", "#8b008b", "#d2691e"]
nrows = words(rows)
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 9in,6.5in font "Helvetica,9"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 1350,975 font "Helvetica,9"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot layout 2,2 title label
  set xlabel "y"
  set key bottom center font ",8"
  set ylabel "area fraction"
  set title "(a) area fraction"
  plot stripes using 1:2:3 with yerrorbars pt 7 ps 0.6 lc "black" title "MD", \
       for [i = 1:nrows] value("curve_" . word(rows, i)) using 1:2 with lines lw 1.5 lc rgb rc[i] title word(rows, i) noenhanced
  set ylabel "u_x"
  set title "(b) velocity"
  set key top left
  plot stripes using 1:7:8 with yerrorbars pt 7 ps 0.6 lc "black" title "MD", \
       for [i = 1:nrows] value("curve_" . word(rows, i)) using 1:3 with lines lw 1.5 lc rgb rc[i] title word(rows, i) noenhanced
  set ylabel "temperature"
  set title (rough ? "(c) T (filled) and T_{rot} (open)" : "(c) T")
  set key top center
  if (rough) {
    plot stripes using 1:12:13 with yerrorbars pt 7 ps 0.6 lc "black" title "MD T", \
         stripes using 1:17:18 with yerrorbars pt 6 ps 0.6 lc "black" title "MD T_{rot}", \
         for [i = 1:nrows] value("curve_" . word(rows, i)) using 1:4 with lines lw 1.5 lc rgb rc[i] title word(rows, i) noenhanced, \
         value("table_rough") using 1:19 with lines dt 2 lw 1.5 lc rgb rc[3] title "rough T_{rot}"
  } else {
    plot stripes using 1:12:13 with yerrorbars pt 7 ps 0.6 lc "black" title "MD", \
         for [i = 1:nrows] value("curve_" . word(rows, i)) using 1:4 with lines lw 1.5 lc rgb rc[i] title word(rows, i) noenhanced
  }
  set ylabel "stress"
  set title "(d) P_{yy} (filled), -P_{xy} (open)"
  set logscale y
  plot stripes using 1:27:28 with yerrorbars pt 7 ps 0.6 lc "black" title "MD P_{yy}", \
       stripes using 1:(-$22):23 with yerrorbars pt 6 ps 0.6 lc "black" title "MD -P_{xy}", \
       for [i = 1:nrows] value("table_" . word(rows, i)) using 1:29 with lines lw 1.5 lc rgb rc[i] notitle, \
       for [i = 1:nrows] value("table_" . word(rows, i)) using 1:(-$24) with lines dt 2 lw 1.5 lc rgb rc[i] notitle
  unset logscale y
  unset multiplot
  unset output
}
