// The replay snapshot reader (ReplayBuffer::load), what the replay's and
// the trainer's checkpoints and the demonstration file hold: bad input must
// end in SnapshotError and leave the buffer as it was.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "flatslide/replay_buffer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace flatslide;
  ReplayBuffer buffer(plain_buffer_options(64));
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    buffer.load(in);
  } catch (const SnapshotError&) {
  }
  return 0;
}
