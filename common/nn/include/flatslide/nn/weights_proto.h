// The weights format as a protobuf message, for adapters that carry the
// message itself (DDS) and for tests that need to build bad messages.
// Same checks and errors as serialize.h.
#pragma once

#include <cstdint>

#include "flatslide/idl/nn.pb.h"
#include "flatslide/nn/serialize.h"

namespace flatslide::nn {

idl::NetworkWeights to_proto(const Sequential<float>& net, const Adam<float>* opt = nullptr);
void from_proto(const idl::NetworkWeights& msg, Sequential<float>& net, Adam<float>* opt = nullptr);

// FNV-1a 64 over a canonical byte stream: architecture, each tensor (name,
// shape, data as IEEE-754 bits, little-endian) and, if present, the
// optimizer (step, hyperparameters, moment tensors). Independent of the
// protobuf wire encoding.
uint64_t weights_checksum(const idl::NetworkWeights& msg);

}  // namespace flatslide::nn
