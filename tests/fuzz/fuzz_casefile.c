/* fuzz_casefile.c - libFuzzer target for the claim-file loader. Any input must
 * either load or give DRAGON_E_PARSE with a filled error record; never crash,
 * leak or read out of bounds. Build and run: bash tests/fuzz/run.sh [SECONDS] */
#include <dragon.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    dragon_case_t c;
    dragon_error_t e;
    dragon_status s = dragon_case_load_string((const char *)data, size, "fuzz.json", &c, &e);
    if (s == DRAGON_OK) {
        if (c.id[0] == 0) abort(); /* a loaded case always has an id */
        dragon_case_free(&c);
    } else {
        if (s != DRAGON_E_PARSE) abort();
        if (e.text[0] == 0) abort(); /* every error says what is wrong */
        char buf[1024];
        dragon_error_format(&e, buf, sizeof buf);
    }
    return 0;
}
