/* The robot's GameController link: a UDP socket on the GameController's
 * port (3838) that takes its broadcast packets into the core
 * (cb_game_state_packet_in, cb_player_game_in) and sends the core's return
 * packets (cb_player_gc_return_out) back to the GameController last heard,
 * on the same port as the v1 return packet wants. Non-blocking: one
 * cb_gc_link_cycle per image cycle, on the image thread, which owns the
 * cognition player; nothing else touches the link. */
#ifndef CB_NAOQI_GC_LINK_H
#define CB_NAOQI_GC_LINK_H

#include <netinet/in.h>
#include <stddef.h>
#include <stdint.h>

#include "cb/player.h"

struct cb_gc_link {
    int fd;                     /* the UDP socket; -1 when closed */
    uint16_t return_port;       /* the GameController's port for return packets */
    struct sockaddr_in gc;      /* the GameController last heard */
    int have_gc;                /* 1 once a packet came */
    uint64_t datagrams;         /* datagrams read (accepted or not) */
    uint64_t returns_sent;
    uint64_t send_errors;
};

/* Opens the link: binds UDP port (0: any free port, for tests) on every
 * interface, with broadcast reception shared with other processes on the
 * host; return packets go to return_port of the sender. Returns 0, or -1
 * with err naming the failing call (l closed). */
int cb_gc_link_open(struct cb_gc_link *l, uint16_t port, uint16_t return_port, char *err, size_t err_size);
/* The port the link is bound to (after port 0, the one picked), 0 if closed. */
uint16_t cb_gc_link_port(const struct cb_gc_link *l);
/* Takes every waiting datagram into p at now (the core counts refused ones
 * in p->robot.game.packets_ignored) and, once a GameController has been
 * heard, sends p's return packet when one is due. Returns the number of
 * datagrams read, or -1 on a socket error other than "nothing waiting". */
int cb_gc_link_cycle(struct cb_gc_link *l, struct cb_player *p, cb_time_us now);
/* Closes the socket (a closed link is left as it is). */
void cb_gc_link_close(struct cb_gc_link *l);

#endif
