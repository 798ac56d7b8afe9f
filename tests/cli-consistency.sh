#!/bin/sh
# Every subcommand the program lists behaves alike: --help (with the common
# table of exit statuses) and --version exit 0; a bad option and a missing
# input file exit 2; every message starts with "couette SUBCOMMAND:".
. "${srcdir:-.}/tests/testlib.sh"

subcommands=$("$COUETTE" --help | sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z]*\)  .*/\1/p')
[ "$(echo "$subcommands" | wc -w)" -ge 8 ] && pass "couette --help lists the subcommands" \
  || fail "subcommands listed: $subcommands"
missing=$work/no-such-dir/missing

for sub in $subcommands; do
  expect_status 0 "$COUETTE" "$sub" --help \
    && [ "$(head -n 1 "$work/out" | cut -c 1-$((15 + ${#sub})))" = "Usage: couette $sub" ] \
    && grep -q '^Exit status (the same for every subcommand):$' "$work/out" \
    && grep -q '^  2  bad input: .*missing or unreadable input$' "$work/out" \
    && pass "$sub --help" || fail "$sub --help: $(head -n 2 "$work/out")"
  for v in --version -V; do
    expect_status 0 "$COUETTE" "$sub" $v && grep -q '^couette (couette) ' "$work/out" \
      && pass "$sub $v" || fail "$sub $v: $(head -n 1 "$work/out")"
  done
  expect_status 2 "$COUETTE" "$sub" --no-such-option \
    && [ "$(head -n 1 "$work/err" | cut -c 1-$((9 + ${#sub})))" = "couette $sub:" ] \
    && pass "$sub: a bad option exits 2, prefixed" \
    || fail "$sub --no-such-option: $(head -n 1 "$work/err")"
  # how each subcommand is given an input file (the default: as its operand)
  case $sub in
    bench) continue ;;   # reads no file
    simulate) set -- "$missing.ini" -o "$work/out.h5" ;;
    sweep) set -- "$missing.ini" --vary init.seed=1..2 -o "$work/sweep" ;;
    merge) set -- "$missing.h5" -o "$work/merged.h5" ;;
    jr|stability) set -- --scene="$missing.ini" --print ;;
    export) set -- "$missing.h5" /results/t ;;
    *) set -- "$missing.h5" ;;
  esac
  expect_status 2 "$COUETTE" "$sub" "$@" \
    && [ "$(head -n 1 "$work/err" | cut -c 1-$((9 + ${#sub})))" = "couette $sub:" ] \
    && grep -q "$missing" "$work/err" \
    && pass "$sub: a missing input exits 2, naming it" \
    || fail "$sub $*: $(head -n 1 "$work/err")"
done
done_testing
