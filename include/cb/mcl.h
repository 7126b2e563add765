/* Monte Carlo localization (report §4.2) with the X-MCL extensions (§4,
 * Kaplan et al. 2006), on the world model's known stationary objects.
 *
 * One step: odometry prediction with noise; importance weights from the
 * bearing and (where usable) distance of every world-model object seen within
 * max_age frames (older memory was moved by the same odometry as the
 * particles: re-weighing it would count one sighting many times) against the
 * landmark map (posts and the centre circle by identity, a post possibly as
 * its partner with post_swap, corners by the best-matching map corner of the
 * same kind, per particle); the best estimate, the mean of the
 * highest-likelihood subset around the previous estimate or, once a heavier
 * cluster has held out, the best particle (circular mean for heading), with a
 * confidence in [0, 1] and a 3x3 covariance; low-variance resampling with a
 * share of fresh particles against kidnapping, part of them drawn where the
 * posts seen put the robot (sensor resetting, cb/sensor_reset.h) in the
 * share Augmented MCL's likelihood averages ask for (1 - w_fast / w_slow).
 *
 * Likelihoods are computed in the log domain: each percept contributes
 * max(-e/2, log lik_floor) where e is its squared Mahalanobis error, so one
 * outlier cannot zero a particle and no exp() is needed per percept. The
 * bearing error enters as its sine (cross product of unit vectors; exact to
 * 1% below 0.25 rad, where the floor takes over anyway), so no atan2 either.
 *
 * The X-MCL extensions, each switchable (struct cb_mcl_ext):
 *   inter_percept   the distance between every two percepts with a distance,
 *                   against the map distance of their associated landmarks,
 *                   is one more similarity term;
 *   count_scaling   a particle's confidence (lik, which ranks the particles
 *                   for the estimate and makes the estimate's confidence) is
 *                   the geometric mean of its terms times
 *                   g(n) = 1 - exp(-n / count_scale), n the number of
 *                   percepts, so three confident percepts (0.8 g(3)) are not
 *                   out-weighed by a single weaker one (0.6 g(1)); the
 *                   importance weights stay the product;
 *   adaptive_count  the number of particles resampled from the previous set is
 *                   proportional to the last confidence, the rest are fresh;
 *   adaptive_spread fresh particles are spread in a window around the estimate
 *                   whose size is inversely proportional to the confidence
 *                   (otherwise uniformly over the field).
 *
 * Field symmetry: the lines alone are symmetric under the half turn about the
 * centre. While no goal post is known to the world model (its memory keeps
 * posts for 270 frames), fresh particles are drawn only within lines_window
 * of the current estimate and the estimate stays with the cluster around the
 * previous estimate, so a mirrored cluster can never be created or chosen on
 * line evidence alone; the goal colours break the symmetry when they return. */
#ifndef CB_MCL_H
#define CB_MCL_H

#include "cb/field.h"
#include "cb/limits.h"
#include "cb/loc_obs.h"
#include "cb/rng.h"
#include "cb/sensor_reset.h"
#include "cb/world.h"

/* The four X-MCL extensions (0 off, 1 on). */
struct cb_mcl_ext {
    int inter_percept;
    int count_scaling;
    int adaptive_count;
    int adaptive_spread;
};

struct cb_mcl_params {
    int n_particles;         /* particles used, 1..CB_MAX_PARTICLES */
    /* prediction noise, standard deviations per step */
    float odo_trans_rel;     /* of the distance walked */
    float odo_rot_rel;       /* of the angle turned */
    float odo_rot_gain;      /* factor on the odometry's turn (the walk's over-reports it) */
    float odo_trans_min;     /* m */
    float odo_rot_min;       /* rad */
    /* observation model */
    float sd_bearing;        /* rad, added (in variance) to the world model's */
    float sd_dist_rel;       /* fraction of the distance, added likewise */
    float sd_dist_min;       /* m */
    float max_dist;          /* m, distances beyond are not used (bearing only) */
    float max_var_bearing;   /* rad^2, objects the world model is less certain of are not used */
    float age_var_bearing;   /* rad^2 added per frame an object has been unseen (memory is stale) */
    float age_var_dist;      /* (fraction of the distance)^2 added per frame unseen */
    float lik_floor;         /* lowest likelihood of one percept (outlier robustness) */
    float obs_power;         /* exponent on a step's likelihood in the importance weights (the world
                              * model repeats its memory every step: tempered, correlated evidence) */
    int max_obs;             /* most objects used per step: posts and circle first, then the surest corners */
    int max_age;             /* frames: objects unseen longer are not used (the particles carry the past) */
    float post_swap;         /* probability vision swapped a post's left and right (0: trusted) */
    int corner_any_kind;     /* 1: a corner percept may be any line junction (L, T, circle crossing) */
    /* resampling and estimate */
    float random_share;      /* share of fresh particles per resampling */
    float best_share;        /* share of highest-likelihood particles for the estimate */
    float best_gate;         /* m, subset members farther from the seed are left out */
    float best_gate_theta;   /* rad, likewise for heading */
    float switch_ratio;      /* the estimate leaves the previous one's cluster for the best particle's only
                              * when that cluster's weight (posterior mass) is below this share of the other's */
    int switch_steps;        /* steps in a row the other cluster must win before the estimate moves there */
    int switch_needs_post;   /* 1: while no post is known the estimate never jumps to another cluster */
    float track_gain;        /* share of the gap to the tracked cluster's mean closed per step (1: none) */
    float conf_decay;        /* confidence factor per step without percepts */
    float field_margin;      /* m beyond the lines where particles may be */
    /* X-MCL */
    float sd_inter;          /* m, inter-percept distance sigma (plus the percepts' own) */
    int max_pairs;           /* most pose-dependent (corner) pairs per particle, in percept order */
    float count_scale;       /* percepts for g(n) = 1 - exp(-n / count_scale) */
    float keep_full_conf;    /* confidence at and above which (1 - random_share) is kept */
    float keep_min;          /* lowest share kept from the previous set */
    float spread_k;          /* m: fresh window half-size = spread_k / confidence */
    float spread_theta_k;    /* rad: heading half-window = spread_theta_k / confidence */
    float spread_min;        /* m, smallest half-window */
    /* symmetry guard */
    float lines_window;      /* m, fresh half-window while no post is known */
    float lines_window_theta; /* rad, likewise */
    /* sensor resetting (cb/sensor_reset.h) driven by Augmented MCL's averages */
    struct cb_sensor_reset_params reset;
    float reset_alpha_slow;  /* per step, long-term average of the mean particle likelihood */
    float reset_alpha_fast;  /* per step, short-term average */
    float reset_share_max;   /* most of the set replaced per step because fast < slow */
    float reset_of_fresh;    /* share of the fresh particles drawn from the percepts when a post is seen */
};

struct cb_mcl_particle {
    float x, y, theta;       /* field frame */
    float w;                 /* importance weight, normalised to sum 1 */
    float lik;               /* absolute likelihood at the last weighting, 0..1 (0: fresh) */
};

struct cb_mcl {
    struct cb_mcl_particle p[CB_MAX_PARTICLES];
    struct cb_mcl_particle next[CB_MAX_PARTICLES]; /* resampling buffer */
    float scratch[CB_MAX_PARTICLES];                /* selection of the best subset */
    int n;
    int valid;               /* an estimate exists */
    struct cb_pose2d estimate;
    float confidence;        /* 0..1 */
    float cov[9];            /* 3x3 row-major of (x, y, theta) */
    float lik_mean;          /* 0..1, mean particle likelihood of the last weighting */
    float w_slow, w_fast;    /* 0..1, its long- and short-term averages (0: none yet) */
    int n_reset;             /* particles drawn from the percepts at the last resampling */
    struct cb_pose2d challenger; /* field frame, the other cluster that beat the estimate's last step */
    int challenger_steps;    /* steps in a row it has (0: none) */
};

/* Draws a fresh particle pose (R-MCL's grid); ctx is the sampler's state. */
typedef struct cb_pose2d (*cb_mcl_sampler)(const void *ctx, struct cb_rng *rng);

void cb_mcl_default_params(struct cb_mcl_params *p);

/* Collects the known stationary objects of the world into out. */
void cb_loc_observations(const struct cb_world *w, const struct cb_mcl_params *p, struct cb_loc_obs_set *out);

/* Log of the confidence of pose given the observations (see the header): the
 * sum of the terms, or with count_scaling the log of their geometric mean times g(n).
 * extra_xy (m) and extra_theta (rad) widen the model (R-MCL's cells). 0 when
 * there are no observations. */
float cb_mcl_log_likelihood(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                            const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs,
                            struct cb_pose2d pose, float extra_xy, float extra_theta);

/* The log-likelihoods (sums of the terms, never count-scaled) of n poses at once into out[0..n). */
void cb_mcl_log_likelihoods(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                            const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs,
                            const struct cb_pose2d *poses, int n, float extra_xy, float extra_theta, float *out);

/* Combines per-term likelihoods lik[0..n) of n_percepts percepts into one: the
 * product, or with count_scaling the geometric mean times g(n_percepts). */
float cb_mcl_combine(const struct cb_mcl_params *p, const struct cb_mcl_ext *ext, const float *lik, int n,
                     int n_percepts);

/* Low-variance (systematic) resampling: draws n_out particles from in[0..n_in)
 * proportionally to their w; writes out with w = 1/n_out. */
void cb_mcl_resample_low_variance(const struct cb_mcl_particle *in, int n_in, struct cb_mcl_particle *out,
                                  int n_out, struct cb_rng *rng);

/* Fills m with p->n_particles particles uniform over the field. */
void cb_mcl_init_uniform(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_rng *rng);
/* Fills m with particles around pose (Gaussian, sd_xy m, sd_theta rad). */
void cb_mcl_init_around(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d pose, float sd_xy,
                        float sd_theta, struct cb_rng *rng);

/* Moves every particle by the odometry step (robot frame) with noise. */
void cb_mcl_predict(struct cb_mcl *m, const struct cb_mcl_params *p, struct cb_pose2d step, struct cb_rng *rng);
/* Weighs every particle by the observations (w and lik) and moves lik_mean,
 * w_slow and w_fast (the first weighing sets both averages to lik_mean). */
void cb_mcl_weigh(struct cb_mcl *m, const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                  const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs);
/* Computes estimate, confidence and covariance from the last weighting.
 * The subset is seeded at the previous estimate; with keep_previous 0 (a post
 * is known) it moves to the best particle's subset when the previous one's
 * weight (sum of w within the gate) has been below switch_ratio times that
 * one's for switch_steps calls in a row (at once when the previous subset is
 * empty). With keep_previous 1 and switch_needs_post it never jumps: an
 * empty previous subset keeps the odometry-moved estimate. While it tracks
 * its own cluster it closes track_gain of the gap to that cluster's mean per
 * call; a jump (a switch, the first estimate) is taken whole. No error case. */
void cb_mcl_estimate(struct cb_mcl *m, const struct cb_mcl_params *p, int keep_previous);
/* Share (0..reset_share_max) of the set Augmented MCL refreshes now: 1 - w_fast / w_slow. */
float cb_mcl_reset_share(const struct cb_mcl *m, const struct cb_mcl_params *p);
/* Resamples with the fresh share of the extensions and of cb_mcl_reset_share;
 * with a post seen recently, reset_of_fresh of the fresh particles are drawn
 * from the percepts (sensor resetting), the rest from sampler (may be NULL),
 * the adaptive window or the whole field. */
void cb_mcl_resample(struct cb_mcl *m, const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                     const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs, struct cb_rng *rng, cb_mcl_sampler sampler,
                     const void *sampler_ctx);

/* One full step: predict, and with observations weigh, estimate, resample. */
void cb_mcl_step(struct cb_mcl *m, const struct cb_mcl_params *p, const struct cb_mcl_ext *ext,
                 const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs, struct cb_pose2d step,
                 struct cb_rng *rng, cb_mcl_sampler sampler, const void *sampler_ctx);

#endif
