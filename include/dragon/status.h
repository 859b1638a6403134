/* dragon/status.h - the one status enum every libdragon routine returns. */
#ifndef DRAGON_STATUS_H
#define DRAGON_STATUS_H
#ifdef __cplusplus
extern "C" {
#endif

typedef enum dragon_status {
    DRAGON_OK = 0,      /**< success */
    DRAGON_E_INVAL,     /**< an argument is invalid (NaN, out of range, NULL) */
    DRAGON_E_DOMAIN,    /**< outside the model's domain (head past the centre,
                             handle more than half a turn behind the previous) */
    DRAGON_E_NOCONV,    /**< an iteration did not reach its tolerance */
    DRAGON_E_NOMEM,     /**< memory allocation failed */
    DRAGON_E_IO,        /**< a file could not be read or written */
    DRAGON_E_PARSE,     /**< a case file is malformed (see dragon_error_t) */
    DRAGON_E_NOTFOUND   /**< the searched event does not occur in the range */
} dragon_status;

/** A static, human-readable description of @p s (never NULL). */
const char *dragon_strerror(dragon_status s);

#ifdef __cplusplus
}
#endif
#endif
