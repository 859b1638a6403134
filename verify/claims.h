// claims.h - deciding one claim file: CERTIFIED, REFUTED (with a proven witness)
// or UNDECIDED (with the reason and what would decide it).
#ifndef DRAGON_VERIFY_CLAIMS_H
#define DRAGON_VERIFY_CLAIMS_H
#include <string>
#include <dragon.h>

namespace dv {

enum class Verdict { CERTIFIED, REFUTED, UNDECIDED };
const char *verdict_name(Verdict v);

struct Progress;
struct Options {
    double budget_seconds = 600;  ///< per case
    long max_prec = 1024;         ///< precision escalation stops here (bits)
    Progress *progress = nullptr; ///< where the sweeps report how far they got (progress.h); none if null
};

struct Outcome {
    Verdict verdict = Verdict::UNDECIDED;
    std::string sentence;      ///< one sentence with the numbers that decided it
    std::string witness_json;  ///< the certificate ("null" if none)
    double seconds = 0;
    long prec_used = 0;
};

Outcome decide_case(const dragon_case_t &c, const Options &opt);

/// --tighten: for a first_collision or min_pitch case, replace the claim by the
/// tightest one the solver's bracket suggests (its ends rounded outward at 9
/// decimals for first_collision, 10 for min_pitch), decide that, and report the certified interval. The case's model
/// is kept; its claimed numbers are not used. *interval receives "[a, b]" when
/// certified.
Outcome tighten_case(const dragon_case_t &c, const Options &opt, std::string *interval);

std::string json_escape(const std::string &s);

}  // namespace dv
#endif
