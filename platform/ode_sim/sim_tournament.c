/* The tournament (sim_tournament.h): child processes, their JSON lines, the figures. */
#define _POSIX_C_SOURCE 200809L
#include "sim_tournament.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cb/plan.h"

struct child {
    pid_t pid;
    int fd;
    int game;
    char out[1024];
    size_t len;
};

static const char *behaviour(int b)
{
    return b == CB_PLAN_CHASER ? "chaser" : "market";
}

static int spawn(const struct sim_tournament_args *a, int game, struct child *c)
{
    int p[2];
    if (pipe(p) != 0)
        return -1;
    char seed[32], half[32], robots[16], loss[32], ready[32];
    snprintf(ready, sizeof ready, "%g", a->ready_s > 0 ? a->ready_s : 20.0);
    snprintf(seed, sizeof seed, "%llu", (unsigned long long)(a->seed + (uint64_t)game));
    snprintf(half, sizeof half, "%g", a->half_minutes);
    snprintf(robots, sizeof robots, "%d", a->per_team);
    snprintf(loss, sizeof loss, "%g", a->loss);
    pid_t pid = fork();
    if (pid < 0) {
        close(p[0]);
        close(p[1]);
        return -1;
    }
    if (pid == 0) {
        dup2(p[1], STDOUT_FILENO);
        close(p[0]);
        close(p[1]);
        char *argv[] = {(char *)a->self, "--scenario", "match", "--seed", seed, "--half-minutes", half,
                        "--robots", robots, "--home", (char *)behaviour(a->home), "--away",
                        (char *)behaviour(a->away), "--loss", loss, "--ready-seconds", ready, "--config",
                        (char *)a->config_dir, "--body",
                        (char *)a->body_file, "--json", "--quiet", NULL, NULL, NULL};
        if (a->away_config_dir) {
            int k = (int)(sizeof argv / sizeof argv[0]) - 3;
            argv[k] = "--away-config";
            argv[k + 1] = (char *)a->away_config_dir;
        }
        execv(a->self, argv);
        _exit(127);
    }
    close(p[1]);
    memset(c, 0, sizeof *c);
    c->pid = pid;
    c->fd = p[0];
    c->game = game;
    return 0;
}

static int json_int(const char *s, const char *key, int *out)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *p = strstr(s, pat);
    return p && sscanf(p + strlen(pat), "%d", out) == 1 ? 0 : -1;
}

/* Reads the output of the child that exited with status; adds its game. */
static void collect(struct child *c, int status, struct sim_tournament_result *res, double *gd, int *n_gd,
                    FILE *games_out)
{
    for (;;) {
        ssize_t k = read(c->fd, c->out + c->len, sizeof c->out - 1 - c->len);
        if (k > 0) {
            c->len += (size_t)k;
            if (c->len >= sizeof c->out - 1)
                break;
            continue;
        }
        if (k < 0 && errno == EINTR)
            continue;
        break;
    }
    c->out[c->len] = '\0';
    close(c->fd);
    int home = 0, away = 0, crashes = 0, stuck = 0, lost = 0, falls = 0, removals = 0;
    int own_home = 0, own_away = 0, falls_home = 0, mouth = 0;
    int ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && json_int(c->out, "goals_home", &home) == 0 &&
             json_int(c->out, "goals_away", &away) == 0 && json_int(c->out, "crashes", &crashes) == 0;
    json_int(c->out, "stuck", &stuck);
    json_int(c->out, "ball_lost", &lost);
    json_int(c->out, "falls", &falls);
    json_int(c->out, "falls_home", &falls_home);
    json_int(c->out, "mouth_home_s", &mouth);
    json_int(c->out, "removals", &removals);
    json_int(c->out, "own_goals_home", &own_home);
    json_int(c->out, "own_goals_away", &own_away);
    res->games++;
    if (!ok || crashes) {
        res->crashes++;
        if (games_out)
            fprintf(games_out, "game: index=%d crashed=1\n", c->game);
        return;
    }
    res->stuck += stuck;
    res->ball_lost += lost;
    res->falls += falls;
    res->falls_home += falls_home;
    res->mouth_home_s += mouth;
    res->removals += removals;
    res->own_goals_home += own_home;
    res->own_goals_away += own_away;
    res->wins += home > away;
    res->draws += home == away;
    res->losses += home < away;
    gd[(*n_gd)++] = home - away;
    if (games_out) {
        fprintf(games_out, "game: index=%d %s", c->game, c->out);
        fflush(games_out);
    }
}

int sim_tournament_run(const struct sim_tournament_args *a, struct sim_tournament_result *res, FILE *games_out,
                       char *err, size_t err_size)
{
    memset(res, 0, sizeof *res);
    if (a->games < 1 || a->games > SIM_TOURNAMENT_MAX_GAMES || a->jobs < 1 || a->jobs > 64) {
        snprintf(err, err_size, "games must be 1..%d and jobs 1..64", SIM_TOURNAMENT_MAX_GAMES);
        return -1;
    }
    double *gd = calloc((size_t)a->games, sizeof *gd);
    struct child *kids = calloc((size_t)a->jobs, sizeof *kids);
    if (!gd || !kids) {
        free(gd);
        free(kids);
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    int next = 0, running = 0, n_gd = 0, rc = 0;
    while (next < a->games || running > 0) {
        while (next < a->games && running < a->jobs) {
            if (spawn(a, next, &kids[running]) != 0) {
                snprintf(err, err_size, "cannot start %s: %s", a->self, strerror(errno));
                rc = -1;
                next = a->games;
                break;
            }
            next++;
            running++;
        }
        if (running == 0)
            break;
        /* Whichever game ends first; its one JSON line waits in the pipe. */
        int status = 0;
        pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR)
                continue;
            snprintf(err, err_size, "waitpid: %s", strerror(errno));
            rc = -1;
            break;
        }
        for (int i = 0; i < running; i++)
            if (kids[i].pid == pid) {
                collect(&kids[i], status, res, gd, &n_gd, games_out);
                kids[i] = kids[--running];
                break;
            }
    }
    double sum = 0.0, sq = 0.0;
    for (int i = 0; i < n_gd; i++)
        sum += gd[i];
    double mean = n_gd ? sum / n_gd : 0.0;
    for (int i = 0; i < n_gd; i++)
        sq += (gd[i] - mean) * (gd[i] - mean);
    res->goal_diff_mean = mean;
    res->goal_diff_se = n_gd > 1 ? sqrt(sq / (n_gd - 1)) / sqrt((double)n_gd) : 0.0;
    res->win_rate = res->games ? (double)res->wins / res->games : 0.0;
    res->draw_rate = res->games ? (double)res->draws / res->games : 0.0;
    free(gd);
    free(kids);
    return rc;
}
