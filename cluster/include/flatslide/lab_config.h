// A lab file: the hosts of one distributed run and each host's roles, for
// deploy/run_host.sh (one command per machine). Format (every key checked
// with file, line and key in the error, as the other configs):
//
//   cluster_config: deploy/config/cluster.yaml  # the settings every host starts from
//   domain_id: 0                 # DDS domain of the run (absent: the cluster file's)
//   discovery: peers             # peers (each host lists the others) | server
//   server: "10.0.0.1:11811"     # discovery server, ip:port (discovery: server)
//   hosts:
//     - {name: learner-box, address: 10.0.0.1, roles: [replay, learner, evaluator]}
//     - {name: sim-a, address: 10.0.0.2, actors: 4}
//
// Each host's transport lists every host's address as a peer (its own too:
// its processes find each other through it) and listens on its own.
// Roles: replay, learner (exactly one host each), evaluator, bridge_sim (the
// robot bridge in the simulated lab on the live weights; at most one each);
// `actors: N` actor processes, numbered across hosts in file order.
#pragma once

#include <string>
#include <vector>

#include "flatslide/cluster_config.h"

namespace flatslide {

struct LabHost {
  std::string name;     // matched against --host (default: the short hostname)
  std::string address;  // IPv4 address the other hosts reach it at
  std::vector<std::string> roles;
  int actors = 0;
};

struct LabConfig {
  std::string cluster_config = "deploy/config/cluster.yaml";  // relative to the repository root
  int domain_id = -1;                  // -1: the cluster file's
  std::string discovery = "peers";     // "peers" | "server"
  std::string server;                  // "ip:port" for discovery "server"
  std::vector<LabHost> hosts;
};

inline constexpr const char* kLabRoles[] = {"replay", "learner", "evaluator", "bridge_sim"};

// Throws ConfigError naming file:line: key (also for a lab that cannot run:
// no or two replay or learner hosts, no actor, duplicate names or addresses).
LabConfig parse_lab_config(const std::string& yaml_text, const std::string& name);
LabConfig load_lab_config(const std::string& path);

// What one host runs.
struct HostPlan {
  const LabHost* host = nullptr;
  int first_actor = 0;  // id of this host's first actor (ids are unique across the lab)
  ClusterConfig cluster;  // `base` with this host's transport: every host as a peer, its address
};

// Throws std::invalid_argument naming the hosts when `host` is not in the lab.
HostPlan plan_host(const LabConfig& lab, const std::string& host, const ClusterConfig& base);

}  // namespace flatslide
