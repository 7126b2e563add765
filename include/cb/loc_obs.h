/* The world model's objects as the localization engines use them: each known
 * stationary object with its total uncertainty (cb_loc_observations in
 * cb/mcl.h fills the set). */
#ifndef CB_LOC_OBS_H
#define CB_LOC_OBS_H

#include "cb/limits.h"

#define CB_MCL_MAX_OBS CB_MAX_LANDMARKS
#define CB_MCL_MAX_PAIRS 64

/* One usable world-model object, with its total uncertainty. */
struct cb_loc_obs {
    int kind;          /* enum cb_object_kind */
    float dist;        /* m */
    float bearing;     /* rad */
    float x, y;        /* m, robot frame */
    float ux, uy;      /* unit vector of the bearing */
    float var_d;       /* m^2 of the distance term; 0 when the distance is not used */
    float var_b;       /* rad^2 of the bearing term */
    int age;           /* frames since the world model last saw it (0: this frame) */
};

struct cb_loc_obs_set {
    struct cb_loc_obs obs[CB_MCL_MAX_OBS];
    int n;
    int n_posts;       /* goal posts among them: they break the field's symmetry */
    /* Pose-independent parts of the inter-percept terms, for i < j with distances. */
    float pair_dist[CB_MCL_MAX_OBS][CB_MCL_MAX_OBS]; /* m between the two percepts */
    float pair_inv_var[CB_MCL_MAX_OBS][CB_MCL_MAX_OBS]; /* 1/m^2 of their difference to the map's */
};

#endif
