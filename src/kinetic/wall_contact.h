/* couette: which contact density the bumpy-wall conditions give the gas
 * at its wall (src/kinetic/wall.h; doc/errata.md, Jenkins-Richman 13).
 *
 *   paper    rho chi with chi = 2 nu g0 (Jenkins and Richman as the paper
 *            uses them): the wall's normal push (1 + e_n)/2 rho chi T is
 *            the collisional pressure alone
 *   balance  rho chi_w = 2 p / ((1 + e_n) T), p the row's pressure at the
 *            wall: the push is the gas's whole pressure, as normal
 *            momentum balance demands; the same as paper for the dense
 *            row up to the factor 2 / (1 + e_n)  */
#ifndef COUETTE_KINETIC_WALL_CONTACT_H
#define COUETTE_KINETIC_WALL_CONTACT_H

typedef enum { WALL_CONTACT_PAPER = 0, WALL_CONTACT_BALANCE } wall_contact;

/* The contact named NAME into *OUT: 0, or -1 for an unknown name. */
int wall_contact_find (const char *name, wall_contact *out);
const char *wall_contact_name (wall_contact c);
/* "paper, balance", for messages. */
const char *wall_contact_names (void);

#endif
