/* couette: inputs of the kinetic commands (see input.h). */
#include <config.h>
#include "kinetic/input.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

void
jr_input_init (jr_input *in)
{
  in->scene_path = NULL;
  in->constitutive = NULL;
  in->wall_contact = NULL;
  in->e_n = in->area_fraction = in->ly = in->radius = in->mass = NAN;
  in->spacing = in->wall_u = in->width = in->theta = NAN;
  in->e_t = in->mu = NAN;
}

int
jr_input_number (const char *name, const char *text, double *value,
                 couette_status *status)
{
  char *end;
  double v;
  errno = 0;
  v = strtod (text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !isfinite (v))
    return couette_fail (status, COUETTE_EINVAL,
                         "--%s = '%s': not a finite number", name, text);
  *value = v;
  return 0;
}

int
jr_range_set (jr_range *r, const char *name, const char *text,
              couette_status *status)
{
  double v;
  int rc = jr_input_number (name, text, &v, status);
  if (!strcmp (name, "points"))
    {
      if (rc || !(v >= 2 && v <= 1e6 && v == floor (v)))
        return couette_fail (status, COUETTE_EINVAL,
                             "--points = '%s': allowed a whole number 2..1e6", text);
      r->points = (size_t) v;
      return 0;
    }
  if (!rc)
    *(!strcmp (name, "from") ? &r->from : !strcmp (name, "to") ? &r->to
      : !strcmp (name, "en-min") ? &r->en_min : &r->en_max) = v;
  return rc;
}

int
jr_input_set (jr_input *in, const char *name, const char *text, int *known,
              couette_status *status)
{
  static const struct
  {
    const char *name;
    size_t offset;
  } keys[] = {
    { "e-n", offsetof (jr_input, e_n) },
    { "e-t", offsetof (jr_input, e_t) },
    { "mu", offsetof (jr_input, mu) },
    { "area-fraction", offsetof (jr_input, area_fraction) },
    { "ly", offsetof (jr_input, ly) },
    { "radius", offsetof (jr_input, radius) },
    { "mass", offsetof (jr_input, mass) },
    { "spacing", offsetof (jr_input, spacing) },
    { "wall-speed", offsetof (jr_input, wall_u) },
    { "width", offsetof (jr_input, width) },
    { "theta", offsetof (jr_input, theta) },
  };
  size_t i;
  *known = 1;
  if (!strcmp (name, "scene"))
    {
      in->scene_path = text;
      return 0;
    }
  if (!strcmp (name, "constitutive"))
    {
      if (!constitutive_find (text, status))
        return couette_context (status, "--constitutive: ");
      in->constitutive = text;
      return 0;
    }
  if (!strcmp (name, "wall-contact"))
    {
      wall_contact c;
      if (wall_contact_find (text, &c))
        return couette_fail (status, COUETTE_EINVAL, "--wall-contact = '%s': "
                             "allowed %s", text, wall_contact_names ());
      in->wall_contact = text;
      return 0;
    }
  for (i = 0; i < sizeof keys / sizeof keys[0]; i++)
    if (!strcmp (name, keys[i].name))
      return jr_input_number (name, text,
                              (double *) ((char *) in + keys[i].offset),
                              status);
  *known = 0;
  return 0;
}

int
jr_input_params (const jr_input *in, jr_params *par, couette_scene **scene,
                 couette_status *status)
{
  couette_scene *sc;
  int rc;

  sc = in->scene_path ? scene_load (in->scene_path, status)
                      : scene_default (status);
  if (!sc)
    return status->code ? status->code : COUETTE_EINVAL;
  if (!isnan (in->ly))
    sc->ly = in->ly;
  if (!isnan (in->radius))
    sc->radius = in->radius;
  if (!isnan (in->mass))
    sc->mass = in->mass;
  if (!isnan (in->spacing))
    sc->wall_spacing = in->spacing;
  if (!isnan (in->e_n))
    sc->gas.e_n = in->e_n;
  if (!isnan (in->wall_u))
    sc->wall_u = in->wall_u;
  if (!isnan (in->area_fraction))
    sc->area_fraction = in->area_fraction;
  else if ((!isnan (in->ly) || !isnan (in->radius)) && sc->n > 0
           && scene_free_area (sc) > 0)
    /* the scene's N in the new geometry */
    sc->area_fraction = sc->n * M_PI * sc->radius * sc->radius
                        / scene_free_area (sc);
  if (!(sc->radius > 0))
    {
      rc = couette_fail (status, COUETTE_EINVAL,
                         "jr: radius = %g: allowed > 0", sc->radius);
      scene_free (sc);
      return rc;
    }
  if (!isnan (in->theta))
    {
      /* the spacing no longer matters: give the one theta implies */
      double s = sin (in->theta);
      if (s > 0 && s < 1)
        sc->wall_spacing = 2.0 * 2.0 * sc->radius * s;
    }
  if ((rc = jr_params_from_scene (sc, par, status)))
    {
      scene_free (sc);
      return rc;
    }
  if (!isnan (in->theta))
    par->theta = in->theta;
  if (!isnan (in->e_t))
    par->e_t = in->e_t;
  if (!isnan (in->mu))
    par->mu = in->mu;
  if (!(par->e_t >= -1 && par->e_t <= 1) || !(par->mu >= 0))
    {
      rc = couette_fail (status, COUETTE_EINVAL,
                         "jr: e_t = %g, mu = %g: allowed -1 <= e_t <= 1 and mu >= 0 "
                         "(--e-t, --mu or the scene's collisions)", par->e_t, par->mu);
      scene_free (sc);
      return rc;
    }
  if (!isnan (in->width))
    par->width = in->width;
  par->law = in->constitutive ? constitutive_find (in->constitutive, status)
                              : constitutive_types[0];
  par->contact = WALL_CONTACT_PAPER;
  if (in->wall_contact)
    wall_contact_find (in->wall_contact, &par->contact);
  if ((rc = jr_params_check (par, status)))
    {
      scene_free (sc);
      return rc;
    }
  *scene = sc;
  return 0;
}
