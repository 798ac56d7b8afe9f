# Shared by fig01.gp and fig02.gp (loaded, not run): draw one snapshot.
# In: couette (the program), file (a run file), snap (the number of a
# snapshot, from 0: a row of /snapshots/x ...), lx, ly, spacing (wall-disk spacing), vscale
# (length of a velocity line per unit speed), title_text.
# Data only through `couette export`.
cmd = sprintf("< %s export --row=%d %s /snapshots/x /snapshots/y /snapshots/vx /snapshots/vy", couette, snap, file)
set title title_text
set size ratio -1
set xrange [-1:lx + 1]
set yrange [-ly/2 - 2:ly/2 + 2]
set xlabel "x / r"
set ylabel "y / r"
set xtics 10
set ytics 10
set key off
nwall = int(lx / spacing + 0.5)
set samples nwall + 1
# The wall disks (radius 1, centres on y = +-Ly/2), then the gas disks and
# their periodic images across x = 0 and x = Lx, then one line from each
# centre along its velocity (in the frame of the centre line).
plot '+' using (($0) * spacing):(-ly/2):(1) every ::0::nwall with circles lc rgb "gray60" fs solid 0.6 noborder, \
     '+' using (($0) * spacing):(ly/2):(1) every ::0::nwall with circles lc rgb "gray60" fs solid 0.6 noborder, \
     cmd using 1:2:(1) with circles lc rgb "#1f4e9c" lw 0.8, \
     cmd using ($1 < 1 ? $1 + lx : 1/0):2:(1) with circles lc rgb "#1f4e9c" lw 0.8 dt 2, \
     cmd using ($1 > lx - 1 ? $1 - lx : 1/0):2:(1) with circles lc rgb "#1f4e9c" lw 0.8 dt 2, \
     cmd using 1:2:($3 * vscale):($4 * vscale) with vectors nohead lc rgb "#b22222" lw 0.8
