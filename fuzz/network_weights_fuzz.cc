// One network's weights message (nn/serialize.h), what every checkpoint's
// agent/*.bin holds (load_weights reads the file, then this): bad input
// must end in nn::WeightsError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"
#include "flatslide/nn/serialize.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace flatslide::nn;
  static Sequential<float> net = [] {
    MlpSpec s;
    s.in = 4;
    s.hidden = {8};
    s.out = 2;
    s.layer_norm = true;
    return make_mlp<float>(s);
  }();
  static Adam<float> opt(net.params(), AdamConfig{1e-3});
  try {
    deserialize_weights(std::string_view(reinterpret_cast<const char*>(data), size), net, &opt);
  } catch (const WeightsError&) {
  }
  return 0;
}
