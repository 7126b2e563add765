/* Representation: cb_game, the match state as the GameController (or the
 * buttons) says, from this robot's side. */
#ifndef CB_GAME_H
#define CB_GAME_H

#include <stdint.h>

#include "cb/time.h"

enum cb_game_state {
    CB_GAME_INITIAL,
    CB_GAME_READY,
    CB_GAME_SET,
    CB_GAME_PLAYING,
    CB_GAME_FINISHED,
    CB_GAME_STATE_NUM
};

enum cb_team_color { CB_TEAM_BLUE, CB_TEAM_RED };

struct cb_game {
    cb_time_us stamp;          /* when last updated */
    int state;                 /* enum cb_game_state */
    int first_half;            /* 1 in the first half */
    int our_kickoff;           /* 1 when our team kicks off */
    int team_color;            /* enum cb_team_color */
    int team_number;
    int our_score, their_score;
    int secs_remaining;        /* s in the half */
    int penalized;             /* 1 while this robot is penalized */
    int penalty_secs;          /* s until the penalty ends */
    uint32_t packets_received; /* accepted GameController packets */
    uint32_t packets_ignored;  /* malformed or foreign packets */
};

/* The robot's side of the GameController return channel: what it has to
 * say and when it last said something. */
struct cb_gc_return {
    cb_time_us last_sent;      /* us, when the last return packet went out */
    int sent_any;              /* 1 once a packet went out */
    int has_pending;           /* 1 while the chest button's request waits */
    uint32_t pending;          /* enum cb_gc_return_message of that request */
    uint32_t sent;             /* return packets written */
};

#endif
