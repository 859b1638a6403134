/* dragon.h - umbrella header of libdragon, the double-precision kinematics of
 * a bench-dragon troupe coiling along an Archimedean spiral (docs/design.md §1). */
#ifndef DRAGON_H
#define DRAGON_H
#include "dragon/version.h"
#include "dragon/status.h"
#include "dragon/model.h"
#include "dragon/spiral.h"
#include "dragon/chain.h"
#include "dragon/geom.h"
#include "dragon/collide.h"
#include "dragon/pitch.h"
#include "dragon/casefile.h"
#include "dragon/xlsx.h"
#include "dragon/uturn.h"
#include "dragon/draw.h"
#include "dragon/view.h"
#include "dragon/output.h"
#include "dragon/path.h"
#endif
