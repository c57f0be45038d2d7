// A reader of the fleet network written against Eclipse Cyclone DDS, another vendor than the
// project's Fast DDS, with types that idlc generated from our idl/convoy_types.idl. It reads
// every fleet topic for a bounded time, checks each decoded sample against the mission (names,
// enum values, finite and plausible numbers, per-writer ordering), writes one JSON line per
// sample and ends with a JSON summary line on stdout.
//
// Exit: 0 every topic was read and every sample passed, 1 a sample failed or a topic was never
// heard, 2 bad usage or Cyclone could not be set up.

// clock_gettime(CLOCK_MONOTONIC) is POSIX, not ISO C.
#define _POSIX_C_SOURCE 200809L

#include <dds/dds.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "convoy_types.h"

#define MAX_VEHICLES 64
#define MAX_NAME 64
#define MAX_REPORTED_FAILURES 20

// Plausible bounds for a Heron on the test missions.
#define MAX_ABS_POS_M 2000.0
#define MAX_SPEED_MPS 4.0
#define MAX_ABS_ANGLE_DEG 720.0
#define MAX_ABS_RATE_DEGPS 360.0

// Loopback only, no multicast (loopback has none), like the Fast DDS side's convoy_participant
// profile. Both sides send discovery to the well-known ports of participant indices 0..63 on
// 127.0.0.1, so Cyclone takes such an index ("auto") to be found by a Fast DDS participant
// that starts later, and announces itself every second as the Fast DDS side does.
static const char* kDefaultConfig =
    "<CycloneDDS><Domain Id=\"any\">"
    "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>"
    "<SPDPInterval>1s</SPDPInterval>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
    "</Domain></CycloneDDS>";

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int sig) {
  (void)sig;
  g_stop = 1;
}

static char g_vehicles[MAX_VEHICLES][MAX_NAME];
static int g_vehicle_count = 0;
static double g_warp = 0.0;  // expected sim clock warp; 0: not checked
static FILE* g_samples = NULL;
static long g_failures = 0;

static void fail(const char* topic, const char* fmt, ...) {
  ++g_failures;
  if (g_failures > MAX_REPORTED_FAILURES) return;
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "cyclone_reader: %s: ", topic);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
}

// ---- checks ----

static int is_vehicle(const char* name) {
  if (name == NULL) return 0;
  for (int i = 0; i < g_vehicle_count; ++i) {
    if (strcmp(g_vehicles[i], name) == 0) return 1;
  }
  return 0;
}

static void check_vehicle(const char* topic, const char* field, const char* name,
                          int may_be_empty) {
  if (may_be_empty && name != NULL && name[0] == '\0') return;
  if (!is_vehicle(name))
    fail(topic, "%s '%s' is not a vehicle of the mission", field, name ? name : "(null)");
}

static void check_range(const char* topic, const char* field, double v, double lo, double hi) {
  if (!isfinite(v) || v < lo || v > hi) fail(topic, "%s %g not in [%g, %g]", field, v, lo, hi);
}

static double g_clock_s = -1.0;  // newest sim time read on sim/clock

// A stamp is sim time: not negative, and not far ahead of the clock read so far.
static void check_stamp(const char* topic, const char* field, double t) {
  const double ahead = g_clock_s < 0.0 ? 1e9 : g_clock_s + 60.0;
  check_range(topic, field, t, 0.0, ahead);
}

static void check_position(const char* topic, double x, double y) {
  check_range(topic, "x_m", x, -MAX_ABS_POS_M, MAX_ABS_POS_M);
  check_range(topic, "y_m", y, -MAX_ABS_POS_M, MAX_ABS_POS_M);
}

// ---- JSON output ----

static void json_string(FILE* f, const char* s) {
  fputc('"', f);
  for (const unsigned char* p = (const unsigned char*)(s ? s : ""); *p; ++p) {
    if (*p == '"' || *p == '\\') {
      fprintf(f, "\\%c", *p);
    } else if (*p < 0x20) {
      fprintf(f, "\\u%04x", *p);
    } else {
      fputc(*p, f);
    }
  }
  fputc('"', f);
}

// JSON has no NaN or infinity: those are written as null (and have failed a check already).
static void json_number(FILE* f, double v) {
  if (isfinite(v)) {
    fprintf(f, "%.17g", v);
  } else {
    fputs("null", f);
  }
}

static void out_begin(const char* topic) {
  fputs("{\"topic\":", g_samples);
  json_string(g_samples, topic);
}
static void out_str(const char* key, const char* v) {
  fprintf(g_samples, ",\"%s\":", key);
  json_string(g_samples, v);
}
static void out_num(const char* key, double v) {
  fprintf(g_samples, ",\"%s\":", key);
  json_number(g_samples, v);
}
static void out_int(const char* key, long long v) {
  fprintf(g_samples, ",\"%s\":%lld", key, v);
}
static void out_uint(const char* key, unsigned long long v) {
  fprintf(g_samples, ",\"%s\":%llu", key, v);
}
static void out_bool(const char* key, bool v) {
  fprintf(g_samples, ",\"%s\":%s", key, v ? "true" : "false");
}
static void out_end(void) {
  fputs("}\n", g_samples);
}

// ---- one handler per topic ----

// Per sender: the newest point seq while the recipient stays the same. A sender that gets a
// new follower re-sends its recent points to it, so the order restarts with a new recipient.
struct PointStream {
  char sender[MAX_NAME];
  char recipient[MAX_NAME];
  unsigned long long seq;
};
static struct PointStream g_streams[MAX_VEHICLES];
static int g_stream_count = 0;

static void on_trajectory_point(const char* topic, const void* sample) {
  const convoy_idl_TrajectoryPoint* p = sample;
  check_vehicle(topic, "sender", p->sender, 0);
  check_vehicle(topic, "recipient", p->recipient, 0);
  check_position(topic, p->x_m, p->y_m);
  check_stamp(topic, "seed_time_s", p->seed_time_s);
  check_range(topic, "speed_mps", p->speed_mps, -0.5, MAX_SPEED_MPS);
  check_range(topic, "heading_deg", p->heading_deg, -MAX_ABS_ANGLE_DEG, MAX_ABS_ANGLE_DEG);
  check_range(topic, "turn_rate_degps", p->turn_rate_degps, -MAX_ABS_RATE_DEGPS,
              MAX_ABS_RATE_DEGPS);
  struct PointStream* s = NULL;
  for (int i = 0; i < g_stream_count; ++i) {
    if (strcmp(g_streams[i].sender, p->sender) == 0) s = &g_streams[i];
  }
  if (s == NULL && g_stream_count < MAX_VEHICLES) {
    s = &g_streams[g_stream_count++];
    snprintf(s->sender, sizeof s->sender, "%s", p->sender);
  } else if (s != NULL && strcmp(s->recipient, p->recipient) == 0 && p->seq <= s->seq) {
    fail(topic, "%s -> %s: seq %llu after %llu (not increasing)", p->sender, p->recipient,
         (unsigned long long)p->seq, s->seq);
  }
  if (s != NULL) {
    snprintf(s->recipient, sizeof s->recipient, "%s", p->recipient);
    s->seq = p->seq;
  }
  out_begin(topic);
  out_str("sender", p->sender);
  out_str("recipient", p->recipient);
  out_uint("convoy_id", p->convoy_id);
  out_uint("seq", p->seq);
  out_num("x_m", p->x_m);
  out_num("y_m", p->y_m);
  out_num("seed_time_s", p->seed_time_s);
  out_num("speed_mps", p->speed_mps);
  out_num("heading_deg", p->heading_deg);
  out_num("turn_rate_degps", p->turn_rate_degps);
  out_end();
}

static void on_neighbour_error(const char* topic, const void* sample) {
  const convoy_idl_NeighbourError* e = sample;
  check_vehicle(topic, "vehicle", e->vehicle, 0);
  if (e->rank < 1 || e->rank >= g_vehicle_count) {
    fail(topic, "%s: rank %d not in [1, %d]", e->vehicle, (int)e->rank, g_vehicle_count - 1);
  }
  check_range(topic, "range_error_m", e->range_error_m, -MAX_ABS_POS_M, MAX_ABS_POS_M);
  check_range(topic, "speed_error_mps", e->speed_error_mps, -2 * MAX_SPEED_MPS, 2 * MAX_SPEED_MPS);
  check_stamp(topic, "stamp_s", e->stamp_s);
  out_begin(topic);
  out_str("vehicle", e->vehicle);
  out_int("rank", e->rank);
  out_num("range_error_m", e->range_error_m);
  out_num("speed_error_mps", e->speed_error_mps);
  out_num("stamp_s", e->stamp_s);
  out_end();
}

// The role's name as our side writes it in logs and tables; NULL for a value not in the IDL.
static const char* role_name(convoy_idl_Role r) {
  switch (r) {
    case convoy_idl_ROLE_IDLE: return "idle";
    case convoy_idl_ROLE_LEADER: return "leader";
    case convoy_idl_ROLE_FOLLOWER: return "follower";
    case convoy_idl_ROLE_RETURNING: return "returning";
  }
  return NULL;
}

static void on_node_report(const char* topic, const void* sample) {
  const convoy_idl_NodeReport* r = sample;
  check_vehicle(topic, "vehicle", r->vehicle, 0);
  check_position(topic, r->x_m, r->y_m);
  check_range(topic, "heading_deg", r->heading_deg, -MAX_ABS_ANGLE_DEG, MAX_ABS_ANGLE_DEG);
  check_range(topic, "speed_mps", r->speed_mps, -0.5, MAX_SPEED_MPS);
  check_stamp(topic, "stamp_s", r->stamp_s);
  const char* role = role_name(r->role);
  if (role == NULL) fail(topic, "%s: role %d is not a Role", r->vehicle, (int)r->role);
  out_begin(topic);
  out_str("vehicle", r->vehicle);
  out_num("x_m", r->x_m);
  out_num("y_m", r->y_m);
  out_num("heading_deg", r->heading_deg);
  out_num("speed_mps", r->speed_mps);
  out_num("stamp_s", r->stamp_s);
  out_str("role", role);
  out_end();
}

static void on_task(const char* topic, const void* sample) {
  const convoy_idl_Task* t = sample;
  const char* kind = t->kind == convoy_idl_TASK_WAYPOINT ? "waypoint"
                     : t->kind == convoy_idl_TASK_CONVOY ? "convoy"
                                                         : NULL;
  if (kind == NULL) fail(topic, "task %u: kind %d is not a TaskKind", t->task_id, (int)t->kind);
  if (t->task_id == 0) fail(topic, "task id 0");
  if (t->issuer[0] == '\0') fail(topic, "task %u: empty issuer", t->task_id);
  check_stamp(topic, "posted_s", t->posted_s);
  check_range(topic, "speed_mps", t->speed_mps, 0.0, MAX_SPEED_MPS);
  if (t->kind == convoy_idl_TASK_WAYPOINT && t->points._length == 0) {
    fail(topic, "waypoint task %u without points", t->task_id);
  }
  for (uint32_t i = 0; i < t->points._length; ++i) {
    check_position(topic, t->points._buffer[i].x_m, t->points._buffer[i].y_m);
  }
  if (t->kind == convoy_idl_TASK_CONVOY) {
    check_vehicle(topic, "target", t->target, 0);
    check_position(topic, t->target_x_m, t->target_y_m);
  }
  for (uint32_t i = 0; i < t->chain._length; ++i)
    check_vehicle(topic, "chain", t->chain._buffer[i], 0);
  out_begin(topic);
  out_uint("task_id", t->task_id);
  out_str("kind", kind ? kind : "?");
  out_str("issuer", t->issuer);
  out_num("posted_s", t->posted_s);
  out_uint("points", t->points._length);
  if (t->points._length > 0) {
    out_num("first_x_m", t->points._buffer[0].x_m);
    out_num("first_y_m", t->points._buffer[0].y_m);
  }
  out_int("laps", t->laps);
  out_num("speed_mps", t->speed_mps);
  out_str("target", t->target);
  out_num("target_x_m", t->target_x_m);
  out_num("target_y_m", t->target_y_m);
  fputs(",\"chain\":[", g_samples);
  for (uint32_t i = 0; i < t->chain._length; ++i) {
    if (i > 0) fputc(',', g_samples);
    json_string(g_samples, t->chain._buffer[i]);
  }
  fputc(']', g_samples);
  out_end();
}

static void on_bid(const char* topic, const void* sample) {
  const convoy_idl_Bid* b = sample;
  check_vehicle(topic, "bidder", b->bidder, 0);
  if (b->task_id == 0) fail(topic, "bid of %s for task id 0", b->bidder);
  check_range(topic, "cost_m", b->cost_m, 0.0, 100 * MAX_ABS_POS_M);
  check_stamp(topic, "stamp_s", b->stamp_s);
  out_begin(topic);
  out_uint("task_id", b->task_id);
  out_str("bidder", b->bidder);
  out_num("cost_m", b->cost_m);
  out_num("stamp_s", b->stamp_s);
  out_end();
}

static const char* activity_name(convoy_idl_Activity a) {
  switch (a) {
    case convoy_idl_ACTIVITY_IDLE: return "idle";
    case convoy_idl_ACTIVITY_LEADING: return "leading";
    case convoy_idl_ACTIVITY_JOINING: return "joining";
    case convoy_idl_ACTIVITY_CONVOYING: return "convoying";
    case convoy_idl_ACTIVITY_RETURNING: return "returning";
    case convoy_idl_ACTIVITY_HOME: return "home";
  }
  return NULL;
}

// What a status' role implies for its rank, target and activity (the agent's own rules).
static void check_status_role(const char* topic, const convoy_idl_ConvoyStatus* s) {
  const char* v = s->vehicle;
  const convoy_idl_Activity a = s->activity;
  if (s->role == convoy_idl_ROLE_LEADER) {
    if (s->rank != 0) fail(topic, "%s: leader with rank %d", v, (int)s->rank);
    if (a != convoy_idl_ACTIVITY_LEADING) fail(topic, "%s: leader not leading", v);
  } else if (s->role == convoy_idl_ROLE_FOLLOWER) {
    if (s->rank < 1 || s->rank >= g_vehicle_count) {
      fail(topic, "%s: follower with rank %d", v, (int)s->rank);
    }
    check_vehicle(topic, "target", s->target, 0);
    if (strcmp(s->target, v) == 0) fail(topic, "%s follows itself", v);
    if (a != convoy_idl_ACTIVITY_JOINING && a != convoy_idl_ACTIVITY_CONVOYING) {
      fail(topic, "%s: follower neither joining nor convoying", v);
    }
  } else if (s->role == convoy_idl_ROLE_IDLE) {
    if (a != convoy_idl_ACTIVITY_IDLE) fail(topic, "%s: idle role, activity %d", v, (int)a);
  } else if (s->role == convoy_idl_ROLE_RETURNING) {
    if (a != convoy_idl_ACTIVITY_RETURNING && a != convoy_idl_ACTIVITY_HOME) {
      fail(topic, "%s: returning role, activity %d", v, (int)a);
    }
  } else {
    fail(topic, "%s: role %d is not a Role", v, (int)s->role);
  }
  if (s->in_range && a != convoy_idl_ACTIVITY_CONVOYING) {
    fail(topic, "%s: in range while not convoying", v);
  }
}

static void on_status(const char* topic, const void* sample) {
  const convoy_idl_ConvoyStatus* s = sample;
  check_vehicle(topic, "vehicle", s->vehicle, 0);
  check_vehicle(topic, "target", s->target, 1);
  const char* activity = activity_name(s->activity);
  if (activity == NULL)
    fail(topic, "%s: activity %d is not an Activity", s->vehicle, (int)s->activity);
  check_status_role(topic, s);
  if (s->queue_length < 0) fail(topic, "%s: queue length %d", s->vehicle, (int)s->queue_length);
  if (s->peers_heard < 0 || s->peers_heard >= g_vehicle_count) {
    fail(topic, "%s: peers heard %d not in [0, %d]", s->vehicle, (int)s->peers_heard,
         g_vehicle_count - 1);
  }
  check_range(topic, "range_error_m", s->range_error_m, -MAX_ABS_POS_M, MAX_ABS_POS_M);
  check_range(topic, "speed_error_mps", s->speed_error_mps, -2 * MAX_SPEED_MPS, 2 * MAX_SPEED_MPS);
  check_range(topic, "desired_speed_mps", s->desired_speed_mps, -MAX_SPEED_MPS, MAX_SPEED_MPS);
  check_range(topic, "desired_heading_deg", s->desired_heading_deg, -MAX_ABS_ANGLE_DEG,
              MAX_ABS_ANGLE_DEG);
  check_stamp(topic, "stamp_s", s->stamp_s);
  out_begin(topic);
  out_str("vehicle", s->vehicle);
  out_str("role", role_name(s->role));
  out_str("target", s->target);
  out_int("rank", s->rank);
  out_int("queue_length", s->queue_length);
  out_num("range_error_m", s->range_error_m);
  out_num("speed_error_mps", s->speed_error_mps);
  out_num("desired_speed_mps", s->desired_speed_mps);
  out_num("desired_heading_deg", s->desired_heading_deg);
  out_bool("in_range", s->in_range);
  out_str("behaviours", s->behaviours);
  out_num("stamp_s", s->stamp_s);
  out_int("peers_heard", s->peers_heard);
  out_str("activity", activity ? activity : "?");
  out_bool("halted", s->halted);
  out_uint("last_command_id", s->last_command_id);
  out_bool("route_complete", s->route_complete);
  out_end();
}

static void on_ground_command(const char* topic, const void* sample) {
  const convoy_idl_GroundCommand* c = sample;
  const char* kind = c->kind == convoy_idl_COMMAND_HALT     ? "halt"
                     : c->kind == convoy_idl_COMMAND_RESUME ? "resume"
                     : c->kind == convoy_idl_COMMAND_RETURN ? "return"
                                                            : NULL;
  if (kind == NULL) fail(topic, "kind %d is not a GroundCommandKind", (int)c->kind);
  if (c->command_id == 0) fail(topic, "command id 0");
  check_vehicle(topic, "vehicle", c->vehicle, 1);
  check_stamp(topic, "stamp_s", c->stamp_s);
  out_begin(topic);
  out_str("kind", kind ? kind : "?");
  out_str("issuer", c->issuer);
  out_num("stamp_s", c->stamp_s);
  out_uint("command_id", c->command_id);
  out_str("vehicle", c->vehicle);
  out_end();
}

static unsigned long long g_clock_step = 0;
static int g_clock_seen = 0;

static void on_sim_clock(const char* topic, const void* sample) {
  const convoy_idl_SimClock* c = sample;
  check_range(topic, "sim_time_s", c->sim_time_s, 0.0, 1e7);
  if (g_warp > 0.0 && !(fabs(c->warp - g_warp) <= 1e-9 * g_warp)) {
    fail(topic, "warp %g, the fleet runs at %g", c->warp, g_warp);
  }
  if (g_clock_seen && (c->step <= g_clock_step || c->sim_time_s < g_clock_s)) {
    fail(topic, "went back: step %llu at %.3f s after step %llu at %.3f s",
         (unsigned long long)c->step, c->sim_time_s, g_clock_step, g_clock_s);
  }
  g_clock_seen = 1;
  g_clock_step = c->step;
  g_clock_s = c->sim_time_s;
  out_begin(topic);
  out_num("sim_time_s", c->sim_time_s);
  out_num("warp", c->warp);
  out_uint("step", c->step);
  out_end();
}

// ---- topics ----

struct Topic {
  const char* name;
  const dds_topic_descriptor_t* desc;
  int reliable;         // the writers are reliable: read reliably too
  int transient_local;  // the writers keep history for late joiners: take it
  void (*handle)(const char* topic, const void* sample);
  dds_entity_t reader;
  long count;
  long invalid;  // samples without data (a writer left: unregistered instance)
};

// Names and writer QoS as in agents/dds/include/convoy/dds/topics.h and qos/convoy_qos.xml.
// Every reader is volatile or transient-local and otherwise at its defaults, which every
// writer offers at least (no partitions, no deadline, automatic liveliness).
static struct Topic g_topics[] = {
    {"convoy/trajectory_point", &convoy_idl_TrajectoryPoint_desc, 1, 0, on_trajectory_point, 0, 0,
     0},
    {"convoy/neighbour_error", &convoy_idl_NeighbourError_desc, 0, 0, on_neighbour_error, 0, 0, 0},
    {"convoy/node_report", &convoy_idl_NodeReport_desc, 0, 0, on_node_report, 0, 0, 0},
    {"convoy/task", &convoy_idl_Task_desc, 1, 1, on_task, 0, 0, 0},
    {"convoy/bid", &convoy_idl_Bid_desc, 1, 0, on_bid, 0, 0, 0},
    {"convoy/status", &convoy_idl_ConvoyStatus_desc, 0, 0, on_status, 0, 0, 0},
    {"convoy/ground_command", &convoy_idl_GroundCommand_desc, 1, 0, on_ground_command, 0, 0, 0},
    {"sim/clock", &convoy_idl_SimClock_desc, 0, 0, on_sim_clock, 0, 0, 0},
};
#define TOPIC_COUNT (sizeof g_topics / sizeof g_topics[0])

static int create_reader(dds_entity_t participant, struct Topic* t) {
  const dds_entity_t topic = dds_create_topic(participant, t->desc, t->name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "cyclone_reader: cannot create topic %s: %s\n", t->name, dds_strretcode(topic));
    return 0;
  }
  dds_qos_t* qos = dds_create_qos();
  // Keep-last with a deep history: the reader never holds a reliable writer back.
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1000);
  dds_qset_reliability(qos, t->reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  dds_qset_durability(
      qos, t->transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  t->reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (t->reader < 0) {
    fprintf(stderr, "cyclone_reader: cannot create a reader on %s: %s\n", t->name,
            dds_strretcode(t->reader));
    return 0;
  }
  return 1;
}

// Takes what a reader holds; returns the number of samples taken.
static int drain(struct Topic* t) {
  enum { kBatch = 64 };
  void* samples[kBatch] = {NULL};
  dds_sample_info_t infos[kBatch];
  const dds_return_t n = dds_take(t->reader, samples, infos, kBatch, kBatch);
  if (n < 0) {
    fail(t->name, "take failed: %s", dds_strretcode(n));
    return 0;
  }
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) {
      ++t->invalid;
      continue;
    }
    ++t->count;
    t->handle(t->name, samples[i]);
  }
  if (n > 0) dds_return_loan(t->reader, samples, n);
  return n;
}

static double wall_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void usage(void) {
  fprintf(stderr,
          "usage: cyclone_reader --domain N --vehicles a,b,... [--duration-s S] [--warp W]\n"
          "                      [--samples FILE] [--config XML]\n"
          "Reads every fleet topic with Cyclone DDS until S wall seconds pass (default 60) or\n"
          "SIGINT/SIGTERM; one JSON line per sample to FILE (default stdout), a summary line\n"
          "on stdout.\n");
}

static int parse_vehicles(const char* list) {
  const char* p = list;
  while (*p) {
    const char* end = strchr(p, ',');
    const size_t len = end ? (size_t)(end - p) : strlen(p);
    if (len == 0 || len >= MAX_NAME || g_vehicle_count == MAX_VEHICLES) return 0;
    memcpy(g_vehicles[g_vehicle_count], p, len);
    g_vehicles[g_vehicle_count][len] = '\0';
    ++g_vehicle_count;
    p = end ? end + 1 : p + len;
  }
  return g_vehicle_count > 0;
}

int main(int argc, char** argv) {
  long domain = -1;
  double duration_s = 60.0;
  const char* samples_path = NULL;
  const char* config = kDefaultConfig;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (v == NULL) {
      fprintf(stderr, "cyclone_reader: %s needs a value\n", a);
      usage();
      return 2;
    }
    char* end = NULL;
    if (strcmp(a, "--domain") == 0) {
      domain = strtol(v, &end, 10);
      if (*end != '\0' || domain < 0 || domain > 231) {
        fprintf(stderr, "cyclone_reader: --domain '%s' is not in [0, 231]\n", v);
        return 2;
      }
    } else if (strcmp(a, "--duration-s") == 0) {
      duration_s = strtod(v, &end);
      if (*end != '\0' || !(duration_s > 0.0)) {
        fprintf(stderr, "cyclone_reader: --duration-s '%s' is not a positive number\n", v);
        return 2;
      }
    } else if (strcmp(a, "--warp") == 0) {
      g_warp = strtod(v, &end);
      if (*end != '\0' || !(g_warp > 0.0)) {
        fprintf(stderr, "cyclone_reader: --warp '%s' is not a positive number\n", v);
        return 2;
      }
    } else if (strcmp(a, "--vehicles") == 0) {
      if (!parse_vehicles(v)) {
        fprintf(stderr, "cyclone_reader: --vehicles '%s': give names a,b,... (under %d chars)\n", v,
                MAX_NAME);
        return 2;
      }
    } else if (strcmp(a, "--samples") == 0) {
      samples_path = v;
    } else if (strcmp(a, "--config") == 0) {
      config = v;
    } else {
      fprintf(stderr, "cyclone_reader: unknown option '%s'\n", a);
      usage();
      return 2;
    }
    ++i;
  }
  if (domain < 0 || g_vehicle_count == 0) {
    fprintf(stderr, "cyclone_reader: --domain and --vehicles are required\n");
    usage();
    return 2;
  }
  g_samples = stdout;
  if (samples_path != NULL) {
    g_samples = fopen(samples_path, "w");
    if (g_samples == NULL) {
      fprintf(stderr, "cyclone_reader: cannot write %s\n", samples_path);
      return 2;
    }
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  const dds_entity_t dom = dds_create_domain((dds_domainid_t)domain, config);
  if (dom < 0) {
    fprintf(stderr, "cyclone_reader: cannot create domain %ld: %s\n", domain, dds_strretcode(dom));
    return 2;
  }
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_reader: cannot create a participant in domain %ld: %s\n", domain,
            dds_strretcode(participant));
    dds_delete(dom);
    return 2;
  }
  const dds_entity_t waitset = dds_create_waitset(participant);
  int ok = waitset >= 0;
  for (size_t i = 0; ok && i < TOPIC_COUNT; ++i) {
    ok = create_reader(participant, &g_topics[i]);
    if (ok) {
      const dds_entity_t cond = dds_create_readcondition(g_topics[i].reader, DDS_ANY_STATE);
      ok = cond >= 0 && dds_waitset_attach(waitset, cond, (dds_attach_t)i) == DDS_RETCODE_OK;
    }
  }
  if (!ok) {
    dds_delete(dom);
    return 2;
  }
  fprintf(stderr, "cyclone_reader: reading %zu topics on domain %ld for up to %.0f s\n",
          TOPIC_COUNT, domain, duration_s);

  const double start = wall_s();
  while (!g_stop && wall_s() - start < duration_s) {
    dds_attach_t triggered[TOPIC_COUNT];
    const dds_return_t n = dds_waitset_wait(waitset, triggered, TOPIC_COUNT, DDS_MSECS(100));
    for (dds_return_t i = 0; i < n; ++i) {
      while (drain(&g_topics[triggered[i]]) > 0) {
      }
    }
  }
  for (size_t i = 0; i < TOPIC_COUNT; ++i) {
    while (drain(&g_topics[i]) > 0) {
    }
  }
  const double elapsed = wall_s() - start;
  if (g_samples != stdout) fclose(g_samples);
  dds_delete(dom);

  long missing = 0;
  for (size_t i = 0; i < TOPIC_COUNT; ++i) {
    if (g_topics[i].count == 0) {
      fprintf(stderr, "cyclone_reader: %s: no sample in %.0f s\n", g_topics[i].name, elapsed);
      ++missing;
    }
  }
  printf("{\"summary\":{\"wall_s\":%.1f,\"failures\":%ld,\"missing_topics\":%ld,\"counts\":{",
         elapsed, g_failures, missing);
  for (size_t i = 0; i < TOPIC_COUNT; ++i) {
    printf("%s\"%s\":%ld", i ? "," : "", g_topics[i].name, g_topics[i].count);
  }
  printf("},\"without_data\":{");
  for (size_t i = 0; i < TOPIC_COUNT; ++i) {
    printf("%s\"%s\":%ld", i ? "," : "", g_topics[i].name, g_topics[i].invalid);
  }
  printf("}}}\n");
  if (g_failures > MAX_REPORTED_FAILURES) {
    fprintf(stderr, "cyclone_reader: %ld more failures not shown\n",
            g_failures - MAX_REPORTED_FAILURES);
  }
  return g_failures == 0 && missing == 0 ? 0 : 1;
}
