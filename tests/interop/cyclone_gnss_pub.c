/* A GNSS receiver on another vendor's DDS: publishes sf::msg::GnssFix samples
 * (types from our IDL, compiled by Cyclone's idlc) for a seafuse vessel to take
 * as a sensor input. Prints each published fix (seq, t_valid_ns, lat, lon, h) so
 * the test can compare what the runtime received.
 *
 *   cyclone_gnss_pub <domain> <topic> <count> <rate_hz> <timeout_s>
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

static long long utc_now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: %s <domain> <topic> <count> <rate_hz> <timeout_s>\n", argv[0]);
    return 2;
  }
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
