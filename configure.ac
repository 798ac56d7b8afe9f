# couette: configure script template.  Run ./bootstrap to make ./configure.
AC_PREREQ([2.69])
AC_INIT([couette], [0.1.0], [couette-bugs@example.org], [couette])
AC_CONFIG_SRCDIR([src/cli/couette.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AM_INIT_AUTOMAKE([1.16 foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])

# MPI (opt-in): ensembles and sweeps over the ranks of `mpirun`.
# Without --with-mpi nothing of MPI is looked for or needed, even where
# mpicc is installed; --with-mpi insists on it.
AC_ARG_WITH([mpi],
  [AS_HELP_STRING([--with-mpi], [spread ensembles and sweeps over MPI ranks as well as
    forked workers; requires mpicc (OpenMPI: apt-get install libopenmpi-dev
    openmpi-bin; default: without MPI)])],
  [AS_CASE([$withval], [yes|no], [],
     [AC_MSG_ERROR([--with-mpi=$withval: allowed --with-mpi or --without-mpi])])],
  [with_mpi=no])
AX_PROG_CC_MPI_CHOOSE([test "x$with_mpi" = xyes])
AC_PROG_CC
AX_PROG_CC_MPI_CHECK(
  [AC_DEFINE([HAVE_MPI], [1], [Define to 1 to run ensembles and sweeps over MPI ranks.])
   AC_PATH_PROGS([MPIRUN], [mpirun mpiexec])
   AC_DEFINE_UNQUOTED([MPIRUN_PATH], ["$MPIRUN"], [The launcher `couette bench --ensemble' times ranks with.])],
  [AS_IF([test "x$with_mpi" = xyes],
     [AC_MSG_ERROR([--with-mpi given but no working mpicc.  On Debian: apt-get install libopenmpi-dev openmpi-bin])])
   MPIRUN=])
AM_CONDITIONAL([HAVE_MPI], [test "x$ax_mpi_found" = xyes])
AC_SUBST([MPIRUN])
AM_PROG_AR
AC_PROG_RANLIB
AC_PROG_AWK
AC_PROG_SED
AC_PROG_MKDIR_P
PKG_PROG_PKG_CONFIG

AC_SEARCH_LIBS([sqrt], [m])

# Required libraries, each through pkg-config, each naming the Debian
# package that provides it when it is missing.
m4_define([COUETTE_REQUIRE],
[PKG_CHECK_MODULES([$1], [$2], [],
  [AC_MSG_ERROR([$3 not found ($2 via pkg-config).  On Debian: apt-get install $4])])])

COUETTE_REQUIRE([GSL], [gsl >= 2.5], [GSL], [libgsl-dev])
COUETTE_REQUIRE([FFTW3], [fftw3 >= 3.3], [FFTW3], [libfftw3-dev])
PKG_CHECK_MODULES([HDF5], [hdf5-serial >= 1.10], [],
  [PKG_CHECK_MODULES([HDF5], [hdf5 >= 1.10], [],
    [AC_MSG_ERROR([HDF5 not found (hdf5-serial or hdf5 via pkg-config).  On Debian: apt-get install libhdf5-dev])])])
# The high-level library's dimension scales (H5DS), beside the library
# pkg-config names: hdf5_serial_hl on Debian, hdf5_hl elsewhere.
couette_save_LIBS=$LIBS
LIBS="$HDF5_LIBS $LIBS"
AC_SEARCH_LIBS([H5DSattach_scale], [hdf5_serial_hl hdf5_hl], [],
  [AC_MSG_ERROR([HDF5's high-level library (H5DS) not found.  On Debian: apt-get install libhdf5-dev])])
AS_IF([test "x$ac_cv_search_H5DSattach_scale" != "xnone required"],
  [HDF5_LIBS="$ac_cv_search_H5DSattach_scale $HDF5_LIBS"])
LIBS=$couette_save_LIBS
COUETTE_REQUIRE([LAPACKE], [lapacke >= 3.8], [LAPACKE], [liblapacke-dev])
COUETTE_REQUIRE([INIH], [inih], [libinih], [libinih-dev])

# Check is needed for the unit tests only.
AC_ARG_ENABLE([tests],
  [AS_HELP_STRING([--disable-tests], [do not require Check (make check then fails)])],
  [], [enable_tests=yes])
AS_IF([test "x$enable_tests" != xno],
  [COUETTE_REQUIRE([CHECK], [check >= 0.11], [Check (unit-test framework)], [check])])
AM_CONDITIONAL([ENABLE_TESTS], [test "x$enable_tests" != xno])

# gnuplot draws the figures; without it the reproductions still make and
# check their data.
AC_ARG_WITH([gnuplot],
  [AS_HELP_STRING([--without-gnuplot], [make figure data without drawing the figures])],
  [], [with_gnuplot=check])
GNUPLOT=
AS_IF([test "x$with_gnuplot" != xno],
  [AC_PATH_PROG([GNUPLOT], [gnuplot])
   AS_IF([test "x$with_gnuplot" = xyes && test -z "$GNUPLOT"],
     [AC_MSG_ERROR([--with-gnuplot given but gnuplot not found.  On Debian: apt-get install gnuplot-nox])])])
AM_CONDITIONAL([HAVE_GNUPLOT], [test -n "$GNUPLOT"])

# help2man makes the man page from --help; without it no man page is made.
AC_PATH_PROG([HELP2MAN], [help2man])
AM_CONDITIONAL([HAVE_HELP2MAN], [test -n "$HELP2MAN"])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT

AC_MSG_NOTICE([
  couette $PACKAGE_VERSION configured
    compiler:   $CC $CFLAGS
    GSL:        $($PKG_CONFIG --modversion gsl)
    FFTW3:      $($PKG_CONFIG --modversion fftw3)
    HDF5:       $HDF5_LIBS
    LAPACKE:    $($PKG_CONFIG --modversion lapacke)
    libinih:    $($PKG_CONFIG --modversion inih)
    Check:      ${CHECK_LIBS:-no (tests disabled)}
    gnuplot:    ${GNUPLOT:-no (figures are not drawn)}
    help2man:   ${HELP2MAN:-no (no man page)}
    MPI:        ${MPIRUN:-no (no --with-mpi: ensembles and sweeps over forked workers only)}
])
