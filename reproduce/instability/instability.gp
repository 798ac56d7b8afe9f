# The decay rate of an odd perturbation of the symmetric state against
# e_n: the simulation's rates (points with jackknife error bars; one
# series per model and delta), the global theory's least stable odd
# k_x = 0 mode and the local theory at k = (0, pi/L) (lines, smooth disks).
# Given by reproduce/instability/run: outbase, outdir, couette, and data,
# a file of "model e_n delta rate rate_err global local box global_second
# size global_balance" lines (box: Lx / Ly; size: L / (20 sigma); global
# and local with the row of the model's gas, the paper's dense row for
# smooth disks, the rough row for rough ones; global_second: the Enskog
# row, smooth disks; global_balance: the Enskog row with the wall contact
# from momentum balance).
set terminal pdfcairo size 5in,3.5in font ",10"
set output sprintf("%s/%s.pdf", outdir, outbase)
set xlabel "e_n"
set ylabel "decay rate of A (1/time; < 0: growth)"
set key top left font ",8"
set zeroaxis
# asinh scale: linear within +-s of zero (the simulation's slow growth),
# logarithmic beyond (the theories' and the hot gas's fast rates)
s = 2e-5
set nonlinear y via asinh(y / s) inverse s * sinh(y)
set ytics (-1e-3, -1e-4, -1e-5, 0, 1e-5, 1e-4, 1e-3, 1e-2)
set format y "%.0e"
# the cases: the paper's cell (box 1, size 1), longer boxes, larger cells
cell(m) = strcol(1) eq m && $8 == 1 && $10 == 1
plot data using 2:(cell("smooth") ? $4 : NaN):5 with yerrorbars pt 7 title "simulation, smooth", \
     data using 2:(strcol(1) eq "smooth" && $8 > 1 ? $4 : NaN):5 with yerrorbars pt 4 title "simulation, smooth, Lx > Ly", \
     data using 2:(strcol(1) eq "smooth" && $10 > 1 ? $4 : NaN):5 with yerrorbars pt 5 title "simulation, smooth, L/sigma = 40", \
     data using 2:(cell("rough") ? $4 : NaN):5 with yerrorbars pt 6 title "simulation, rough", \
     data using 2:(cell("smooth") ? $6 : NaN) with linespoints pt 1 lw 1.5 title "global theory (dense), odd k_x = 0", \
     data using 2:(cell("smooth") ? $9 : NaN) with linespoints pt 3 lw 1.5 title "global theory (Enskog), odd k_x = 0", \
     data using 2:(cell("smooth") ? $11 : NaN) with linespoints pt 8 lw 1.5 title "global theory (Enskog, balance wall), odd k_x = 0", \
     data using 2:(strcol(1) eq "smooth" && $10 > 1 ? $6 : NaN) with points pt 1 ps 1.5 title "global (dense), L/sigma = 40", \
     data using 2:(strcol(1) eq "smooth" && $10 > 1 ? $9 : NaN) with points pt 3 ps 1.5 title "global (Enskog), L/sigma = 40", \
     data using 2:(cell("rough") ? $6 : NaN) with linespoints pt 6 dt 3 title "global theory (rough row), rough disks", \
     data using 2:(cell("smooth") ? $7 : NaN) with linespoints pt 2 dt 2 title "local theory (dense), k = (0, pi/L)", \
     data using 2:(cell("rough") ? $7 : NaN) with linespoints pt 2 dt 3 title "local theory (rough row), rough disks"
set terminal pngcairo size 800,560
set output sprintf("%s/%s.png", outdir, outbase)
replot
