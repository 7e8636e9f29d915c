#include "flatslide/critic_input.h"

#include <cmath>
#include <numbers>

#include "flatslide/object_features.h"

namespace flatslide {

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kDecimetres = 10.0f;  // per metre, the observation's length unit
}  // namespace

CriticInput::CriticInput(bool displacement, double d_min, double d_max)
    : displacement_(displacement), d_min_(d_min), d_max_(d_max) {}

float CriticInput::distance_dm(float a_d) const {
  return kDecimetres * float(d_min_ + 0.5 * (d_max_ - d_min_) * (a_d + 1.0));
}

void CriticInput::build(const nn::CRef<float>& a, const nn::CRef<float>& x,
                        const std::vector<int>& column, nn::Mat<float>& out) const {
  out.resize(rows(), a.cols());
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const float theta = kPi * a(1, i);
    const float c = std::cos(theta), s = std::sin(theta);
    out(0, i) = a(0, i);
    out(1, i) = c;
    out(2, i) = s;
    if (!displacement_) continue;
    const float d = distance_dm(a(0, i));
    const float dx = d * c, dy = d * s;
    const auto o = x.col(column[static_cast<size_t>(i)]);
    out(3, i) = dx;
    out(4, i) = dy;
    out(5, i) = o(kFeatToXMin) + dx;
    out(6, i) = o(kFeatToXMax) - dx;
    out(7, i) = o(kFeatToYMin) + dy;
    out(8, i) = o(kFeatToYMax) - dy;
  }
}

void CriticInput::backward(const nn::CRef<float>& a, const nn::CRef<float>& d_out,
                           nn::Mat<float>& d_a) const {
  d_a.resize(2, a.cols());
  const float half_span = float(0.5 * (d_max_ - d_min_));
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const float theta = kPi * a(1, i);
    const float c = std::cos(theta), s = std::sin(theta);
    d_a(0, i) = d_out(0, i);
    d_a(1, i) = kPi * (-s * d_out(1, i) + c * d_out(2, i));
    if (!displacement_) continue;
    const float d = distance_dm(a(0, i));
    const float dd = kDecimetres * half_span;  // d(d)/d(a_d), dm per action unit
    const float g_dx = d_out(3, i) + d_out(5, i) - d_out(6, i);
    const float g_dy = d_out(4, i) + d_out(7, i) - d_out(8, i);
    d_a(0, i) += dd * (c * g_dx + s * g_dy);
    d_a(1, i) += kPi * d * (-s * g_dx + c * g_dy);
  }
}

}  // namespace flatslide
