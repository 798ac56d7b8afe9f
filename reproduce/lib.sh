# Shared by the reproduction scripts: sourced, not run.
# Environment from reproduce/local.mk: COUETTE, GNUPLOT, REPRODUCE_MODE,
# REPRODUCE_OUT, srcdir.
set -eu
: "${COUETTE:?}" "${REPRODUCE_OUT:?}" "${REPRODUCE_MODE:=quick}" "${srcdir:?}"
GNUPLOT=${GNUPLOT:-}

# The numbers behind every verdict come from couette stats (tested C:
# means, errors, z-scores, fits); awk here only formats them and, through
# `holds`, compares them once they are known to be numbers.

# not_numbers VAR=VALUE...: the names of the VARs whose VALUE is not a
# finite number (empty when all are).
not_numbers () {
  _nn=
  for _nn_a in "$@"; do isnum "${_nn_a#*=}" || _nn="$_nn ${_nn_a%%=*}"; done
  printf '%s' "$_nn"
}

# holds EXPR VAR=VALUE...: true when every VALUE is a finite number
# (isnum) and the awk comparison EXPR in the variables holds; false
# otherwise, since awk reads an empty value as 0 and mawk (Debian's awk)
# compares nan as true.
holds () {
  _ho_e=$1; shift
  [ -z "$(not_numbers "$@")" ] || return 1
  _ho_a=
  for _ho_v in "$@"; do _ho_a="$_ho_a -v $_ho_v"; done
  # shellcheck disable=SC2086
  awk $_ho_a "BEGIN { exit !($_ho_e) }" </dev/null
}

# check NAME EXPR VAR=VALUE...: one regression check, EXPR as in holds;
# each check prints one line, and `finish` fails the script if any check
# failed.  A VALUE that is not a finite number fails the check.
repro_failures=0
check () {
  name=$1; expr=$2; shift 2
  if holds "$expr" "$@"; then
    echo "check $name: ok ($expr; $*)"
  else
    bad=$(not_numbers "$@")
    echo "check $name: FAILED (${bad:+not a finite number:$bad; }$expr; $*)"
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

# scene_set IN OUT SECTION.KEY=VALUE...: the scene IN with the given keys
# set, validated and resolved by `couette simulate --dry-run --set`
# (every default written out), as the scene file OUT.
scene_set () {
  _ss_in=$1; _ss_out=$2; shift 2
  # shellcheck disable=SC2046
  "$COUETTE" simulate "$_ss_in" --dry-run $(set_options "$@") > "$_ss_out.tmp" &&
    mv "$_ss_out.tmp" "$_ss_out" || { rm -f "$_ss_out.tmp"; echo "scene_set $_ss_in $*: failed"; exit 1; }
}

# set_options SECTION.KEY=VALUE...: " --set SECTION.KEY=VALUE" for each
# (values without blanks).
set_options () {
  for _so_a in "$@"; do printf ' --set %s' "$_so_a"; done
}

# queue_run LIST SCENE NAME SECTION.KEY=VALUE...: add to the run list
# LIST (`couette sweep --runs`: one run a line) the run of SCENE with
# the given keys set, as `couette simulate --set` sets them, into
# NAME.h5 of the directory sweep_runs runs LIST into.
queue_run () {
  _qr_list=$1; _qr_scene=$2; _qr_name=$3; shift 3
  echo "$_qr_scene${*:+ $*} -o $_qr_name" >> "$_qr_list"
}

# sweep_runs LIST DIR [keep]: the runs of the run list LIST (queue_run):
# `couette sweep --runs LIST -o DIR`, REPRODUCE_JOBS at a time, each
# into DIR/NAME.h5, the sweep's messages in LIST.log and the runs'
# statuses in DIR/index.tsv.  Each listed run's file is removed first (a
# reproduction makes every run anew), unless REPRODUCE_RESUME=1 or keep
# is given: then a complete run of the same scene is kept and a stopped
# one goes on from its checkpoint, so that a long experiment is taken up
# where it stopped.  A run that ends in inelastic collapse is kept as
# data, any other failure stops the script.  It prints how many of the
# runs collapsed (`collapsed=K of N runs`; the goal with the TC model is
# 0), kept runs included.
REPRODUCE_JOBS=${REPRODUCE_JOBS:-2}
sweep_runs () {
  _su_l=$1; _su_d=$2
  if [ -z "${REPRODUCE_RESUME:-}" ] && [ "${3:-}" != keep ]; then
    sed -n 's/.* -o \([^ ]*\)$/\1/p' "$_su_l" | while read -r _su_n; do
      rm -f "$_su_d/$_su_n.h5" "$_su_d/$_su_n.h5.ckpt"
    done
  fi
  _su_rc=0
  "$COUETTE" sweep --runs "$_su_l" -o "$_su_d" -j "$REPRODUCE_JOBS" -q 2> "$_su_l.log" ||
    _su_rc=$?
  case $_su_rc in
    0|1) ;;    # 1: a run failed, named below
    *) echo "sweep --runs $_su_l failed (exit $_su_rc): $(tail -n 3 "$_su_l.log")"; exit 1 ;;
  esac
  _su_col=0; _su_n=0
  # each run's status and file (awk: the scene's assignments may be empty)
  awk -F'\t' '!/^#/ { print $(NF - 1), $(NF - 2) }' "$_su_d/index.tsv" > "$_su_l.status"
  while read -r _su_st _su_f; do
    _su_n=$((_su_n + 1))
    case $_su_st in
      done) ;;
      collapsed|skipped)
        [ "$_su_st" = collapsed ] || run_collapsed "$_su_d/$_su_f" || continue
        if [ "$_su_st" = collapsed ]; then   # the run's message, from the sweep's log
          _su_m=$(grep -F "sweep: ${_su_f%.h5}: " "$_su_l.log" | tail -n 1)
          _su_m=${_su_m#*": ${_su_f%.h5}: "}
        else
          _su_m="inelastic collapse at t = $(value "$_su_d/$_su_f" collapse_time) (a run kept)"
        fi
        echo "note: $_su_d/$_su_f: $_su_m"
        _su_col=$((_su_col + 1)) ;;
      *) echo "run $_su_d/$_su_f: $_su_st: $(grep -F "sweep: ${_su_f%.h5}: " "$_su_l.log" | tail -n 3)" ;;
    esac
  done < "$_su_l.status"
  echo "collapsed=$_su_col of $_su_n runs"
  [ "$_su_rc" -eq 0 ] || { echo "simulation failed"; exit 1; }
}

# run_collapsed FILE: true when the run FILE ended in inelastic collapse
# (its output, written up to the collapse, says so).
run_collapsed () {
  [ "$(value "$1" collapsed)" = 1 ]
}

# sweep_all DIR SCENE OPTION...: `couette sweep SCENE OPTION... -o DIR`,
# the product of the values of its --vary options (--set for the keys the
# same in every run), REPRODUCE_JOBS at a time, each run into
# DIR/NAME.h5 named from its values (run_name), the sweep's messages in
# DIR.log.  DIR is emptied first: a reproduction makes every run anew.  A
# run that ends in inelastic collapse is kept as data, any other failure
# stops the script.
sweep_all () {
  _sw_d=$1; _sw_s=$2; shift 2
  rm -rf "$_sw_d"
  if ! "$COUETTE" sweep "$_sw_s" "$@" -o "$_sw_d" -j "$REPRODUCE_JOBS" -q 2> "$_sw_d.log"; then
    echo "sweep of $_sw_s failed: $(tail -n 3 "$_sw_d.log")"; exit 1
  fi
  awk -F'\t' '$(NF - 1) == "collapsed" { print "note: " $(NF - 2) ": inelastic collapse (exit 3)" }' \
    "$_sw_d/index.tsv"
}

# run_name KEY=VALUE...: the name couette sweep gives the run of these
# values (keys without their section, in the order of the --vary options).
run_name () {
  _rn=; for _rn_a in "$@"; do _rn="$_rn${_rn:+,}$_rn_a"; done
  printf '%s\n' "$_rn"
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
# error from their scatter, and their count: "MEAN ERR N" (couette stats
# --mean; nan where there are too few numbers).
meanerr () {
  "$COUETTE" stats --mean - | awk -F' = ' '{ v[$1] = $2 }
    END { print v["mean"], v["err"], v["n"] }'
}

# stat_value NAME: the value of NAME in the `name = value` lines of
# couette stats on stdin (nothing when it is not there).
stat_value () {
  awk -F' = ' -v n="$1" '$1 == n { print $2 }'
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
# A(t) on the window TSKIP <= t <= TMAX (default: to the end): one line of
# name=value words, from couette stats --plateau: A, A_err (blocking
# error), A_conv (1: the blocking reached a plateau; 0: A_err is a lower
# bound), blocks (at the plateau), tau_c (tau_int of A), tau_conv (1: its
# window was found), A_err_tau (the error sqrt(2 tau_c var / n) that tau_c
# implies), dn, dn_err, and what A does on the window: tau_rise,
# switches, h_noise, reversed, t_plateau.  A=nan with a note where the
# run does not reach TMAX or the window is too short.
asym_stats () {
  _as_w="--from=$2"; [ -z "${3:-}" ] || _as_w="$_as_w --to=$3"
  # shellcheck disable=SC2086
  _as_a=$("$COUETTE" stats $_as_w --plateau -d /timeseries/asymmetry "$1")
  # shellcheck disable=SC2086
  _as_d=$("$COUETTE" stats $_as_w -d /timeseries/dn "$1")
  _as_m=$(printf '%s\n' "$_as_a" | stat_value mean)
  if ! isnum "$_as_m" || ! isnum "$(printf '%s\n' "$_as_a" | stat_value tau_int)"; then
    echo "A=nan A_err=nan note=$(printf '%s\n' "$_as_a" | stat_value window_reached | sed 's/^0$/window_not_reached/; s/^1$/plateau_too_short/')"
    return 0
  fi
  _as_s=
  for _as_k in mean:A err:A_err err_converged:A_conv blocks:blocks tau_int:tau_c \
      tau_converged:tau_conv err_tau:A_err_tau tau_rise:tau_rise switches:switches \
      h_noise:h_noise reversed:reversed t_plateau:t_plateau; do
    _as_s="$_as_s ${_as_k#*:}=$(printf '%s\n' "$_as_a" | stat_value "${_as_k%%:*}")"
  done
  echo "${_as_s# } dn=$(printf '%s\n' "$_as_d" | stat_value mean) dn_err=$(printf '%s\n' "$_as_d" | stat_value err)"
}

# decay_stats TSKIP BIN DATASET SIGNS FILE...: the decay of the ensemble
# mean of DATASET (each run's series times its sign in the comma-separated
# list SIGNS) in bins of BIN from TSKIP on (couette stats --decay), as
# one line of name=value words: rate, rate_err (jackknife over the runs),
# rate_fit_err (the fit's own), tau_d, tau_lo95, tau_fit_lo95, first,
# last, bins, runs.
decay_stats () {
  _ds_t=$1; _ds_b=$2; _ds_d=$3; _ds_s=$4; shift 4
  "$COUETTE" stats --decay="$_ds_b" --from="$_ds_t" -d "$_ds_d" --sign="$_ds_s" "$@" |
    awk -F' = ' '$1 != "note" { printf "%s%s=%s", sep, $1, $2; sep = " " } END { print "" }'
}

# ensemble_stats: statistics over the runs whose "SIGN name=value..."
# lines (SIGN = sign(v_d), then asym_stats' words) come on stdin, as one
# line of name=value words (couette stats --seeds: means and their
# seed-scatter errors, the runs that follow sign(v_d) with the
# Clopper-Pearson bound follow_lo95, the chi^2 reference of a symmetric
# flow).
ensemble_stats () {
  "$COUETTE" stats --seeds - |
    awk -F' = ' '{ printf "%s%s=%s", sep, $1, $2; sep = " " } END { print "" }'
}

# hinge_fit SIDE FILE: the two-segment fit of the "x y err" lines of FILE
# (couette stats --hinge=SIDE, SIDE below or above) as one line of words
# e_c, e_c_err, e_c_lo, e_c_hi, bounded, slope, slope_err, plateau,
# plateau_err, chi2, dof, points.
hinge_fit () {
  "$COUETTE" stats --hinge="$1" "$2" | awk -F' = ' '
    $1 == "note" { next }
    { k = $1; sub(/^knee/, "e_c", k); sub(/^e_c_bounded$/, "bounded", k)
      printf "%s%s=%s", sep, k, $2; sep = " " }
    END { print "" }'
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

# isnum X: true when X is a finite number in decimal or exponent form
# (not empty, nan, -nan, inf: mawk compares nan as true).
isnum () {
  printf '%s\n' "$1" | grep -Eqx '[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?'
}

# zcompare A EA B EB: couette stats --compare of A +- EA against B +- EB
# (an error 0: a value known exactly) as name=value words: diff, err, z,
# rel, rel_err, q, side; z=nan when an input is not a finite number or
# both errors are 0 (so that missing data never reads as "no
# difference").
zcompare () {
  if [ -n "$(not_numbers a="$1" ea="$2" b="$3" eb="$4")" ]; then
    echo "z=nan rel=nan rel_err=nan side=nan"; return 0
  fi
  "$COUETTE" stats --compare="$1,$2,$3,$4" |
    awk -F' = ' '$1 != "note" { printf "%s%s=%s", sep, $1, $2; sep = " " } END { print "" }'
}

# zdiff A EA B EB: (A - B) / sqrt(EA^2 + EB^2), the difference in
# combined standard errors (zcompare's z).
zdiff () {
  kv z $(zcompare "$@")
}

# zdof EA NA EB NB: Welch's degrees of freedom, rounded down, of a
# difference of two means whose errors EA, EB come from the scatter of NA
# and NB seeds (couette stats --welch); empty when they give none.
zdof () {
  "$COUETTE" stats --welch="0,$1,$2,0,$3,$4" 2>/dev/null | stat_value test_dof
}

# zverdict Z [DOF]: "supported" when Z > q (a difference beyond q
# standard errors in the claimed direction), "contradicted" when Z < -q,
# else (or when Z or DOF is not a number) "undecided".  q = 2, the
# Gaussian two-sided 4.55 % point; with DOF (errors from a few seeds:
# zdof), Student's t quantile at that level (couette stats --student:
# 4.53 for 2 dof, 2.43 for 7), so that a verdict from 2 to 8 seeds is as
# sure as the Gaussian 2 sigma.
zverdict () {
  if ! isnum "$1"; then echo undecided; return 0; fi
  _zv_q=2
  if [ $# -ge 2 ]; then
    isnum "$2" || { echo undecided; return 0; }
    _zv_q=$("$COUETTE" stats --student="$2" --alpha=0.0455 2>/dev/null | stat_value quantile)
    isnum "$_zv_q" || { echo undecided; return 0; }
  fi
  if holds 'z > q' z="$1" q="$_zv_q"; then echo supported
  elif holds 'z < -q' z="$1" q="$_zv_q"; then echo contradicted
  else echo undecided; fi
}

# agree NAME X EX REF EREF [NQ NF]: a regression check that a measured
# X +- EX agrees with a reference REF +- EREF (the full-mode measurement
# recorded in the run script).
# Without NQ NF the two are taken as independent Gaussian estimates and
# must agree within 3 combined standard errors: a false alarm has
# probability 0.27 %.
# With NQ NF, EX and EREF are errors from the scatter of NQ and NF seeds:
# Welch's test (couette stats --welch), the difference over sqrt(EX^2 +
# EREF^2) against Student's t with the Welch-Satterthwaite degrees of
# freedom rounded down, failing beyond the two-sided 1 % point.  A false
# alarm then has probability at most 1 % when the quick runs are
# independent of the recorded ones (as after any change of the engine's
# trajectories), and less when they are the same seeds' unchanged runs
# (the difference of nested means has the smaller variance EX^2 (1 -
# NQ/NF)).
agree () {
  if [ $# -ge 7 ]; then
    check "$1" 'ok == 1' \
      ok="$("$COUETTE" stats --welch="$2,$3,$6,$4,$5,$7" --alpha=0.01 2>/dev/null | stat_value agree)" \
      ex="$3" er="$5" nq="$6" nf="$7" x="$2" ref="$4"
  else
    check "$1" 'z <= 3 && z >= -3' z="$(zdiff "$2" "$3" "$4" "$5")" \
      ex="$3" er="$5" x="$2" ref="$4"
  fi
}

# binom_ok NAME K N P: a regression check that K of N runs is not too few
# for a success probability P (a full-mode lower bound): the binomial
# probability of K or fewer is at least 1 % (couette stats --binomial).
binom_ok () {
  check "$1" 'cdf >= 0.01' \
    cdf="$("$COUETTE" stats --binomial="$2/$3" --p="$4" 2>/dev/null | stat_value cdf)" \
    k="$2" n="$3" p="$4"
}
