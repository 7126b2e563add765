/* What happens in a match, measured from the simulator's truth (never seen
 * by the robots): why goals are scored or not.
 *
 *   per robot: reaches (times it comes within reach_dist of the ball after
 *   being farther than twice that), touches (the ball's velocity jumps by
 *   more than touch_dv in one cycle with this robot the nearest within
 *   touch_range), touches_fwd (the ball then moves within 60 deg of the
 *   goal the robot attacks), push_m (the ball's gain towards that goal over
 *   the touch_window_s after its touches), kick requests (new
 *   CB_MOTION_KICK) and kick_m (the ball's gain towards that goal over the
 *   kick_window_s after each: the kick motion's lead-in, the swing and the
 *   roll), and the seconds spent fallen, removed (penalized),
 *   lost (localization error above lost_dist while in play), near the
 *   ball (within reach_dist) and searching for a ball within blind_dist
 *   (the ring round the feet the camera cannot see);
 *   the seconds each action of the planner acted (up, in play: where the
 *   time of a robot that is neither fallen nor removed goes);
 *   the ball: seconds in play in each team's half (home = the half the home
 *   team defends), standing still (slower than still_speed) and in each
 *   team's goal mouth (within mouth_dist of its goal line, between the posts).
 *
 * One call a cycle; a few hypot()s per robot. */
#ifndef CB_SIM_PLAY_STATS_H
#define CB_SIM_PLAY_STATS_H

#include <stdio.h>

#include "cb/plan.h"
#include "sim.h"
#include "sim_referee.h"

struct sim_play_robot {
    int reaches, touches, touches_fwd, kicks;
    double push_m;                  /* m the ball gained towards the attacked goal after its touches */
    double kick_m;                  /* m the ball gained towards the attacked goal after its kick requests */
    double kick_from, kick_last;    /* ball x (attacking +1) at the kick request, and last in play */
    double kick_left_s;             /* s left to follow the kick */
    double near_s, fallen_s, removed_s, lost_s, play_s; /* s; play_s: in PLAYING, not removed */
    double search_near_s;           /* s searching for the ball with it within blind_dist */
    double action_s[CB_ACTION_NUM]; /* s up and in play that each enum cb_action_id acted */
    int was_near, was_kick;
};

struct sim_play_stats {
    double reach_dist;              /* m, torso to ball */
    double touch_range;             /* m */
    double touch_dv;                /* m/s */
    double touch_window_s;          /* s */
    double kick_window_s;           /* s */
    double lost_dist;               /* m */
    double still_speed;             /* m/s */
    double blind_dist;              /* m, torso to ball: the camera's blind ring round the feet */
    struct sim_play_robot robot[CB_MAX_ROBOTS];
    double ball_home_half_s, ball_away_half_s, ball_still_s; /* s in PLAYING */
    double ball_home_mouth_s, ball_away_mouth_s;             /* s in PLAYING */
    double mouth_dist;              /* m */
    double last_vel[2];             /* m/s, the ball's velocity a cycle ago */
    int push_robot;                 /* robot whose touch is being followed, -1 none */
    double push_from, push_left_s;  /* ball x (attacking +1) at the touch; s left to follow */
    double push_sign;               /* +1 / -1: world x direction the pusher attacks */
};

/* Resets s with the default thresholds (reach 0.3 m, touch within 0.35 m
 * and 0.15 m/s, 2 s window, a kick followed 6 s, lost beyond 0.5 m, still below 0.02 m/s,
 * blind ring 0.5 m, goal mouth 0.3 m). */
void sim_play_stats_init(struct sim_play_stats *s);
/* One cycle of dt s: the ball and the robots of w under referee ref; team[r]
 * is robot r's team (0 home), loc_err[r] its localization error now (m, <0
 * unknown), kick[r] 1 when its motion request is a kick, action[r] the
 * enum cb_action_id its planner acted with. */
void sim_play_stats_step(struct sim_play_stats *s, const struct sim_world *w, const struct sim_referee *ref,
                         const int *team, const double *loc_err, const int *kick, const int *action, double dt);
/* Writes a "play:" line (the ball), one "play_robot:" line per robot and
 * one "play_actions:" line per robot (the seconds of each action that
 * acted, the actions that never did left out). */
void sim_play_stats_print(FILE *f, const struct sim_play_stats *s, int n_robots, const int *team, const int *number);

#endif
