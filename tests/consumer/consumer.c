/* consumer.c - a program that uses an installed libdragon (pkg-config or
 * find_package): the head at t = 300 s, and the headers' and the library's
 * versions (which must agree). */
#include <dragon.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    dragon_model_t m = dragon_model_default();
    dragon_state_t *st = dragon_state_alloc(m.benches);
    if (!st || dragon_state_at_time(&m, 300.0, st) != DRAGON_OK) return 1;
    if (strcmp(dragon_version(), DRAGON_VERSION_STRING) != 0) {
        fprintf(stderr, "headers %s, library %s\n", DRAGON_VERSION_STRING, dragon_version());
        return 1;
    }
    printf("head at 300 s: (%.6f, %.6f), libdragon %s\n", st->x[0], st->y[0], dragon_version());
    dragon_state_free(st);
    return 0;
}
