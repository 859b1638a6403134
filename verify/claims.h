// claims.h - deciding one claim file: CERTIFIED, REFUTED (with a proven witness)
// or UNDECIDED (with the reason and what would decide it).
#ifndef DRAGON_VERIFY_CLAIMS_H
#define DRAGON_VERIFY_CLAIMS_H
#include <cmath>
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
    /// Read and add to the run's store of proven ranges (reuse.h, when the program
    /// turned it on); false: this claim is proven on its own, whatever ran before it.
    bool reuse = true;
    /// The sweeps' time shift of alike benches (boxes.h); false: every pair proven on
    /// every box, for certificates.
    bool time_shift = true;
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
    /// members the certificate adds (certificate.h): "sweeps":[...] when the verdict
    /// rests on spiral sweeps; empty otherwise
    std::string cert_json;
};

Outcome decide_case(const dragon_case_t &c, const Options &opt);

/// --tighten and each point of an atlas: what the bracket must achieve, and what the
/// solver said besides the verdict.
struct TightenInfo {
    std::string tolerance = "1e-12";  ///< in: the bracket's largest width (a decimal in (0, 1])
    bool no_answer = false;           ///< out: the solver finds no answer at this model (no collision before the head
                                      ///< leaves the model, no speed peak): its finding, not proven (why: the sentence)
    bool within = false;              ///< out: CERTIFIED and hi - lo <= tolerance, exactly
    double solver = NAN;              ///< out: libdragon's double answer (its bracket's midpoint); NaN if none
    int pair[2] = {-1, -1};           ///< out: the solver's colliding pair; for max_head_speed pair[0] is the limiting handle
};

/// --tighten: for a first_collision, min_pitch, max_head_speed or uturn case, replace the
/// claim by one of width at most info->tolerance (default 1e-12) around a high-precision
/// candidate (the solver's bracket, rounded outward at 9 or 10 decimals, when there is
/// none), decide that, and report the certified interval. The case's model is kept; its
/// claimed value is not used and may be absent (an atlas point). *interval receives
/// "[a, b]" when certified. When the solver finds no answer at the model (no collision
/// before the head leaves it, no speed peak) the outcome is UNDECIDED with
/// info->no_answer set; a solver range that misses the minimum pitch is UNDECIDED.
Outcome tighten_case(const dragon_case_t &c, const Options &opt, std::string *interval, TightenInfo *info = nullptr);

std::string json_escape(const std::string &s);

}  // namespace dv
#endif
