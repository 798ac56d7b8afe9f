#!/bin/sh
# The program as a user first meets it: help, version, errors, info, export.
. "${srcdir:-.}/tests/testlib.sh"

expect_status 0 "$COUETTE" --help && grep -q '^Usage: couette SUBCOMMAND' "$work/out" \
  && pass "--help" || fail "--help text"
expect_status 0 "$COUETTE" --version && grep -q '^couette (couette) ' "$work/out" \
  && pass "--version" || fail "--version text"
expect_status 2 "$COUETTE" && pass "no subcommand: exit 2"
expect_status 2 "$COUETTE" frobnicate && grep -q "unknown subcommand 'frobnicate'" "$work/err" \
  && pass "unknown subcommand" || fail "unknown subcommand message"
# every subcommand's --help and --version: tests/cli-consistency.sh
expect_status 2 "$COUETTE" info --no-such-option && pass "bad option: exit 2"

# info and export on a file written by the library's own HDF5 helpers
"$top_builddir_tests"/make_sample_h5 "$work/s.h5" || fail "make_sample_h5"
expect_status 0 "$COUETTE" info "$work/s.h5" && grep -qx 'marker = 7.25' "$work/out" \
  && grep -qx 'scene.e_n = 0.80000000000000004' "$work/out" \
  && pass "info prints results and prefixed parameters" || fail "info output: $(cat "$work/out")"
expect_status 0 "$COUETTE" info --provenance "$work/s.h5" && grep -q '^couette_version = ' "$work/out" \
  && grep -q '^command_line = ' "$work/out" && pass "info --provenance" || fail "info --provenance"
expect_status 0 "$COUETTE" export "$work/s.h5" /results/t /results/xy \
  && [ "$(sed -n 2p "$work/out")" = "1 2 -2" ] && [ "$(wc -l < "$work/out")" -eq 3 ] \
  && pass "export columns" || fail "export columns: $(cat "$work/out")"
expect_status 2 "$COUETTE" export "$work/s.h5" /results/t /results/short \
  && expect_in "$work/err" 'has 2 rows' "export refuses ragged columns"
expect_status 2 "$COUETTE" export "$work/s.h5" /results/missing \
  && expect_in "$work/err" 'no dataset /results/missing' "export missing dataset"

# foreign and damaged files: a clear error, never a crash
echo "plain text" > "$work/plain.h5"
expect_status 2 "$COUETTE" info "$work/plain.h5" \
  && expect_in "$work/err" 'not an HDF5 file' "info refuses a non-HDF5 file"
head -c 700 "$work/s.h5" > "$work/cut.h5"
expect_status 2 "$COUETTE" info "$work/cut.h5" && pass "info refuses a truncated file"
expect_status 2 "$COUETTE" info "$work/none.h5" \
  && expect_in "$work/err" 'none.h5: No such file' "info on a missing file"
done_testing
