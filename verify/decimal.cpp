// decimal.cpp - exact decimal texts (decimal.h).
#include "decimal.h"
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <flint/fmpz.h>

namespace dv {

bool ball_from_decimal(arb_t out, const char *text, slong prec)
{
    if (!text || !*text) return false;
    mpz_t m;
    long e;
    mpz_init(m);
    bool ok = parse_decimal(text, m, e);
    if (ok) {
        // the decimal is the rational m 10^e exactly: m 10^e (an integer, rounded once)
        // or m / 10^-e (Arb's quotient of two exact integers), a ball that contains it.
        // (arb_set_str gives such a ball too, by a power of ten in balls: a workbook's
        // 200k values made it a tenth of the check.)
        fmpz_t M, P;
        fmpz_init(M);
        fmpz_init(P);
        fmpz_set_mpz(M, m);
        fmpz_ui_pow_ui(P, 10, (ulong)(e < 0 ? -e : e));
        if (e >= 0) {
            fmpz_mul(M, M, P);
            arb_set_round_fmpz(out, M, prec);
        } else {
            arb_fmpz_div_fmpz(out, M, P, prec);
        }
        fmpz_clear(M);
        fmpz_clear(P);
        ok = arb_is_finite(out);
    }
    mpz_clear(m);
    return ok;
}

bool parse_decimal(const char *s, mpz_t m, long &e)
{
    std::string digits;
    bool neg = false, dot = false, any = false;
    long frac = 0, ex = 0;
    const char *p = s;
    if (*p == '-' || *p == '+') neg = *p++ == '-';
    for (; *p && *p != 'e' && *p != 'E'; ++p) {
        if (*p == '.') { if (dot) return false; dot = true; continue; }
        if (*p < '0' || *p > '9') return false;
        digits += *p;
        any = true;
        if (dot) ++frac;
    }
    if (!any) return false;
    if (*p) {
        // an exponent is digits after an optional sign ("1e 5" is no number: strtol
        // would skip the space)
        const char *d = p + 1 + (p[1] == '+' || p[1] == '-');
        if (*d < '0' || *d > '9') return false;
        char *end;
        errno = 0;
        ex = std::strtol(p + 1, &end, 10);
        if (*end || end == p + 1 || errno || ex > 100000 || ex < -100000) return false;
    }
    mpz_set_str(m, digits.c_str(), 10);
    if (neg) mpz_neg(m, m);
    e = ex - frac;
    return true;
}

std::string decimal_text(const mpz_t m, long e, bool trim)
{
    mpz_t a;
    mpz_init(a);
    mpz_abs(a, m);
    const bool neg = mpz_sgn(m) < 0;
    char *d = mpz_get_str(nullptr, 10, a);
    std::string digits(d), out;
    free(d);
    mpz_clear(a);
    if (e >= 0) {
        out = digits + std::string((size_t)e, '0');
    } else {
        size_t f = (size_t)(-e);
        if (digits.size() <= f) digits = std::string(f - digits.size() + 1, '0') + digits;
        out = digits.substr(0, digits.size() - f) + "." + digits.substr(digits.size() - f);
        if (trim) {
            while (!out.empty() && out.back() == '0') out.pop_back();
            if (!out.empty() && out.back() == '.') out.pop_back();
        }
    }
    bool zero = out.find_first_not_of("0.") == std::string::npos;
    return neg && !zero ? "-" + out : out;
}

// Claims are decimals, so their sums and differences are decimals too.
std::string decimal_add(const char *a, const char *b, int sign)
{
    mpz_t ma, mb;
    mpz_init(ma);
    mpz_init(mb);
    long ea, eb;
    std::string out;
    if (parse_decimal(a, ma, ea) && parse_decimal(b, mb, eb)) {
        long e = std::min(ea, eb);
        mpz_t t;
        mpz_init(t);
        mpz_ui_pow_ui(t, 10, (unsigned long)(ea - e));
        mpz_mul(ma, ma, t);
        mpz_ui_pow_ui(t, 10, (unsigned long)(eb - e));
        mpz_mul(mb, mb, t);
        if (sign < 0) mpz_sub(ma, ma, mb); else mpz_add(ma, ma, mb);
        mpz_clear(t);
        out = decimal_text(ma, e, true);
    }
    mpz_clear(ma);
    mpz_clear(mb);
    return out;
}

std::string decimal_canonical(const char *a) { return decimal_add(a, "0", +1); }

int decimal_cmp_scaled(const char *a, long k, const char *b, bool *ok)
{
    mpz_t ma, mb;
    mpz_init(ma);
    mpz_init(mb);
    long ea, eb;
    int r = 0;
    bool good = parse_decimal(a, ma, ea) && parse_decimal(b, mb, eb);
    if (good) {
        // a k - b = (ma k 10^(ea - e) - mb 10^(eb - e)) 10^e with e = min(ea, eb)
        long e = std::min(ea, eb);
        mpz_t t;
        mpz_init(t);
        mpz_mul_si(ma, ma, k);
        mpz_ui_pow_ui(t, 10, (unsigned long)(ea - e));
        mpz_mul(ma, ma, t);
        mpz_ui_pow_ui(t, 10, (unsigned long)(eb - e));
        mpz_mul(mb, mb, t);
        r = mpz_cmp(ma, mb);
        r = r < 0 ? -1 : r > 0 ? 1 : 0;
        mpz_clear(t);
    }
    if (ok) *ok = good;
    mpz_clear(ma);
    mpz_clear(mb);
    return r;
}

namespace {
// 5 * x / 10 exactly: halves of decimals are decimals
std::string decimal_half(const std::string &x)
{
    if (x.empty()) return "";
    mpz_t m;
    mpz_init(m);
    long e;
    std::string out;
    if (parse_decimal(x.c_str(), m, e)) {
        mpz_mul_ui(m, m, 5);
        char *t = mpz_get_str(nullptr, 10, m);
        out = decimal_add((std::string(t) + "e" + std::to_string(e - 1)).c_str(), "0", +1);
        free(t);
    }
    mpz_clear(m);
    return out;
}
}  // namespace

std::string decimal_midpoint(const char *a, const char *b) { return decimal_half(decimal_add(a, b, +1)); }
std::string decimal_halfwidth(const char *a, const char *b) { return decimal_half(decimal_add(b, a, -1)); }

void need_decimal(arb_t out, const dragon_number_t &n, const char *field, slong prec)
{
    if (!n.text[0])
        throw DecimalError(field, std::string(field) + " has no exact decimal text (the loader did not find where it is written)");
    if (!ball_from_decimal(out, n.text, prec))
        throw DecimalError(field, std::string(field) + " = '" + n.text + "' is not a decimal number the verifier can read exactly");
}

void need_decimal(arb_t out, const std::string &text, const char *what, slong prec)
{
    if (!ball_from_decimal(out, text.c_str(), prec))
        throw DecimalError(what, std::string(what) + " = '" + text + "' is not a decimal number the verifier can read exactly");
}

std::string decimal_round(const arb_t x, int j, int dir)
{
    if (!arb_is_finite(x) || j < 0 || j > 60) return "";
    // n = floor(lower(x) 10^j) or ceil(upper(x) 10^j), exactly: the bound is an
    // exact arf, 10^j an exact integer, and the product is formed exactly
    arf_t b;
    arf_init(b);
    if (dir < 0) arb_get_lbound_arf(b, x, ARF_PREC_EXACT);
    else arb_get_ubound_arf(b, x, ARF_PREC_EXACT);
    fmpz_t p10, n;
    fmpz_init(p10);
    fmpz_init(n);
    fmpz_ui_pow_ui(p10, 10, (ulong)j);
    arf_mul_fmpz(b, b, p10, ARF_PREC_EXACT, ARF_RND_DOWN);
    if (dir < 0) arf_get_fmpz(n, b, ARF_RND_FLOOR);
    else arf_get_fmpz(n, b, ARF_RND_CEIL);
    mpz_t z;
    mpz_init(z);
    fmpz_get_mpz(z, n);
    std::string out = decimal_text(z, -(long)j, false);
    mpz_clear(z);
    fmpz_clear(p10);
    fmpz_clear(n);
    arf_clear(b);
    return out;
}

}  // namespace dv
