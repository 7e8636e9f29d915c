// save_weights_file / load_weights_file (flatslide/weights_file.h): a small
// agent's acting networks round trip into a fresh agent of the same
// architecture; a damaged file is refused with the file and what is wrong.
#include "flatslide/weights_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/weights_codec.h"

namespace flatslide {
namespace {

std::unique_ptr<Agent> agent(uint64_t seed) {
  const AppConfig app;
  AgentConfig ac;
  ac.td3.actor.encoder = {16, 16};
  ac.td3.critic.encoder = {16, 16};
  ac.td3.seed = seed;
  return make_agent(ac, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
}

std::string temp_file(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

std::string error_of(const std::string& path) {
  try {
    load_weights_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(WeightsFileTest, ActingNetworksRoundTripIntoAFreshAgent) {
  auto trained = agent(1), fresh = agent(2);
  protocol::WeightsPacket packet = pack_weights(*trained, 7);
  packet.learner_updates = 1234;
  const std::string path = temp_file("a.weights");
  save_weights_file(path, packet);
  const protocol::WeightsPacket back = load_weights_file(path);
  EXPECT_EQ(back.version, 7u);
  EXPECT_EQ(back.learner_updates, 1234);
  EXPECT_EQ(back.architecture, packet.architecture);
  EXPECT_TRUE(back.blob == packet.blob);
  ASSERT_FALSE(pack_weights(*fresh, 7).blob == packet.blob);
  unpack_weights(back, *fresh);
  EXPECT_TRUE(pack_weights(*fresh, 7).blob == packet.blob);
}

TEST(WeightsFileTest, ADamagedFileIsRefusedWithWhatIsWrong) {
  const protocol::WeightsPacket packet = pack_weights(*agent(1), 1);
  const std::string path = temp_file("b.weights");
  save_weights_file(path, packet);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 10);
  EXPECT_NE(error_of(path).find("cut short"), std::string::npos) << error_of(path);
  save_weights_file(path, packet);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size) - 5);
    f.put('\x7f');  // one byte of the networks changed: the checksum no longer holds
  }
  EXPECT_NE(error_of(path).find("checksum"), std::string::npos) << error_of(path);
  std::ofstream(path) << "FSWEIGHTS 2\n";
  EXPECT_NE(error_of(path).find("not a weights file"), std::string::npos);
  EXPECT_NE(error_of(temp_file("missing.weights")).find("cannot read"), std::string::npos);
  protocol::WeightsPacket other = pack_weights(*agent(1), 1);
  save_weights_file(path, other);
  auto wider = make_agent(AgentConfig{}, ObservationConfig{}, AppConfig{}.sim.workspace,
                          AppConfig{}.task, AppConfig{}.sim.primitive);
  EXPECT_THROW(unpack_weights(load_weights_file(path), *wider), std::exception);
}

TEST(WeightsFileTest, TheHeadersByteCountMustMatchWhatFollows) {
  std::ostringstream file;
  const std::string path = temp_file("c.weights");
  save_weights_file(path, pack_weights(*agent(1), 1));
  file << std::ifstream(path, std::ios::binary).rdbuf();
  const std::string good = file.str();
  const auto error_in = [](const std::string& text) {
    std::istringstream in(text);
    try {
      read_weights_file(in, "mem");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_in(good), "");
  EXPECT_NE(error_in(good + "x").find("mem: bytes after the blob"), std::string::npos);
  // 60 MiB claimed, a few bytes there: refused before the blob is allocated
  const std::string huge = "FSWEIGHTS 1\nversion 1\nlearner_updates 0\narchitecture a\nchecksum 0\n"
                           "bytes 62914560\nabc";
  EXPECT_NE(error_in(huge).find("mem: the blob is cut short"), std::string::npos) << error_in(huge);
}

}  // namespace
}  // namespace flatslide
