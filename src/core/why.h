/* why.h - internal to libdragon: the one way a routine fills its caller's
 * "why" buffer (a sentence; a NULL or empty buffer is allowed and ignored). */
#ifndef DRAGON_SRC_WHY_H
#define DRAGON_SRC_WHY_H
#include <stddef.h>

void dragon_why(char *why, size_t len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
