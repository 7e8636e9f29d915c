// The DomainParticipant: XML profile "flatslide_participant" plus the
// discovery and transports of TransportConfig set on top of it.
#include "participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>

// fastcdr before the type objects' headers (idl/CMakeLists.txt says why)
#include <fastcdr/Cdr.h>

#include "flatslide/idl/flatslideTypeObject.h"
#include "net_address.h"

namespace flatslide::transport::detail {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace {

constexpr const char* kParticipantProfile = "flatslide_participant";

rtps::Locator_t udp_locator(const std::string& ip, uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(l, ip.empty() ? "0.0.0.0" : ip);
  l.port = port;  // 0: the well-known port of the domain and participant id
  return l;
}

void drop_shared_memory(dds::DomainParticipantQos& qos) {
  auto& transports = qos.transport().user_transports;
  for (auto it = transports.begin(); it != transports.end();) {
    const bool shm = std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(*it) != nullptr;
    it = shm ? transports.erase(it) : it + 1;
  }
}

// Static peers, unicast only: SPDP goes to the peers' well-known ports.
void set_peers(const TransportConfig& c, dds::DomainParticipantQos& qos) {
  auto& builtin = qos.wire_protocol().builtin;
  for (const std::string& peer : c.peers) builtin.initialPeersList.push_back(udp_locator(peer, 0));
  builtin.metatrafficUnicastLocatorList.push_back(udp_locator(c.listen_address, 0));
  builtin.metatrafficMulticastLocatorList.clear();
  if (!c.listen_address.empty()) {
    qos.wire_protocol().default_unicast_locator_list.push_back(udp_locator(c.listen_address, 0));
  }
}

// file:// URI of a document in the security folder, which must exist.
std::string security_file(const TransportConfig& c, const std::string& name) {
  const std::filesystem::path p = std::filesystem::absolute(std::filesystem::path(c.security_dir) / name);
  if (!std::filesystem::is_regular_file(p)) {
    throw std::runtime_error("transport: security '" + c.security + "' needs " + p.string() +
                             " (deploy/security/make_pki.sh " + c.security_dir + " makes it)");
  }
  return "file://" + p.string();
}

// DDS-Security plugins and documents for `name`'s role (TransportConfig::security).
void set_security(const TransportConfig& c, const std::string& name, dds::DomainParticipantQos& qos) {
  const std::string role = role_of(name);
  if (role.empty()) {
    throw std::runtime_error("transport: participant '" + name + "' has no security role (its name " +
                             "must start with actor, replay, learner, evaluator, bridge or monitor)");
  }
  auto& p = qos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back(auth + "identity_ca", security_file(c, "ca_cert.pem"));
  p.emplace_back(auth + "identity_certificate", security_file(c, role + "_cert.pem"));
  p.emplace_back(auth + "private_key", security_file(c, role + "_key.pem"));
  if (c.security == "auth") return;
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back(access + "permissions_ca", security_file(c, "ca_cert.pem"));
  p.emplace_back(access + "governance", security_file(c, "governance_" + c.security + ".p7s"));
  p.emplace_back(access + "permissions", security_file(c, "permissions_" + role + ".p7s"));
  if (c.security == "encrypt") p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

// A CLIENT of the discovery server `fastdds discovery -i 0`.
void set_server(const TransportConfig& c, dds::DomainParticipantQos& qos) {
  std::string host;
  int port = 0;
  split_host_port(c.server, host, port);
  rtps::RemoteServerAttributes server;
  rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
  server.metatrafficUnicastLocatorList.push_back(udp_locator(host, static_cast<uint32_t>(port)));
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.push_back(server);
  if (!c.listen_address.empty()) {
    qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(udp_locator(c.listen_address, 0));
    qos.wire_protocol().default_unicast_locator_list.push_back(udp_locator(c.listen_address, 0));
  }
}

dds::DomainParticipantQos participant_qos(const TransportConfig& c, const std::string& name,
                                          const std::string& file) {
  dds::DomainParticipantQos qos;
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("transport: no participant profile '" + std::string(kParticipantProfile) +
                             "' in " + file);
  }
  qos.name(name);
  if (!c.shared_memory) drop_shared_memory(qos);
  if (c.discovery == "peers") set_peers(c, qos);
  if (c.discovery == "server") set_server(c, qos);
  if (c.security != "off") set_security(c, name, qos);
  return qos;
}

}  // namespace

void load_profiles(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(path)) return;
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("transport: the DDS profiles file " + path + " does not exist");
  }
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("transport: Fast DDS rejected the profiles file " + path + " (see its log above)");
  }
  loaded.insert(path);
}

Participant::Participant(const TransportConfig& c, const std::string& name)
    : profiles_file_(profiles_path(c)), type_object_(c.type_object) {
  if (std::string e = validate(c); !e.empty()) throw std::runtime_error("transport: " + e);
  load_profiles(profiles_file_);
  // The type objects, once per process and before any participant's
  // discovery thread reads the factory (idl/CMakeLists.txt says why here).
  static std::once_flag types_registered;
  std::call_once(types_registered, [] { registerflatslideTypes(); });
  auto* factory = dds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(c.domain_id),
                                             participant_qos(c, name, profiles_file_));
  if (participant_ == nullptr) {
    throw std::runtime_error("transport: Fast DDS could not create participant '" + name + "' in domain " +
                             std::to_string(c.domain_id) + " (" + c.discovery + " discovery; see its log above)");
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("transport: Fast DDS could not create a publisher or subscriber for '" + name + "'");
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::acquire_topic(const std::string& name, dds::TopicDataType* type) {
  std::lock_guard<std::mutex> lock(mutex_);
  dds::TypeSupport support(type);
  auto it = topics_.find(name);
  if (it != topics_.end()) {
    ++it->second.second;
    return it->second.first;
  }
  const std::string type_name = support.get_type_name();
  type->auto_fill_type_object(type_object_);
  type->auto_fill_type_information(false);  // TransportConfig::type_object says why
  if (participant_->find_type(type_name).empty() && support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("transport: Fast DDS could not register type " + type_name);
  }
  dds::Topic* topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("transport: Fast DDS could not create topic " + name);
  topics_[name] = {topic, 1};
  return topic;
}

void Participant::release_topic(dds::Topic* topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = topics_.begin(); it != topics_.end(); ++it) {
    if (it->second.first != topic || --it->second.second > 0) continue;
    participant_->delete_topic(topic);
    topics_.erase(it);
    return;
  }
}

}  // namespace flatslide::transport::detail
