#include "flatslide/live_weights.h"

#include "flatslide/weights_codec.h"

namespace flatslide {

LiveWeights::LiveWeights(transport::Reader<protocol::WeightsPacket> reader, Agent& agent)
    : reader_(std::move(reader)), agent_(agent) {}

uint64_t LiveWeights::refresh(std::vector<std::string>& refused) {
  std::vector<protocol::WeightsPacket> waiting;
  protocol::WeightsPacket p;
  while (reader_.take(p)) waiting.push_back(std::move(p));
  if (reader_.rejected() > reported_) {  // failed validate(): a bad checksum, a malformed packet
    refused.push_back(std::to_string(reader_.rejected() - reported_) + " weights packet(s) refused: " +
                      reader_.last_rejection());
    reported_ = reader_.rejected();
  }
  // Newest first; an older packet is tried only when a newer one is refused.
  for (auto it = waiting.rbegin(); it != waiting.rend(); ++it) {
    if (it->version <= version_) break;
    try {
      unpack_weights(*it, agent_);
      version_ = it->version;
      break;
    } catch (const std::exception& e) {
      refused.push_back("weights v" + std::to_string(it->version) + " refused: " + e.what());
    }
  }
  return version_;
}

uint64_t LiveWeights::wait_first(std::chrono::milliseconds timeout, std::vector<std::string>& refused) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (refresh(refused) == 0 && std::chrono::steady_clock::now() < end) {
    reader_.wait(std::chrono::milliseconds(200));
  }
  return version_;
}

}  // namespace flatslide
