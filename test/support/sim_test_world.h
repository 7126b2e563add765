/* Shared by the simulator tests: a world built from the shipped body and
 * player configuration. */
#ifndef SIM_TEST_WORLD_H
#define SIM_TEST_WORLD_H

#include "cb_test.h"
#include "sim.h"

/* Loads config/nao_body.ini into body and config/ into config, then creates w
 * with n_robots robots and the given seed, with params p (NULL: the
 * simulator's defaults). Fails the running test, naming the error, when a
 * file or the world is bad. */
static inline void sim_test_world_create(struct sim_world *w, struct cb_body *body, struct cb_player_config *config,
                                         const struct sim_params *p, int n_robots, uint64_t seed)
{
    struct sim_params def;
    struct cb_config_error e;
    char msg[400];
    if (cb_body_load_file("config/nao_body.ini", body, &e) != 0) {
        print_error("%s\n", cb_config_error_format(&e, msg, sizeof msg));
        fail();
    }
    cb_player_default_config(config);
    if (cb_player_load_config("config", config, &e) != 0) {
        print_error("%s\n", cb_config_error_format(&e, msg, sizeof msg));
        fail();
    }
    if (!p) {
        sim_default_params(&def);
        p = &def;
    }
    if (sim_world_create(w, p, body, config, n_robots, seed, msg, sizeof msg) != 0) {
        print_error("%s\n", msg);
        fail();
    }
}

#endif
