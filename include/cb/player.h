/* cb_player: one robot's core. It owns the modules and a cb_robot and is the
 * only entry the platforms call:
 *   cb_player_cognition  at camera rate: camera -> vision -> world model ->
 *                        localization -> planner -> motion request;
 *   cb_player_motion     at actuator rate (100 Hz): engines -> joint targets,
 *                        stiffness, odometry;
 *   cb_player_team_in/out, cb_player_game_in, cb_player_gc_return_out,
 *   cb_player_chest_button: team messages and game state.
 * Cognition and motion meet only in p->exchange (the report's Figure 2.5):
 * cognition writes the motion request there and reads odometry and motion
 * status; motion does the opposite. In the simulator they run in lock-step;
 * a threaded platform guards the exchange and nothing else. */
#ifndef CB_PLAYER_H
#define CB_PLAYER_H

#include <stddef.h>
#include <stdint.h>

#include "cb/body.h"
#include "cb/camera_model.h"
#include "cb/colortable.h"
#include "cb/config.h"
#include "cb/gc_packet.h"
#include "cb/loc.h"
#include "cb/motion.h"
#include "cb/plan.h"
#include "cb/robot.h"
#include "cb/vision.h"
#include "cb/world_model.h"

struct cb_player_params {
    int team_number;
    int player_number;         /* 1..CB_MAX_TEAM */
    int team_color;            /* enum cb_team_color */
    float teammate_timeout_s;  /* s of silence before a teammate drops out */
};

/* Every module's parameters, as loaded from one config directory. */
struct cb_player_config {
    struct cb_player_params player;
    struct cb_camera_params camera;
    struct cb_vision_params vision;
    struct cb_world_model_params world_model;
    struct cb_loc_params loc;
    struct cb_plan_params plan;
    struct cb_motion_params motion;
    /* The body (nao_body.ini) for the camera matrix from the joint angles at
     * capture; n_links 0 (the default) leaves the camera matrix invalid. */
    struct cb_body body;
    /* The colour table (colortable.bin) given to vision; colortable_set 0
     * (the default) leaves every pixel "none". */
    struct cb_colortable colortable;
    int colortable_set;
};

struct cb_exchange {
    struct cb_motion_request request;   /* cognition -> motion */
    struct cb_odometry odometry;        /* motion -> cognition */
    struct cb_motion_status status;     /* motion -> cognition */
};

struct cb_player {
    struct cb_player_config config;
    struct cb_robot robot;
    struct cb_exchange exchange;
    struct cb_vision vision;
    struct cb_world_model world_model;
    struct cb_loc loc;
    struct cb_plan plan;
    struct cb_motion motion;
    uint32_t cognition_cycles;
    uint32_t motion_cycles;
    int chest_down;            /* the chest button at the last cognition cycle */
};

/* The parameter table for config/player.ini. */
extern const struct cb_param_table cb_player_param_table;
/* Writes the default player parameters into p. */
void cb_player_default_params(struct cb_player_params *p);
/* Writes every module's defaults into c. */
void cb_player_default_config(struct cb_player_config *c);
/* Loads player.ini, camera.ini, vision.ini, world_model.ini, loc.ini,
 * plan.ini, motion.ini, walk.ini, the key-frame motions in dir/motions, the
 * body nao_body.ini and the colour table colortable.bin on top of c. All or
 * nothing: returns 0, or -1 with err naming the file, line and key (or the
 * table file's problem), and c unchanged. */
int cb_player_load_config(const char *dir, struct cb_player_config *c, struct cb_config_error *err);

/* Initialises p from config (copied) with every random stream derived from seed. */
void cb_player_init(struct cb_player *p, const struct cb_player_config *config, uint64_t seed);
/* One camera-rate cycle on image (pixels may be NULL when the camera gave no
 * frame) with the sensors read at capture time: the camera matrix comes from
 * their joint angles and torso_angle through the config's body (invalid
 * without a frame, sensors or body), then vision. A press of the chest
 * button (released at the last cycle, down now) is cb_player_chest_button. */
void cb_player_cognition(struct cb_player *p, const struct cb_image *image,
                         const struct cb_sensors *sensors, cb_time_us now);
/* One actuator cycle: writes the joint targets and stiffness into act. */
void cb_player_motion(struct cb_player *p, const struct cb_sensors *sensors, cb_time_us now,
                      struct cb_actuators *act);
/* Takes a teammate's message received at now. Messages from another team, from
 * this robot itself or with a player number out of range are dropped and
 * counted. Returns 0 when taken, -1 when dropped. */
int cb_player_team_in(struct cb_player *p, const struct cb_team_message *msg, cb_time_us now);
/* Writes this robot's message for its teammates at now. */
void cb_player_team_out(struct cb_player *p, cb_time_us now, struct cb_team_message *msg);
/* Takes the game state (parsed from the GameController or set by buttons). */
void cb_player_game_in(struct cb_player *p, const struct cb_game *game, cb_time_us now);
/* Writes this robot's GameController return packet into out when one is due
 * at now (cb_game_state_return_due). Returns CB_GC_RETURN_SIZE, or 0 when
 * nothing is due. */
size_t cb_player_gc_return_out(struct cb_player *p, cb_time_us now, uint8_t out[CB_GC_RETURN_SIZE]);
/* The chest button was pressed at now (cb_game_state_button). */
void cb_player_chest_button(struct cb_player *p, cb_time_us now);

#endif
