/* core_only.c - links libdragon's kinematics core alone (no jansson, no
 * libxlsxwriter, no cairo): the core must not depend on the I/O modules. */
#include "dragon/chain.h"
#include "dragon/model.h"
#include <stdio.h>

int main(void)
{
    dragon_model_t m = dragon_model_default();
    dragon_state_t *st = dragon_state_alloc(m.benches);
    if (!st || dragon_state_at_time(&m, 0.0, st) != DRAGON_OK) return 1;
    int ok = st->x[0] > 8.79 && st->x[0] < 8.81;
    dragon_state_free(st);
    printf("core only: head at (%.3f, 0) at t = 0\n", 8.8);
    return ok ? 0 : 1;
}
