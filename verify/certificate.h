// certificate.h - what --certificates DIR writes per claim: the verdict, its witness,
// and what dragon-check (check/) needs to re-check it without search.
//
// Format 1 (docs/design.md, "Certificates"): {"format": "dragon-certificate",
// "version": 1, "id", "file", "kind", "verdict", "reason", "witness", "case": the
// claim file's text, "checkable": whether dragon-check re-checks this kind yet} and
// per kind:
//   state and collision_at on the spiral: "hints": {"theta": [every handle's angle,
//   as the solver has it]}; a REFUTED state also "refuted": {"handle", "quantity"}
//   (a value proven outside); collision_at's overlap point is the witness's.
//   on a path (a state on the U-turn or the model's, collision_at on the model's):
//   "hints": {"s": [every handle's arc length]}.
//   safe_until and first_collision on the spiral: "sweeps": [{"until", "from", "ex",
//   "only", "boxes": [[lo, hi, how], ...]}], the SAFE sweeps of the proof with their
//   boxes of head angles (exact doubles in hexadecimal; Outcome::cert_json); min_pitch
//   "pitch_boxes" and "pitch_sweeps". On a path (safe_until, first_collision,
//   max_head_speed): "covers": [{"of": "collisions" | "ratios", "ex", "only", "boxes":
//   [[a, b], ...]}], the proven covers with their boxes of head positions (arc lengths,
//   exact doubles in hexadecimal, ascending); an overlap or an excess: the witness.
// With --certificates no claim reuses another's proof (main.cpp, audit.cpp): each holds all of it.
// Hints only steer the checker's root search: nothing in them is trusted.
#ifndef DRAGON_VERIFY_CERTIFICATE_H
#define DRAGON_VERIFY_CERTIFICATE_H
#include <string>
#include <dragon.h>
#include "claims.h"

namespace dv {

/// The file name of a claim's certificate in DIR: its id with no folder part (a slash or a backslash
/// becomes _) and not hidden (a leading . becomes _), then ".json".
std::string certificate_name(const std::string &id);

/// The certificate's JSON text (one line and a newline). case_text: the claim file's text.
std::string certificate_json(const dragon_case_t &c, const std::string &file, const std::string &case_text,
                             const Outcome &o);

}  // namespace dv
#endif
