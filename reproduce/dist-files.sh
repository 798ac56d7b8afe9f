#!/bin/sh
# reproduce/dist-files.sh SRCDIR DISTDIR: every file that the reproduction
# scripts read (run, checks, lib.sh, *.sh, the gnuplot scripts, the make
# rules) is in the tarball.  `make distcheck` does not run the
# reproduce-* targets, so a file that only they read would go missing
# from the release unnoticed; `make dist` runs this (dist-hook) and fails.
#
# A script names its inputs as $here/NAME (here: the script's folder),
# $srcdir/PATH, $(srcdir)/PATH or, in gnuplot, here . "NAME"; a shell
# variable inside a name ($en in en$en.ini) stands for any text.
set -eu
srcdir=$1 distdir=$2
cd "$srcdir"
missing=0 checked=0
for script in reproduce/lib.sh reproduce/*.sh reproduce/*.mk reproduce/*/run \
              reproduce/*/checks reproduce/*/*.sh reproduce/*/*.mk reproduce/*/*.gp; do
  [ -f "$script" ] || continue
  dir=${script%/*}
  for name in $(grep -oE '(\$here/|here \. *"|\$\{?srcdir\}?/|\$\((abs_top_)?srcdir\)/)[A-Za-z0-9_./$(){}-]+' "$script" \
                | sed -e "s|^\$here/|$dir/|" -e "s|^here \. *\"|$dir/|" \
                      -e 's|^\$[{(]*\(abs_top_\)*srcdir[})]*/||' \
                      -e 's|\$[({][A-Za-z_]*[)}]|*|g' -e 's|\$[A-Za-z_][A-Za-z_0-9]*|*|g'); do
    for file in $name; do
      [ -f "$file" ] || continue
      checked=$((checked + 1))
      if [ ! -f "$distdir/$file" ]; then
        echo "reproduce/dist-files.sh: $script reads $file, which is not in the tarball (add it to EXTRA_DIST)" >&2
        missing=$((missing + 1))
      fi
    done
  done
done
[ "$checked" -gt 0 ] || { echo "reproduce/dist-files.sh: no file named by the scripts found" >&2; exit 1; }
[ "$missing" -eq 0 ]
