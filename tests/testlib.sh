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
