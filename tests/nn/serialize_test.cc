// The weights format: bit-exact round trips and rejection of bad messages.
#include "flatslide/nn/serialize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "flatslide/nn/init.h"
#include "flatslide/nn/weights_proto.h"

namespace flatslide::nn {
namespace {

using MatF = Mat<float>;

const MlpSpec kSpec{.in = 5, .hidden = {8, 8}, .out = 2, .layer_norm = true};

// 7 columns of uniform [0, 1) data from `seed`.
MatF data(int rows, uint64_t seed) {
  std::mt19937_64 rng(seed);
  MatF m(rows, 7);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(uniform01(rng));
  return m;
}

// A network and its optimizer after a few updates, so every moment is set.
struct Trained {
  Sequential<float> net = make_mlp<float>(kSpec);
  Adam<float> adam{net.params(), {.lr = 1e-2}};
  explicit Trained(uint64_t seed, int steps = 3) {
    net.init(seed);
    const MatF x = data(5, seed), y = data(2, seed + 1);
    MatF grad;
    for (int k = 0; k < steps; ++k) step(x, y, grad);
  }
  void step(const MatF& x, const MatF& y, MatF& grad) {
    mse_loss<float>(net.forward(x), y, grad);
    net.zero_grad();
    net.backward(grad, false);
    adam.step();
  }
};

bool same_bits(const Sequential<float>& a, const Sequential<float>& b) {
  for (size_t i = 0; i < a.params().size(); ++i) {
    const auto& p = a.params()[i];
    if (std::memcmp(p.data, b.params()[i].data, p.size * sizeof(float)) != 0) return false;
  }
  return true;
}

bool same_bits(const Adam<float>& a, const Adam<float>& b) {
  if (a.steps() != b.steps()) return false;
  for (size_t i = 0; i < a.params().size(); ++i) {
    const size_t n = a.params()[i].size * sizeof(float);
    if (std::memcmp(a.first_moment(i).data(), b.first_moment(i).data(), n) != 0) return false;
    if (std::memcmp(a.second_moment(i).data(), b.second_moment(i).data(), n) != 0) return false;
  }
  return true;
}

// The message of a load that must fail, or "" if it loaded.
std::string load_error(const std::string& bytes, Sequential<float>& net,
                       Adam<float>* opt = nullptr) {
  try {
    deserialize_weights(bytes, net, opt);
  } catch (const WeightsError& e) {
    return e.what();
  }
  return "";
}

std::string reserialize(idl::NetworkWeights msg, bool fix_checksum) {
  if (fix_checksum) msg.set_checksum(weights_checksum(msg));
  return msg.SerializeAsString();
}

TEST(Weights, RoundTripIsBitExactIncludingOptimizerState) {
  Trained a(/*seed=*/1);
  Trained b(/*seed=*/2, /*steps=*/1);
  deserialize_weights(serialize_weights(a.net, &a.adam), b.net, &b.adam);
  EXPECT_TRUE(same_bits(a.net, b.net));
  EXPECT_TRUE(same_bits(a.adam, b.adam));
  EXPECT_EQ(b.adam.steps(), 3);
  // Training goes on identically from the restored state.
  const MatF x = data(5, 10), y = data(2, 11);
  MatF grad;
  a.step(x, y, grad);
  b.step(x, y, grad);
  EXPECT_TRUE(same_bits(a.net, b.net));
}

TEST(Weights, RoundTripThroughAFileLoadsTheWeights) {
  Trained a(1);
  Sequential<float> b = make_mlp<float>(kSpec);
  const auto path = std::filesystem::temp_directory_path() / "flatslide_nn_test.weights";
  save_weights(path, a.net);
  load_weights(path, b);
  std::filesystem::remove(path);
  EXPECT_TRUE(same_bits(a.net, b));
}

TEST(Weights, LoadsWeightsWithoutTouchingAnOptimizerNotAskedFor) {
  Trained a(1);
  Sequential<float> b = make_mlp<float>(kSpec);
  EXPECT_EQ(load_error(serialize_weights(a.net, &a.adam), b), "");
  EXPECT_TRUE(same_bits(a.net, b));
}

TEST(Weights, RejectsAnUnknownFormatVersion) {
  Trained a(1);
  idl::NetworkWeights msg = to_proto(a.net);
  msg.set_format_version(2);
  const std::string err = load_error(reserialize(msg, true), a.net);
  EXPECT_NE(err.find("format version 2"), std::string::npos) << err;
}

TEST(Weights, RejectsADifferentArchitecture) {
  Sequential<float> small =
      make_mlp<float>({.in = 5, .hidden = {4, 8}, .out = 2, .layer_norm = true});
  small.init(1);
  Trained a(1);
  const std::string err = load_error(serialize_weights(small), a.net);
  EXPECT_NE(err.find("architecture mismatch"), std::string::npos) << err;
  EXPECT_NE(err.find("Linear(5,4)"), std::string::npos) << err;
}

TEST(Weights, RejectsACorruptedValueByItsChecksum) {
  Trained a(1);
  idl::NetworkWeights msg = to_proto(a.net);
  msg.mutable_tensors(2)->set_data(3, msg.tensors(2).data(3) + 1e-3f);
  const std::string err = load_error(reserialize(msg, false), a.net);
  EXPECT_NE(err.find("checksum mismatch"), std::string::npos) << err;
}

TEST(Weights, RejectsNanAndInfEvenWithAValidChecksum) {
  Trained a(1);
  for (float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    idl::NetworkWeights msg = to_proto(a.net);
    msg.mutable_tensors(0)->set_data(1, bad);
    const std::string err = load_error(reserialize(msg, true), a.net);
    EXPECT_NE(err.find("'0.weight' value 1 is"), std::string::npos) << err;
  }
  idl::NetworkWeights msg = to_proto(a.net, &a.adam);
  msg.mutable_optimizer()->mutable_first_moment(0)->set_data(0, std::nanf(""));
  const std::string err = load_error(reserialize(msg, true), a.net, &a.adam);
  EXPECT_NE(err.find("first-moment tensor '0.weight'"), std::string::npos) << err;
}

TEST(Weights, RejectsATensorOfTheWrongShapeOrSize) {
  Trained a(1);
  idl::NetworkWeights msg = to_proto(a.net);
  msg.mutable_tensors(0)->set_shape(0, 5);
  msg.mutable_tensors(0)->set_shape(1, 8);
  std::string err = load_error(reserialize(msg, true), a.net);
  EXPECT_NE(err.find("has shape [5,8], network needs [8,5]"), std::string::npos) << err;
  msg = to_proto(a.net);
  msg.mutable_tensors(1)->add_data(0.f);
  err = load_error(reserialize(msg, true), a.net);
  EXPECT_NE(err.find("holds 9 values"), std::string::npos) << err;
  msg = to_proto(a.net);
  msg.mutable_tensors()->RemoveLast();
  err = load_error(reserialize(msg, true), a.net);
  EXPECT_NE(err.find("network tensors"), std::string::npos) << err;
}

TEST(Weights, RejectsTruncatedBytesAtEveryLength) {
  Trained a(1);
  const std::string bytes = serialize_weights(a.net, &a.adam);
  Sequential<float> b = make_mlp<float>(kSpec);
  for (size_t len = 0; len < bytes.size(); len += 1 + len / 50) {
    EXPECT_NE(load_error(bytes.substr(0, len), b), "") << "length " << len;
  }
  EXPECT_NE(load_error(bytes.substr(0, bytes.size() - 1), b), "");
}

TEST(Weights, RejectsBytesThatAreNotAWeightsMessage) {
  Trained a(1);
  const std::string err = load_error(std::string("\xff\xff\xff\xff garbage", 12), a.net);
  EXPECT_NE(err.find("cannot parse"), std::string::npos) << err;
}

TEST(Weights, RejectsMissingOptimizerStateWhenItIsRequested) {
  Trained a(1);
  const std::string err = load_error(serialize_weights(a.net), a.net, &a.adam);
  EXPECT_NE(err.find("no optimizer state"), std::string::npos) << err;
}

TEST(Weights, AFailedLoadLeavesNetworkAndOptimizerUnchanged) {
  Trained a(1), b(2);
  Trained before(2);
  idl::NetworkWeights msg = to_proto(a.net, &a.adam);
  msg.mutable_optimizer()->mutable_second_moment(5)->set_data(0, -1.f);
  const std::string err = load_error(reserialize(msg, true), b.net, &b.adam);
  EXPECT_NE(err.find("negative second moment"), std::string::npos) << err;
  EXPECT_TRUE(same_bits(b.net, before.net));
  EXPECT_TRUE(same_bits(b.adam, before.adam));
}

TEST(Weights, FileErrorsNameThePath) {
  Sequential<float> b = make_mlp<float>(kSpec);
  const auto path = std::filesystem::temp_directory_path() / "flatslide_nn_test_garbage.weights";
  { std::ofstream(path) << "not weights"; }
  try {
    load_weights(path, b);
    FAIL() << "loaded garbage";
  } catch (const WeightsError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace flatslide::nn
