# The soft-sphere engine's error against its cost (reproduce/speed-error/run).
# Variables: outbase, outdir, data (the bench's --data file: one block per
# e_n; columns e_n engine max_overlap steps_per_contact k_n dt
# cpu_per_time err_density err_u_x err_T).  err_X: rms over the stripes of
# the difference of the seed-averaged profiles in units of the combined
# standard error (each engine's se from its seed-to-seed scatter); the
# open symbols at the event-driven cost are the reference's two halves
# against each other (noise alone); the dashed line is the 2 se bound.
set terminal pdfcairo size 16cm,8cm font ",9"
set output outdir.'/'.outbase.'.pdf'
set multiplot layout 1,2
set logscale x
set logscale y
set xlabel 'CPU seconds per simulated time unit'
set ylabel 'rms over stripes of |diff| / combined s.e.'
set key top right font ",7"
set yrange [0.1:30]
set arrow 1 from graph 0, first 2 to graph 1, first 2 nohead dt 2 lc rgb 'gray40'
dem(col) = strcol(2) eq 'dem' ? column(col) : NaN
noise(col) = strcol(2) eq 'edmd-half' ? column(col) : NaN
do for [b = 0:1] {
  set title sprintf('e_n = %s', b == 0 ? '0.8' : '0.9')
  plot data index b using (dem(7)):(dem(8)) with points pt 7 lc 1 title 'density (soft spheres)', \
       data index b using (dem(7)):(dem(9)) with points pt 5 lc 2 title 'u_x', \
       data index b using (dem(7)):(dem(10)) with points pt 9 lc 3 title 'T', \
       data index b using (noise(7)):(noise(8)) with points pt 6 ps 2 lc 1 title 'event-driven, half vs half', \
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
       data index b using (noise(7)):(noise(8)) with points pt 6 ps 2 lc 1 title 'event-driven, half vs half', \
       data index b using (noise(7)):(noise(9)) with points pt 4 ps 2 lc 2 notitle, \
       data index b using (noise(7)):(noise(10)) with points pt 8 ps 2 lc 3 notitle
}
unset multiplot
