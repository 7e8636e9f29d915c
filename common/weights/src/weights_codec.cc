#include "flatslide/weights_codec.h"

#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "flatslide/nn/serialize.h"

namespace flatslide {

namespace {
constexpr std::string_view kMagic = "FSWTS";
constexpr uint32_t kBlobVersion = 1;

using Part = ActingNetwork;

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  for (size_t i = 0; i < sizeof(T); ++i) b[i] = static_cast<char>((uint64_t(v) >> (8 * i)) & 0xff);
  out.append(b, sizeof(T));
}

// Reads little-endian integers and byte runs from a blob, with bounds checks.
class BlobReader {
 public:
  explicit BlobReader(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    uint64_t v = 0;
    for (size_t i = 0; i < sizeof(T); ++i) v |= uint64_t(uint8_t(bytes_[pos_ + i])) << (8 * i);
    pos_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string_view take(uint64_t n, const char* what) {
    need(n, what);
    const std::string_view s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void need(uint64_t n, const char* what) const {
    if (n > bytes_.size() - pos_) {
      throw nn::WeightsError(std::string("weights blob truncated at ") + what);
    }
  }
  std::string_view bytes_;
  size_t pos_ = 0;
};
}  // namespace

protocol::WeightsPacket pack_weights(Agent& agent, uint64_t version) {
  protocol::WeightsPacket p;
  p.version = version;
  p.learner_updates = agent.updates();
  p.architecture = agent.acting_architecture();
  p.blob.append(kMagic);
  put<uint32_t>(p.blob, kBlobVersion);
  const std::vector<Part> ps = agent.acting_networks();
  put<uint32_t>(p.blob, static_cast<uint32_t>(ps.size()));
  for (const Part& part : ps) {
    const std::string bytes = nn::serialize_weights(*part.net);
    put<uint32_t>(p.blob, static_cast<uint32_t>(std::strlen(part.name)));
    p.blob.append(part.name);
    put<uint64_t>(p.blob, bytes.size());
    p.blob.append(bytes);
  }
  p.checksum = protocol::fnv1a64(p.blob);
  return p;
}

void unpack_weights(const protocol::WeightsPacket& packet, Agent& agent) {
  if (const std::string why = protocol::validate(packet); !why.empty()) {
    throw nn::WeightsError("weights v" + std::to_string(packet.version) + ": " + why);
  }
  const std::string mine = agent.acting_architecture();
  if (packet.architecture != mine) {
    throw nn::WeightsError("weights v" + std::to_string(packet.version) +
                           ": architecture differs: got '" + packet.architecture +
                           "', this process has '" + mine + "'");
  }
  BlobReader r(packet.blob);
  if (r.take(kMagic.size(), "magic") != kMagic) throw nn::WeightsError("weights blob: bad magic");
  if (const auto v = r.get<uint32_t>("version"); v != kBlobVersion) {
    throw nn::WeightsError("weights blob: unsupported version " + std::to_string(v));
  }
  const std::vector<Part> ps = agent.acting_networks();
  if (const auto n = r.get<uint32_t>("part count"); n != ps.size()) {
    throw nn::WeightsError("weights blob: " + std::to_string(n) + " parts, expected " +
                           std::to_string(ps.size()));
  }
  // Parse every part's bytes first, then load them; if a part fails its
  // own checks, the parts already loaded get their previous weights back
  // (all or nothing).
  std::vector<std::string_view> payloads;
  for (const Part& part : ps) {
    const std::string_view name = r.take(r.get<uint32_t>("name length"), "name");
    if (name != part.name) {
      throw nn::WeightsError("weights blob: part '" + std::string(name) + "', expected '" +
                             part.name + "'");
    }
    payloads.push_back(r.take(r.get<uint64_t>("part length"), part.name));
  }
  if (!r.at_end()) throw nn::WeightsError("weights blob: trailing bytes");
  std::vector<std::string> previous;
  for (const Part& part : ps) previous.push_back(nn::serialize_weights(*part.net));
  for (size_t i = 0; i < ps.size(); ++i) {
    try {
      nn::deserialize_weights(payloads[i], *ps[i].net);
    } catch (const nn::WeightsError& e) {
      for (size_t j = 0; j < i; ++j) nn::deserialize_weights(previous[j], *ps[j].net);
      throw nn::WeightsError(std::string("weights blob part ") + ps[i].name + ": " + e.what());
    }
  }
}

}  // namespace flatslide
