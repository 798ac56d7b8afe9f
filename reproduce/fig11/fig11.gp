# Fig. 11: the self-diffusion coefficient D against e_n (Lx = Ly = 20,
# N = 50, walls at +-5), from the MSD (diamonds: half the slope of r_x^2
# on the second half of the lags) and from the VACF (triangles: A tau of
# c_x = A exp(-t/tau)), each the mean over independent runs with its
# standard error; the dashed line is the paper's e_c = 0.82, the dotted
# one the two-line fit's e_c (when a rise was found), the dash-dotted one
# the knee e_k of the mirror fit (plateau below, fall above; when that
# model fits).  Given by
# reproduce/fig11/run: outbase, outdir, couette, data (the table it made
# from `couette diffusion` of every run), ec, ek (-1: none found).
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo size 5in,3.6in font "Helvetica,10"
    set output outdir . "/" . outbase . ".pdf"
  } else {
    set terminal pngcairo size 800,576 font "Helvetica,10"
    set output outdir . "/" . outbase . ".png"
  }
  set xlabel "e_n"
  set ylabel "D  (natural units: r = 1, U = 5)"
  set key top right
  set title "self-diffusion along the flow, L_x = L_y = 20, N = 50"
  set autoscale
  set yrange [0:*]
  set arrow 1 from 0.82, graph 0 to 0.82, graph 1 nohead dt 2 lc rgb "gray40"
  set label 1 "paper e_c = 0.82" at 0.822, graph 0.08 left font ",8" tc rgb "gray40"
  if (ec > 0) {
    set arrow 2 from ec, graph 0 to ec, graph 1 nohead dt 3 lc rgb "#b22222"
  } else {
    unset arrow 2
  }
  if (ek > 0) {
    set arrow 3 from ek, graph 0 to ek, graph 1 nohead dt 4 lc rgb "#2e8b57"
    set label 3 sprintf("knee e_k = %.3f", ek) at ek + 0.002, graph 0.15 left font ",8" tc rgb "#2e8b57"
  } else {
    unset arrow 3
    unset label 3
  }
  plot data using 1:2:3 with yerrorbars pt 12 ps 1.2 lc rgb "#1f4e9c" title "from r_x^2 (MSD)", \
       data using 1:4:5 with yerrorbars pt 8 ps 1.2 lc rgb "#b22222" title "A {/Symbol t} (VACF)"
  unset output
}
