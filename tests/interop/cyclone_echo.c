/* A subscriber written with Eclipse Cyclone DDS (C API, types compiled from our
 * IDL by Cyclone's idlc): proof that any vendor's client receives seafuse's
 * topics. Prints one line per sample, numbers at full precision, for the test to
 * compare field by field with what was published.
 *
 *   cyclone_echo state|water_quality|odom|fix|imu <domain> <topic> <count> <timeout_s>
 *
 * odom, fix and imu read the ROS 2 mirror topics with types from
 * idl/Ros2Messages.idl (the ROS 2 wire layout), as a ROS 2 node would.
 *
 * Loopback only: the participant's domain is configured with 127.0.0.1 as its
 * only interface, no multicast, and 127.0.0.1 as its discovery peer. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "FusedState.h"
#include "Ros2Messages.h"
#include "WaterQualitySample.h"
#include "dds/dds.h"

static const char* kLoopback =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

static void print_state(const sf_msg_FusedState* s) {
  printf("%s %s %lld %.17g %.17g %.17g", s->vessel, s->filter, (long long)s->t_ns, s->lat_deg, s->lon_deg,
         s->height_m);
  for (int i = 0; i < 3; ++i) printf(" %.17g", s->v_ned_mps[i]);
  for (int i = 0; i < 4; ++i) printf(" %.17g", s->q_nb_wxyz[i]);
  for (int i = 0; i < 3; ++i) printf(" %.17g", s->rpy_deg[i]);
  for (int i = 0; i < 81; ++i) printf(" %.17g", s->cov[i]);
  printf(" %.17g %.17g %s %u %u\n", s->h95_m, s->v95_m, s->iho_s44_order, s->status, s->faulty_inputs);
}

static void print_sample(const sf_msg_WaterQualitySample* s) {
  printf("%s %s %llu %lld %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %s %u %s %u", s->vessel, s->sensor,
         (unsigned long long)s->seq, (long long)s->t_ns, s->lat_deg, s->lon_deg, s->height_m, s->sigma_north_m,
         s->sigma_east_m, s->sigma_down_m, s->h95_m, s->v95_m, s->iho_s44_order, s->flags, s->filter,
         s->parameters._length);
  for (uint32_t i = 0; i < s->parameters._length; ++i)
    printf(" %s %s %.17g", s->parameters._buffer[i].name, s->parameters._buffer[i].unit,
           s->parameters._buffer[i].value);
  printf("\n");
}

static void print_header(const std_msgs_msg_dds__Header_* h) {
  printf("%d %u %s", h->stamp.sec, h->stamp.nanosec, h->frame_id);
}

static void print_doubles(const double* v, int n) {
  for (int i = 0; i < n; ++i) printf(" %.17g", v[i]);
}

static void print_odom(const nav_msgs_msg_dds__Odometry_* m) {
  print_header(&m->header);
  printf(" %s", m->child_frame_id);
  const geometry_msgs_msg_dds__Pose_* p = &m->pose.pose;
  printf(" %.17g %.17g %.17g %.17g %.17g %.17g %.17g", p->position.x, p->position.y, p->position.z,
         p->orientation.x, p->orientation.y, p->orientation.z, p->orientation.w);
  print_doubles(m->pose.covariance, 36);
  const geometry_msgs_msg_dds__Twist_* t = &m->twist.twist;
  printf(" %.17g %.17g %.17g %.17g %.17g %.17g", t->linear.x, t->linear.y, t->linear.z, t->angular.x,
         t->angular.y, t->angular.z);
  print_doubles(m->twist.covariance, 36);
  printf("\n");
}

static void print_fix(const sensor_msgs_msg_dds__NavSatFix_* m) {
  print_header(&m->header);
  printf(" %d %u %.17g %.17g %.17g", m->status.status, m->status.service, m->latitude, m->longitude, m->altitude);
  print_doubles(m->position_covariance, 9);
  printf(" %u\n", m->position_covariance_type);
}

static void print_imu(const sensor_msgs_msg_dds__Imu_* m) {
  print_header(&m->header);
  printf(" %.17g %.17g %.17g %.17g", m->orientation.x, m->orientation.y, m->orientation.z, m->orientation.w);
  print_doubles(m->orientation_covariance, 9);
  printf(" %.17g %.17g %.17g", m->angular_velocity.x, m->angular_velocity.y, m->angular_velocity.z);
  print_doubles(m->angular_velocity_covariance, 9);
  printf(" %.17g %.17g %.17g", m->linear_acceleration.x, m->linear_acceleration.y, m->linear_acceleration.z);
  print_doubles(m->linear_acceleration_covariance, 9);
  printf("\n");
}

enum Kind { kState, kWaterQuality, kOdom, kFix, kImu };

int main(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: %s state|water_quality|odom|fix|imu <domain> <topic> <count> <timeout_s>\n", argv[0]);
    return 2;
  }
  static const char* kKinds[] = {"state", "water_quality", "odom", "fix", "imu"};
  static const dds_topic_descriptor_t* kTypes[] = {&sf_msg_FusedState_desc, &sf_msg_WaterQualitySample_desc,
                                                   &nav_msgs_msg_dds__Odometry__desc,
                                                   &sensor_msgs_msg_dds__NavSatFix__desc,
                                                   &sensor_msgs_msg_dds__Imu__desc};
  int kind = -1;
  for (int k = 0; k < 5; ++k)
    if (strcmp(argv[1], kKinds[k]) == 0) kind = k;
  if (kind < 0) {
    fprintf(stderr, "cyclone_echo: unknown kind '%s'\n", argv[1]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[2]);
  const int count = atoi(argv[4]);
  const double timeout_s = atof(argv[5]);
  /* SF_CYCLONE_TRACE=<file> writes Cyclone's discovery trace there (debugging). */
  char config[2048];
  const char* trace = getenv("SF_CYCLONE_TRACE");
  snprintf(config, sizeof config, "%s", kLoopback);
  if (trace != NULL) {
    char* end = strstr(config, "</Domain>");
    snprintf(end, sizeof config - (size_t)(end - config),
             "<Tracing><Verbosity>finer</Verbosity><OutputFile>%s</OutputFile></Tracing></Domain></CycloneDDS>",
             trace);
  }
  const dds_entity_t dom = dds_create_domain(domain, config);
  if (dom < 0) {
    fprintf(stderr, "cyclone_echo: cannot create domain %d: %s\n", (int)domain, dds_strretcode(dom));
    return 1;
  }
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_echo: cannot create participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  const dds_topic_descriptor_t* type = kTypes[kind];
  const dds_entity_t topic = dds_create_topic(participant, type, argv[3], NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "cyclone_echo: cannot create topic %s: %s\n", argv[3], dds_strretcode(topic));
    return 1;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  if (kind == kWaterQuality) dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "cyclone_echo: cannot create reader: %s\n", dds_strretcode(reader));
    return 1;
  }
  /* The first line says when this reader has matched a writer: a volatile reader
   * only gets what is written after both sides know each other, so a test must
   * not publish before it reads this line. */
  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  dds_subscription_matched_status_t matched = {0};
  while (matched.current_count == 0 && dds_time() < deadline) {
    dds_get_subscription_matched_status(reader, &matched);
    if (matched.current_count == 0) dds_sleepfor(DDS_MSECS(5));
  }
  printf("%s\n", matched.current_count > 0 ? "matched" : "unmatched");
  fflush(stdout);

  int received = 0;
  void* samples[16] = {NULL};
  dds_sample_info_t infos[16];
  while (received < count && dds_time() < deadline) {
    const int n = dds_take(reader, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      switch (kind) {
        case kState: print_state((const sf_msg_FusedState*)samples[i]); break;
        case kWaterQuality: print_sample((const sf_msg_WaterQualitySample*)samples[i]); break;
        case kOdom: print_odom((const nav_msgs_msg_dds__Odometry_*)samples[i]); break;
        case kFix: print_fix((const sensor_msgs_msg_dds__NavSatFix_*)samples[i]); break;
        default: print_imu((const sensor_msgs_msg_dds__Imu_*)samples[i]); break;
      }
      ++received;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n <= 0) dds_sleepfor(DDS_MSECS(5));
    fflush(stdout);
  }
  dds_delete(participant);
  return received >= count ? 0 : 3;
}
