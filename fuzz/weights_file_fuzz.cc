// A weights file (models/*.weights, flatslide/weights_file.h) as
// tools/evaluate and the robot bridge read it: bad input must end in
// std::runtime_error naming what is wrong, never a crash, and never an
// allocation the file does not back.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flatslide/weights_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    flatslide::read_weights_file(in, "input");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
