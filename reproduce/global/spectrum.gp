# (a) the global spectrum at the paper's cell, e_n = 0.9: Re lambda against
# Im lambda (lambda = -s: Re < 0 unstable) at k_x = 0 and 2 pi / Lx, for
# both constitutive rows.  Data: dir/spectrum-ROW-M.dat (re im parity
# convergence), from reproduce/global/checks through reproduce/lib.sh's
# plot_with (outbase, outdir, dir, points).
rows = "dense enskog"
set style line 1 pt 7 ps 0.6 lc rgb '#c00000'   # odd
set style line 2 pt 6 ps 0.7 lc rgb '#0060c0'   # even
set style line 3 pt 2 ps 0.6 lc rgb '#008000'   # mixed (k_x > 0)
set xrange [-0.01:0.45]
set yrange [-1.2:1.2]
set xlabel 'Re {/Symbol l}  (< 0 unstable)'
set ylabel 'Im {/Symbol l}'
set grid lc rgb '#dddddd'
set arrow 1 from 0, graph 0 to 0, graph 1 nohead lc rgb 'black' dt 2
set key top right font ',8' opaque
do for [t in "pdf png"] {
  if (t eq "pdf") { set terminal pdfcairo size 8in,6.5in font ',9' } \
  else { set terminal pngcairo size 1200,975 font ',9' }
  set output outdir.'/'.outbase.'.'.t
  set multiplot layout 2,2 title sprintf("Global spectrum, paper's cell (L = 38.5, mean area fraction 0.486), e_n = 0.9, %d Chebyshev points (modes converged N vs 3N/2)", points) noenhanced
  do for [r in rows] {
    do for [m=0:1] {
      f = dir.'/spectrum-'.r.'-'.m.'.dat'
      set title sprintf("%s relations, k_x = %s", r, (m == 0 ? "0" : "2{/Symbol p}/L_x (L_x = 40)"))
      if (m == 0) {
        plot f using ($3 == -1 ? $1 : 1/0):2 with points ls 1 title 'odd (d{/Symbol r} antisymmetric)', \
             f using ($3 == 1 ? $1 : 1/0):2 with points ls 2 title 'even'
      } else {
        plot f using 1:2 with points ls 3 title 'mixed parity (k_x > 0)'
      }
    }
  }
  unset multiplot
  unset output
}
