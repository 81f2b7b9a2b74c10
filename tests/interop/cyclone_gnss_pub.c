/* A GNSS receiver on another vendor's DDS: publishes sf::msg::GnssFix samples
 * (types from our IDL, compiled by Cyclone's idlc) for a seafuse vessel to take
 * as a sensor input. Prints each published fix (seq, t_valid_ns, lat, lon, h) so
 * the test can compare what the runtime received.
 *
 *   cyclone_gnss_pub <domain> <topic> <count> <rate_hz> <timeout_s> [malformed]
 *
 * With "malformed", every other sample is a good fix and the ones between are
 * each broken in one way (the cases of malformed_case() in turn): what a buggy
 * or hostile writer can put on the topic. Each line then starts with the case's
 * name ("good" for the good ones).
 *
 * Loopback only, as cyclone_echo. Waits for a reader before the first sample
 * and for every sample to be acknowledged before it exits. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "Measurements.h"
#include "dds/dds.h"

static const char* kLoopback =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

/* The ways a sample can be wrong, each applied to an otherwise good fix. */
static const char* const kCases[] = {"nan_latitude", "infinite_covariance", "negative_variance",
                                     "asymmetric_covariance", "latitude_100",   "fix_type_200",
                                     "geoid_source_9",        "huge_sensor_name", "other_sensor",
                                     "an_hour_ahead",         "before_1970"};
enum { kCaseCount = sizeof kCases / sizeof kCases[0] };

static char* huge_name(void) {
  static char name[200001];
  memset(name, 'g', sizeof name - 1);
  name[sizeof name - 1] = 0;
  return name;
}

static void break_fix(sf_msg_GnssFix* f, int which) {
  const char* c = kCases[which];
  if (!strcmp(c, "nan_latitude")) f->lat_deg = 0.0 / 0.0;
  if (!strcmp(c, "infinite_covariance")) f->cov_ned_m2[4] = 1.0 / 0.0;
  if (!strcmp(c, "negative_variance")) f->cov_ned_m2[0] = -1.0;
  if (!strcmp(c, "asymmetric_covariance")) f->cov_ned_m2[1] = 0.5;
  if (!strcmp(c, "latitude_100")) f->lat_deg = 100.0;
  if (!strcmp(c, "fix_type_200")) f->fix = 200;
  if (!strcmp(c, "geoid_source_9")) f->geoid = 9;
  if (!strcmp(c, "huge_sensor_name")) f->header.sensor = huge_name();
  if (!strcmp(c, "other_sensor")) f->header.sensor = "not_the_gps";
  if (!strcmp(c, "an_hour_ahead")) f->header.t_valid_ns += 3600LL * 1000000000LL;
  if (!strcmp(c, "before_1970")) f->header.t_valid_ns = -5;
}

static long long utc_now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc != 6 && !(argc == 7 && !strcmp(argv[6], "malformed"))) {
    fprintf(stderr, "usage: %s <domain> <topic> <count> <rate_hz> <timeout_s> [malformed]\n", argv[0]);
    return 2;
  }
  const int malformed = argc == 7;
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const int count = atoi(argv[3]);
  const double rate_hz = atof(argv[4]);
  const dds_time_t deadline = dds_time() + (dds_duration_t)(atof(argv[5]) * 1e9);
  if (dds_create_domain(domain, kLoopback) < 0) return 1;
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  const dds_entity_t topic = dds_create_topic(participant, &sf_msg_GnssFix_desc, argv[2], NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (participant < 0 || topic < 0 || writer < 0) {
    fprintf(stderr, "cyclone_gnss_pub: cannot create the writer on %s\n", argv[2]);
    return 1;
  }
  dds_publication_matched_status_t matched = {0};
  while (matched.current_count == 0 && dds_time() < deadline) {
    dds_get_publication_matched_status(writer, &matched);
    if (matched.current_count == 0) dds_sleepfor(DDS_MSECS(5));
  }
  if (matched.current_count == 0) {
    fprintf(stderr, "cyclone_gnss_pub: no reader matched\n");
    return 3;
  }
  for (int i = 0; i < count && dds_time() < deadline; ++i) {
    sf_msg_GnssFix f;
    memset(&f, 0, sizeof f);
    f.header.vessel = "other_boat";
    f.header.sensor = "gps";
    f.header.t_valid_ns = utc_now_ns();
    f.header.t_receive_ns = f.header.t_valid_ns;
    f.header.seq = (unsigned long long)i;
    f.lat_deg = 46.5 + 1e-6 * i;
    f.lon_deg = 6.6 - 2e-6 * i;
    f.height_m = 420.25 + 0.125 * i;
    f.height_msl_m = f.height_m - 49.5;
    f.fix = 4; /* RTK fixed */
    f.satellites = 14;
    f.hdop = 0.7;
    f.cov_ned_m2[0] = 0.02 * 0.02;
    f.cov_ned_m2[4] = 0.03 * 0.03;
    f.cov_ned_m2[8] = 0.05 * 0.05;
    f.cov_from_receiver = true;
    f.has_height = true;
    f.geoid = 0; /* the receiver's own separation */
    const int broken = malformed && i % 2 == 1 ? (i / 2) % kCaseCount : -1;
    if (broken >= 0) break_fix(&f, broken);
    if (malformed) printf("%s ", broken >= 0 ? kCases[broken] : "good");
    if (dds_write(writer, &f) < 0) {
      fprintf(stderr, "cyclone_gnss_pub: write failed\n");
      return 1;
    }
    printf("%d %lld %.17g %.17g %.17g\n", i, (long long)f.header.t_valid_ns, f.lat_deg, f.lon_deg, f.height_m);
    fflush(stdout);
    dds_sleepfor((dds_duration_t)(1e9 / rate_hz));
  }
  dds_wait_for_acks(writer, DDS_SECS(5));
  dds_delete(participant);
  return 0;
}
