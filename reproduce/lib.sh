# Shared by the reproduction scripts: sourced, not run.
# Environment from reproduce/local.mk: COUETTE, GNUPLOT, REPRODUCE_MODE,
# REPRODUCE_OUT, srcdir.
set -eu
: "${COUETTE:?}" "${REPRODUCE_OUT:?}" "${REPRODUCE_MODE:=quick}" "${srcdir:?}"
GNUPLOT=${GNUPLOT:-}

# check NAME EXPR VAR=VALUE...: one regression check.  EXPR is an awk
# expression in the variables; each check prints one line, and `finish`
# fails the script if any check failed.
repro_failures=0
check () {
  name=$1; expr=$2; shift 2
  args=
  for a in "$@"; do args="$args -v $a"; done
  # shellcheck disable=SC2086
  if awk $args "BEGIN { exit !($expr) }" </dev/null; then
    echo "check $name: ok ($expr; $*)"
  else
    echo "check $name: FAILED ($expr; $*)"
    repro_failures=$((repro_failures + 1))
  fi
}

# value FILE NAME: one scalar from `couette info`.
value () {
  "$COUETTE" info "$1" | awk -v n="$2" -F' = ' '$1 == n { print $2; found = 1 } END { exit !found }'
}

# plot SCRIPT OUTBASE: draw PDF and PNG with gnuplot when it is there.
plot () {
  if [ -z "$GNUPLOT" ]; then
    echo "gnuplot not configured: $2.pdf not drawn (data and checks still made)"
    return 0
  fi
  "$GNUPLOT" -e "outbase='$2'; outdir='$REPRODUCE_OUT'" "$1"
}

finish () {
  if [ "$repro_failures" -ne 0 ]; then
    echo "$repro_failures check(s) FAILED"
    exit 1
  fi
}

# ---- helpers for the simulation figures (fig01-03, asymmetry) ----------
# (their variables carry a _xx_ prefix: sh functions share the caller's)

# scene_set IN OUT SECTION.KEY=VALUE...: copy the scene IN to OUT with the
# given keys set (replaced where IN has them, added to their section, or
# in a new section at the end, otherwise).
scene_set () {
  _ss_in=$1; _ss_out=$2; shift 2
  printf '%s\n' "$@" | awk -v scene="$_ss_in" '
    { i = index($0, "="); k = substr($0, 1, i - 1); want[k] = substr($0, i + 1)
      order[++n] = k }
    END {
      sec = ""
      while ((getline line < scene) > 0) {
        if (match(line, /^[ \t]*\[[^]]*\]/)) {
          flush(sec); s = line; sub(/^[ \t]*\[/, "", s); sub(/\].*$/, "", s)
          sec = s; print line; continue }
        if (match(line, /^[ \t]*[A-Za-z_0-9]+[ \t]*=/)) {
          k = line; sub(/^[ \t]*/, "", k); sub(/[ \t]*=.*$/, "", k)
          if ((sec "." k) in want) { print k " = " want[sec "." k]; done[sec "." k] = 1; continue }
        }
        print line
      }
      flush(sec)
      for (j = 1; j <= n; j++) if (!(order[j] in done)) {
        split(order[j], p, "."); print "[" p[1] "]"; flush(p[1]) }
    }
    function flush(s,   j, p) {
      if (s == "") return
      for (j = 1; j <= n; j++) {
        split(order[j], p, ".")
        if (p[1] == s && !(order[j] in done)) {
          print p[2] " = " want[order[j]]; done[order[j]] = 1 }
      }
    }' > "$_ss_out"
}

# simulate_all LIST: run `couette simulate SCENE -o OUT` for every
# "SCENE OUT" line of the file LIST, REPRODUCE_JOBS (default 2) at a time.
# Each run's stderr goes to OUT.log and its exit status to OUT.rc; a run
# that ends in inelastic collapse (exit 3) is kept as data, any other
# failure stops the script.
REPRODUCE_JOBS=${REPRODUCE_JOBS:-2}
simulate_all () {
  # shellcheck disable=SC2016
  xargs -P "$REPRODUCE_JOBS" -L 1 sh -c \
    '"$0" simulate "$1" -o "$2" >"$2.log" 2>&1; echo $? >"$2.rc"' \
    "$COUETTE" < "$1"
  _sa_bad=0
  while read -r _sa_s _sa_o; do
    _sa_rc=$(cat "$_sa_o.rc" 2>/dev/null || echo 99)
    case $_sa_rc in
      0) ;;
      3) echo "note: $_sa_o: inelastic collapse (exit 3): $(tail -n 1 "$_sa_o.log")" ;;
      *) echo "simulate $_sa_s failed (exit $_sa_rc): $(tail -n 3 "$_sa_o.log")"; _sa_bad=1 ;;
    esac
  done < "$1"
  [ "$_sa_bad" -eq 0 ] || { echo "simulation failed"; exit 1; }
}

# cost FILE...: total CPU seconds and collisions of the runs (from
# `couette info`), as "cpu_s=X collisions=Y runs=Z".
cost () {
  _co_t=0; _co_n=0; _co_r=0
  for _co_f in "$@"; do
    [ -f "$_co_f" ] || continue
    _co_c=$(value "$_co_f" cpu_s 2>/dev/null || echo 0)
    _co_k=$(value "$_co_f" collisions 2>/dev/null || echo 0)
    _co_t=$(awk -v a="$_co_t" -v b="$_co_c" 'BEGIN { printf "%.2f", a + b }')
    _co_n=$(awk -v a="$_co_n" -v b="$_co_k" 'BEGIN { printf "%.0f", a + b }')
    _co_r=$((_co_r + 1))
  done
  echo "cpu_s=$_co_t collisions=$_co_n runs=$_co_r"
}

# meanerr: the mean of the numbers on stdin (one a line), its standard
# error from their scatter, and their count: "MEAN ERR N".
meanerr () {
  awk '{ s += $1; ss += $1 * $1; n++ }
       END { if (n == 0) { print "nan nan 0"; exit }
             m = s / n; v = n > 1 ? (ss - n * m * m) / (n - 1) : 0
             if (v < 0) v = 0
             printf "%.6g %.6g %d\n", m, sqrt(v / n), n }'
}

# plot_with SCRIPT OUTBASE NAME=VALUE...: like `plot`, and also hands the
# script couette='$COUETTE' and each NAME as a gnuplot variable (a number
# when VALUE is one, else a string: run files, lists), so that the script
# reads its data through `couette export`.
plot_with () {
  if [ -z "$GNUPLOT" ]; then
    echo "gnuplot not configured: $2.pdf not drawn (data and checks still made)"
    return 0
  fi
  _pw_s=$1; _pw_b=$2; shift 2
  _pw_gp="outbase='$_pw_b'; outdir='$REPRODUCE_OUT'; couette='$COUETTE'"
  for _pw_a in "$@"; do
    _pw_v=${_pw_a#*=}
    if printf '%s\n' "$_pw_v" | grep -Eq '^[-+]?[0-9]+([.][0-9]*)?([eE][-+]?[0-9]+)?$'
    then _pw_gp="$_pw_gp; ${_pw_a%%=*}=$_pw_v"        # a number stays a number
    else _pw_gp="$_pw_gp; ${_pw_a%%=*}='$_pw_v'"; fi
  done
  "$GNUPLOT" -e "$_pw_gp" "$_pw_s"
}

# asym_stats FILE TSKIP [TMAX]: statistics of a run's asymmetry time series
# A(t) on the window TSKIP <= t <= TMAX (default: to the end)
# (reproduce/asymmetry/series.awk): one line of name=value words (A, A_err,
# dn, tau_c, tau_rise, slope, switches, ...).
asym_stats () {
  "$COUETTE" export "$1" /timeseries/t /timeseries/asymmetry /timeseries/dn |
    awk -v tskip="$2" -v tmax="${3:-}" -f "$srcdir/reproduce/asymmetry/series.awk"
}

# aligned_series FILE SIGN: "t A*SIGN" lines of a run's asymmetry series.
aligned_series () {
  "$COUETTE" export "$1" /timeseries/t /timeseries/asymmetry |
    awk -v s="$2" '{ print $1, $2 * s }'
}

# vx_series FILE SIGN T0 DT COUNT: "t <v_x>*SIGN" at each of the COUNT
# snapshots of a run (the k-th at T0 + k DT): the mean x-velocity of the gas in the frame
# of the centre line, i.e. v_d(t).  (/timeseries has no mean v_x column.)
vx_series () {
  _vx_n=$5
  _vx_d=
  _vx_k=0
  while [ "$_vx_k" -lt "$_vx_n" ]; do
    _vx_d="$_vx_d $(printf '/snapshots/%06d/vx' "$_vx_k")"; _vx_k=$((_vx_k + 1))
  done
  # a run stopped by inelastic collapse has fewer snapshots: drop the
  # missing ones from the end until the export works
  # shellcheck disable=SC2086
  while [ -n "$_vx_d" ] && ! "$COUETTE" export "$1" $_vx_d >/dev/null 2>&1; do
    _vx_d=${_vx_d% *}
  done
  [ -n "$_vx_d" ] || return 0
  # shellcheck disable=SC2086
  "$COUETTE" export "$1" $_vx_d |
    awk -v s="$2" -v t0="$3" -v dt="$4" '
      { for (k = 1; k <= NF; k++) m[k] += $k; n++ }
      END { for (k = 1; k <= NF; k++) print t0 + (k - 1) * dt, s * m[k] / n }'
}

# decay_fit TSKIP BIN < "RUN t X" lines: the ensemble decay of X (A or
# v_d aligned with sign(v_d)) (reproduce/asymmetry/decay.awk).
decay_fit () {
  awk -v tskip="$1" -v bin="$2" -f "$srcdir/reproduce/asymmetry/decay.awk"
}

# ensemble_stats: statistics over the runs whose "SIGN name=value..."
# lines (SIGN = sign(v_d), then asym_stats' words) come on stdin
# (reproduce/asymmetry/ensemble.awk).
ensemble_stats () {
  awk -f "$srcdir/reproduce/asymmetry/ensemble.awk"
}

# kv NAME WORDS...: the value of NAME in name=value words.
kv () {
  _kv_k=$1; shift
  _kv_s=" $* "
  case $_kv_s in
    *" $_kv_k="*) _kv_s=${_kv_s#*" $_kv_k="}; printf '%s\n' "${_kv_s%% *}" ;;
  esac
}

# claim NAME VERDICT TEXT: one line saying what the data say about one of
# the paper's claims (supported, contradicted, undecided).  Not a check:
# a claim the data contradict is a result, not a failure.
claim () {
  echo "claim $1: $2 ($3)"
}

# isnum X: true when X is a finite number (mawk compares nan as true).
isnum () {
  case $1 in
    ''|*nan*|*inf*|*[!-+.0-9eE]*) return 1 ;;
  esac
  return 0
}

# zverdict Z: "supported" when Z > 2 (a difference of two standard errors
# in the claimed direction), "contradicted" when Z < -2, else (or when Z
# is not a number) "undecided".
zverdict () {
  if ! isnum "$1"; then echo undecided
  elif awk -v z="$1" 'BEGIN { exit !(z > 2) }'; then echo supported
  elif awk -v z="$1" 'BEGIN { exit !(z < -2) }'; then echo contradicted
  else echo undecided; fi
}

# agree NAME X EX REF EREF: a regression check that a measured X +- EX
# agrees with a reference REF +- EREF (the full-mode measurement recorded
# in the run script) within 3 combined standard errors: a false alarm
# then has probability 0.3 % for Gaussian errors.
agree () {
  check "$1" 'd <= 3 * sqrt(ex * ex + er * er)' \
    d="$(awk -v x="$2" -v r="$4" 'BEGIN { d = x - r; print d < 0 ? -d : d }')" \
    ex="$3" er="$5"
}

# binom_ok NAME K N P: a regression check that K of N runs is not too few
# for a success probability P (a full-mode lower bound): the binomial
# probability of K or fewer is at least 1 %.
binom_ok () {
  check "$1" 'cdf >= 0.01' cdf="$(awk -v k="$2" -v n="$3" -v p="$4" 'BEGIN {
    c = 0; lb = 0
    for (j = 0; j <= k; j++) {
      lb = 0; for (i = 1; i <= n; i++) lb += log(i)
      for (i = 1; i <= j; i++) lb -= log(i)
      for (i = 1; i <= n - j; i++) lb -= log(i)
      c += exp(lb + j * log(p) + (n - j) * log(1 - p)) }
    printf "%.4g", c }')" k="$2" n="$3" p="$4"
}
