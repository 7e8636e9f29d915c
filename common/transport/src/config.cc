// TransportConfig: reading from YAML, validation, the default profiles file.
#include <arpa/inet.h>

#include <algorithm>
#include <string>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/transport.h"
#include "net_address.h"

namespace flatslide::transport {
namespace {

const std::vector<std::string_view> kDiscoveries = {"multicast", "peers", "server"};
const std::vector<std::string_view> kSecurityLevels = {"off", "auth", "access", "encrypt"};
const std::vector<std::string_view> kRoles = {"actor", "replay", "learner", "evaluator", "bridge",
                                              "monitor"};

// Reads an IPv4 address; `allow_empty` for "" = any.
std::string read_ipv4(const YamlNode& n, bool allow_empty) {
  std::string s = read_string(n);
  if ((s.empty() && allow_empty) || is_ipv4(s)) return s;
  n.fail("'" + s + "' is not an IPv4 address (a.b.c.d)");
}

bool valid_prefix(const std::string& p) {
  return !p.empty() && p.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_/") == std::string::npos;
}

// What single fields cannot say: the keys the discovery kind needs.
void check_combination(const MapReader& r, const TransportConfig& c) {
  if (c.discovery == "peers" && c.peers.empty()) r.fail("peers", "needs at least one address with discovery 'peers'");
  if (c.discovery == "server" && c.server.empty()) r.fail("server", "needs ip:port with discovery 'server'");
  if (!valid_prefix(c.topic_prefix)) r.fail("topic_prefix", "'" + c.topic_prefix + "' is empty or not [A-Za-z0-9_/]");
  if (c.security != "off" && c.security_dir.empty()) {
    r.fail("security_dir", "needs the folder of deploy/security/make_pki.sh with security '" + c.security + "'");
  }
}

}  // namespace

std::string role_of(const std::string& name) {
  const std::string letters = name.substr(0, name.find_first_of("0123456789-_"));
  for (std::string_view r : kRoles) {
    if (letters == r) return letters;
  }
  return "";
}

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

bool split_host_port(const std::string& s, std::string& host, int& port) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos) return false;
  host = s.substr(0, colon);
  const std::string p = s.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos) return false;
  port = std::stoi(p);
  return is_ipv4(host) && port > 0 && port < 65536;
}

void read_transport(const YamlNode& node, TransportConfig& c) {
  MapReader r(node);
  r.read("domain_id", c.domain_id, 0, 232);
  r.read("profiles_file", c.profiles_file);
  if (auto n = r.get("discovery")) c.discovery = std::string(kDiscoveries[read_name(*n, kDiscoveries)]);
  if (auto n = r.get("peers")) {
    c.peers.clear();
    for_each_element(*n, [&](const YamlNode& e) { c.peers.push_back(read_ipv4(e, false)); });
  }
  if (auto n = r.get("listen_address")) c.listen_address = read_ipv4(*n, true);
  if (auto n = r.get("server")) {
    c.server = read_string(*n);
    std::string host;
    int port = 0;
    if (!split_host_port(c.server, host, port)) n->fail("'" + c.server + "' is not ip:port (e.g. 10.0.0.1:11811)");
  }
  r.read("shared_memory", c.shared_memory);
  r.read("topic_prefix", c.topic_prefix);
  r.read("type_object", c.type_object);
  if (auto n = r.get("security")) {
    // YAML 1.1 tools (PyYAML) read `off` as a boolean and write it back as
    // `false`: both mean off.
    const std::string text = read_string(*n);
    c.security = text == "false" || text == "no"
                     ? "off"
                     : std::string(kSecurityLevels[read_name(*n, kSecurityLevels)]);
  }
  r.read("security_dir", c.security_dir);
  r.finish();
  check_combination(r, c);
}

std::string validate(const TransportConfig& c) {
  if (c.domain_id < 0 || c.domain_id > 232) {
    return "transport.domain_id " + std::to_string(c.domain_id) + " is outside [0, 232]";
  }
  if (c.discovery != "multicast" && c.discovery != "peers" && c.discovery != "server") {
    return "transport.discovery '" + c.discovery + "' is none of multicast, peers, server";
  }
  for (const std::string& p : c.peers) {
    if (!is_ipv4(p)) return "transport.peers: '" + p + "' is not an IPv4 address";
  }
  if (c.discovery == "peers" && c.peers.empty()) return "transport.peers is empty with discovery 'peers'";
  if (!c.listen_address.empty() && !is_ipv4(c.listen_address)) {
    return "transport.listen_address '" + c.listen_address + "' is not an IPv4 address";
  }
  std::string host;
  int port = 0;
  if (c.discovery == "server" && !split_host_port(c.server, host, port)) {
    return "transport.server '" + c.server + "' is not ip:port with discovery 'server'";
  }
  if (!valid_prefix(c.topic_prefix)) {
    return "transport.topic_prefix '" + c.topic_prefix + "' is empty or has characters other than [A-Za-z0-9_/]";
  }
  if (std::find(kSecurityLevels.begin(), kSecurityLevels.end(), c.security) == kSecurityLevels.end()) {
    return "transport.security '" + c.security + "' is none of off, auth, access, encrypt";
  }
  if (c.security != "off" && c.security_dir.empty()) {
    return "transport.security_dir is empty with security '" + c.security + "'";
  }
  return {};
}

std::string profiles_path(const TransportConfig& c) {
  return c.profiles_file.empty() ? repository_root() + "/deploy/dds/profiles.xml" : c.profiles_file;
}

}  // namespace flatslide::transport
