#include "flatslide/large_margin.h"

#include <stdexcept>

namespace flatslide {

MarginResult large_margin(const float* q, int q_size, const std::vector<MarginRow>& rows,
                          double margin, double weight) {
  MarginResult r;
  r.grad.assign(static_cast<size_t>(q_size), 0.0f);
  if (rows.empty()) return r;
  const float scale = static_cast<float>(weight / static_cast<double>(rows.size()));
  for (const MarginRow& row : rows) {
    if (row.others <= 0) continue;
    if (row.expert < 0 || row.expert >= q_size || row.first_other < 0 ||
        row.first_other + row.others > q_size) {
      throw std::invalid_argument("large_margin: a row indexes outside q");
    }
    int best = row.first_other;
    for (int i = row.first_other + 1; i < row.first_other + row.others; ++i) {
      if (q[i] > q[best]) best = i;
    }
    const double hinge = double(q[best]) + margin - double(q[row.expert]);
    if (hinge <= 0) continue;
    ++r.active;
    r.loss += scale * hinge;
    r.grad[best] += scale;
    r.grad[row.expert] -= scale;
  }
  return r;
}

}  // namespace flatslide
