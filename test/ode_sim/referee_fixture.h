/* Shared by the referee and drill tests: a world of two robots (home player
 * 2, away player 2) standing at their kick-off poses under a fresh referee,
 * to be stepped without physics. */
#ifndef TEST_ODE_SIM_REFEREE_FIXTURE_H
#define TEST_ODE_SIM_REFEREE_FIXTURE_H

#include "sim.h"
#include "sim_referee.h"

/* Builds it from config/; returns 0, or -1 when a config or the world fails. */
static inline int referee_fixture_setup(struct sim_world *world, struct cb_body *body, struct cb_player_config *config,
                                        struct sim_referee *ref)
{
    struct sim_params p;
    struct cb_config_error e;
    char msg[400];
    if (cb_body_load_file("config/nao_body.ini", body, &e) != 0 || cb_player_load_config("config", config, &e) != 0)
        return -1;
    sim_default_params(&p);
    if (sim_world_create(world, &p, body, config, 2, 1, msg, sizeof msg) != 0)
        return -1;
    int team[2] = {0, 1}, number[2] = {2, 2};
    struct sim_referee_params rp;
    sim_referee_default_params(&rp);
    sim_referee_init(ref, &rp, 2, team, number, 1, 2);
    for (int r = 0; r < 2; r++) {
        double pose[3];
        sim_referee_kickoff_pose(ref, r, pose);
        sim_robot_place(world, r, pose[0], pose[1], pose[2], config->motion.stand_pose, 0.0);
    }
    return 0;
}

#endif
