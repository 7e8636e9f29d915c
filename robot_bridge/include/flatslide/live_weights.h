// The learner's live weights for the bridge: the weights topic (the
// evaluator's QoS: the newest packet reaches a late joiner), taken only
// between episodes, never mid-motion. A packet of another architecture, a
// bad checksum or NaN weights is refused and the weights in use stay.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/transport.h"

namespace flatslide {

class LiveWeights {
 public:
  LiveWeights(transport::Reader<protocol::WeightsPacket> reader, Agent& agent);
  // Takes every packet waiting and loads the newest that unpacks; returns
  // the version in use (0: none yet). Each refusal is appended to `refused`.
  uint64_t refresh(std::vector<std::string>& refused);
  // refresh() until weights are in use or `timeout` passes.
  uint64_t wait_first(std::chrono::milliseconds timeout, std::vector<std::string>& refused);
  uint64_t version() const { return version_; }

 private:
  transport::Reader<protocol::WeightsPacket> reader_;
  Agent& agent_;
  uint64_t version_ = 0;
  uint64_t reported_ = 0;  // reader rejections already reported
};

}  // namespace flatslide
