/* The GameController protocol, version 7 (shared/reference/spl-protocols.md
 * §2.2): the 116-byte RoboCupGameControlData packet ("RGme") and the 16-byte
 * return packet ("RGrt", version 1), little-endian, as pure functions on
 * byte buffers. The platforms own the sockets; the simulator's referee
 * encodes with the same code the robots parse with.
 *
 * cb_gc_to_game() turns an accepted packet into this robot's cb_game. */
#ifndef CB_GC_PACKET_H
#define CB_GC_PACKET_H

#include <stddef.h>
#include <stdint.h>

#include "cb/game.h"
#include "cb/time.h"

#define CB_GC_PACKET_SIZE 116
#define CB_GC_VERSION 7
#define CB_GC_RETURN_SIZE 16
#define CB_GC_RETURN_VERSION 1
#define CB_GC_MAX_PLAYERS 11
#define CB_GC_PORT 3838

enum cb_gc_team_colour { CB_GC_TEAM_BLUE = 0, CB_GC_TEAM_RED = 1 };
enum cb_gc_goal_colour { CB_GC_GOAL_BLUE = 0, CB_GC_GOAL_YELLOW = 1 };
enum cb_gc_state { CB_GC_INITIAL = 0, CB_GC_READY = 1, CB_GC_SET = 2, CB_GC_PLAYING = 3, CB_GC_FINISHED = 4 };
/* Return messages: the two of v1, and ALIVE of the 2013 v7 headers, which
 * tells the GameController the robot is on the network. */
enum cb_gc_return_message { CB_GC_MAN_PENALISE = 0, CB_GC_MAN_UNPENALISE = 1, CB_GC_ALIVE = 2 };

/* Why a packet was refused (0: accepted). */
enum cb_gc_result {
    CB_GC_OK = 0,
    CB_GC_SHORT,         /* fewer bytes than the layout */
    CB_GC_OVERSIZED,     /* more bytes than the layout */
    CB_GC_BAD_HEADER,    /* not "RGme" / "RGrt" */
    CB_GC_BAD_VERSION,
    CB_GC_BAD_FIELD,     /* a state, colour or count out of its range */
    CB_GC_OTHER_TEAMS,   /* neither team is ours */
    CB_GC_RESULT_NUM
};

struct cb_gc_robot_info {
    uint16_t penalty;               /* 0 none; SPL v7 penalty codes otherwise */
    uint16_t secs_till_unpenalised; /* s */
};

struct cb_gc_team_info {
    uint8_t team_number;
    uint8_t team_colour;            /* enum cb_gc_team_colour */
    uint8_t goal_colour;            /* enum cb_gc_goal_colour: the goal this team defends */
    uint8_t score;
    struct cb_gc_robot_info players[CB_GC_MAX_PLAYERS]; /* [player number - 1] */
};

struct cb_gc_packet {
    uint32_t version;
    uint8_t players_per_team;
    uint8_t state;                  /* enum cb_gc_state */
    uint8_t first_half;             /* 1 in the first half */
    uint8_t kick_off_team;          /* team colour */
    uint8_t secondary_state;        /* 0 normal, 1 penalty shoot-out */
    uint8_t drop_in_team;           /* team colour */
    uint16_t drop_in_time;          /* s since the last drop-in; 0xFFFF before the first */
    uint32_t secs_remaining;        /* s in the half */
    struct cb_gc_team_info teams[2];
};

/* Parses a GameController packet of len bytes. Returns CB_GC_OK and fills
 * out, or the reason it was refused (out untouched). */
int cb_gc_parse(const uint8_t *buf, size_t len, struct cb_gc_packet *out);

/* Encodes p as a 116-byte version-7 packet into out. */
void cb_gc_encode(const struct cb_gc_packet *p, uint8_t out[CB_GC_PACKET_SIZE]);

/* Writes into game what p says for robot player_number (1-based) of
 * team_number, stamped now; the packet counters in game are kept. Returns
 * CB_GC_OK, or CB_GC_OTHER_TEAMS (game untouched) when neither team is ours. */
int cb_gc_to_game(const struct cb_gc_packet *p, int team_number, int player_number, cb_time_us now,
                  struct cb_game *game);

/* Encodes the robot's return packet (message: enum cb_gc_return_message). */
void cb_gc_encode_return(int team_number, int player_number, uint32_t message, uint8_t out[CB_GC_RETURN_SIZE]);

/* Parses a return packet. Returns CB_GC_OK and fills the outputs, or why not. */
int cb_gc_parse_return(const uint8_t *buf, size_t len, int *team_number, int *player_number, uint32_t *message);

/* Returns a short name for a cb_gc_result ("short", "bad header", ...). */
const char *cb_gc_result_name(int result);

#endif
