/* cyclone_probe: a participant of another DDS implementation (Eclipse
 * Cyclone DDS 0.10, C API) on a running flatslide cluster's domain. Its types
 * come from the same idl/flatslide.idl through Cyclone's idlc, so what it
 * decodes is what the cluster's Fast DDS processes encoded.
 *
 *   cyclone_probe DOMAIN PREFIX read weights|curriculum|status COUNT SECONDS
 *     takes COUNT samples of "<PREFIX>/<topic>" (weights and curriculum as
 *     the cluster's reliable, transient-local readers do, so a late joiner
 *     gets the last one), prints one line per sample, exits 0 when COUNT
 *     decoded within SECONDS (a weights sample also has to match its
 *     checksum), 1 otherwise.
 *   cyclone_probe DOMAIN PREFIX command checkpoint|stop ID SECONDS [DIRECTORY]
 *     publishes one Command (as the cluster's reliable command writers do)
 *     once a reader matched, waits for its acknowledgement; exit 0 when
 *     acknowledged within SECONDS. */
#include <dds/dds.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flatslide.h"

enum { kProtocolVersion = 2 }; /* common/protocol/include/flatslide/protocol.h */

static uint64_t fnv1a64(const uint8_t* bytes, uint32_t n) {
  uint64_t h = 14695981039346656037ull;
  for (uint32_t i = 0; i < n; ++i) {
    h ^= bytes[i];
    h *= 1099511628211ull;
  }
  return h;
}

static int fail(const char* what, dds_return_t rc) {
  fprintf(stderr, "cyclone_probe: %s: %s\n", what, dds_strretcode(rc));
  return 1;
}

/* One line for a sample of `topic`; 0 when it decoded as a valid message. */
static int print_sample(const char* topic, const void* s) {
  if (strcmp(topic, "weights") == 0) {
    const flatslide_msg_WeightsPacket* w = s;
    const int ok = fnv1a64(w->blob._buffer, w->blob._length) == w->checksum;
    printf("weights version=%llu updates=%lld protocol=%u bytes=%u architecture=%.40s checksum=%s\n",
           (unsigned long long)w->version, (long long)w->learner_updates, w->protocol_version,
           w->blob._length, w->architecture, ok ? "ok" : "BAD");
    return ok && w->protocol_version == kProtocolVersion ? 0 : 1;
  }
  if (strcmp(topic, "curriculum") == 0) {
    const flatslide_msg_CurriculumBroadcast* c = s;
    printf("curriculum version=%llu mu=%d zeta=%.3f epsilon=%.3f episodes=%lld window=%u\n",
           (unsigned long long)c->version, c->mu, c->zeta, c->epsilon, (long long)c->episodes,
           c->window_objects._length);
    return c->protocol_version == kProtocolVersion && c->mu > 0 ? 0 : 1;
  }
  const flatslide_msg_StatusReport* r = s;
  printf("status process=%s id=%u uptime_s=%.1f values=%u", r->process, r->id, r->uptime_s, r->values._length);
  for (uint32_t i = 0; i < r->values._length && i < 3; ++i) {
    printf(" %s=%g", r->values._buffer[i].name, r->values._buffer[i].value);
  }
  printf("\n");
  return r->protocol_version == kProtocolVersion && r->process[0] != '\0' ? 0 : 1;
}

static const dds_topic_descriptor_t* descriptor(const char* topic) {
  if (strcmp(topic, "weights") == 0) return &flatslide_msg_WeightsPacket_desc;
  if (strcmp(topic, "curriculum") == 0) return &flatslide_msg_CurriculumBroadcast_desc;
  if (strcmp(topic, "status") == 0) return &flatslide_msg_StatusReport_desc;
  return NULL;
}

static int read_topic(dds_entity_t participant, const char* prefix, const char* topic, int count,
                      double seconds) {
  const dds_topic_descriptor_t* desc = descriptor(topic);
  if (desc == NULL) {
    fprintf(stderr, "cyclone_probe: no topic '%s' (weights, curriculum, status)\n", topic);
    return 2;
  }
  char name[256];
  snprintf(name, sizeof name, "%s/%s", prefix, topic);
  dds_entity_t t = dds_create_topic(participant, desc, name, NULL, NULL);
  if (t < 0) return fail("dds_create_topic", t);
  dds_qos_t* qos = dds_create_qos();
  if (strcmp(topic, "status") == 0) {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0); /* heartbeats: the latest will do */
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  }
  dds_entity_t reader = dds_create_reader(participant, t, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) return fail("dds_create_reader", reader);
  int decoded = 0, bad = 0;
  const dds_time_t end = dds_time() + (dds_duration_t)(seconds * 1e9);
  while (decoded < count && dds_time() < end) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(reader, samples, info, 1, 1);
    if (n < 0) return fail("dds_take", n);
    if (n == 1 && info[0].valid_data) {
      if (print_sample(topic, samples[0]) == 0) ++decoded; else ++bad;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n == 0) dds_sleepfor(DDS_MSECS(20));
  }
  fflush(stdout);
  if (decoded < count) {
    fprintf(stderr, "cyclone_probe: %d of %d %s samples decoded in %.0f s (%d invalid)\n", decoded, count, name,
            seconds, bad);
    return 1;
  }
  return 0;
}

static int command(dds_entity_t participant, const char* prefix, const char* kind, unsigned long long id,
                   double seconds, const char* directory) {
  char name[256];
  snprintf(name, sizeof name, "%s/command", prefix);
  dds_entity_t t = dds_create_topic(participant, &flatslide_msg_Command_desc, name, NULL, NULL);
  if (t < 0) return fail("dds_create_topic", t);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
  dds_entity_t writer = dds_create_writer(participant, t, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) return fail("dds_create_writer", writer);
  const dds_time_t end = dds_time() + (dds_duration_t)(seconds * 1e9);
  dds_publication_matched_status_t matched = {0};
  while (matched.current_count == 0 && dds_time() < end) {
    dds_get_publication_matched_status(writer, &matched);
    if (matched.current_count == 0) dds_sleepfor(DDS_MSECS(20));
  }
  if (matched.current_count == 0) {
    fprintf(stderr, "cyclone_probe: no reader of %s matched in %.0f s\n", name, seconds);
    return 1;
  }
  flatslide_msg_Command c;
  memset(&c, 0, sizeof c);
  c.protocol_version = kProtocolVersion;
  c.kind = strcmp(kind, "stop") == 0 ? 1 : 0; /* protocol::Command::Kind */
  c.id = id;
  c.directory = (char*)(directory != NULL ? directory : "");
  dds_return_t rc = dds_write(writer, &c);
  if (rc != DDS_RETCODE_OK) return fail("dds_write", rc);
  rc = dds_wait_for_acks(writer, end - dds_time());
  if (rc != DDS_RETCODE_OK) return fail("dds_wait_for_acks", rc);
  printf("command %s id=%llu acknowledged by %d reader(s)\n", kind, id, matched.current_count);
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 6) {
    fprintf(stderr,
            "usage: cyclone_probe DOMAIN PREFIX read weights|curriculum|status COUNT SECONDS\n"
            "       cyclone_probe DOMAIN PREFIX command checkpoint|stop ID SECONDS [DIRECTORY]\n");
    return 2;
  }
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)atoi(argv[1]), NULL, NULL);
  if (participant < 0) return fail("dds_create_participant", participant);
  int rc = 2;
  if (strcmp(argv[3], "read") == 0 && argc == 7) {
    rc = read_topic(participant, argv[2], argv[4], atoi(argv[5]), atof(argv[6]));
  } else if (strcmp(argv[3], "command") == 0 && argc >= 7) {
    rc = command(participant, argv[2], argv[4], strtoull(argv[5], NULL, 10), atof(argv[6]),
                 argc > 7 ? argv[7] : NULL);
  } else {
    fprintf(stderr, "cyclone_probe: bad arguments (run it without any for the usage)\n");
  }
  dds_delete(participant);
  return rc;
}
