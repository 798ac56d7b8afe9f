# (b) the growth rate: Re lambda of the least stable global mode against
# k_x = m 2 pi / Lx (Lx = 40) for several e_n, paper's cell, both rows.
# Data: dir/growth-ROW-E.dat: m, k_x, Re, Im, parity (en: the list of E).
rows = "dense enskog"
set xlabel 'k_x L_x / 2{/Symbol p}'
set ylabel 'Re {/Symbol l} of the least stable mode (< 0 unstable)'
set grid lc rgb '#dddddd'
set xzeroaxis lt -1 lw 1.5
set key outside right font ',8'
do for [t in "pdf png"] {
  if (t eq "pdf") { set terminal pdfcairo size 9in,3.8in font ',9' } \
  else { set terminal pngcairo size 1350,570 font ',9' }
  set output outdir.'/'.outbase.'.'.t
  set multiplot layout 1,2 title sprintf("Growth rate of the least stable global mode, paper's cell, %d points (filled: real, open: oscillatory)", points)
  do for [r in rows] {
    set title (r.' relations')
    plot for [i=1:words(en)] dir.'/growth-'.r.'-'.word(en, i).'.dat' using 1:3 with lines lc i lw 1.5 notitle, \
         for [i=1:words(en)] dir.'/growth-'.r.'-'.word(en, i).'.dat' using 1:((abs($4) <= 1e-9) ? $3 : 1/0) with points lc i pt 7 ps 0.7 title 'e_n = '.word(en, i), \
         for [i=1:words(en)] dir.'/growth-'.r.'-'.word(en, i).'.dat' using 1:((abs($4) > 1e-9) ? $3 : 1/0) with points lc i pt 6 ps 0.9 notitle
  }
  unset multiplot
  unset output
}
