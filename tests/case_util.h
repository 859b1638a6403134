// case_util.h - what the verifier's test suites share: a case loaded from text
// (the test fails, naming the place, if it does not load) and the head's angle
// at a time in doubles.
#ifndef DRAGON_TESTS_CASE_UTIL_H
#define DRAGON_TESTS_CASE_UTIL_H
#include <boost/test/unit_test.hpp>
#include <string>
#include <dragon.h>

inline dragon_case_t load(const std::string &t)
{
    dragon_case_t c;
    dragon_error_t e;
    char buf[1024];
    BOOST_REQUIRE_MESSAGE(dragon_case_load_string(t.data(), t.size(), "x", &c, &e) == DRAGON_OK,
                          dragon_error_format(&e, buf, sizeof buf));
    return c;
}

// A randomly drawn model (fields: the "model" object's members) in a safe_until case:
// false (nothing to free) when the model fails its own check, a draw to skip; the text
// itself must load.
inline bool load_drawn(const std::string &fields, dragon_case_t &c)
{
    c = load(R"({"id":"x","model":{)" + fields + R"(},"claim":{"kind":"safe_until","time":1}})");
    if (dragon_model_check(&c.model, nullptr, 0, nullptr, 0) == DRAGON_OK) return true;
    dragon_case_free(&c);
    return false;
}

inline double head_theta_at(const dragon_model_t &m, double t)
{
    double th, thd;
    BOOST_REQUIRE_EQUAL(dragon_head_theta(&m, t, &th, &thd), DRAGON_OK);
    return th;
}
#endif
