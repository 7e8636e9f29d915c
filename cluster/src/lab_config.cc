#include "flatslide/lab_config.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

bool is_role(const std::string& r) {
  return std::find(std::begin(kLabRoles), std::end(kLabRoles), r) != std::end(kLabRoles);
}

LabHost read_host(const YamlNode& node) {
  LabHost h;
  MapReader r(node);
  h.name = read_string(r.require("name"));
  if (h.name.empty()) r.fail("name", "must not be empty");
  const YamlNode address = r.require("address");
  h.address = read_string(address);
  transport::TransportConfig probe;
  probe.discovery = "peers";
  probe.peers = {h.address};
  if (!transport::validate(probe).empty()) address.fail("'" + h.address + "' is not an IPv4 address");
  if (auto n = r.get("roles")) {
    for_each_element(*n, [&](const YamlNode& e) {
      const std::string role = read_string(e);
      if (!is_role(role)) e.fail("'" + role + "' is not a role (replay, learner, evaluator, bridge_sim)");
      if (std::count(h.roles.begin(), h.roles.end(), role)) e.fail("'" + role + "' is listed twice");
      h.roles.push_back(role);
    });
  }
  r.read("actors", h.actors, 0, 64);
  r.finish();
  if (h.roles.empty() && h.actors == 0) r.fail("roles", "host '" + h.name + "' runs nothing");
  return h;
}

int hosts_with(const LabConfig& lab, const std::string& role) {
  return static_cast<int>(std::count_if(lab.hosts.begin(), lab.hosts.end(), [&](const LabHost& h) {
    return std::count(h.roles.begin(), h.roles.end(), role) > 0;
  }));
}

void check_lab(MapReader& r, const LabConfig& lab) {
  std::set<std::string> names, addresses;
  int actors = 0;
  for (const LabHost& h : lab.hosts) {
    if (!names.insert(h.name).second) r.fail("hosts", "two hosts are named '" + h.name + "'");
    if (!addresses.insert(h.address).second) r.fail("hosts", "two hosts have address " + h.address);
    actors += h.actors;
  }
  for (const char* role : {"replay", "learner"}) {
    if (hosts_with(lab, role) != 1) r.fail("hosts", std::string("exactly one host must run the ") + role);
  }
  for (const char* role : {"evaluator", "bridge_sim"}) {
    if (hosts_with(lab, role) > 1) r.fail("hosts", std::string("at most one host may run the ") + role);
  }
  if (actors == 0) r.fail("hosts", "no host runs an actor");
}

LabConfig read_lab(const YamlNode& root) {
  LabConfig lab;
  MapReader r(root);
  r.read("cluster_config", lab.cluster_config);
  if (lab.cluster_config.empty()) r.fail("cluster_config", "must name a cluster file");
  r.read("domain_id", lab.domain_id, 0, 232);
  if (auto n = r.get("discovery")) {
    lab.discovery = read_string(*n);
    if (lab.discovery != "peers" && lab.discovery != "server") {
      n->fail("'" + lab.discovery + "' is neither peers nor server (multicast needs no lab file)");
    }
  }
  r.read("server", lab.server);
  for_each_element(r.require("hosts"), [&](const YamlNode& e) { lab.hosts.push_back(read_host(e)); });
  r.finish();
  if (lab.discovery == "server" && lab.server.empty()) r.fail("server", "discovery 'server' needs server: \"ip:port\"");
  check_lab(r, lab);
  return lab;
}

}  // namespace

LabConfig parse_lab_config(const std::string& yaml_text, const std::string& name) {
  return read_lab(parse_yaml(yaml_text, name));
}

LabConfig load_lab_config(const std::string& path) {
  return parse_lab_config(read_text_file(path), path);
}

HostPlan plan_host(const LabConfig& lab, const std::string& host, const ClusterConfig& base) {
  HostPlan plan;
  plan.cluster = base;
  for (const LabHost& h : lab.hosts) {
    if (h.name == host) {
      plan.host = &h;
      break;
    }
    plan.first_actor += h.actors;
  }
  if (plan.host == nullptr) {
    std::string names;
    for (const LabHost& h : lab.hosts) names += (names.empty() ? "" : ", ") + h.name;
    throw std::invalid_argument("host '" + host + "' is not in the lab file (hosts: " + names + ")");
  }
  transport::TransportConfig& t = plan.cluster.transport;
  if (lab.domain_id >= 0) t.domain_id = lab.domain_id;
  t.discovery = lab.discovery;
  t.server = lab.server;
  t.listen_address = plan.host->address;
  // Every host, this one included: with a static peer list, the processes
  // of one host find each other only through its own address.
  t.peers.clear();
  for (const LabHost& h : lab.hosts) t.peers.push_back(h.address);
  const std::string bad = transport::validate(t);
  if (!bad.empty()) throw std::invalid_argument("lab file: " + bad);
  return plan;
}

}  // namespace flatslide
