// The critics' action input x^k of Q(s, o^k, x^k) (ours and Q-TD3): how the
// slide a = (a_d, a_theta) of object k reaches the critic.
//   always:       (a_d, cos theta, sin theta), theta = pi a_theta, continuous
//                 across theta = +-pi;
//   displacement: also (dx, dy) = d (cos theta, sin theta), the slide in the
//                 table frame, and the slid object's centroid margins to the
//                 four table edges after it, were it to follow the pusher
//                 exactly: to_x_min + dx, to_x_max - dx, to_y_min + dy,
//                 to_y_max - dy (the observation's kFeatTo* rows of object k).
//                 Lengths in decimetres, as the observation's.
// Why the displacement (agent.critic_displacement, ours beyond the paper):
// a push past the edge is the largest share of falls with two targets (the
// slid target itself fell in about two thirds of the r6 falls measured),
// and whether it falls is a product of d, theta and the object's margins
// that the critic's MLP must otherwise learn; here the margin after the
// push is one input. The clip of d to the reach and pusher slip are not
// modelled (they are for the critic to learn). Off by default: a full run
// with it on learned no better than the defaults (docs/learning.md).
#pragma once

#include <vector>

#include "flatslide/nn/types.h"

namespace flatslide {

class CriticInput {
 public:
  // d_min, d_max: m, the primitive's distance bounds (a_d = -1 .. 1).
  CriticInput(bool displacement, double d_min, double d_max);
  int rows() const { return displacement_ ? 9 : 3; }
  // a: 2 x m actions; x: the observation columns; column[i] is the column of
  // x that action i slides. out: rows() x m.
  void build(const nn::CRef<float>& a, const nn::CRef<float>& x, const std::vector<int>& column,
             nn::Mat<float>& out) const;
  // dL/da (2 x m) from dL/dout (rows() x m) at the same a.
  void backward(const nn::CRef<float>& a, const nn::CRef<float>& d_out, nn::Mat<float>& d_a) const;

 private:
  float distance_dm(float a_d) const;  // the slide's d, decimetres
  bool displacement_;
  double d_min_, d_max_;
};

}  // namespace flatslide
