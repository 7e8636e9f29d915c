// The lab file (flatslide/lab_config.h): a host's plan, and what a lab that
// cannot run is refused for, with file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "flatslide/lab_config.h"
#include "flatslide/yaml_fields.h"

namespace flatslide {
namespace {

const char* kLab = R"(domain_id: 7
hosts:
  - {name: a, address: 10.0.0.1, roles: [replay, learner]}
  - {name: b, address: 10.0.0.2, actors: 3, roles: [evaluator]}
  - {name: c, address: 10.0.0.3, actors: 2}
)";

std::string error_of(const std::string& text) {
  try {
    parse_lab_config(text, "lab.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LabConfigTest, EachHostGetsEveryHostAsAPeerAndItsActorIds) {
  const LabConfig lab = parse_lab_config(kLab, "lab.yaml");
  const HostPlan c = plan_host(lab, "c", ClusterConfig{});
  EXPECT_EQ(c.first_actor, 3);
  EXPECT_EQ(c.host->actors, 2);
  EXPECT_EQ(c.cluster.transport.discovery, "peers");
  EXPECT_EQ(c.cluster.transport.listen_address, "10.0.0.3");
  EXPECT_EQ(c.cluster.transport.peers,
            (std::vector<std::string>{"10.0.0.1", "10.0.0.2", "10.0.0.3"}));
  EXPECT_EQ(c.cluster.transport.domain_id, 7);
  const HostPlan a = plan_host(lab, "a", ClusterConfig{});
  EXPECT_EQ(a.first_actor, 0);
  EXPECT_EQ(a.host->roles, (std::vector<std::string>{"replay", "learner"}));
  EXPECT_THROW(plan_host(lab, "d", ClusterConfig{}), std::invalid_argument);
}

TEST(LabConfigTest, ALabThatCannotRunIsRefusedWithFileLineAndKey) {
  const std::string two_learners = R"(hosts:
  - {name: a, address: 10.0.0.1, roles: [replay, learner]}
  - {name: b, address: 10.0.0.2, actors: 1, roles: [learner]}
)";
  EXPECT_NE(error_of(two_learners).find("exactly one host must run the learner"), std::string::npos)
      << error_of(two_learners);
  const std::string bad_role = "hosts:\n  - {name: a, address: 10.0.0.1, roles: [replay, lerner]}\n";
  EXPECT_NE(error_of(bad_role).find("lab.yaml:2"), std::string::npos) << error_of(bad_role);
  EXPECT_NE(error_of(bad_role).find("'lerner' is not a role"), std::string::npos);
  const std::string bad_address = "hosts:\n  - {name: a, address: 10.0.0, roles: [replay]}\n";
  EXPECT_NE(error_of(bad_address).find("not an IPv4 address"), std::string::npos);
  const std::string same_name = R"(hosts:
  - {name: a, address: 10.0.0.1, roles: [replay, learner]}
  - {name: a, address: 10.0.0.2, actors: 1}
)";
  EXPECT_NE(error_of(same_name).find("two hosts are named 'a'"), std::string::npos);
  const std::string no_actor = "hosts:\n  - {name: a, address: 10.0.0.1, roles: [replay, learner]}\n";
  EXPECT_NE(error_of(no_actor).find("no host runs an actor"), std::string::npos);
  const std::string idle = R"(hosts:
  - {name: a, address: 10.0.0.1, roles: [replay, learner], actors: 1}
  - {name: b, address: 10.0.0.2}
)";
  EXPECT_NE(error_of(idle).find("runs nothing"), std::string::npos);
  EXPECT_NE(error_of(std::string(kLab) + "typo: 1\n").find("typo"), std::string::npos);
}

TEST(LabConfigTest, TheExampleLabIsValid) {
  const LabConfig lab = load_lab_config(repository_root() + "/deploy/config/lab.example.yaml");
  EXPECT_EQ(lab.hosts.size(), 3u);
  EXPECT_EQ(plan_host(lab, "sim-b", ClusterConfig{}).first_actor, 4);
}

}  // namespace
}  // namespace flatslide
