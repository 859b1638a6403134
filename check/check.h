/* check.h - dragon-check: the independent re-check of dragon-verify's certificates.
 *
 * Guarantee. ACCEPTED means: from the claim's exact decimal texts (read by
 * libdragon's case loader, nothing else of libdragon) this program re-derived, in
 * MPFI interval arithmetic (outward-rounded MPFR intervals), an enclosure of every
 * quantity the verdict rests on, and the verdict follows from those enclosures by
 * comparisons of interval ends. The certificate only steers: its hints say where
 * to look for each root; a wrong hint can make a check fail (REJECTED), never pass.
 * Nothing here includes or links verify/ (the search it checks), and no double is
 * trusted: doubles appear only as hints and as the radii of trial intervals.
 *
 * Certificate format 1 (docs/design.md, "Certificates"): a JSON object with
 *   "format": "dragon-certificate", "version": 1, "kind", "verdict",
 *   "case": the claim file's text, and per kind the data to re-check it.
 */
#ifndef DRAGON_CHECK_H
#define DRAGON_CHECK_H
#include <jansson.h>
#include <mpfi.h>
#include <dragon.h>

/* working precision (bits) of every enclosure */
#define CHECK_PREC 128

typedef struct check_result {
    int accepted;     /* 1: ACCEPTED; 0: REJECTED */
    char why[1024];   /* the first step that failed, or what was shown */
} check_result;

/* A state claim on the spiral (claim kind "state", no path): every claimed
   position and speed within the tolerance (CERTIFIED), or the named one outside
   it (REFUTED). cert: the certificate object; c: its loaded case. */
void check_state(const json_t *cert, const dragon_case_t *c, check_result *r);

/* set x to an interval holding the decimal text s; 0 if s is no decimal */
int check_decimal(mpfi_t x, const char *s);

/* The troupe on the spiral at the claim's instant (state.c): every handle's angle,
   position and speed enclosed, from the hints' angles ("hints": {"theta": [...]}),
   and the model's numbers the benches need. */
typedef struct check_troupe {
    int n;                 /* handles (benches + 1) */
    mpfi_t *th, *x, *y, *sp;
    mpfi_t inset;          /* the handle inset */
    mpfi_t *half_len;      /* per bench: d_k / 2 + inset (half its length) */
    mpfi_t *half_wid;      /* per bench: half its width */
} check_troupe;
/* 1 when enclosed; else 0 with why (the first step that failed). Clear it either way. */
int check_troupe_at(const dragon_case_t *c, const json_t *hints, check_troupe *t, char *why, size_t nwhy);
void check_troupe_clear(check_troupe *t);

/* A collision_at claim on the spiral: benches k and m at the instant overlap (an
   interior point of both, the witness's) or are apart (a separating axis among
   their four edge normals), as the verdict says (collision.c). */
void check_collision_at(const json_t *cert, const dragon_case_t *c, check_result *r);

#endif
