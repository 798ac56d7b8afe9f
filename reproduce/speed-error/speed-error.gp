# The soft-sphere engine's error against its cost (reproduce/speed-error/run).
# Variables: outbase, outdir, data (the bench's --data file: one block per
# e_n; columns e_n engine max_overlap steps_per_contact k_n dt
# cpu_per_time err_density err_u_x err_T).
set terminal pdfcairo size 16cm,8cm font ",9"
set output outdir.'/'.outbase.'.pdf'
set multiplot layout 1,2
set logscale x
set logscale y
set xlabel 'CPU seconds per simulated time unit'
set ylabel 'rms profile error / reference standard error'
set key top right font ",7"
set yrange [0.3:30]
dem(col) = strcol(2) eq 'dem' ? column(col) : NaN
noise(col) = strcol(2) eq 'edmd-seed2' ? column(col) : NaN
do for [b = 0:1] {
  set title sprintf('e_n = %s', b == 0 ? '0.8' : '0.9')
  plot data index b using (dem(7)):(dem(8)) with points pt 7 lc 1 title 'density (soft spheres)', \
       data index b using (dem(7)):(dem(9)) with points pt 5 lc 2 title 'u_x', \
       data index b using (dem(7)):(dem(10)) with points pt 9 lc 3 title 'T', \
       data index b using (noise(7)):(noise(8)) with points pt 6 ps 2 lc 1 title 'event-driven, other seed', \
       data index b using (noise(7)):(noise(9)) with points pt 4 ps 2 lc 2 notitle, \
       data index b using (noise(7)):(noise(10)) with points pt 8 ps 2 lc 3 notitle
}
unset multiplot
set terminal pngcairo size 1200,600 font ",10"
set output outdir.'/'.outbase.'.png'
set multiplot layout 1,2
do for [b = 0:1] {
  set title sprintf('e_n = %s', b == 0 ? '0.8' : '0.9')
  plot data index b using (dem(7)):(dem(8)) with points pt 7 lc 1 title 'density (soft spheres)', \
       data index b using (dem(7)):(dem(9)) with points pt 5 lc 2 title 'u_x', \
       data index b using (dem(7)):(dem(10)) with points pt 9 lc 3 title 'T', \
       data index b using (noise(7)):(noise(8)) with points pt 6 ps 2 lc 1 title 'event-driven, other seed', \
       data index b using (noise(7)):(noise(9)) with points pt 4 ps 2 lc 2 notitle, \
       data index b using (noise(7)):(noise(10)) with points pt 8 ps 2 lc 3 notitle
}
unset multiplot
