// TransportConfig from YAML: errors name file:line: key and the allowed
// values; Node refuses what it cannot use with a sentence.
#include <gtest/gtest.h>

#include <stdexcept>

#include "test_util.h"

namespace flatslide::transport::test {
namespace {

TransportConfig read(const std::string& text) {
  YamlNode root = parse_yaml(text, "t.yaml");
  MapReader r(root);
  TransportConfig c;
  read_transport(r.require("transport"), c);
  return c;
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TransportConfig, SecurityNeedsItsFolderAndAKnownLevel) {
  const TransportConfig c =
      read("transport:\n  security: access\n  security_dir: /tmp/pki\n");
  EXPECT_EQ(c.security, "access");
  EXPECT_EQ(c.security_dir, "/tmp/pki");
  EXPECT_EQ(read("transport:\n  security: false\n").security, "off");  // PyYAML's `off`
  const std::string no_dir = error_of("transport:\n  security: encrypt\n");
  EXPECT_NE(no_dir.find("security_dir"), std::string::npos) << no_dir;
  const std::string bad = error_of("transport:\n  security: tls\n");
  EXPECT_NE(bad.find("t.yaml:2"), std::string::npos) << bad;
  EXPECT_NE(bad.find("encrypt"), std::string::npos) << bad;  // the allowed values listed
}

TEST(TransportConfig, ARoleIsTheNamesLeadingLetters) {
  EXPECT_EQ(role_of("actor12"), "actor");
  EXPECT_EQ(role_of("learner0"), "learner");
  EXPECT_EQ(role_of("monitor"), "monitor");
  EXPECT_EQ(role_of("bridge"), "bridge");
  EXPECT_EQ(role_of("probe-read"), "");
  EXPECT_EQ(role_of("actors"), "");
}

TEST(TransportConfig, ReadsEveryKey) {
  const TransportConfig c = read(
      "transport:\n  domain_id: 7\n  discovery: peers\n  peers: [10.0.0.2, 10.0.0.3]\n"
      "  listen_address: 10.0.0.1\n  shared_memory: true\n  topic_prefix: rt/run1\n  type_object: false\n");
  EXPECT_EQ(c.domain_id, 7);
  EXPECT_EQ(c.discovery, "peers");
  EXPECT_EQ(c.peers, (std::vector<std::string>{"10.0.0.2", "10.0.0.3"}));
  EXPECT_EQ(c.listen_address, "10.0.0.1");
  EXPECT_TRUE(c.shared_memory);
  EXPECT_EQ(c.topic_prefix, "rt/run1");
  EXPECT_FALSE(c.type_object);
  EXPECT_EQ(validate(c), "");
}

TEST(TransportConfig, ErrorsNameTheKey) {
  EXPECT_EQ(error_of("transport:\n  discovery: bonjour\n").rfind("t.yaml:2: transport.discovery:", 0), 0u)
      << error_of("transport:\n  discovery: bonjour\n");
  EXPECT_NE(error_of("transport:\n  discovery: bonjour\n").find("multicast"), std::string::npos);
  EXPECT_NE(error_of("transport:\n  domain_id: 300\n").find("transport.domain_id"), std::string::npos);
  EXPECT_NE(error_of("transport:\n  peers: [10.0.0.300]\n").find("transport.peers[0]"), std::string::npos);
  EXPECT_NE(error_of("transport:\n  discovery: peers\n").find("transport.peers"), std::string::npos);
  EXPECT_NE(error_of("transport:\n  discovery: server\n  server: 10.0.0.1\n").find("transport.server"),
            std::string::npos);
  EXPECT_NE(error_of("transport:\n  shared_memroy: true\n").find("shared_memory"), std::string::npos);
}

TEST(TransportConfig, NodeRefusesAMissingProfilesFile) {
  TransportConfig c = test_config();
  c.profiles_file = "/nonexistent/profiles.xml";
  try {
    Node n(c, "x");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/profiles.xml"), std::string::npos) << e.what();
  }
}

TEST(TransportConfig, NodeRefusesAnInvalidConfig) {
  TransportConfig c = test_config();
  c.discovery = "peers";
  EXPECT_THROW(Node(c, "x"), std::runtime_error);
}

}  // namespace
}  // namespace flatslide::transport::test
