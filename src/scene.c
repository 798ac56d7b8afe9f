/* couette: scene files (see scene.h).
 *
 * The INI syntax is parsed by libinih; this file owns the schema: one
 * table row per key with its type, default and allowed range, so that the
 * parser, the validation messages and the manual all say the same thing.
 * Every error reads "FILE:LINE: section.key: what is wrong and what is
 * allowed".  */
#include <config.h>
#include "scene.h"
#include "ini_text.h"

#include <ctype.h>
#include <errno.h>
#include <inttypes.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Densest packing of equal disks (hexagonal): pi / (2 sqrt 3). */
#define SCENE_CLOSE_PACKING 0.9068996821171089

typedef enum { KEY_DOUBLE, KEY_SIZE, KEY_UINT64, KEY_BOOL, KEY_ENUM, KEY_STRING }
  key_type;

typedef struct
{
  const char *section;
  const char *name;
  key_type type;
  size_t offset;            /* of the field in couette_scene */
  double lo, hi;            /* allowed range (numbers) */
  int lo_open, hi_open;     /* 1: the bound itself is not allowed */
  const char *const *words; /* KEY_ENUM: the allowed words, NULL-terminated */
} scene_key;

#define OFF(field) offsetof (couette_scene, field)
#define INF HUGE_VAL

static const char *const w_periodic[] = { "x", "xy", NULL };
static const char *const w_model[] = { "walton", "smooth", NULL };
static const char *const w_frame[] = { "symmetric", "lower_at_rest", NULL };
static const char *const w_collapse[] = { "stop", "tc", NULL };
static const char *const w_placement[] = { "random", "stripe", "restart",
                                           "lattice", NULL };
static const char *const w_engine[] = { "edmd", "dem", NULL };
static const char *const w_backstop[] = { "auto", "yes", "no", NULL };

/* The schema.  Defaults are set in scene_defaults(); the manual
 * (doc/scene.texi) documents each row. */
static const scene_key scene_keys[] = {
  { "box", "Lx", KEY_DOUBLE, OFF (lx), 0, INF, 1, 1, NULL },
  { "box", "Ly", KEY_DOUBLE, OFF (ly), 0, INF, 1, 1, NULL },
  { "box", "periodic", KEY_ENUM, OFF (periodic), 0, 0, 0, 0, w_periodic },

  { "particles", "N", KEY_SIZE, OFF (n), 1, 1e8, 0, 0, NULL },
  { "particles", "area_fraction", KEY_DOUBLE, OFF (area_fraction),
    0, SCENE_CLOSE_PACKING, 1, 1, NULL },
  { "particles", "radius", KEY_DOUBLE, OFF (radius), 0, INF, 1, 1, NULL },
  { "particles", "mass", KEY_DOUBLE, OFF (mass), 0, INF, 1, 1, NULL },
  { "particles", "inertia_q", KEY_DOUBLE, OFF (inertia_q), 0, 1, 1, 0, NULL },

  { "collisions", "model", KEY_ENUM, OFF (model), 0, 0, 0, 0, w_model },
  { "collisions", "e_n", KEY_DOUBLE, OFF (gas.e_n), 0, 1, 0, 0, NULL },
  { "collisions", "e_t", KEY_DOUBLE, OFF (gas.e_t), -1, 1, 0, 0, NULL },
  { "collisions", "mu", KEY_DOUBLE, OFF (gas.mu), 0, INF, 0, 1, NULL },
  { "collisions", "tc", KEY_DOUBLE, OFF (tc), 0, INF, 0, 1, NULL },
  { "collisions", "collapse", KEY_ENUM, OFF (collapse), 0, 0, 0, 0, w_collapse },
  { "collisions", "collapse_dt", KEY_DOUBLE, OFF (collapse_dt), 0, INF, 1, 1,
    NULL },

  { "walls", "spacing", KEY_DOUBLE, OFF (wall_spacing), 0, INF, 1, 1, NULL },
  { "walls", "U", KEY_DOUBLE, OFF (wall_u), 0, INF, 0, 1, NULL },
  { "walls", "frame", KEY_ENUM, OFF (frame), 0, 0, 0, 0, w_frame },
  { "walls", "e_n", KEY_DOUBLE, OFF (wall.e_n), 0, 1, 0, 0, NULL },
  { "walls", "e_t", KEY_DOUBLE, OFF (wall.e_t), -1, 1, 0, 0, NULL },
  { "walls", "mu", KEY_DOUBLE, OFF (wall.mu), 0, INF, 0, 1, NULL },
  { "walls", "backstop", KEY_ENUM, OFF (backstop), 0, 0, 0, 0, w_backstop },

  { "init", "placement", KEY_ENUM, OFF (placement), 0, 0, 0, 0, w_placement },
  { "init", "v_d", KEY_DOUBLE, OFF (v_d), -INF, INF, 1, 1, NULL },
  { "init", "temperature", KEY_DOUBLE, OFF (temperature), 0, INF, 0, 1, NULL },
  { "init", "seed", KEY_UINT64, OFF (seed), 0, 0, 0, 0, NULL },
  { "init", "stripe_width", KEY_DOUBLE, OFF (stripe_width), 0, INF, 0, 1, NULL },
  { "init", "restart_file", KEY_STRING, OFF (restart_file), 0, 0, 0, 0, NULL },

  { "run", "engine", KEY_ENUM, OFF (engine), 0, 0, 0, 0, w_engine },
  { "run", "time", KEY_DOUBLE, OFF (time), 0, INF, 1, 1, NULL },
  { "run", "relax", KEY_DOUBLE, OFF (relax), 0, INF, 0, 1, NULL },
  { "run", "checkpoint_every", KEY_DOUBLE, OFF (checkpoint_every), 0, INF, 0, 1,
    NULL },
  { "run", "rebase_every", KEY_DOUBLE, OFF (rebase_every), 0, INF, 1, 1, NULL },
  { "run", "stiffness", KEY_DOUBLE, OFF (dem_stiffness), 0, INF, 0, 1, NULL },
  { "run", "dt", KEY_DOUBLE, OFF (dem_dt), 0, INF, 0, 1, NULL },
  { "run", "max_overlap", KEY_DOUBLE, OFF (dem_max_overlap), 0, 0.1, 1, 0, NULL },

  { "observe", "profiles", KEY_BOOL, OFF (profiles), 0, 0, 0, 0, NULL },
  { "observe", "stripe_width", KEY_DOUBLE, OFF (stripe_width_obs), 0, INF, 1, 1,
    NULL },
  { "observe", "sample_every", KEY_DOUBLE, OFF (sample_every), 0, INF, 1, 1,
    NULL },
  { "observe", "snapshots", KEY_SIZE, OFF (snapshots), 0, 1e6, 0, 0, NULL },
  { "observe", "timeseries", KEY_DOUBLE, OFF (timeseries), 0, INF, 0, 1, NULL },
  { "observe", "pressure", KEY_BOOL, OFF (pressure), 0, 0, 0, 0, NULL },
  { "observe", "stress", KEY_BOOL, OFF (stress), 0, 0, 0, 0, NULL },
  { "observe", "wall_sequences", KEY_BOOL, OFF (wall_sequences), 0, 0, 0, 0,
    NULL },
  { "observe", "msd", KEY_BOOL, OFF (msd), 0, 0, 0, 0, NULL },
  { "observe", "vacf", KEY_BOOL, OFF (vacf), 0, 0, 0, 0, NULL },
  { "observe", "corr_time", KEY_DOUBLE, OFF (corr_time), 0, INF, 1, 1, NULL },
  { "observe", "transport_stripe", KEY_DOUBLE, OFF (transport_stripe), 0, INF,
    0, 1, NULL },
  { "observe", "ensemble", KEY_SIZE, OFF (ensemble), 1, 100000, 0, 0, NULL },
  { "observe", "ensemble_relax", KEY_DOUBLE, OFF (ensemble_relax), 0, INF, 0, 1,
    NULL },
  { "observe", "ensemble_profile_time", KEY_DOUBLE, OFF (ensemble_profile_time),
    0, INF, 1, 1, NULL },
};
#define N_KEYS (sizeof scene_keys / sizeof scene_keys[0])

/* Where each key and section was given (0 = not given). */
typedef struct
{
  couette_scene *scene;
  const char *path;
  int line;                 /* line the reader handed to inih last */
  int key_line[N_KEYS];
  char sections[8][32];
  int section_line[8];
  int n_sections;
  couette_status *status;
  int failed;
} parse_ctx;

/* ---- defaults ---- */

static void
scene_defaults (couette_scene *s)
{
  memset (s, 0, sizeof *s);
  s->periodic = SCENE_PERIODIC_X;
  s->radius = 1.0;
  s->mass = 1.0;
  s->inertia_q = 0.4;          /* Walton's sphere, the paper's 1/7, 7/2 */
  s->model = SCENE_MODEL_WALTON;
  s->gas.e_n = 1.0;
  s->gas.e_t = -0.3;
  s->gas.mu = 0.2;
  s->collapse = SCENE_COLLAPSE_STOP;
  s->collapse_dt = 1e-12;
  s->frame = SCENE_FRAME_SYMMETRIC;
  s->backstop = SCENE_BACKSTOP_AUTO;
  s->placement = SCENE_PLACE_RANDOM;
  s->temperature = 1.0;
  s->seed = 1;
  s->engine = SCENE_ENGINE_EDMD;
  s->rebase_every = 100.0;
  s->dem_max_overlap = 0.01;
  s->profiles = 1;
  s->sample_every = 0.5;
  s->corr_time = 100.0;
  s->ensemble = 1;
  s->ensemble_relax = 20.0;
  s->ensemble_profile_time = 100.0;
}

/* ---- small helpers ---- */

static const char *
key_range (const scene_key *k, char *buf, size_t size)
{
  switch (k->type)
    {
    case KEY_BOOL:
      return "yes or no";
    case KEY_UINT64:
      return "an integer 0 .. 2^64-1";
    case KEY_STRING:
      return "a file name";
    case KEY_ENUM:
      {
        size_t i, used = 0;
        buf[0] = '\0';
        for (i = 0; k->words[i]; i++)
          used += (size_t) snprintf (buf + used, used < size ? size - used : 0,
                                     "%s%s", i ? " | " : "one of ", k->words[i]);
        return buf;
      }
    case KEY_SIZE:
      snprintf (buf, size, "an integer %.0f .. %.0f", k->lo, k->hi);
      return buf;
    case KEY_DOUBLE:
      if (isinf (k->lo) && isinf (k->hi))
        snprintf (buf, size, "a finite number");
      else if (isinf (k->hi))
        snprintf (buf, size, "a number %s %g", k->lo_open ? ">" : ">=", k->lo);
      else
        snprintf (buf, size, "a number in %s%g, %g%s", k->lo_open ? "(" : "[",
                  k->lo, k->hi, k->hi_open ? ")" : "]");
      return buf;
    }
  return "";
}

static int
find_key (const char *section, const char *name)
{
  size_t i;
  for (i = 0; i < N_KEYS; i++)
    if (!strcmp (scene_keys[i].section, section)
        && !strcmp (scene_keys[i].name, name))
      return (int) i;
  return -1;
}

static int
section_known (const char *section)
{
  size_t i;
  for (i = 0; i < N_KEYS; i++)
    if (!strcmp (scene_keys[i].section, section))
      return 1;
  return 0;
}

static int
fail_at (parse_ctx *ctx, int line, const char *section, const char *name,
         const char *fmt, ...) __attribute__ ((format (printf, 5, 6)));

static int
fail_at (parse_ctx *ctx, int line, const char *section, const char *name,
         const char *fmt, ...)
{
  char what[COUETTE_STATUS_MSG_MAX / 2];
  va_list ap;

  if (ctx->failed)
    return 0;     /* the first error is the one reported */
  va_start (ap, fmt);
  vsnprintf (what, sizeof what, fmt, ap);
  va_end (ap);
  if (name && !strcmp (name, "*"))
    couette_fail (ctx->status, COUETTE_EINVAL, "%s:%d: [%s]: %s", ctx->path,
                  line, section, what);
  else if (name)
    couette_fail (ctx->status, COUETTE_EINVAL, "%s:%d: %s.%s: %s", ctx->path,
                  line, section, name, what);
  else
    couette_fail (ctx->status, COUETTE_EINVAL, "%s:%d: %s", ctx->path, line,
                  what);
  ctx->failed = 1;
  return 0;
}

static int
parse_double (const char *text, double *value)
{
  char *end;
  errno = 0;
  *value = strtod (text, &end);
  while (isspace ((unsigned char) *end))
    end++;
  return end != text && *end == '\0' && errno == 0 && isfinite (*value);
}

static int
parse_bool (const char *text, int *value)
{
  static const char *const yes[] = { "yes", "true", "on", "1", NULL };
  static const char *const no[] = { "no", "false", "off", "0", NULL };
  int i;
  for (i = 0; yes[i]; i++)
    if (!strcasecmp (text, yes[i]))
      return *value = 1, 1;
  for (i = 0; no[i]; i++)
    if (!strcasecmp (text, no[i]))
      return *value = 0, 1;
  return 0;
}

/* ---- the inih callbacks ---- */

static int remember_section (parse_ctx *ctx, const char *section);

/* inih calls the key handler only for keys, so section headers are seen
 * here: an unknown (even empty) section is an error at its own line. */
static void
note_section_header (parse_ctx *ctx, const char *line)
{
  const char *p = line, *end;
  char name[32];
  size_t len;

  while (isspace ((unsigned char) *p))
    p++;
  if (*p != '[' || ctx->failed)
    return;
  end = strchr (p, ']');
  if (!end)
    return;     /* inih reports the syntax error */
  p++;
  while (p < end && isspace ((unsigned char) *p))
    p++;
  while (end > p && isspace ((unsigned char) end[-1]))
    end--;
  len = (size_t) (end - p);
  if (len >= sizeof name)
    len = sizeof name - 1;
  memcpy (name, p, len);
  name[len] = '\0';
  if (!section_known (name))
    {
      fail_at (ctx, ctx->line, name, "*",
               "unknown section [%s]; allowed: [box], [particles], "
               "[collisions], [walls], [init], [run], [observe]", name);
      return;
    }
  remember_section (ctx, name);
}

/* Each line as inih reads it: the line number of the key the handler sees
 * next is the count of lines read. */
static void
count_line (void *user, const char *line)
{
  parse_ctx *ctx = user;
  ctx->line++;
  note_section_header (ctx, line);
}

static int
remember_section (parse_ctx *ctx, const char *section)
{
  int i;
  for (i = 0; i < ctx->n_sections; i++)
    if (!strcmp (ctx->sections[i], section))
      return 1;
  if (ctx->n_sections < 8)
    {
      snprintf (ctx->sections[ctx->n_sections], sizeof ctx->sections[0], "%s",
                section);
      ctx->section_line[ctx->n_sections++] = ctx->line;
    }
  return 1;
}

static int
store_value (parse_ctx *ctx, const scene_key *k, const char *value)
{
  char range[256];
  void *field = (char *) ctx->scene + k->offset;
  double d;

  key_range (k, range, sizeof range);
  switch (k->type)
    {
    case KEY_DOUBLE:
      if (!parse_double (value, &d))
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "'%s' is not a number; allowed: %s", value, range);
      if (d < k->lo || d > k->hi || (k->lo_open && d == k->lo)
          || (k->hi_open && d == k->hi))
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "%g is out of range; allowed: %s", d, range);
      *(double *) field = d;
      return 1;
    case KEY_SIZE:
      if (!parse_double (value, &d) || d != floor (d))
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "'%s' is not an integer; allowed: %s", value, range);
      if (d < k->lo || d > k->hi)
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "%g is out of range; allowed: %s", d, range);
      if (k->offset == OFF (ensemble))
        *(int *) field = (int) d;
      else
        *(size_t *) field = (size_t) d;
      return 1;
    case KEY_UINT64:
      {
        char *end;
        unsigned long long u;
        errno = 0;
        u = strtoull (value, &end, 10);
        if (end == value || *end != '\0' || errno || value[0] == '-')
          return fail_at (ctx, ctx->line, k->section, k->name,
                          "'%s' is not an integer; allowed: %s", value, range);
        *(uint64_t *) field = (uint64_t) u;
        return 1;
      }
    case KEY_BOOL:
      if (!parse_bool (value, (int *) field))
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "'%s' is not a yes/no value; allowed: %s", value, range);
      return 1;
    case KEY_ENUM:
      {
        int i;
        for (i = 0; k->words[i]; i++)
          if (!strcmp (value, k->words[i]))
            {
              *(int *) field = i;
              return 1;
            }
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "'%s' is not allowed; allowed: %s", value, range);
      }
    case KEY_STRING:
      if (!*value)
        return fail_at (ctx, ctx->line, k->section, k->name,
                        "empty; allowed: %s", range);
      free (*(char **) field);
      *(char **) field = strdup (value);
      return 1;
    }
  return 1;
}

static int
handle_key (void *user, const char *section, const char *name,
            const char *value)
{
  parse_ctx *ctx = user;
  int idx;

  if (ctx->failed)
    return 1;
  if (!name)    /* a section header (INI_CALL_HANDLER_ON_NEW_SECTION) */
    return 1;
  if (!*section)
    return fail_at (ctx, ctx->line, "(none)", name,
                    "key outside any section; keys belong in [box], "
                    "[particles], [collisions], [walls], [init], [run] or "
                    "[observe]");
  if (!section_known (section))
    return fail_at (ctx, ctx->line, section, name,
                    "unknown section [%s]; allowed: [box], [particles], "
                    "[collisions], [walls], [init], [run], [observe]", section);
  remember_section (ctx, section);
  idx = find_key (section, name);
  if (idx < 0)
    {
      char known[512];
      size_t i, used = 0;
      known[0] = '\0';
      for (i = 0; i < N_KEYS; i++)
        if (!strcmp (scene_keys[i].section, section))
          used += (size_t) snprintf (known + used,
                                     used < sizeof known ? sizeof known - used : 0,
                                     "%s%s", used ? ", " : "", scene_keys[i].name);
      return fail_at (ctx, ctx->line, section, name,
                      "unknown key; [%s] allows: %s", section, known);
    }
  if (ctx->key_line[idx])
    return fail_at (ctx, ctx->line, section, name,
                    "given twice (first at line %d); allowed once",
                    ctx->key_line[idx]);
  ctx->key_line[idx] = ctx->line;
  return store_value (ctx, &scene_keys[idx], value);
}

/* ---- cross-key validation ---- */

static int
given (const parse_ctx *ctx, const char *section, const char *name)
{
  int idx = find_key (section, name);
  return idx >= 0 && ctx->key_line[idx];
}

static int
line_of (const parse_ctx *ctx, const char *section, const char *name)
{
  int idx = find_key (section, name), i;
  if (idx >= 0 && ctx->key_line[idx])
    return ctx->key_line[idx];
  for (i = 0; i < ctx->n_sections; i++)
    if (!strcmp (ctx->sections[i], section))
      return ctx->section_line[i];
  return ctx->line;   /* the end of the file */
}

static int
require (parse_ctx *ctx, const char *section, const char *name,
         const char *what)
{
  if (given (ctx, section, name))
    return 1;
  return fail_at (ctx, line_of (ctx, section, name), section, name,
                  "missing; required: %s", what);
}

/* Reject a key that the rest of the scene makes meaningless, rather than
 * ignore it silently. */
static int
forbid (parse_ctx *ctx, const char *section, const char *name, const char *why)
{
  if (!given (ctx, section, name))
    return 1;
  return fail_at (ctx, line_of (ctx, section, name), section, name,
                  "not used %s; remove it", why);
}

static int
validate (parse_ctx *ctx)
{
  couette_scene *s = ctx->scene;
  const int walls = s->periodic == SCENE_PERIODIC_X;
  const double sigma = 2 * s->radius;
  double area, ratio;
  size_t i;

  if (!require (ctx, "box", "Lx", "a number > 0")
      || !require (ctx, "box", "Ly", "a number > 0")
      || !require (ctx, "collisions", "e_n", "a number in [0, 1]")
      || !require (ctx, "run", "time", "a number > 0"))
    return 0;
  if (given (ctx, "particles", "N") == given (ctx, "particles", "area_fraction"))
    return fail_at (ctx, line_of (ctx, "particles", "N"), "particles", "N",
                    given (ctx, "particles", "N")
                    ? "given together with particles.area_fraction; give one"
                    : "missing; required: particles.N or "
                      "particles.area_fraction (one of them)");

  /* Walls only exist in a box periodic in x alone. */
  if (walls)
    {
      if (!require (ctx, "walls", "U", "a number >= 0 (the wall speed)"))
        return 0;
      if (!given (ctx, "walls", "spacing"))
        s->wall_spacing = sigma;   /* touching wall disks */
      if (!given (ctx, "walls", "e_n"))
        s->wall.e_n = s->gas.e_n;
      if (!given (ctx, "walls", "e_t"))
        s->wall.e_t = s->gas.e_t;
      if (!given (ctx, "walls", "mu"))
        s->wall.mu = s->gas.mu;
    }
  else
    for (i = 0; i < N_KEYS; i++)
      if (!strcmp (scene_keys[i].section, "walls")
          && !forbid (ctx, "walls", scene_keys[i].name,
                      "in a fully periodic box (box.periodic = xy has no walls)"))
        return 0;

  if (s->model == SCENE_MODEL_SMOOTH)
    {
      static const char *const why = "by collisions.model = smooth (smooth "
                                     "disks have no tangential impulse)";
      if (!forbid (ctx, "collisions", "e_t", why)
          || !forbid (ctx, "collisions", "mu", why)
          || !forbid (ctx, "walls", "e_t", why)
          || !forbid (ctx, "walls", "mu", why))
        return 0;
      s->gas.e_t = s->wall.e_t = 1.0;
      s->gas.mu = s->wall.mu = 0.0;
    }

  if (s->collapse == SCENE_COLLAPSE_TC && !(s->tc > 0))
    return fail_at (ctx, line_of (ctx, "collisions", "collapse"), "collisions",
                    "collapse", "'tc' needs collisions.tc > 0 (the contact "
                    "duration of the TC model)");

  /* Geometry: the channel must hold at least one disk across. */
  if (walls && s->ly <= 2 * sigma)
    return fail_at (ctx, line_of (ctx, "box", "Ly"), "box", "Ly",
                    "%g leaves no room between the wall disks (radius %g); "
                    "allowed: Ly > %g", s->ly, s->radius, 2 * sigma);
  if (s->lx < sigma || (!walls && s->ly < sigma))
    return fail_at (ctx, line_of (ctx, "box", "Lx"), "box", "Lx",
                    "%g is smaller than a disk diameter %g; allowed: >= %g",
                    s->lx, sigma, sigma);
  if (walls)
    {
      ratio = s->lx / s->wall_spacing;
      if (fabs (ratio - floor (ratio + 0.5)) > 1e-9 * ratio
          || floor (ratio + 0.5) < 1)
        return fail_at (ctx, line_of (ctx, "walls", "spacing"), "walls",
                        "spacing", "%g does not divide box.Lx = %g (Lx/spacing "
                        "= %.6g); allowed: Lx / spacing a whole number, e.g. %g",
                        s->wall_spacing, s->lx, ratio,
                        s->lx / fmax (1.0, floor (ratio + 0.5)));
      /* Two wall disks spaced d apart leave a gap d - sigma: a disk of
       * diameter sigma escapes through it when d >= 2 sigma. */
      s->has_backstop = s->backstop == SCENE_BACKSTOP_YES
                        || (s->backstop == SCENE_BACKSTOP_AUTO
                            && s->wall_spacing >= 2 * sigma);
      if (s->backstop == SCENE_BACKSTOP_NO && s->wall_spacing >= 2 * sigma)
        return fail_at (ctx, line_of (ctx, "walls", "spacing"), "walls",
                        "spacing", "%g lets a disk of diameter %g pass between "
                        "two wall disks, and walls.backstop = no; allowed: "
                        "spacing < %g, or walls.backstop = yes or auto",
                        s->wall_spacing, sigma, 2 * sigma);
    }

  /* Particle number and area fraction, one from the other. */
  area = scene_free_area (s);
  if (given (ctx, "particles", "area_fraction"))
    s->n = (size_t) floor (s->area_fraction * area / (M_PI * s->radius
                                                      * s->radius) + 0.5);
  if (s->n < 1)
    return fail_at (ctx, line_of (ctx, "particles", "area_fraction"),
                    "particles", "area_fraction",
                    "%g gives no disk in this box; allowed: at least one disk",
                    s->area_fraction);
  s->area_fraction = (double) s->n * M_PI * s->radius * s->radius / area;
  if (s->area_fraction >= SCENE_CLOSE_PACKING)
    return fail_at (ctx, line_of (ctx, "particles", "N"), "particles", "N",
                    "%zu disks of radius %g do not fit (area fraction %.4g); "
                    "allowed: area fraction below close packing %.4f, i.e. "
                    "N < %.0f", s->n, s->radius, s->area_fraction,
                    SCENE_CLOSE_PACKING,
                    SCENE_CLOSE_PACKING * area / (M_PI * s->radius * s->radius));

  if (s->placement == SCENE_PLACE_RESTART)
    {
      if (!require (ctx, "init", "restart_file", "a file name (the run "
                    "whose /state to start from)"))
        return 0;
    }
  else if (!forbid (ctx, "init", "restart_file",
                    "unless init.placement = restart"))
    return 0;
  if ((s->msd || s->vacf) && s->corr_time < s->sample_every)
    return fail_at (ctx, line_of (ctx, "observe", "corr_time"), "observe",
                    "corr_time", "%g is shorter than observe.sample_every = %g; "
                    "allowed: >= sample_every", s->corr_time, s->sample_every);
  if (!given (ctx, "observe", "stripe_width"))
    s->stripe_width_obs = 2 * sigma;
  return 1;
}

/* ---- public ---- */

static char *
resolve_beside (const char *scene_path, const char *file)
{
  const char *slash = strrchr (scene_path, '/');
  size_t dir;
  char *out;

  if (file[0] == '/' || !slash)
    return strdup (file);
  dir = (size_t) (slash - scene_path) + 1;
  out = malloc (dir + strlen (file) + 1);
  if (out)
    {
      memcpy (out, scene_path, dir);
      strcpy (out + dir, file);
    }
  return out;
}

couette_scene *
scene_parse (const char *text, const char *path, couette_status *status)
{
  couette_scene *s = calloc (1, sizeof *s);
  parse_ctx ctx;
  ini_text stream = { text, 0, count_line, NULL, 0, 0 };
  int rc;

  if (!s)
    {
      couette_fail (status, COUETTE_ENOMEM, "out of memory");
      return NULL;
    }
  scene_defaults (s);
  memset (&ctx, 0, sizeof ctx);
  ctx.scene = s;
  ctx.path = path;
  ctx.status = status;
  stream.user = &ctx;
  rc = ini_parse_stream (ini_text_read, &stream, handle_key, &ctx);
  if (!ctx.failed && stream.overlong)
    fail_at (&ctx, stream.overlong, NULL, NULL,
             "the line is longer than %d characters, the most a scene "
             "line may have (a restart_file may be named relative to the "
             "scene's folder)", stream.line_max);
  if (!ctx.failed && rc > 0)
    fail_at (&ctx, rc, NULL, NULL,
             "syntax error: expected '[section]', 'key = value' or a "
             "comment (';' or '#')");
  if (!ctx.failed && rc < 0)
    couette_fail (status, COUETTE_ENOMEM, "%s: out of memory", path),
      ctx.failed = 1;
  if (!ctx.failed)
    validate (&ctx);
  if (!ctx.failed)
    {
      s->path = strdup (path);
      s->text = strdup (text);
      if (s->restart_file)
        {
          char *full = resolve_beside (path, s->restart_file);
          free (s->restart_file);
          s->restart_file = full;
        }
      if (!s->path || !s->text)
        {
          couette_fail (status, COUETTE_ENOMEM, "out of memory");
          ctx.failed = 1;
        }
    }
  if (ctx.failed)
    {
      scene_free (s);
      return NULL;
    }
  return s;
}

couette_scene *
scene_load (const char *path, couette_status *status)
{
  FILE *f = fopen (path, "rb");
  char *text = NULL;
  size_t size = 0, cap = 0, got;
  couette_scene *s;

  if (!f)
    {
      couette_fail (status, COUETTE_ENOINPUT, "%s: %s", path, strerror (errno));
      return NULL;
    }
  do
    {
      if (size + 4096 + 1 > cap)
        {
          char *bigger;
          cap = 2 * cap + 4096 + 1;
          bigger = realloc (text, cap);
          if (!bigger)
            {
              free (text);
              fclose (f);
              couette_fail (status, COUETTE_ENOMEM, "out of memory");
              return NULL;
            }
          text = bigger;
        }
      got = fread (text + size, 1, 4096, f);
      size += got;
    }
  while (got == 4096);
  if (ferror (f))
    {
      couette_fail (status, COUETTE_ENOINPUT, "%s: read error", path);
      fclose (f);
      free (text);
      return NULL;
    }
  fclose (f);
  text[size] = '\0';
  if (strlen (text) != size)
    {
      free (text);
      couette_fail (status, COUETTE_EINVAL,
                    "%s: not a scene file (it contains NUL bytes)", path);
      return NULL;
    }
  s = scene_parse (text, path, status);
  free (text);
  return s;
}

couette_scene *
scene_default (couette_status *status)
{
  static const char paper_cell[] =
    "; the paper's cell (Sasvari, Kertesz, Wolf, Sec. II)\n"
    "[box]\nLx = 40\nLy = 40\n"
    "[particles]\nN = 240\n"
    "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n"
    "[walls]\nU = 5\n"
    "[run]\ntime = 2000\nrelax = 500\n";
  return scene_parse (paper_cell, "(built-in paper cell)", status);
}

int
scene_validate (couette_scene *scene, couette_status *status)
{
  /* Re-run the rules on a scene built in code, treating every key as
   * given: simplest is to reparse its text when it has one. */
  couette_scene *copy;

  if (!scene->text)
    return couette_fail (status, COUETTE_EINVAL,
                         "scene has no text to validate");
  copy = scene_parse (scene->text, scene->path ? scene->path : "(scene)",
                      status);
  if (!copy)
    return status ? status->code : COUETTE_EINVAL;
  scene_free (copy);
  return 0;
}

void
scene_free (couette_scene *scene)
{
  if (!scene)
    return;
  free (scene->restart_file);
  free (scene->path);
  free (scene->text);
  free (scene);
}

void
scene_fields (const couette_scene *s, scene_field_table *t)
{
  t->n = 0;
  for (size_t k = 0; k < N_KEYS && t->n < SCENE_FIELDS_MAX; k++)
    {
      const scene_key *key = &scene_keys[k];
      const char *field = (const char *) s + key->offset;
      couette_field *f = &t->f[t->n];
      double *v = &t->value[t->n];
      int repeated = 0;
      for (size_t j = 0; j < k; j++)
        repeated |= !strcmp (scene_keys[j].name, key->name);
      if (repeated)
        snprintf (t->name[t->n], sizeof t->name[t->n], "%s_%s", key->section, key->name);
      else
        snprintf (t->name[t->n], sizeof t->name[t->n], "%s", key->name);
      *f = (couette_field) { t->name[t->n], FIELD_SCALAR, v, 1, 0 };
      switch (key->type)
        {
        case KEY_DOUBLE:
          *v = *(const double *) field;
          break;
        case KEY_SIZE:
          *v = key->offset == OFF (ensemble) ? *(const int *) field
                                             : (double) *(const size_t *) field;
          break;
        case KEY_BOOL:
          *v = *(const int *) field;
          break;
        case KEY_UINT64:
          f->type = FIELD_COUNT;
          f->pointer = (void *) field;
          break;
        case KEY_ENUM:
          f->type = FIELD_TEXT;
          f->pointer = (void *) key->words[*(const int *) field];
          f->count = 0;
          break;
        case KEY_STRING:
          if (!*(char *const *) field)
            continue;
          f->type = FIELD_TEXT;
          f->pointer = *(char *const *) field;
          f->count = 0;
          break;
        }
      t->n++;
    }
}

size_t
scene_key_count (void)
{
  return N_KEYS;
}

static scene_key_role
key_role (const couette_scene *s, const scene_key *key)
{
  const int tangential = !strcmp (key->name, "e_t") || !strcmp (key->name, "mu");
  if (key->offset == OFF (area_fraction))
    return SCENE_KEY_DERIVED;
  if (!strcmp (key->section, "walls") && s->periodic == SCENE_PERIODIC_XY)
    return SCENE_KEY_UNUSED;
  if (tangential && s->model == SCENE_MODEL_SMOOTH)
    return SCENE_KEY_UNUSED;
  if (key->type == KEY_STRING
      && !*(char *const *) ((const char *) s + key->offset))
    return SCENE_KEY_UNUSED;
  return SCENE_KEY_SET;
}

void
scene_key_show (const couette_scene *s, size_t i, scene_key_view *view)
{
  const scene_key *key = &scene_keys[i];
  const char *field = (const char *) s + key->offset;
  const size_t size = sizeof view->value;

  view->section = key->section;
  view->name = key->name;
  view->role = key_role (s, key);
  view->value[0] = '\0';
  switch (key->type)
    {
    case KEY_DOUBLE:
      /* the shortest text that reads back as the same double */
      for (int digits = 15; digits <= 17; digits++)
        {
          snprintf (view->value, size, "%.*g", digits, *(const double *) field);
          if (strtod (view->value, NULL) == *(const double *) field)
            break;
        }
      break;
    case KEY_SIZE:
      if (key->offset == OFF (ensemble))
        snprintf (view->value, size, "%d", *(const int *) field);
      else
        snprintf (view->value, size, "%zu", *(const size_t *) field);
      break;
    case KEY_UINT64:
      snprintf (view->value, size, "%" PRIu64, *(const uint64_t *) field);
      break;
    case KEY_BOOL:
      snprintf (view->value, size, "%s", *(const int *) field ? "yes" : "no");
      break;
    case KEY_ENUM:
      snprintf (view->value, size, "%s", key->words[*(const int *) field]);
      break;
    case KEY_STRING:
      if (*(char *const *) field)
        snprintf (view->value, size, "%s", *(char *const *) field);
      break;
    }
}

double
scene_sigma (const couette_scene *scene)
{
  return 2 * scene->radius;
}

double
scene_free_area (const couette_scene *scene)
{
  if (scene->periodic == SCENE_PERIODIC_XY)
    return scene->lx * scene->ly;
  return scene->lx * (scene->ly - 1.5 * scene->radius);
}

double
scene_wall_speed (const couette_scene *scene, int upper)
{
  if (scene->frame == SCENE_FRAME_LOWER_AT_REST)
    return upper ? 2 * scene->wall_u : 0.0;
  return upper ? scene->wall_u : -scene->wall_u;
}

size_t
scene_wall_disks (const couette_scene *scene)
{
  if (scene->periodic != SCENE_PERIODIC_X)
    return 0;
  return (size_t) floor (scene->lx / scene->wall_spacing + 0.5);
}
