/* The planner's layers below its interface (cb/plan.h): the view a cycle is
 * decided on, the skills, the actions, the roles, the goalkeeper, the chaser
 * and the game state. Each file has its prefix:
 *   plan_view.c   cb_plan_view_    what this robot knows, in the field frame
 *   skills.c      cb_skills_       walk to a pose avoiding obstacles, turn to,
 *                                  track the ball, scan for landmarks
 *   actions.c     cb_actions_      the actions and the chain of responsibility
 *   goalkeeper.c  cb_goalkeeper_   the goalkeeper's guard point and clearing
 *   roles.c       cb_roles_        the role factory and the market's role choice
 *   chaser.c      cb_chaser_       the baseline: everyone chases the ball
 *   game_state.c  cb_game_state_   GameController packets in, return packets
 *                                  out, what each game state asks, kick-off
 *                                  positions
 * All are pure functions of their arguments (the state lives in struct cb_plan). */
#ifndef CB_PLAN_LAYERS_H
#define CB_PLAN_LAYERS_H

#include <stddef.h>
#include <stdint.h>

#include "cb/field.h"
#include "cb/plan.h"

/* ---------------------------------------------------------------- view */

/* What the planner knows this cycle. Positions in the team's field frame
 * (x towards the opponent goal); ball_rel in the robot frame. */
struct cb_plan_view {
    cb_time_us now;
    int number;                  /* this robot's player number */
    struct cb_pose2d me;         /* m, rad: localization's estimate */
    int me_valid;
    struct cb_vec2 ball;         /* m, field frame */
    struct cb_vec2 ball_rel;     /* m, robot frame (from the own world model when seen, else from ball) */
    int ball_known;              /* own recent estimate, or a teammate's */
    int ball_own;                /* the ball comes from this robot's own world model */
    float ball_age_s;            /* s since the own world model last saw the ball (ball_own) */
    int charging;                /* a push (cb_plan.charge_until) is under way */
    struct cb_vec2 ball_last;    /* m, field frame: where the ball was last known (own or a teammate's) */
    float ball_last_age_s;       /* s since then; < 0 never known */
    struct cb_vec2 goal_opp;     /* m, centre of the goal attacked (where its posts were just seen, when they were) */
    int goal_seen;               /* goal_opp comes from both its posts seen within goal_seen_frames */
    struct cb_vec2 goal_own;     /* m, centre of the goal defended */
    /* Teammates heard (active, not penalized); obstacles = their positions. */
    int n_mates;
    int mate_number[CB_MAX_TEAM];
    struct cb_pose2d mate_pose[CB_MAX_TEAM];
    float mate_cost_es[CB_MAX_TEAM];
    struct cb_vec2 obstacles[CB_MAX_TEAM];
    int n_obstacles;
    /* What the walk goes round: the teammates, the robots this one saw in
     * the last robot_memory_s (cb_plan.seen_robots), and in go_round_ball
     * the ball. The market's costs keep to the teammates, which every
     * teammate knows alike, so that all compute the same assignment. */
    struct cb_vec2 avoid[CB_MAX_TEAM + CB_MAX_OBSTACLES + 1];
    int n_avoid;
    int pass_to;                 /* market decision: 0 shoot, else the player to pass to */
    int on_goal_line;            /* goalkeeper: the on-goal-line percept */
    int our_kickoff;
};

/* Builds v from the representations. A ball estimate of the own world model
 * seen within p->ball_timeout wins, unless unseen for p->own_ball_stale with
 * a teammate's ball seen more recently; else the freshest teammate ball
 * younger than p->team_ball_timeout. */
void cb_plan_view_build(const struct cb_plan_params *p, int number, cb_time_us now, const struct cb_game *game,
                        const struct cb_world *world, const struct cb_pose_estimate *pose,
                        const struct cb_team *team, struct cb_plan_view *v);

/* ---------------------------------------------------------------- skills */

/* Walks from v->me to target (field frame) into req, walking round any
 * obstacle closer than p->avoid_radius to the straight path through a
 * waypoint beside it. Returns 1 when arrived (req all zero), else 0. */
int cb_skills_walk_to(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_pose2d target,
                      struct cb_walk_request *req);
/* The waypoint cb_skills_walk_to heads for: target itself when the path from
 * `from` is clear, else a point avoid_radius beside the nearest obstacle on it. */
struct cb_vec2 cb_skills_waypoint(const struct cb_plan_params *p, struct cb_vec2 from, struct cb_vec2 target,
                                  const struct cb_vec2 *obstacles, int n_obstacles);
/* Clamps req into the walk's envelope (max_vx, max_vy, max_turn; the
 * forward command shrinks by turn_slowdown at full turn). */
void cb_skills_envelope(const struct cb_plan_params *p, struct cb_walk_request *req);
/* Turns on the spot from heading `from` to `to` (rad) into req. Returns 1
 * when within p->align_tol (req zero), else 0. */
int cb_skills_turn_to(const struct cb_plan_params *p, float from, float to, struct cb_walk_request *req);
/* Head: look at the ball at ball_rel (robot frame, on the carpet). */
void cb_skills_track_ball(const struct cb_plan_params *p, struct cb_vec2 ball_rel, struct cb_head_request *head);
/* Head: the landmark scan (goalie = 1: the goalkeeper's wide low sweep; 0:
 * the field player's ball-and-landmark sweep). */
void cb_skills_scan(const struct cb_plan_params *p, int goalie, struct cb_head_request *head);

/* ---------------------------------------------------------------- actions */

/* Whether action id applies to view v. Returns 0 for an unknown id. */
int cb_actions_applies(int id, const struct cb_plan_params *p, const struct cb_plan_view *v);
/* Runs action id: writes out (motion and head) and may update pl (kick
 * timer, search direction). Unknown ids stand. */
void cb_actions_act(int id, const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                    struct cb_motion_request *out);
/* The chain of responsibility: the first of chain[0..n-1] that applies acts.
 * Returns its id, or CB_ACTION_NONE (out: stand, head scanning) when none does. */
int cb_actions_run_chain(const int *chain, int n, const struct cb_plan_params *p, const struct cb_plan_view *v,
                         struct cb_plan *pl, struct cb_motion_request *out);
/* The pose approach_dist behind the ball on the line from the ball to
 * target, facing target; kept at most 0.1 m beyond the field lines (a ball
 * on the line is approached from the field). */
struct cb_pose2d cb_actions_approach_pose(const struct cb_plan_params *p, struct cb_vec2 ball, struct cb_vec2 target);
/* Where a push sends a ball at ball (field frame): towards goal_opp, unless
 * its approach pose would be nearer the own end line than line_margin
 * (behind the ball is the own goal, where no robot gets): then a point as
 * far forward as that margin allows, out to the ball's side of the field
 * (at worst straight to the side); and unless the pose would be nearer a
 * side line than line_margin (a robot lining up there, or falling, leaves
 * the field) with the ball farther than shoot_range from goal_opp: then
 * along that line, as far towards the goal as the margin allows. */
struct cb_vec2 cb_actions_push_target(const struct cb_plan_params *p, struct cb_vec2 ball, struct cb_vec2 goal_opp);
/* Whether the ball at ball_rel (robot frame) is in front of a foot, close
 * enough to kick or push; *leg gets the cb_foot on the ball's side. */
int cb_actions_ball_at_foot(const struct cb_plan_params *p, struct cb_vec2 ball_rel, int *leg);

/* ---------------------------------------------------------------- goalkeeper */

/* The goalkeeper's guard pose: on the line from its goal centre to the ball,
 * p->guard_dist in front of the goal line, inside the posts, facing the ball. */
struct cb_pose2d cb_goalkeeper_guard_pose(const struct cb_plan_params *p, const struct cb_field *f, struct cb_vec2 ball);
/* Whether the ball at ball (field frame) is the goalkeeper's to clear: in its
 * penalty area widened by p->clear_margin. */
int cb_goalkeeper_should_clear(const struct cb_plan_params *p, const struct cb_field *f, struct cb_vec2 ball);
/* Whether ball (field frame) lies in the own penalty area widened by margin
 * (m) on its three open sides. */
int cb_goalkeeper_in_area(const struct cb_field *f, struct cb_vec2 ball, float margin);

/* ---------------------------------------------------------------- roles */

/* One role: its cb_role and the chain its actions are tried in. */
struct cb_plan_role {
    int kind;                    /* enum cb_plan_role_kind */
    int role;                    /* enum cb_role */
    int chain[CB_PLAN_MAX_CHAIN];
    int n_chain;
};

/* The role factory: role `kind` with its chain from p->chain[kind]. Returns
 * 0, or -1 (out untouched) for an unknown kind. */
int cb_roles_make(const struct cb_plan_params *p, int kind, struct cb_plan_role *out);
/* The role kind of cb_role `role` (CB_ROLE_NONE and unknown: supporter). */
int cb_roles_kind_of(int role);
/* This robot's costs (eq. 6.1 and 6.4) from view v; *es gets the C_ES it
 * broadcasts (less p->role_hysteresis when it is the attacker now). Without
 * a ball or a pose both costs are large (1e4 s). */
void cb_roles_costs(const struct cb_plan_params *p, const struct cb_plan_view *v, int attacker_now, float *es,
                    float *defender);
/* The market's answer for this robot: everyone's broadcast costs (its own
 * and those of the teammates in v) through cb_market_assign. Returns the
 * cb_role of player v->number. */
int cb_roles_assign(const struct cb_plan_params *p, const struct cb_plan_view *v, const struct cb_team *team,
                    float my_es, float my_defender, int fallen, struct cb_market_assignment *out);
/* The attacker's shoot-or-pass decision (eq. 6.2 against 6.3) from view v
 * and its own C_ES. Returns 0 to shoot, else the player number to pass to. */
int cb_roles_shoot_or_pass(const struct cb_plan_params *p, const struct cb_plan_view *v, float my_es);

/* ---------------------------------------------------------------- chaser */

/* The chaser baseline's role for every robot: CB_PLAN_ROLE_CHASER, whatever
 * the teammates do. */
int cb_chaser_role_kind(int number);

/* ---------------------------------------------------------------- game state */

/* What the game state asks of the robot. */
enum cb_game_mode {
    CB_GAME_MODE_STAND,      /* INITIAL, SET: stand (SET: watch the ball) */
    CB_GAME_MODE_READY,      /* walk to the kick-off position */
    CB_GAME_MODE_PLAY,       /* the roles */
    CB_GAME_MODE_PENALIZED,  /* stand still, head straight */
    CB_GAME_MODE_FINISHED,   /* limp (or stand, plan.ini) */
    CB_GAME_MODE_NUM
};

/* The mode for game g. */
int cb_game_state_mode(const struct cb_game *g);
/* Takes one received GameController packet (len bytes) for robot
 * player_number of team_number at now: accepted packets update game and
 * count in packets_received; short, oversized, wrong-header, wrong-version,
 * out-of-range and other teams' packets leave game as it was and count in
 * packets_ignored. Returns the enum cb_gc_result. */
int cb_game_state_packet_in(struct cb_game *game, const uint8_t *buf, size_t len, int team_number,
                            int player_number, cb_time_us now);
/* How often a robot tells the GameController it is alive (1 Hz: the later
 * rules cap return packets at 2 per second). */
#define CB_GC_RETURN_PERIOD_US 1000000
/* Whether a return packet is due at now: the chest button's queued request
 * at once, otherwise ALIVE once per CB_GC_RETURN_PERIOD_US. Returns 1 and
 * the message (enum cb_gc_return_message) and marks it sent in r, or 0. */
int cb_game_state_return_due(struct cb_gc_return *r, cb_time_us now, uint32_t *message);
/* The chest button (2008 rules: the robot handler penalises and
 * unpenalises by hand): queues MAN_PENALISE, or MAN_UNPENALISE while game
 * says penalized. The GameController answers in its next packet; with no
 * GameController heard yet (packets_received 0) the button also toggles
 * game->penalized itself. */
void cb_game_state_button(struct cb_game *game, struct cb_gc_return *r);
/* The kick-off position of player `number` (1..CB_MAX_TEAM) in the team's
 * field frame (2008 rules: own half; the kicking team's attacker at the
 * centre circle, the other team outside it). */
struct cb_pose2d cb_game_state_kickoff_pose(int number, int our_kickoff);
/* Where a removed robot comes back (team frame): on the right side line of
 * its own half, facing into the field; players apart by 0.4 m. */
struct cb_pose2d cb_game_state_reentry_pose(int number);

#endif
