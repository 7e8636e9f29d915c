// Bytes and files around the NetworkWeights message.
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flatslide/atomic_dir.h"
#include "flatslide/nn/weights_proto.h"

namespace flatslide::nn {

std::string serialize_weights(const Sequential<float>& net, const Adam<float>* opt) {
  std::string bytes;
  if (!to_proto(net, opt).SerializeToString(&bytes)) {
    throw WeightsError("weights: protobuf serialisation failed");
  }
  return bytes;
}

void deserialize_weights(std::string_view bytes, Sequential<float>& net, Adam<float>* opt) {
  if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    throw WeightsError("weights: message of " + std::to_string(bytes.size()) +
                       " bytes is too large");
  }
  idl::NetworkWeights msg;
  if (!msg.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    throw WeightsError("weights: cannot parse " + std::to_string(bytes.size()) +
                       " bytes as NetworkWeights (truncated or not a weights message)");
  }
  from_proto(msg, net, opt);
}

void save_weights(const std::filesystem::path& path, const Sequential<float>& net,
                  const Adam<float>* opt) {
  const std::string bytes = serialize_weights(net, opt);
  try {
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("save_weights: ") + e.what());
  }
}

void load_weights(const std::filesystem::path& path, Sequential<float>& net, Adam<float>* opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("load_weights: cannot open " + path.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    deserialize_weights(bytes, net, opt);
  } catch (const WeightsError& e) {
    throw WeightsError(path.string() + ": " + e.what());
  }
}

}  // namespace flatslide::nn
