// decimal.h - the one place where the verifier reads numbers: the exact decimal
// texts of a case file (never their doubles), their exact sums, and their
// enclosures in balls.
//
// Contract: every number a proof uses comes through need_decimal (or
// ball_from_decimal, whose result the caller must check). A text that is not a
// decimal never becomes a value: need_decimal throws DecimalError, and
// decide_case turns that into UNDECIDED with the field's name -- no verdict is
// ever drawn from a number the verifier could not read exactly.
#ifndef DRAGON_VERIFY_DECIMAL_H
#define DRAGON_VERIFY_DECIMAL_H
#include <arb.h>
#include <gmp.h>
#include <stdexcept>
#include <string>
#include <dragon.h>

namespace dv {

/// An exact decimal (digits, optional '.', optional exponent; JSON's number
/// grammar and a little more) enclosed in a ball at prec bits: the ball contains
/// the exact rational. False (out untouched or indeterminate) if the text is
/// empty or not a number.
bool ball_from_decimal(arb_t out, const char *text, slong prec);

/// The text as m * 10^e exactly; false if it is not a plain decimal or its
/// exponent is beyond +-100000 (such a text is refused, not rounded).
bool parse_decimal(const char *s, mpz_t m, long &e);

/// The text of m * 10^e (exact): digits, a point before the last -e of them; trim:
/// drop trailing zeros of the fraction (and a bare point). The one place a decimal
/// text is written.
std::string decimal_text(const mpz_t m, long e, bool trim);

/// Exact a + sign * b of two decimal texts, as a decimal text; "" if either is
/// not a plain decimal.
std::string decimal_add(const char *a, const char *b, int sign);

/// The one text of a decimal's exact value: equal values give equal texts
/// ("300", "300.0", "3e2" and "300.000" all give "300"; "-0" gives "0"), so
/// decimals compare exactly by their canonical texts. "" if not a plain decimal.
std::string decimal_canonical(const char *a);

/// The sign of a * k - b (-1, 0, +1), exactly, for decimal texts a, b and an
/// integer k; *ok false (0 returned) when a or b is not a plain decimal.
int decimal_cmp_scaled(const char *a, long k, const char *b, bool *ok);

/// Exact (a + b) / 2 and (b - a) / 2 of two decimal texts ("" on failure).
std::string decimal_midpoint(const char *a, const char *b);
std::string decimal_halfwidth(const char *a, const char *b);

/// A decimal with j fraction digits (0 <= j <= 60) at or below every point of
/// x (dir < 0) or at or above (dir > 0): outward rounding of a ball to a text,
/// exact (fmpz arithmetic). "" when x is not finite.
std::string decimal_round(const arb_t x, int j, int dir);

/// A number of a case that a proof needs but cannot read exactly.
struct DecimalError : std::runtime_error {
    std::string field;
    DecimalError(const std::string &f, const std::string &what) : std::runtime_error(what), field(f) {}
};

/// out := the exact value of n (a ball at prec bits), or throw DecimalError naming
/// field when n has no exact text or the text is not a decimal.
void need_decimal(arb_t out, const dragon_number_t &n, const char *field, slong prec);
/// The same for a text the verifier made itself (sums of claim decimals, candidates).
void need_decimal(arb_t out, const std::string &text, const char *what, slong prec);

}  // namespace dv
#endif
