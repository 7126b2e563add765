/* Planner: decides what the robot does (report chapter 6), in four layers:
 *
 *   planner  (plan.c)       this interface: builds the cycle's view, obeys the
 *                           game state (game_state.c), asks the role for the
 *                           action and the action for the motion request;
 *   roles    (roles.c)      attacker, defender, supporter, goalkeeper and the
 *                           chaser baseline, made by a factory from the action
 *                           chains in config/plan.ini; who plays which is the
 *                           market's answer (market.c) or, for the chaser
 *                           team, the same chase for everyone;
 *   actions  (actions.c,    go to ball, align to goal, shoot, pass, dribble,
 *             goalkeeper.c) block, position, search ball, return to own half,
 *                           ready-state positioning, the goalkeeper's guard and
 *                           clear: a chain of responsibility, each says whether
 *                           it applies and the first that does acts;
 *   skills   (skills.c)     walk to a pose avoiding obstacles, turn to, track
 *                           the ball with the head, scan for landmarks.
 *
 * Step reads: cb_game, cb_percepts (on-goal-line), cb_world, cb_pose_estimate, cb_team, cb_motion_status.
 * Step writes: cb_motion_request, cb_team.my_role, and in cb_plan the costs
 * this robot broadcasts (cost_es, cost_defender) and its counters.
 * The field frame is the team's: x towards the goal it attacks. */
#ifndef CB_PLAN_H
#define CB_PLAN_H

#include "cb/config.h"
#include "cb/game.h"
#include "cb/market.h"
#include "cb/motion_request.h"
#include "cb/percepts.h"
#include "cb/team.h"
#include "cb/world.h"

#define CB_PLAN_MAX_CHAIN 6 /* actions per role */

/* Team behaviour: the market-driven roles, or the chaser baseline (everyone
 * goes for the ball, no communication). */
enum cb_plan_behaviour { CB_PLAN_MARKET, CB_PLAN_CHASER, CB_PLAN_BEHAVIOUR_NUM };

/* The roles the factory can make (cb_plan_params.chain index). */
enum cb_plan_role_kind {
    CB_PLAN_ROLE_GOALKEEPER,
    CB_PLAN_ROLE_ATTACKER,
    CB_PLAN_ROLE_DEFENDER,
    CB_PLAN_ROLE_SUPPORTER,
    CB_PLAN_ROLE_CHASER,
    CB_PLAN_ROLE_KIND_NUM
};

/* The actions (enum order = names in cb_action_names). */
enum cb_action_id {
    CB_ACTION_NONE,
    CB_ACTION_SHOOT,
    CB_ACTION_PASS,
    CB_ACTION_DRIBBLE,
    CB_ACTION_ALIGN_TO_GOAL,
    CB_ACTION_GO_TO_BALL,
    CB_ACTION_BLOCK,
    CB_ACTION_POSITION,
    CB_ACTION_SEARCH_BALL,
    CB_ACTION_RETURN_TO_OWN_HALF,
    CB_ACTION_READY_POSITION,
    CB_ACTION_GUARD_GOAL,
    CB_ACTION_CLEAR_BALL,
    CB_ACTION_CLEAR_ZONE,
    CB_ACTION_NUM
};

struct cb_plan_params {
    float head_speed;      /* rad/s, head speed limit asked of motion */
    int limp_when_finished;
    int behaviour;         /* enum cb_plan_behaviour */
    struct cb_market_params market;
    float role_hysteresis; /* s of cost taken off this robot's broadcast C_ES while it is the attacker */
    int keeper_min;        /* robots in play (heard, not penalized, itself included) a goalkeeper needs; fewer: it plays the field */
    float role_hold_s;     /* s after its last sighting that an attacker which lost the ball keeps bidding its last C_ES; 0 off */
    /* The role factory's recipes: chain[kind] is the ordered action list of
     * role kind (enum cb_action_id, CB_ACTION_NONE ends it early). */
    int chain[CB_PLAN_ROLE_KIND_NUM][CB_PLAN_MAX_CHAIN];
    /* Actions. */
    float kick_dist;       /* m: ball closer than this (robot frame x) can be kicked */
    float kick_width;      /* m: ... and at most this far sideways from a foot's line */
    float foot_offset;     /* m: a foot's line from the robot's centre line */
    float align_tol;       /* rad: facing the target within this is aligned */
    float near_ball;       /* m: inside this, behind the ball, the robot lines up on the approach pose instead of going round */
    float charge_s;        /* s a push lasts once started: the robot walks on blind through the ball under its camera */
    float charge_bearing;  /* rad: a push starts with the ball at most this far off the robot's heading ... */
    float charge_reach;    /* m: ... and at most approach_dist + this ahead, seen within the last 0.5 s */
    float shoot_range;     /* m from the opponent goal centre inside which the attacker shoots (else dribbles) */
    int use_kick;          /* 0: never kick, dribble and push instead */
    float ball_timeout;    /* s: own ball estimate older than this is not used */
    int goal_seen_frames;  /* camera frames: both opponent posts seen within this put the goal where they are; 0 never */
    float team_ball_timeout; /* s: a teammate's ball older than this is not used */
    float own_ball_stale;  /* s: an own ball unseen this long gives way to a teammate's fresher one; 0: never */
    float team_ball_near;  /* m: a teammate's ball closer to me than this is searched for, not used; 0: always used */
    float ball_field_margin; /* m: a ball (own or a teammate's) farther beyond the field's lines is not used */
    float support_dist;    /* m: the supporter's distance behind and beside the ball */
    float block_frac;      /* 0..1: the defender's point on the own-goal -> ball segment */
    float block_min_dist;  /* m: ... but at least this far from the ball (outside the camera's blind ring) */
    float watch_s;         /* s: a ball lost this recently is still blocked (watched) where it was last known */
    float own_half_margin; /* m: the defender returns when beyond this into the opponent half */
    float line_margin;     /* m: a push's approach pose stays this far inside the own end line and the side lines (else the push turns) */
    float search_turn;     /* -1..1: turn command while searching */
    float blind_dist;      /* m: a ball lost closer than this is in the blind ring round the feet: walk out to see it */
    float back_off_s;      /* s after losing such a ball that the robot walks out (forward facing the opponent half, else back); also per search_period */
    float search_period;   /* s: the search turns, then walks out back_off_s, every period */
    /* Skills. */
    float avoid_radius;    /* m: obstacles closer than this to the path are walked round */
    float robot_memory_s;  /* s a robot seen stays an obstacle */
    float robot_range;     /* m: robots seen farther than this are not remembered */
    float turn_gain;       /* command per rad for turn_to */
    /* The walk's envelope, what the walk engine does without falling (the
     * CPG walk of walk.ini today: forward and turning, no sideways). */
    float max_vx;          /* -1..1 command */
    float max_vy;          /* 0: never sideways; walk_to then faces its target and walks */
    float max_turn;        /* command */
    float turn_slowdown;   /* 0..1: forward command given up at full turn */
    /* Goalkeeper. */
    float guard_dist;      /* m: the goalkeeper's distance in front of its goal line */
    float clear_margin;    /* m: the ball this far beyond the penalty area is left to the others */
    /* Defender. */
    float zone_margin;     /* m: the defender clears a ball in its penalty area widened by this (clear_zone) */
};

struct cb_plan {
    int last_state;        /* enum cb_game_state of the previous step */
    int state_changes;
    int role;              /* enum cb_role now */
    int role_kind;         /* enum cb_plan_role_kind now */
    int action;            /* enum cb_action_id that acted last */
    int role_switches;     /* changes of role while playing */
    float cost_es;         /* eq. 6.1 as broadcast (hysteresis applied), s */
    float cost_defender;   /* eq. 6.4, s */
    int pass_to;           /* the market's decision last cycle: 0 shoot, else a player number */
    int search_dir;        /* +1 / -1: the way the search turns */
    struct cb_vec2 last_ball_rel; /* m, robot frame, at the last own sighting */
    cb_time_us last_ball_at;      /* when; 0 never */
    struct cb_vec2 last_ball_field; /* m, field frame, where the ball was last known (own or a teammate's) */
    cb_time_us last_ball_field_at;  /* when; 0 never */
    struct cb_vec2 seen_robots[CB_MAX_OBSTACLES]; /* m, field frame: robots seen (vision's robot percepts) */
    cb_time_us seen_robots_at[CB_MAX_OBSTACLES];  /* when each was last seen */
    int n_seen_robots;
    cb_time_us kick_since; /* when the kick now running was asked for, 0 none */
    cb_time_us charge_until; /* the push under way ends then; 0 none */
    cb_time_us ball_void_before; /* own ball sightings older than this are not used (the ball went under the camera in a push) */
    int charges;           /* pushes started */
};

/* Writes the default planner parameters into p. */
void cb_plan_default_params(struct cb_plan_params *p);
/* The parameter table for config/plan.ini. */
extern const struct cb_param_table cb_plan_param_table;
/* NULL-terminated names of enum cb_action_id ("none", "shoot", ...). */
extern const char *const cb_action_names[CB_ACTION_NUM + 1];

/* Resets pl. */
void cb_plan_init(struct cb_plan *pl, const struct cb_plan_params *p);
/* Decides one cycle's motion request (out) and role (team->my_role) for the
 * robot with player number `number` at time now; percepts may be NULL
 * (the goalkeeper then does without its on-goal-line percept). */
void cb_plan_step(struct cb_plan *pl, const struct cb_plan_params *p, int number, cb_time_us now,
                  const struct cb_game *game, const struct cb_percepts *percepts, const struct cb_world *world,
                  const struct cb_pose_estimate *pose, const struct cb_motion_status *status,
                  struct cb_team *team, struct cb_motion_request *out);

#endif
