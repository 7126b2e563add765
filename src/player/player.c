#include "cb/player.h"

#include <stdio.h>
#include <string.h>

#include "cb/camera_matrix.h"
#include "cb/ini.h"
#include "cb/plan_layers.h"
#include "cb/walk.h"

static const char *const color_names[] = {"blue", "red", NULL};

static const struct cb_param_desc player_params[] = {
    CB_PARAM_I(struct cb_player_params, "player", "team_number", team_number, 0, 255),
    CB_PARAM_I(struct cb_player_params, "player", "number", player_number, 1, CB_MAX_TEAM),
    CB_PARAM_E(struct cb_player_params, "player", "team_color", team_color, color_names),
    CB_PARAM_F(struct cb_player_params, "team", "teammate_timeout", teammate_timeout_s, 0.1, 60.0),
};

const struct cb_param_table cb_player_param_table = {
    "player", player_params, (int)(sizeof player_params / sizeof player_params[0]), sizeof(struct cb_player_params)};

void cb_player_default_params(struct cb_player_params *p)
{
    p->team_number = 1;
    p->player_number = 1;
    p->team_color = CB_TEAM_BLUE;
    p->teammate_timeout_s = 1.85f;
}

void cb_player_default_config(struct cb_player_config *c)
{
    cb_player_default_params(&c->player);
    cb_camera_default_params(&c->camera);
    cb_vision_default_params(&c->vision);
    cb_world_model_default_params(&c->world_model);
    cb_loc_default_params(&c->loc);
    cb_plan_default_params(&c->plan);
    cb_motion_default_params(&c->motion);
    memset(&c->body, 0, sizeof c->body);
    cb_colortable_clear(&c->colortable);
    c->colortable_set = 0;
}

int cb_player_load_config(const char *dir, struct cb_player_config *c, struct cb_config_error *err)
{
    struct cb_player_config staged = *c;
    const struct {
        const char *file;
        const struct cb_param_table *table;
        void *params;
    } files[] = {
        {"player.ini", &cb_player_param_table, &staged.player},
        {"camera.ini", &cb_camera_param_table, &staged.camera},
        {"vision.ini", &cb_vision_param_table, &staged.vision},
        {"distance.ini", &cb_distance_param_table, &staged.vision.distance},
        {"world_model.ini", &cb_world_model_param_table, &staged.world_model},
        {"loc.ini", &cb_loc_param_table, &staged.loc},
        {"plan.ini", &cb_plan_param_table, &staged.plan},
        {"motion.ini", &cb_motion_param_table, &staged.motion},
        {"walk.ini", &cb_walk_param_table, &staged.motion.walk},
    };
    char path[CB_CONFIG_MAX_PATH];
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        int n = snprintf(path, sizeof path, "%s/%s", dir, files[i].file);
        if (n < 0 || (size_t)n >= sizeof path) {
            if (err) {
                memset(err, 0, sizeof *err);
                snprintf(err->file, sizeof err->file, "%s", files[i].file);
                snprintf(err->message, sizeof err->message, "config directory path too long");
            }
            return -1;
        }
        if (cb_config_load_file(path, files[i].table, files[i].params, err) != 0)
            return -1;
    }
    int n = snprintf(path, sizeof path, "%s/motions", dir);
    if (n < 0 || (size_t)n >= sizeof path) {
        cb_config_error_set(err, "motions", 0, "", "", "config directory path too long");
        return -1;
    }
    if (cb_motion_load_motions(path, &staged.motion, err) != 0)
        return -1;
    n = snprintf(path, sizeof path, "%s/nao_body.ini", dir);
    if (n < 0 || (size_t)n >= sizeof path) {
        cb_config_error_set(err, "nao_body.ini", 0, "", "", "config directory path too long");
        return -1;
    }
    if (cb_body_load_file(path, &staged.body, err) != 0)
        return -1;
    n = snprintf(path, sizeof path, "%s/colortable.bin", dir);
    if (n < 0 || (size_t)n >= sizeof path) {
        cb_config_error_set(err, "colortable.bin", 0, "", "", "config directory path too long");
        return -1;
    }
    if (cb_colortable_load_file(path, &staged.colortable, err) != 0)
        return -1;
    staged.colortable_set = 1;
    *c = staged;
    return 0;
}

void cb_player_init(struct cb_player *p, const struct cb_player_config *config, uint64_t seed)
{
    memset(p, 0, sizeof *p);
    p->config = *config;
    p->robot.team_number = config->player.team_number;
    p->robot.player_number = config->player.player_number;
    p->robot.game.team_number = config->player.team_number;
    p->robot.game.team_color = config->player.team_color;
    p->robot.game.state = CB_GAME_INITIAL;
    cb_vision_init(&p->vision, &config->vision);
    cb_vision_set_opponent_goal(&p->vision, config->player.team_color == CB_TEAM_BLUE);
    if (config->colortable_set)
        cb_vision_set_colortable(&p->vision, &config->colortable);
    cb_world_model_init(&p->world_model, &config->world_model, &p->robot.world);
    cb_loc_init(&p->loc, &config->loc, seed);
    cb_plan_init(&p->plan, &config->plan);
    cb_motion_init(&p->motion, &config->motion);
    p->exchange.request.type = CB_MOTION_STAND;
}

static void expire_teammates(struct cb_team *team, cb_time_us now, float timeout_s)
{
    cb_time_us timeout = cb_time_from_s(timeout_s);
    for (int i = 0; i < CB_MAX_TEAM; i++) {
        struct cb_teammate *m = &team->mates[i];
        if (m->active && now - m->last_heard > timeout)
            m->active = 0;
    }
    team->stamp = now;
}

void cb_player_cognition(struct cb_player *p, const struct cb_image *image, const struct cb_sensors *sensors,
                         cb_time_us now)
{
    struct cb_robot *r = &p->robot;
    const struct cb_player_config *c = &p->config;
    struct cb_odometry odo = p->exchange.odometry;
    struct cb_motion_status status = p->exchange.status;

    r->now = now;
    r->image = *image;
    if (sensors) {
        if (sensors->chest_button && !p->chest_down)
            cb_player_chest_button(p, now); /* the 2008 manual penalty, on the press */
        p->chest_down = sensors->chest_button != 0;
    }
    if (image->yuyv && sensors && c->body.n_links > 0)
        cb_camera_compute(&c->camera, &c->body, sensors->joint_angle, sensors->torso_angle, image->width,
                          image->height, image->stamp, &r->camera);
    else
        r->camera.valid = 0;
    cb_vision_step(&p->vision, &c->vision, &r->image, &r->camera, &r->percepts);
    cb_world_model_step(&p->world_model, &c->world_model, &r->percepts, &odo, &r->world);
    cb_loc_step(&p->loc, &c->loc, &r->world, &odo, &r->pose, &r->particles);
    expire_teammates(&r->team, now, c->player.teammate_timeout_s);
    cb_plan_step(&p->plan, &c->plan, r->player_number, now, &r->game, &r->percepts, &r->world, &r->pose, &status, &r->team,
                 &r->motion_request);
    r->motion_request.stamp = now;
    p->exchange.request = r->motion_request;
    /* The image's pixels belong to the platform: never keep them past the cycle. */
    r->image.yuyv = NULL;
    p->cognition_cycles++;
}

void cb_player_motion(struct cb_player *p, const struct cb_sensors *sensors, cb_time_us now,
                      struct cb_actuators *act)
{
    struct cb_robot *r = &p->robot;
    struct cb_motion_request req = p->exchange.request;
    r->sensors = *sensors;
    cb_motion_step(&p->motion, &p->config.motion, &req, &r->sensors, now, &r->actuators, &r->odometry,
                   &r->motion_status);
    p->exchange.odometry = r->odometry;
    p->exchange.status = r->motion_status;
    *act = r->actuators;
    p->motion_cycles++;
}

int cb_player_team_in(struct cb_player *p, const struct cb_team_message *msg, cb_time_us now)
{
    struct cb_team *team = &p->robot.team;
    if (msg->team_number != p->robot.team_number || msg->player_number < 1 || msg->player_number > CB_MAX_TEAM ||
        msg->player_number == p->robot.player_number) {
        team->messages_dropped++;
        return -1;
    }
    struct cb_teammate *m = &team->mates[msg->player_number - 1];
    m->active = 1;
    m->last_heard = now;
    m->last = *msg;
    team->messages_received++;
    return 0;
}

void cb_player_team_out(struct cb_player *p, cb_time_us now, struct cb_team_message *msg)
{
    const struct cb_robot *r = &p->robot;
    memset(msg, 0, sizeof *msg);
    msg->team_number = r->team_number;
    msg->player_number = r->player_number;
    msg->stamp = now;
    msg->pose = r->pose.pose;
    msg->pose_confidence = r->pose.confidence;
    msg->ball = r->pose.ball;
    msg->ball_known = r->pose.ball_known;
    msg->ball_age_s = r->world.ball.last_seen ? (float)cb_time_to_s(now - r->world.ball.last_seen) : -1.0f;
    msg->cost_es = p->plan.cost_es;
    msg->cost_defender = p->plan.cost_defender;
    msg->role = r->team.my_role;
    msg->fallen = p->exchange.status.fallen;
    msg->penalized = r->game.penalized;
}

/* Localization restarted around a pose the rules put the robot at. */
static void relocate(struct cb_player *p, struct cb_pose2d at, int attack_yellow)
{
    struct cb_loc_params lp = p->config.loc;
    lp.start[0] = at.x;
    lp.start[1] = at.y;
    lp.start[2] = at.theta;
    lp.init = CB_LOC_INIT_START;
    lp.opponent_goal_yellow = attack_yellow;
    cb_loc_init(&p->loc, &lp, ((uint64_t)p->robot.player_number << 32) ^ p->cognition_cycles);
}

void cb_player_game_in(struct cb_player *p, const struct cb_game *game, cb_time_us now)
{
    /* 2008 rules: the blue team defends the sky-blue goal and attacks the yellow one. */
    int attack_yellow = game->team_color == CB_TEAM_BLUE;
    const struct cb_game *was = &p->robot.game;
    /* Placements by the rules the robot can know: a removed robot comes back
     * at its re-entry point; for the second half robots are put on their
     * kick-off positions of the new side. */
    if (was->penalized && !game->penalized)
        relocate(p, cb_game_state_reentry_pose(p->robot.player_number), attack_yellow);
    else if (was->first_half && !game->first_half && game->state == CB_GAME_INITIAL)
        relocate(p, cb_game_state_kickoff_pose(p->robot.player_number, game->our_kickoff), attack_yellow);
    p->robot.game = *game;
    p->robot.game.stamp = now;
    if (attack_yellow != p->loc.opponent_goal_yellow)
        cb_loc_set_opponent_goal(&p->loc, attack_yellow);
    cb_vision_set_opponent_goal(&p->vision, attack_yellow);
}

size_t cb_player_gc_return_out(struct cb_player *p, cb_time_us now, uint8_t out[CB_GC_RETURN_SIZE])
{
    uint32_t message;
    if (!cb_game_state_return_due(&p->robot.gc_return, now, &message))
        return 0;
    cb_gc_encode_return(p->robot.team_number, p->robot.player_number, message, out);
    return CB_GC_RETURN_SIZE;
}

void cb_player_chest_button(struct cb_player *p, cb_time_us now)
{
    struct cb_game g = p->robot.game;
    cb_game_state_button(&g, &p->robot.gc_return);
    cb_player_game_in(p, &g, now);
}
