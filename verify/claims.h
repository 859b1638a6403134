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
    /// CERTIFIED claims of an interval (first_collision, min_pitch, max_head_speed,
    /// uturn): the claimed interval [value - tolerance, value + tolerance], proven,
    /// as exact decimal texts (min_pitch's excludes its low end: the least feasible
    /// pitch is in (lo, hi]); empty otherwise.
    std::string bracket_lo, bracket_hi;
    double seconds = 0;        ///< wall time of the whole claim (main sets it around --tighten too)
    std::string reused_from;   ///< ids of the earlier claims of this run whose proofs it used (reuse.h), comma-separated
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
