# Fig. 10: c_x(t) / U^2 (U = 5) in the cell Lx = Ly = 20, N = 50 for
# e_n = 0.8, 0.78, 0.77, 0.76; inset: c_x^i(t) / U^2 in the long cell
# Lx = 80, Ly = 20, N = 200, e_n = 0.76, in the wall stripes (width 4),
# t <= 50: solid at the wall of the denser stripe (the paper's cluster
# wall), dot-dashed at the other.  Given by reproduce/fig10/run: outbase, outdir, couette, f80,
# f78, f77, f76 (the runs), flong (the long cell), cw, ow (stripe indices
# of the cluster wall and the other), dt (the sample interval).
cx(f) = sprintf("< %s export %s /transport/t /transport/vacf_x", couette, f)
cs(f) = sprintf("< %s export %s /transport/vacf_x_stripe", couette, f)
U2 = 25.0
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 5in,3.6in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 800,576 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set multiplot
  set origin 0, 0
  set size 1, 1
  set xlabel "t  (r = 1, U = 5)"
  set ylabel "c_x / U^2"
  set xrange [0:400]
  set yrange [*:*]
  set key at graph 0.97, graph 0.55 right
  set title "velocity autocorrelation, L_x = L_y = 20, N = 50"
  plot cx(f80) using 1:($2/U2) with lines lw 1.5 lc rgb "#1f4e9c" title "e_n = 0.80", \
       cx(f78) using 1:($2/U2) with lines lw 1.5 lc rgb "#2e8b57" title "e_n = 0.78", \
       cx(f77) using 1:($2/U2) with lines lw 1.5 lc rgb "#d2691e" title "e_n = 0.77", \
       cx(f76) using 1:($2/U2) with lines lw 1.5 lc rgb "#b22222" title "e_n = 0.76"
  # inset
  set origin 0.42, 0.52
  set size 0.55, 0.38
  unset title
  set xlabel "t" offset 0, 0.8 font ",8"
  set ylabel "c_x^i / U^2" offset 1.5, 0 font ",8"
  set xtics font ",7"
  set ytics font ",7"
  set xrange [0:50]
  set key top right font ",7"
  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "white" fs solid 1.0 noborder
  plot cs(flong) matrix using ($1*dt):($2 == cw ? $3/U2 : NaN) with lines lw 1.5 dt 1 lc rgb "black" title sprintf("stripe %d (denser wall)", cw), \
       cs(flong) matrix using ($1*dt):($2 == ow ? $3/U2 : NaN) with lines lw 1.5 dt "-." lc rgb "black" title sprintf("stripe %d (other wall)", ow)
  unset object 1
  unset multiplot
  unset output
}
