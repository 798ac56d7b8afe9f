# Fig. 7: e_n = 0.999, y = 0, mean area fraction 0.486, k along alpha = pi/4
# Data: columns of fig07.dat (couette export of /stability): scan variable,
# Re of eigenvalues 1..4 (ascending real part), Im 1..4.  Called by
# reproduce/lib.sh's plot with outbase and outdir set.
datafile = outdir.'/'.outbase.'.dat'
set xlabel "k L / {/Symbol p}"
set ylabel 'Re {/Symbol w}_i  (eigenvalues of A; < 0 unstable)'
set xrange [0:4]
set xzeroaxis lt -1
set key outside right
set title "Fig. 7: e_n = 0.999, y = 0, mean area fraction 0.486, k along alpha = pi/4" noenhanced
set arrow from 2, graph 0 to 2, graph 1 nohead dt 3 lc rgb 'gray'; set label '2{/Symbol p}/L' at 2.05, graph 0.93
set style line 1 lw 2 lc rgb '#c00000'
set style line 2 lw 1.5 lc rgb '#0060c0'
set style line 3 lw 1.5 lc rgb '#008000' dt 2
set style line 4 lw 1.5 lc rgb '#806000' dt 4
do for [t in "pdf png"] {
  if (t eq "pdf") { set terminal pdfcairo size 6in,3.6in font ',10' } \
  else { set terminal pngcairo size 900,540 font ',10' }
  set output outdir.'/'.outbase.'.'.t
  plot for [i=1:4] datafile using 1:(column(1+i)) with lines ls i \
       title sprintf('Re {/Symbol w}_%d', i)
  unset output
}
