// A per-object network with a scene context (weight sharing, DeepSets):
//   e_j   = enc(x_j)                 for every object j of a state
//   c     = mean of e_j over the state's objects
//   m_k   = elementwise max of e_j over the state's objects j != k
//           (SetNetSpec::context_max; 0 when k is alone)
//   out_k = head([e_k; c; m_k; extra_k])  for the queried objects k
//           (head([e_k; c; extra_k]) without context_max)
// The same weights serve every object and any object count; the context
// lets object k's output depend on the rest of the scene. The mean dilutes
// one object's features by the object count; the max over the others keeps
// "some other object is X" (another target not yet graspable, a neighbour
// at the edge) at full strength whatever the count, and leaves k itself out
// so the head can tell k's features from the others'. It is off in the
// shipped agent: a full run learned more slowly with it (docs/learning.md).
//
// Batch layout (nn/types.h): one object per column. `x` holds the objects of
// several states, state by state; `offsets` (size S + 1) says state s owns
// columns [offsets[s], offsets[s + 1]). `query` lists the columns whose
// output is wanted and `extra` adds extra_dim rows per queried column (the
// action, for a critic). Not thread-safe; no allocation once sizes were seen.
#pragma once

#include <string>
#include <vector>

#include <filesystem>

#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"

namespace flatslide {

struct SetNetSpec {
  std::vector<int> encoder = {128, 128};  // hidden widths of enc (last = width of e)
  std::vector<int> head = {128};          // hidden widths of head
  bool tanh_output = false;               // outputs squashed to (-1, 1)
  bool layer_norm = false;                // LayerNorm after each hidden Linear
  bool context_max = false;               // m_k (above) in the head's input
};

class SetNet {
 public:
  using Mat = nn::Mat<float>;
  SetNet(int object_dim, int extra_dim, int out_dim, const SetNetSpec& spec);

  // Returns out_dim x query.size(). `x` must stay alive and unchanged until
  // backward(). Throws std::invalid_argument on inconsistent sizes.
  nn::CMap<float> forward(const nn::CRef<float>& x, const std::vector<int>& offsets,
                          const std::vector<int>& query, const nn::CRef<float>& extra);
  // dy: out_dim x query.size() of the last forward. Accumulates parameter
  // gradients; returns dL/d extra (extra_dim x query.size()).
  nn::CMap<float> backward(const nn::CRef<float>& dy);

  std::vector<nn::ParamView<float>> params() const;
  void zero_grad();
  void init(uint64_t seed);
  std::string describe() const;
  int object_dim() const { return object_dim_; }
  int extra_dim() const { return extra_dim_; }
  int out_dim() const { return out_dim_; }
  // Polyak update toward `source` (same architecture), tau in [0, 1].
  void soft_update_from(const SetNet& source, double tau);
  nn::Sequential<float>& encoder() { return enc_; }
  nn::Sequential<float>& head() { return head_; }

 private:
  int context_rows() const { return context_max_ ? 2 * width_ : width_; }
  void max_over_others(const nn::CRef<float>& e);
  void max_backward(const nn::CRef<float>& d_max);

  int object_dim_, extra_dim_, out_dim_, width_;
  bool context_max_;
  nn::Sequential<float> enc_, head_;
  // State of the last forward.
  std::vector<int> offsets_, query_, state_of_;
  Mat context_, head_in_, d_enc_, d_context_;
  // context_max: the encoder's output of the last forward; per row, whether
  // the max's gradient is still unassigned (backward).
  Mat enc_out_;
  nn::Vec<float> open_;
  nn::Buffer<float> d_extra_;
};

// Adam over a SetNet: one Adam per part (encoder, head). Adam is elementwise
// with one shared step count, so this equals one Adam over every tensor; per
// part, each part saves in the nn weights format with its own state.
class SetNetAdam {
 public:
  SetNetAdam(SetNet& net, const nn::AdamConfig& config)
      : enc_(net.encoder().params(), config), head_(net.head().params(), config) {}
  void step() {
    enc_.step();
    head_.step();
  }
  nn::Adam<float>& encoder() { return enc_; }
  nn::Adam<float>& head() { return head_; }

 private:
  nn::Adam<float> enc_, head_;
};

// Writes <dir>/<name>.enc.bin and <name>.head.bin (nn/serialize.h format,
// with the optimizer state when `opt` is given); each file atomically.
void save_set_net(const std::filesystem::path& dir, const std::string& name, SetNet& net,
                  SetNetAdam* opt = nullptr);
// Loads them; throws nn::WeightsError naming the file and the problem.
void load_set_net(const std::filesystem::path& dir, const std::string& name, SetNet& net,
                  SetNetAdam* opt = nullptr);

}  // namespace flatslide
