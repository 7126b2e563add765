/* Walk to a pose: a small proportional controller from the robot's pose and a
 * target pose (same frame) to a walk command (struct cb_walk_request, -1..1).
 * Far away it turns towards the target and walks forward; near it walks
 * omnidirectionally (forward and sideways in the robot frame) while turning
 * to the target heading, the turn limited to what the translation leaves of
 * max_sum (but at least near_turn), the translation then cut so the three
 * commands' sizes add up to at most max_sum; it reports arrival inside the
 * tolerances.
 * No state: call it every cycle. */
#ifndef CB_WALK_TO_H
#define CB_WALK_TO_H

#include "cb/geometry.h"
#include "cb/motion_request.h"

struct cb_walk_to_params {
    float k_dist;       /* command per m of distance (forward and sideways) */
    float k_turn;       /* command per rad of heading error */
    float far;          /* m: beyond this face the target, then walk forward */
    float face_first;   /* rad: far away, beyond this bearing error turn on the spot */
    float tol_dist;     /* m: arrived inside this distance ... */
    float tol_angle;    /* rad: ... and this heading error */
    float min_cmd;      /* smallest nonzero translation command (the walk's dead band) */
    float max_sum;      /* most |vx| + |vy| + |vturn|: full translation and full turn at once topple the walk */
    float near_turn;    /* near: the turn's command may always take this much of max_sum */
};

void cb_walk_to_default_params(struct cb_walk_to_params *p);
/* Writes the command to walk from pose towards target into req. Returns 1
 * when arrived (req is then all zero), else 0. */
int cb_walk_to(const struct cb_walk_to_params *p, struct cb_pose2d pose, struct cb_pose2d target,
               struct cb_walk_request *req);

#endif
