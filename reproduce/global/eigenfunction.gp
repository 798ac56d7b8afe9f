# (c) the least stable mode at k_x = 0, e_n = 0.9 in the paper's cell, and
# the steady state it perturbs, for both constitutive rows.  Data:
# dir/eigenfunction-ROW.dat: y, nu, u, T (steady), |drho|, Re du_x,
# Re du_y, Re dT (each scaled to max |.| = 1).
rows = "dense enskog"
set style line 1 lw 2 lc rgb '#c00000'
set style line 2 lw 1.5 lc rgb '#0060c0' dt 2
set style line 3 lw 1.5 lc rgb '#008000' dt 4
set style line 4 lw 1.5 lc rgb '#806000'
set xlabel 'y'
set grid lc rgb '#dddddd'
set key font ',8' top left
set xzeroaxis lt -1
do for [t in "pdf png"] {
  if (t eq "pdf") { set terminal pdfcairo size 8in,6.5in font ',9' } \
  else { set terminal pngcairo size 1200,975 font ',9' }
  set output outdir.'/'.outbase.'.'.t
  set multiplot layout 2,2 title sprintf("Least stable global mode at k_x = 0, e_n = 0.9, paper's cell, %d points", points) noenhanced
  do for [r in rows] {
    f = dir.'/eigenfunction-'.r.'.dat'
    set title (r.' relations: eigenfunction (each scaled to max 1)')
    set ylabel 'perturbation / max'
    set yrange [-1.1:1.1]
    plot f using 1:5 with lines ls 1 title '|d{/Symbol r}|', \
         f using 1:6 with lines ls 2 title 'Re du_x', \
         f using 1:8 with lines ls 3 title 'Re dT'
    set title (r.' relations: steady state (jr --steady)')
    unset ylabel
    set autoscale y
    plot f using 1:2 with lines ls 1 title '{/Symbol n} (area fraction)', \
         f using 1:($3 / 5) with lines ls 2 title 'u_x / U (U = 5)', \
         f using 1:4 with lines ls 4 title 'T'
  }
  unset multiplot
  unset output
}
