// state_guard.h - RAII ownership of a dragon_state_t in the tests.
#ifndef DRAGON_TESTS_STATE_GUARD_H
#define DRAGON_TESTS_STATE_GUARD_H
#include <dragon.h>

struct State {
    dragon_state_t *s;
    explicit State(int n) : s(dragon_state_alloc(n)) {}
    ~State() { dragon_state_free(s); }
    State(const State &) = delete;
    State &operator=(const State &) = delete;
    dragon_state_t *operator->() { return s; }
};
#endif
