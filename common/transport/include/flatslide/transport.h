// The DDS transport of the distributed system (Fast DDS 2.9): one Node (a
// DomainParticipant) per process, typed writers and readers of the topics
// of protocol.h. Messages that fail protocol::validate() are never sent and
// never handed out. QoS comes from the XML profiles (deploy/dds/profiles.xml,
// one profile per topic kind); discovery and transports from TransportConfig.
//
// Single-threaded use: nothing here calls back into user code from Fast
// DDS's threads; readers are polled (take) or waited on (wait).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flatslide/protocol.h"
#include "flatslide/yaml_fields.h"

namespace flatslide::transport {

struct TransportConfig {
  int domain_id = 0;                  // DDS domain, 0 to 232 (UDP ports 7400 + 250 * id ...)
  std::string profiles_file;          // "" = repository_root() + "/deploy/dds/profiles.xml"
  std::string discovery = "multicast";  // "multicast" | "peers" | "server"
  std::vector<std::string> peers;     // "peers": IPv4 addresses of the other hosts
  std::string listen_address;         // "peers"/"server": this host's IPv4 address, "" = any
  std::string server;                 // "server": "ip:port" of `fastdds discovery -i 0 ...`
  // true: shared memory between processes of one host, beside UDPv4. Off by
  // default: a replay restarted after kill -9 once received nothing for
  // 90 s, likely Fast DDS 2.9's shared-memory transport letting a restarted
  // process take over its predecessor's port while the peers keep writing
  // into the old one; UDP with 4 MB socket buffers carries the same traffic
  // as fast (docs/distributed.md).
  bool shared_memory = false;
  // Topics are "<prefix>/<kind>"; "rt/flatslide" gives ROS 2's names (its
  // tools list "rt/a/b" as the topic /a/b).
  std::string topic_prefix = "flatslide";
  // true: every endpoint announces its type's XTypes type object in
  // discovery, so DDS tools that read types from discovery see ours
  // (docs/distributed.md "Other DDS tools"); false: names alone, smaller
  // discovery messages. Never the XTypes type information: Cyclone DDS 0.10
  // rejects Fast DDS 2.9's encoding of it and drops the whole endpoint.
  bool type_object = true;
  // DDS-Security (docs/distributed.md "Secured DDS"): "off"; "auth"
  // (PKI-DH authentication under the lab's CA); "access" (plus the signed
  // governance and each role's permissions: who may publish what);
  // "encrypt" (plus AES-GCM payload protection). The documents come from
  // deploy/security/make_pki.sh in security_dir; a participant's identity is
  // the role its name starts with (actor3 -> actor; role_of()).
  std::string security = "off";
  std::string security_dir;  // absolute, or relative to the working directory
};

// The security role of a participant name: its leading letters ("actor3"
// -> "actor", "learner0" -> "learner"); "" when that is not one of actor,
// replay, learner, evaluator, bridge, monitor.
std::string role_of(const std::string& participant_name);

// Reads a `transport:` mapping (keys as the fields); throws ConfigError
// naming file:line: key and the allowed values.
void read_transport(const YamlNode& node, TransportConfig& config);
// Empty when usable, else a sentence naming the bad field.
std::string validate(const TransportConfig& config);
// The profiles file `config` uses (its default resolved).
std::string profiles_path(const TransportConfig& config);

namespace detail {
class Participant;
class WriterCore;
class ReaderCore;
}  // namespace detail

// Publishes messages of type T on one topic. Default-constructed: unusable
// (write() returns false).
template <class T>
class Writer {
 public:
  Writer();
  ~Writer();
  Writer(Writer&&) noexcept;
  Writer& operator=(Writer&&) noexcept;

  // False (never throws) when `message` fails validate() or DDS refuses it
  // after a bounded retry (last_error() says which).
  bool write(const T& message);
  int matched() const;                       // readers matched now
  // Blocks until every matched reliable reader acknowledged what was
  // written, or `timeout` passes; true when acknowledged (before a clean exit).
  bool wait_acknowledged(std::chrono::milliseconds timeout);
  const std::string& last_error() const { return error_; }
  const std::string& topic() const;

 private:
  friend class Node;
  explicit Writer(std::unique_ptr<detail::WriterCore> core);
  std::unique_ptr<detail::WriterCore> core_;
  std::string error_;
};

// Receives messages of type T from one topic.
template <class T>
class Reader {
 public:
  Reader();
  ~Reader();
  Reader(Reader&&) noexcept;
  Reader& operator=(Reader&&) noexcept;

  // Non-blocking: the next valid message into `out`, true; false when none
  // is waiting. Invalid samples (wrong protocol_version, failed conversion
  // or validate(), a payload that does not decode) are skipped and counted.
  bool take(T& out);
  // Blocks until a sample is waiting or `timeout` passes; true when one is.
  bool wait(std::chrono::milliseconds timeout);
  int matched() const;                       // writers matched now
  int alive_writers() const;                 // writers whose liveliness holds
  uint64_t rejected() const { return rejected_; }
  const std::string& last_rejection() const { return rejection_; }
  const std::string& topic() const;

 private:
  friend class Node;
  explicit Reader(std::unique_ptr<detail::ReaderCore> core);
  void count_undecodable();  // samples Fast DDS dropped undecoded, into rejected_
  std::unique_ptr<detail::ReaderCore> core_;
  uint64_t rejected_ = 0;
  uint64_t undecodable_seen_ = 0;
  std::string rejection_;
};

// One DomainParticipant. Endpoints keep what they need alive: a Node may be
// destroyed before its writers and readers.
class Node {
 public:
  // Throws std::runtime_error with a sentence when the config is invalid,
  // the profiles file is missing or DDS refuses the participant.
  Node(const TransportConfig& config, const std::string& name);
  ~Node();
  Node(Node&&) noexcept;
  Node& operator=(Node&&) noexcept;

  // Each throws std::runtime_error when DDS refuses the endpoint.
  Writer<protocol::TransitionBatch> transitions_writer();
  Reader<protocol::TransitionBatch> transitions_reader();
  Writer<protocol::EpisodeResult> episodes_writer();
  Reader<protocol::EpisodeResult> episodes_reader();
  Writer<protocol::WeightsPacket> weights_writer();
  Reader<protocol::WeightsPacket> weights_reader();
  Writer<protocol::CurriculumBroadcast> curriculum_writer();
  Reader<protocol::CurriculumBroadcast> curriculum_reader();
  Writer<protocol::SampleRequest> sample_request_writer();
  Reader<protocol::SampleRequest> sample_request_reader();
  // A reply topic per learner ("<prefix>/sample_reply/<id>").
  Writer<protocol::SampleReply> sample_reply_writer(uint32_t learner_id);
  Reader<protocol::SampleReply> sample_reply_reader(uint32_t learner_id);
  Writer<protocol::Command> command_writer();
  Reader<protocol::Command> command_reader();
  Writer<protocol::StatusReport> status_writer();
  Reader<protocol::StatusReport> status_reader();
  Writer<protocol::EvalReport> eval_writer();
  Reader<protocol::EvalReport> eval_reader();

  const std::string& name() const { return name_; }

 private:
  template <class T>
  Writer<T> writer(const std::string& kind, const std::string& topic);
  template <class T>
  Reader<T> reader(const std::string& kind, const std::string& topic);

  std::shared_ptr<detail::Participant> participant_;
  std::string name_;
  std::string prefix_;
};

#define FLATSLIDE_TRANSPORT_EXTERN(T) \
  extern template class Writer<protocol::T>; \
  extern template class Reader<protocol::T>;
FLATSLIDE_TRANSPORT_EXTERN(TransitionBatch)
FLATSLIDE_TRANSPORT_EXTERN(EpisodeResult)
FLATSLIDE_TRANSPORT_EXTERN(WeightsPacket)
FLATSLIDE_TRANSPORT_EXTERN(CurriculumBroadcast)
FLATSLIDE_TRANSPORT_EXTERN(SampleRequest)
FLATSLIDE_TRANSPORT_EXTERN(SampleReply)
FLATSLIDE_TRANSPORT_EXTERN(Command)
FLATSLIDE_TRANSPORT_EXTERN(StatusReport)
FLATSLIDE_TRANSPORT_EXTERN(EvalReport)
#undef FLATSLIDE_TRANSPORT_EXTERN

}  // namespace flatslide::transport
