// The weights topic's decoder (weights_codec.h): the input is a packet's
// blob, given the right architecture and checksum so that the blob's own
// parser is what runs. Bad input must end in nn::WeightsError and leave the
// agent as it was.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/nn/serialize.h"
#include "flatslide/observation.h"
#include "flatslide/weights_codec.h"

namespace {
std::unique_ptr<flatslide::Agent> small_agent() {
  using namespace flatslide;
  const AppConfig app;
  AgentConfig c;
  c.td3.actor = {{8}, {8}, false};
  c.td3.critic = {{8}, {8}, false};
  return make_agent(c, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace flatslide;
  static const std::unique_ptr<Agent> agent = small_agent();
  static const protocol::WeightsPacket good = pack_weights(*agent, 1);
  protocol::WeightsPacket p = good;
  p.blob.assign(reinterpret_cast<const char*>(data), size);
  p.checksum = protocol::fnv1a64(p.blob);
  try {
    unpack_weights(p, *agent);
  } catch (const nn::WeightsError&) {
  }
  return 0;
}
