// uturn.h - the U-turn is a path: its four pieces as balls (path.h, ball_path_init),
// the chain on it (links.h) and the covers (cover.h).
#ifndef DRAGON_VERIFY_UTURN_H
#define DRAGON_VERIFY_UTURN_H
#include "path.h"
#include "links.h"
#include "cover.h"
#endif
