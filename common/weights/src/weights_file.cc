#include "flatslide/weights_file.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace flatslide {
namespace {

constexpr const char* kMagic = "FSWEIGHTS";
constexpr int kVersion = 1;

}  // namespace

void save_weights_file(const std::string& path, const protocol::WeightsPacket& p) {
  if (p.architecture.find('\n') != std::string::npos) {
    throw std::runtime_error("weights file: the architecture holds a line break");
  }
  std::ofstream out(path, std::ios::binary);
  out << kMagic << " " << kVersion << "\nversion " << p.version << "\nlearner_updates "
      << p.learner_updates << "\narchitecture " << p.architecture << "\nchecksum " << p.checksum
      << "\nbytes " << p.blob.size() << "\n";
  out.write(p.blob.data(), static_cast<std::streamsize>(p.blob.size()));
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

protocol::WeightsPacket load_weights_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  return read_weights_file(in, path);
}

protocol::WeightsPacket read_weights_file(std::istream& in, const std::string& path) {
  const auto fail = [&](const std::string& what) { throw std::runtime_error(path + ": " + what); };
  std::string key;
  int version = 0;
  if (!(in >> key >> version) || key != kMagic || version != kVersion) {
    fail("not a weights file (expected 'FSWEIGHTS 1')");
  }
  protocol::WeightsPacket p;
  uint64_t bytes = 0;
  const auto read = [&](const char* name, auto& value) {
    if (!(in >> key >> value) || key != name) fail(std::string("expected '") + name + " ...'");
  };
  read("version", p.version);
  read("learner_updates", p.learner_updates);
  if (!(in >> key) || key != "architecture" || in.get() != ' ' || !std::getline(in, p.architecture)) {
    fail("expected 'architecture ...'");
  }
  read("checksum", p.checksum);
  read("bytes", bytes);
  if (in.get() != '\n' || bytes > protocol::kMaxWeightsBytes) fail("bad blob size " + std::to_string(bytes));
  // The header's count against what the file holds, before allocating it.
  const std::streampos blob_at = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - blob_at;
  in.seekg(blob_at);
  if (left < static_cast<std::streamoff>(bytes)) fail("the blob is cut short");
  if (left > static_cast<std::streamoff>(bytes)) fail("bytes after the blob");
  p.blob.resize(bytes);
  if (!in.read(p.blob.data(), static_cast<std::streamsize>(bytes))) fail("the blob is cut short");
  if (std::string e = protocol::validate(p); !e.empty()) fail(e);
  return p;
}

}  // namespace flatslide
