// Versioned binary weights (+ optional Adam state), the format of
// checkpoints and of the DDS weights topic: a Protocol Buffers
// flatslide.idl.NetworkWeights message (idl/nn.proto).
//
// Loading is all-or-nothing: every check passes before anything is written
// into the network or optimizer. A load throws WeightsError naming what was
// wrong: unparsable/truncated bytes, an unknown format version, an
// architecture different from the network's describe(), a checksum mismatch,
// a tensor with the wrong name/shape/size, a NaN or Inf value, or missing
// or malformed optimizer state. float32 networks only.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"

namespace flatslide::nn {

inline constexpr uint32_t kWeightsFormatVersion = 1;

class WeightsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The serialised message. With opt, also its step count and moments; opt
// must have been built on net.params() (else std::invalid_argument).
std::string serialize_weights(const Sequential<float>& net, const Adam<float>* opt = nullptr);

// Verifies and loads bytes into net (and, with opt, the optimizer state;
// the file must then hold one). Hyperparameters in the file are not applied:
// opt keeps its own config. Throws WeightsError (see above).
void deserialize_weights(std::string_view bytes, Sequential<float>& net,
                         Adam<float>* opt = nullptr);

// File forms: save writes path.tmp, fsyncs it and renames it over path (a
// reader never sees a half-written file, nor an empty one after a power
// loss); load reads the whole file. Errors (I/O or WeightsError) carry the
// path.
void save_weights(const std::filesystem::path& path, const Sequential<float>& net,
                  const Adam<float>* opt = nullptr);
void load_weights(const std::filesystem::path& path, Sequential<float>& net,
                  Adam<float>* opt = nullptr);

}  // namespace flatslide::nn
