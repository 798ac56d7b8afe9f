# (d) the critical e_n against L/sigma (sigma = 2, mean area fraction
# 0.486): global (the least stable mode at k_x = 0 and 2 pi / L through
# zero) and local (the paper's --scan=critical: the upper zero along pi/4
# through 2 pi / L), both rows.  Data: dir/critical-ROW-{g0,g1,local}.dat:
# L/sigma, e_c, parity, Im (only the scans that found a crossing; the
# checks' log says why the others have none).  Plotted as 1 - e_c.
rows = "dense enskog"
set xlabel 'L / {/Symbol s}'
set ylabel '1 - e_n^{crit}'
set logscale xy
set format y '10^{%T}'
set xrange [7:110]
set grid lc rgb '#dddddd'
set key bottom left font ',8'
set style line 1 lw 1.5 pt 7 lc rgb '#c00000'
set style line 2 lw 1.5 pt 5 lc rgb '#806000' dt 2
set style line 3 lw 1.5 pt 9 lc rgb '#0060c0'
set arrow 1 from 19.25, graph 0 to 19.25, graph 1 nohead lc rgb 'gray' dt 3
do for [t in "pdf png"] {
  if (t eq "pdf") { set terminal pdfcairo size 9in,3.8in font ',9' } \
  else { set terminal pngcairo size 1350,570 font ',9' }
  set output outdir.'/'.outbase.'.'.t
  set multiplot layout 1,2 title sprintf("Critical e_n: global (%d points) and local, against L/sigma (dotted: the paper's cell, 19.25); unstable below each curve; missing points: no crossing or no steady state (see the log)", points)
  do for [r in rows] {
    set title (r.' relations')
    plot dir.'/critical-'.r.'-g0.dat' using 1:(1 - $2) with linespoints ls 1 title 'global, k_x = 0', \
         dir.'/critical-'.r.'-g1.dat' using 1:(1 - $2) with linespoints ls 2 title 'global, k_x = 2{/Symbol p}/L', \
         dir.'/critical-'.r.'-local.dat' using 1:(1 - $2) with linespoints ls 3 title 'local (paper), |k| = 2{/Symbol p}/L, {/Symbol a} = {/Symbol p}/4'
  }
  unset multiplot
  unset output
}
