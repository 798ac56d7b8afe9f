# Shared by reproduce/global/checks (`make reproduce-global`): sourced
# after reproduce/lib.sh.  The data are the global stability of the whole
# channel (`couette stability --global`), the exact steady state of the
# discretised equations (`couette jr --steady`) and its continuation
# (`couette jr --continue`), read back through `couette export` and the
# `--print` scalars, nothing else.  (Variables carry a _gl_ prefix: sh
# functions share the caller's.)

# The paper's cell (reproduce/fig04/scene.ini: Lx = Ly = 40, r = 1, the
# width of the theory L = Ly - 1.5 r = 38.5) at the paper's mean area
# fraction 0.486.
GL_CELL="--scene $srcdir/reproduce/fig04/scene.ini --area-fraction 0.486"
GL_PI=3.14159265358979323846
GL_LX=40

# Tolerances and reference values of reproduce/global/checks and
# tests/reproduce-global.sh.
# CONV: the least stable eigenvalue at 33 and 65 points agrees to 1e-8
#   relative: issue 17's convergence requirement; measured 1e-11 (dense)
#   and 2e-10 (enskog) at e_n = 0.9, so 1e-8 fails only on a real loss of
#   spectral convergence (a wrong boundary row or Jacobian gives 1e-3).
CONV=1e-8
# QTOL: the critical e_n is bisected to 1e-8 in q = log(1 - e_n)
#   (src/kinetic/global_scan.c); different brackets give values 3e-9 apart
#   in e_n (1.2e-8 in q); the reference is per grid (below).  QTOL = 1e-7:
#   ten bisection tolerances, the platform
#   margin for another compiler / LAPACK moving a sign decision by one
#   bisection step or two; any physical change (>= 1e-6 in lambda) moves
#   e_c by >= 1e-4 in q.
QTOL=1e-7
# Reference values, measured with `couette stability --global
# --scan=critical` at 33 points (quick) and 65 points (full): dense gives the same value
# on both grids; enskog's moves by 1.1e-8 in e_n (2.2e-7 in q) between
# them (near the crossing |lambda| is below the neutral filter, 1e-7 of
# the rate scale: src/kinetic/global_scan.c), so each grid has its own.
REF_DENSE=0.75653862303918662       # dense, paper's cell, k_x = 0 (odd Hopf)
REF_ENSKOG=0.95012596264985194      # enskog, k_x = 0 (odd, real), 33 points
REF_ENSKOG_65=0.95012595159082269   # the same at 65 points


# gl_get FILE NAME: the value of a `name = value` line of a --print output
# (empty when there is none).
gl_get () {
  awk -v n="$2" -F' = ' '$1 == n { print $2; exit }' "$1" 2>/dev/null || true
}

# gl_kx M [L]: M 2 pi / L (default L = Lx = 40), to 17 digits.
gl_kx () {
  awk -v m="$1" -v l="${2:-$GL_LX}" -v pi="$GL_PI" 'BEGIN { printf "%.17g\n", m * 2 * pi / l }'
}

# gl_reldiff A B: |A - B| / |B| (nan when either is not a number).
gl_reldiff () {
  if isnum "$1" && isnum "$2"; then
    awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; d = d < 0 ? -d : d; b = b < 0 ? -b : b
      printf "%.3g\n", (b > 0 ? d / b : d) }'
  else echo nan; fi
}

# gl_dq A B: |log(1 - A) - log(1 - B)|, the distance of two e_n in the
# variable the critical-e_n bisection works in (nan unless both are
# numbers in (0, 1)).
gl_dq () {
  if isnum "$1" && isnum "$2"; then
    awk -v a="$1" -v b="$2" 'BEGIN { if (a >= 1 || b >= 1) { print "nan"; exit }
      d = log(1 - a) - log(1 - b); printf "%.3g\n", (d < 0 ? -d : d) }'
  else echo nan; fi
}

# gl_spectrum OUT ARG...: `couette stability --global --print ARG... -o
# OUT.h5`; the printed lines go to OUT.txt, stderr to OUT.err; exit status
# kept (a failed run leaves no OUT.h5).
gl_spectrum () {
  _gl_o=$1; shift
  rm -f "$_gl_o.h5"
  "$COUETTE" stability --global --print "$@" -o "$_gl_o.h5" >"$_gl_o.txt" 2>"$_gl_o.err"
}

# gl_jobs LIST: run each line of LIST (a command line for sh) REPRODUCE_JOBS
# at a time; each writes its own files, failures are the caller's to read.
gl_jobs () {
  xargs -P "$REPRODUCE_JOBS" -I '{}' sh -c '{}' < "$1" || true
}

# gl_why FILE: the first line of an error file, for the log.
gl_why () {
  head -n 1 "$1" 2>/dev/null | cut -c 1-200
}
