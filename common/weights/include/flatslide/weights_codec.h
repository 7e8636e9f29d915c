// The weights topic's payload: the networks an actor, the evaluator and the
// robot bridge need to act (Agent::acting_networks(); for the paper's method
// the policy pi and the first critic Q1, which picks k* = argmax_k Q1),
// packed from and into any Agent.
//
// Blob layout (all integers little-endian):
//   "FSWTS" (5 bytes), u32 blob version (1), u32 part count,
//   per part: u32 name length, name, u64 byte length, bytes (one
//   nn::serialize_weights message: the part's own version, architecture
//   and checksum, idl/nn.proto).
// Parts: the agent's acting networks, in order (the paper's method:
// actor.enc, actor.head, critic1.enc, critic1.head).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/protocol.h"

namespace flatslide {

// A packet of version `version` (checksum filled in).
protocol::WeightsPacket pack_weights(Agent& agent, uint64_t version);

// Loads a packet's networks into `agent` (all or nothing). Throws
// nn::WeightsError naming the problem: a failed validate(), an
// architecture that differs from the agent's, a malformed blob, a part
// missing or failing its own checks (NaN/Inf values included).
void unpack_weights(const protocol::WeightsPacket& packet, Agent& agent);

}  // namespace flatslide
