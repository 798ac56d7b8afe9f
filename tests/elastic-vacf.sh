#!/bin/sh
# End to end through `couette simulate` (the ensemble protocol, forked
# workers) and `couette diffusion`: for an elastic fluid of smooth hard
# disks (periodic 30 x 30 box, area fraction 0.3, e_n = 1) the MSD and
# the VACF of the same trajectories must give one D (Green-Kubo, per
# direction: (1/2) d r_x^2/dt at t = integral of c_x up to t):
#   D_slope, half the slope of r_x^2 on [5, 10] (`couette diffusion`),
#   against the trapezoid integral of c_x (`couette export`) up to the
#   window's middle, 7.5,
# within 3 standard errors: D_slope_err (fit) combined with the integral's
# error bound sum(err_l dt) (vacf_x_err between the 16 members, taken as
# fully correlated across lags, an upper bound).  The trapezoid rule on
# samples 0.1 apart with tau ~ 0.8 is good to (dt/tau)^2/12 ~ 0.1 %.  The
# 2D long-time tail makes D(t) grow slowly with t; between t = 7.5 and
# the ends of the window it changes by ~2 %, inside the tolerance (and
# the window average is close to its middle for a slow drift).
# Also: the same scene with --jobs=1 and --jobs=2 gives the same VACF to
# round-off (the parallel ensemble is the sequential one).
. "${srcdir:-.}/tests/testlib.sh"

cat > "$work/elastic.ini" <<'INI'
[box]
Lx = 30
Ly = 30
periodic = xy
[particles]
area_fraction = 0.3
[collisions]
model = smooth
e_n = 1
[init]
temperature = 1
seed = 11
[run]
relax = 20
time = 100
[observe]
profiles = no
sample_every = 0.1
msd = yes
vacf = yes
corr_time = 10
ensemble = 16
ensemble_relax = 5
ensemble_profile_time = 10
INI

expect_status 0 "$COUETTE" simulate -q --jobs=2 "$work/elastic.ini" -o "$work/run2.h5" \
  && pass "simulate an elastic ensemble with 2 workers"
expect_status 0 "$COUETTE" simulate -q --jobs=1 "$work/elastic.ini" -o "$work/run1.h5" \
  && pass "simulate it sequentially"
ls "$work"/run2.h5.ensemble.* >/dev/null 2>&1 && fail "worker files left behind"

for d in x y; do
  expect_status 0 "$COUETTE" diffusion --print --direction=$d --fit-from=5 --fit-to=10 \
    "$work/run2.h5" || continue
  D=$(sed -n 's/^D_slope = //p' "$work/out"); De=$(sed -n 's/^D_slope_err = //p' "$work/out")
  "$COUETTE" export "$work/run2.h5" /transport/t /transport/vacf_$d /transport/vacf_${d}_err \
    > "$work/vacf" || { fail "export vacf_$d"; continue; }
  set -- $(awk '{ t[NR] = $1; c[NR] = $2; e[NR] = $3 }
    END { for (i = 2; i <= NR && t[i] <= 7.5 + 1e-9; i++) {
            I += (c[i] + c[i - 1]) / 2 * (t[i] - t[i - 1])
            E += (e[i] + e[i - 1]) / 2 * (t[i] - t[i - 1]) }
          print I, E }' "$work/vacf")
  I=$1; Ie=$2
  if awk -v a="$D" -v ae="$De" -v b="$I" -v be="$Ie" \
       'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a > 0 && b > 0 && d <= 3 * sqrt(ae * ae + be * be)) }'
  then pass "$d: MSD slope D = $D +- $De equals the VACF integral $I +- $Ie"
  else fail "$d: MSD slope D = $D +- $De, VACF integral $I +- $Ie"; fi
done

# the two runs' VACF: same members, sums merged in another order
"$COUETTE" export "$work/run1.h5" /transport/vacf_x > "$work/v1"
"$COUETTE" export "$work/run2.h5" /transport/vacf_x > "$work/v2"
if paste "$work/v1" "$work/v2" | awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > 1e-12 * ($1 < 0 ? -$1 : $1) + 1e-15) bad++ } END { exit bad > 0 }'
then pass "--jobs=1 and --jobs=2 give the same VACF to round-off"
else fail "--jobs=1 and --jobs=2 differ: $(paste "$work/v1" "$work/v2" | head -n 3)"; fi
done_testing
