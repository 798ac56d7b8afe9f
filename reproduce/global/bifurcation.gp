# (e) the bifurcation diagram: the asymmetry A = <y>/(L/2) (nu-weighted)
# of the steady branches against e_n (jr --continue, paper's cell), both
# rows, with the measured |A| of the simulations of smooth disks, the gas
# both rows describe (reproduce/asymmetry's smooth series, A =
# <y>/(Ly/2), Ly = 40) drawn at +-|A| where those data exist.  Data:
# dir/branch-ROW.dat (one index per branch: e_n A kind),
# dir/sim-smooth-{early,late}.dat (e_n |A| err); simnote: where
# the simulation data came from, or that there are none.  nd, ne: the
# branches in branch-dense.dat and branch-enskog.dat.
set xlabel 'e_n'
set ylabel 'asymmetry A'
set grid lc rgb '#dddddd'
set xzeroaxis lt -1
set xrange [0.55:1]
set key outside right font ',8' width -4
# nd, ne: the number of branches (indices) of each file, from the checks
sim(s, w) = dir.'/sim-'.s.'-'.w.'.dat'
do for [t in "pdf png"] {
  if (t eq "pdf") { set terminal pdfcairo size 8in,4.5in font ',9' } \
  else { set terminal pngcairo size 1200,675 font ',9' }
  set output outdir.'/'.outbase.'.'.t
  set title "Steady branches of the smooth-disk theory (lines) and the simulations' |A| (points: smooth disks)\n".simnote noenhanced
  plot for [i=0:nd-1] dir.'/branch-dense.dat' index i using 1:2 with linespoints lw 1.5 pt 7 ps 0.3 lc rgb (i == 0 ? '#c00000' : '#ff8080') title (i == 0 ? 'theory, dense: symmetric branch' : (i == 1 ? 'theory, dense: other branches' : '')), \
       for [i=0:ne-1] dir.'/branch-enskog.dat' index i using 1:2 with linespoints lw 1.5 pt 7 ps 0.3 lc rgb (i == 0 ? '#0060c0' : '#60a0ff') title (i == 0 ? 'theory, enskog: symmetric branch' : (i == 1 ? 'theory, enskog: banded branch' : '')), \
       dir.'/branch-enskog.dat' using (strcol(3) eq 'bifurcation' ? $1 : 1/0):2 with points pt 4 ps 1.5 lc rgb 'black' title 'branch point', \
       dir.'/branch-dense.dat' using (strcol(3) eq 'bifurcation' ? $1 : 1/0):2 with points pt 4 ps 1.5 lc rgb 'black' notitle, \
       dir.'/branch-dense.dat' using (strcol(3) eq 'unresolved' ? $1 : 1/0):2 with points pt 2 ps 1.5 lc rgb 'black' title 'unresolved sign change (grid artefact)', \
       dir.'/branch-enskog.dat' using (strcol(3) eq 'unresolved' ? $1 : 1/0):2 with points pt 2 ps 1.5 lc rgb 'black' notitle, \
       sim('smooth', 'early') using 1:2:3 with yerrorbars pt 9 lc rgb '#806000' title 'simulation, smooth, |A| early', \
       sim('smooth', 'early') using 1:(-$2):3 with yerrorbars pt 9 lc rgb '#806000' notitle
  unset output
}
