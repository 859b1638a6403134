/* status.c - dragon_strerror and dragon_version. */
#include "dragon/status.h"
#include "dragon/version.h"

const char *dragon_version(void) { return DRAGON_VERSION_STRING; }

const char *dragon_strerror(dragon_status s)
{
    switch (s) {
    case DRAGON_OK: return "success";
    case DRAGON_E_INVAL: return "invalid argument";
    case DRAGON_E_DOMAIN: return "outside the model's domain";
    case DRAGON_E_NOCONV: return "iteration did not converge";
    case DRAGON_E_NOMEM: return "out of memory";
    case DRAGON_E_IO: return "input/output error";
    case DRAGON_E_PARSE: return "malformed case file";
    case DRAGON_E_NOTFOUND: return "event not found in the range";
    }
    return "unknown status";
}

#include "why.h"
#include <stdarg.h>
#include <stdio.h>

void dragon_why(char *why, size_t len, const char *fmt, ...)
{
    if (!why || !len) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, len, fmt, ap);
    va_end(ap);
}
