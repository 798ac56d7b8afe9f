#!/bin/sh
# The manual's tutorial (doc/tutorial.texi) cannot go stale: every command
# in an @example block marked "@c tutorial-commands" runs, as written, in
# an empty folder, with `couette` the built program and the installed
# examples folder the source tree's reproduce/.  Each must exit 0 and
# print something or write a new file.  A `couette ls`
# line is skipped while the program has no ls subcommand, a gnuplot line
# where gnuplot is not installed.  The transcript goes to the log.
. "${srcdir:-.}/tests/testlib.sh"

top=$(cd "$top_srcdir" && pwd)
mkdir "$work/bin" "$work/run"
ln -s "$COUETTE" "$work/bin/couette"
sed -n '/^@c tutorial-commands$/,/^@end example$/{/^@/d;p;}' "$top/doc/tutorial.texi" \
  | sed -e 's/@{/{/g' -e 's/@}/}/g' -e 's/@@/@/g' \
        -e "s|/usr/share/doc/couette/examples|$top/reproduce|g" > "$work/commands"
[ "$(wc -l < "$work/commands")" -ge 10 ] && pass "the tutorial has its commands" \
  || fail "tutorial commands: $(cat "$work/commands")"

# every example the tutorial names is one that is installed
for f in $(sed -n 's|.*/usr/share/doc/couette/examples/\([^ ]*\).*|\1|p' "$top/doc/tutorial.texi"); do
  grep -q "reproduce/$f\b" "$top/reproduce/examples.mk" && pass "example $f is installed" \
    || fail "the tutorial names example $f, which reproduce/examples.mk does not install"
done

has_gnuplot=yes; command -v gnuplot > /dev/null 2>&1 || has_gnuplot=

while IFS= read -r cmd; do
  case $cmd in
    gnuplot*) [ -n "$has_gnuplot" ] || { echo "skipped (no gnuplot): $cmd"; continue; } ;;
  esac
  echo "\$ $cmd"
  before=$(ls "$work/run" | wc -l)
  (cd "$work/run" && PATH="$work/bin:$PATH" sh -c "$cmd") > "$work/cmd.out" 2>&1
  rc=$?
  sed 's/^/  /' "$work/cmd.out"
  if [ "$rc" -ne 0 ]; then fail "exit $rc: $cmd"
  elif [ ! -s "$work/cmd.out" ] && [ "$(ls "$work/run" | wc -l)" -eq "$before" ]; then
    fail "neither output nor a new file: $cmd"
  else pass "$cmd"; fi
done < "$work/commands"
done_testing
