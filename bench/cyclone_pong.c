/* The Cyclone DDS end of bench/dds_latency: a reader written with Cyclone's C API
 * (types compiled from idl/FusedState.idl by Cyclone's idlc). It answers the
 * Fast DDS sender not with an echo but with receive times: an echo's return leg
 * would mix Cyclone → Fast DDS into a Fast DDS → Cyclone figure, whereas one host
 * has one CLOCK_MONOTONIC, so receive time − the sender's stamp (t_ns) is the
 * one-way latency itself.
 *
 *   cyclone_pong <domain> <topic> <reliable 0|1> stamps|count <expect> <timeout_s>
 *
 * Prints "matched" (or "unmatched") once its reader has matched a writer, then
 * collects until <expect> samples, 1 s without any once some came, or the timeout;
 * then prints "t_ns receive_ns" per sample (stamps), or "count first_ns last_ns"
 * (count). Samples are taken and stamped in the data-available listener, on
 * Cyclone's receive thread, as Fast DDS's listener does on the other side.
 *
 * Loopback only: 127.0.0.1 is the only interface, no multicast, and 127.0.0.1 is
 * the discovery peer. */

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "FusedState.h"
#include "dds/dds.h"

static const char* kLoopback =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

typedef struct {
  long long sent;
  long long received;
} Stamp;

static pthread_mutex_t g_mutex = PTHREAD_MUTEX_INITIALIZER;
static Stamp* g_stamps = NULL;
static long long g_capacity = 0;
static long long g_count = 0;
static long long g_first_ns = 0;
static long long g_last_ns = 0;

static long long monotonic_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

static void on_data_available(dds_entity_t reader, void* arg) {
  (void)arg;
  void* samples[16] = {NULL};
  dds_sample_info_t infos[16];
  int n;
  while ((n = dds_take(reader, samples, infos, 16, 16)) > 0) {
    const long long now = monotonic_ns();
    pthread_mutex_lock(&g_mutex);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      if (g_count++ == 0) g_first_ns = now;
      g_last_ns = now;
      if (g_stamps != NULL && g_count <= g_capacity) {
        g_stamps[g_count - 1].sent = (long long)((const sf_msg_FusedState*)samples[i])->t_ns;
        g_stamps[g_count - 1].received = now;
      }
    }
    pthread_mutex_unlock(&g_mutex);
    dds_return_loan(reader, samples, n);
  }
}

int main(int argc, char** argv) {
  if (argc != 7) {
    fprintf(stderr, "usage: %s <domain> <topic> <reliable 0|1> stamps|count <expect> <timeout_s>\n",
            argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const int reliable = atoi(argv[3]) != 0;
  const int stamps = strcmp(argv[4], "stamps") == 0;
  const long long expect = atoll(argv[5]);
  const double timeout_s = atof(argv[6]);
  if (stamps) {
    g_capacity = expect;
    g_stamps = calloc((size_t)expect, sizeof(Stamp));
    if (g_stamps == NULL) return 1;
  }

  const dds_entity_t dom = dds_create_domain(domain, kLoopback);
  if (dom < 0) {
    fprintf(stderr, "cyclone_pong: cannot create domain %d: %s\n", (int)domain,
            dds_strretcode(dom));
    return 1;
  }
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_pong: cannot create participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  const dds_entity_t topic =
      dds_create_topic(participant, &sf_msg_FusedState_desc, argv[2], NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "cyclone_pong: cannot create topic %s: %s\n", argv[2], dds_strretcode(topic));
    return 1;
  }
  /* As the Fast DDS receiver: KEEP_LAST 100, best effort or reliable. */
  dds_qos_t* qos = dds_create_qos();
  if (reliable)
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  else
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
  dds_listener_t* listener = dds_create_listener(NULL);
  dds_lset_data_available(listener, on_data_available);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "cyclone_pong: cannot create reader: %s\n", dds_strretcode(reader));
    return 1;
  }

  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  dds_subscription_matched_status_t matched = {0};
  while (matched.current_count == 0 && dds_time() < deadline) {
    dds_get_subscription_matched_status(reader, &matched);
    if (matched.current_count == 0) dds_sleepfor(DDS_MSECS(5));
  }
  printf("%s\n", matched.current_count > 0 ? "matched" : "unmatched");
  fflush(stdout);

  for (int done = 0; !done && dds_time() < deadline;) {
    dds_sleepfor(DDS_MSECS(20));
    pthread_mutex_lock(&g_mutex);
    done = g_count >= expect || (g_count > 0 && monotonic_ns() - g_last_ns > 1000000000LL);
    pthread_mutex_unlock(&g_mutex);
  }
  /* Stop the listener before reading what it wrote. */
  dds_delete(participant);
  if (stamps) {
    const long long n = g_count < g_capacity ? g_count : g_capacity;
    for (long long i = 0; i < n; ++i) printf("%lld %lld\n", g_stamps[i].sent, g_stamps[i].received);
  } else {
    printf("%lld %lld %lld\n", g_count, g_first_ns, g_last_ns);
  }
  free(g_stamps);
  return 0;
}
