# Sourced by the shell tests.  COUETTE (the built program), srcdir and
# top_srcdir come from tests/local.mk's AM_TESTS_ENVIRONMENT.
set -u
: "${COUETTE:?COUETTE is not set: run through make check}"
: "${srcdir:=.}"
work=$(mktemp -d "${TMPDIR:-/tmp}/couette-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0

fail () { echo "FAIL: $*"; failures=$((failures + 1)); }
pass () { echo "ok: $*"; }
done_testing () {
  if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
  exit 0
}
# expect_in FILE PATTERN WHAT: pass WHAT when a line of FILE matches the
# grep pattern PATTERN, else record a failure that shows FILE.
expect_in () {
  if grep -q -- "$2" "$1"; then pass "$3"
  else fail "$3: no '$2' in: $(head -c 400 "$1")"; fi
}
# expect_status WANT CMD...: run CMD, keep its stdout/stderr in $work/out
# and $work/err, and compare the exit status.
expect_status () {
  want=$1; shift
  "$@" >"$work/out" 2>"$work/err"
  got=$?
  if [ "$got" -eq "$want" ]; then return 0; fi
  fail "$* exited $got, expected $want; stderr: $(head -c 400 "$work/err")"
  return 1
}
# same_run A B WHAT: the runs in A.h5 and B.h5 are identical to the last
# bit -- final state, profiles, time series (`couette export` prints
# %.17g, which round-trips doubles) and the tallies and results.
same_run () {
  _sr_data="/state/x /state/y /state/vx /state/vy /state/omega /state/image_x /state/image_y"
  _sr_prof="/profiles/area_fraction /profiles/T_x /profiles/T_x_err"
  _sr_tally='^(collisions|events|wall_collisions_lower|dissipated|power_in|asymmetry|asymmetry_err) ='
  for _sr_f in "$1" "$2"; do
    # shellcheck disable=SC2086
    { "$COUETTE" export "$_sr_f.h5" $_sr_data && "$COUETTE" export "$_sr_f.h5" $_sr_prof &&
      "$COUETTE" export "$_sr_f.h5" /timeseries/t /timeseries/mean_y; } > "$_sr_f.txt" ||
      fail "$3: export of $_sr_f.h5"
    "$COUETTE" info "$_sr_f.h5" | grep -E "$_sr_tally" > "$_sr_f.info"
  done
  if [ -s "$1.txt" ] && cmp -s "$1.txt" "$2.txt"; then
    pass "$3: final state and profiles identical bit for bit ($(wc -l < "$1.txt") rows)"
  else
    fail "$3: final state or profiles differ: $(diff "$1.txt" "$2.txt" | head -n 4)"
  fi
  if [ -s "$1.info" ] && cmp -s "$1.info" "$2.info"; then
    pass "$3: tallies and results identical: $(tr '\n' ' ' < "$1.info")"
  else
    fail "$3: tallies differ: $(paste "$1.info" "$2.info" | head -n 4)"
  fi
}

# ensemble_results FILE: what the ensemble tests compare, as text (%.17g
# round-trips doubles): every scalar result but the CPU times, and the
# datasets of each group.
ensemble_results () {
  "$COUETTE" info "$1" | grep -vE '^(cpu_s|collisions_per_s|ensemble_cpu_s|ensemble_jobs) ='
  "$COUETTE" export "$1" /transport/t /transport/msd_x /transport/msd_y /transport/vacf_x \
    /transport/vacf_y /transport/msd_x_err /transport/vacf_x_err
  "$COUETTE" export "$1" /state/x /state/y /state/vx /state/vy /state/omega
  "$COUETTE" export "$1" /profiles/y /profiles/T_x /profiles/T_x_err /profiles/area_fraction
  "$COUETTE" export "$1" /timeseries/t /timeseries/mean_y /timeseries/asymmetry
}

# cell_scene TIME: the paper's cell (N = 240, Lx = Ly = 40) measured for
# TIME after a relaxation of 10, rebasing every 7, with a time series and
# the pressure.
cell_scene () {
  printf '%s\n' "; the paper's cell" '[box]' 'Lx = 40' 'Ly = 40' '[particles]' 'N = 240' \
    '[collisions]' 'e_n = 0.8' 'e_t = -0.3' 'mu = 0.2' '[walls]' 'U = 5' '[run]' \
    'relax = 10' "time = $1" 'rebase_every = 7' '[observe]' 'timeseries = 1' 'pressure = yes'
}
