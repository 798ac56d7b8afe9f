# The decay rate of an odd perturbation of the symmetric state against
# e_n: the simulation's rates (points with jackknife error bars; one
# series per model and delta), the global theory's least stable odd
# k_x = 0 mode and the local theory at k = (0, pi/L) (lines: for smooth
# disks the dense row, for rough disks the rough row).
# Given by reproduce/instability/run: outbase, outdir, couette, and data,
# a file of "model e_n delta rate rate_err global local box" lines (box:
# Lx / Ly).
set terminal pdfcairo size 5in,3.5in font ",10"
set output sprintf("%s/%s.pdf", outdir, outbase)
set xlabel "e_n"
set ylabel "decay rate of A (1/time; < 0: growth)"
set key top left
set zeroaxis
plot data using 2:(strcol(1) eq "smooth" && $8 == 1 ? $4 : NaN):5 with yerrorbars pt 7 title "simulation, smooth", \
     data using 2:(strcol(1) eq "smooth" && $8 > 1 ? $4 : NaN):5 with yerrorbars pt 4 title "simulation, smooth, Lx > Ly", \
     data using 2:(strcol(1) eq "rough" ? $4 : NaN):5 with yerrorbars pt 6 title "simulation, rough", \
     data using 2:(strcol(1) eq "smooth" ? $6 : NaN) with linespoints pt 1 lw 1.5 title "global theory, odd k_x = 0, smooth (dense row)", \
     data using 2:(strcol(1) eq "smooth" ? $7 : NaN) with linespoints pt 2 dt 2 title "local theory, k = (0, pi/L), smooth (dense row)", \
     data using 2:(strcol(1) eq "rough" ? $6 : NaN) with linespoints pt 1 lw 1.5 lc rgb "#2e8b57" title "global theory, odd k_x = 0, rough (rough row)", \
     data using 2:(strcol(1) eq "rough" ? $7 : NaN) with linespoints pt 2 dt 2 lc rgb "#2e8b57" title "local theory, k = (0, pi/L), rough (rough row)"
set terminal pngcairo size 800,560
set output sprintf("%s/%s.png", outdir, outbase)
replot
