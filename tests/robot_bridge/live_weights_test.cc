// The bridge's live weights over real DDS: the newest packet is taken, and
// one of another architecture is refused while the weights in use stay.
#include "flatslide/live_weights.h"

#include <unistd.h>

#include <thread>

#include <gtest/gtest.h>

#include "flatslide/app_config.h"
#include "flatslide/weights_codec.h"

namespace flatslide {
namespace {

transport::TransportConfig config() {
  transport::TransportConfig c;
  c.domain_id = 1 + static_cast<int>((getpid() + 77) % 232);
  c.topic_prefix = "livew" + std::to_string(getpid());
  return c;
}

std::unique_ptr<Agent> agent(int hidden) {
  const AppConfig app;
  AgentConfig ac;
  ac.td3.actor.encoder = {hidden, hidden};
  return make_agent(ac, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
}

// refresh() until it returns `want` or 15 s pass (only a failure waits).
uint64_t refresh_until(LiveWeights& live, uint64_t want, std::vector<std::string>& refused) {
  for (int i = 0; i < 1500 && live.refresh(refused) != want; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return live.version();
}

TEST(LiveWeightsTest, AGoodPacketIsTakenOneOfAnotherArchitectureRefused) {
  transport::Node node(config(), "live_weights_test");
  transport::Writer<protocol::WeightsPacket> writer = node.weights_writer();
  const std::unique_ptr<Agent> bridge = agent(128), learner = agent(128), other = agent(64);
  LiveWeights live(node.weights_reader(), *bridge);
  std::vector<std::string> refused;
  EXPECT_EQ(live.refresh(refused), 0u);

  ASSERT_TRUE(writer.write(pack_weights(*learner, 3)));
  EXPECT_EQ(refresh_until(live, 3, refused), 3u);
  EXPECT_TRUE(refused.empty());

  // Another architecture: refused by name, v3 stays in use.
  ASSERT_TRUE(writer.write(pack_weights(*other, 4)));
  for (int i = 0; i < 1500 && refused.empty(); ++i) {
    live.refresh(refused);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0].find("weights v4 refused"), std::string::npos) << refused[0];
  EXPECT_EQ(live.version(), 3u);

  // A bad checksum is refused before it leaves our writer; one from a
  // foreign writer is dropped by the reader (transport's reject_test), and
  // refresh() reports the reader's count.
  protocol::WeightsPacket bad = pack_weights(*learner, 5);
  bad.checksum ^= 1;
  EXPECT_FALSE(writer.write(bad));
  EXPECT_EQ(live.refresh(refused), 3u);
}

}  // namespace
}  // namespace flatslide
