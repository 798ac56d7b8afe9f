/* Print the layout tables (io/layout.h), datasets and scalars, as the Texinfo tables of the
 * manual's file-layout section (doc/layout.texi, between its
 * "@c layout begin" and "@c layout end" lines), which
 * tests/file-layout.sh compares with the manual. */
#include <config.h>
#include <stdio.h>
#include "io/layout.h"

/* Texinfo's special characters in a table cell. */
static void
put_texi (const char *s)
{
  for (; *s; s++)
    {
      if (*s == '@' || *s == '{' || *s == '}')
        putchar ('@');
      putchar (*s);
    }
}

/* One table of rows: name, units, description and the scales. */
static void
put_rows (const h5_layout_row *rows, size_t n)
{
  printf ("@multitable @columnfractions .22 .16 .62\n");
  for (size_t r = 0; r < n; r++)
    {
      const h5_layout_row *row = &rows[r];
      printf ("@item @code{");
      put_texi (row->name);
      printf ("} @tab ");
      put_texi (row->units);
      printf (" @tab ");
      put_texi (row->description);
      for (int d = 0; d < 2; d++)
        if (row->scale[d])
          {
            printf ("%s", d && row->scale[0] ? ", by @code{" : d ? "; dimension 2 against @code{" : "; against @code{");
            put_texi (row->scale[d]);
            printf ("}");
          }
      printf ("\n");
    }
  printf ("@end multitable\n");
}

int
main (void)
{
  size_t n;
  const h5_layout_group *g = h5_layout_groups (&n);
  for (size_t k = 0; k < n; k++)
    {
      printf ("@item @code{");
      put_texi (g[k].group);
      printf ("} (couette ");
      put_texi (g[k].writer);
      printf (")%s\n",
              g[k].has_errors ? ": each with @code{_err}, @code{_err_tau}, @code{_err_converged}" : "");
      if (g[k].n_rows)
        put_rows (g[k].rows, g[k].n_rows);
      if (g[k].n_scalars)
        {
          printf ("Scalars (0-D datasets):\n");
          put_rows (g[k].scalars, g[k].n_scalars);
        }
    }
  return 0;
}
