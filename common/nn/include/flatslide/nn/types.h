// Basic types of the flatslide neural-network library.
//
// Conventions (all layers, all functions):
// - Scalar T is float (training, inference) or double (gradient checks).
// - A batch is a column-major matrix with one SAMPLE PER COLUMN: features are
//   rows, so an input batch of 2304 samples of 64 features is 64 x 2304.
//   Images are flattened per column as channel-major, then row-major:
//   index c * H * W + y * W + x.
// - Parameters are stored as Eigen matrices; a ParamView exposes one tensor
//   (name, shape, data, grad) for optimisers and serialisation. Tensor data
//   are contiguous and ROW-MAJOR over the shape (like PyTorch): a Linear
//   weight has shape {out, in}, a Conv2d weight {out_c, in_c, k, k}.
// - Single-threaded: EIGEN_DONT_PARALLELIZE is defined for every user of
//   this library; no OpenMP.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace flatslide::nn {

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
template <typename T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
// Read-only view of a batch; binds without copying to a Mat, a Map of one,
// or a block of whole columns or rows. Passing an expression makes a copy.
template <typename T>
using CRef = Eigen::Ref<const Mat<T>>;
// Read-only view into a layer's internal buffer (valid until the layer's
// next forward/backward call).
template <typename T>
using CMap = Eigen::Map<const Mat<T>>;
template <typename T>
using MatMap = Eigen::Map<Mat<T>>;
// The read-only form of a buffer view (Eigen has no implicit conversion).
template <typename T>
CMap<T> const_view(const MatMap<T>& m) {
  return CMap<T>(m.data(), m.rows(), m.cols());
}
// Weight matrices are row-major so their memory matches the {out, in} shape.
template <typename T>
using RowMat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One parameter tensor. `data` and `grad` point at `size` contiguous
// scalars, row-major over `shape`; owned by the layer, valid while it lives.
template <typename T>
struct ParamView {
  std::string name;            // unique within a network, e.g. "2.weight"
  std::vector<int64_t> shape;  // {out, in} for weights, {n} for vectors
  T* data = nullptr;
  T* grad = nullptr;
  int64_t size = 0;
};

// A growable scratch buffer: reshaping to a size it has held before does not
// allocate, so the hot path allocates only the first time a batch size is
// seen (and again only if a larger one comes).
template <typename T>
class Buffer {
 public:
  MatMap<T> shape(Eigen::Index rows, Eigen::Index cols) {
    const size_t n = static_cast<size_t>(rows * cols);
    if (n > data_.size()) data_.resize(n);
    return MatMap<T>(data_.data(), rows, cols);
  }
  // The view last shaped; rows x cols must not exceed the capacity.
  MatMap<T> view(Eigen::Index rows, Eigen::Index cols) {
    return MatMap<T>(data_.data(), rows, cols);
  }

 private:
  std::vector<T, Eigen::aligned_allocator<T>> data_;
};

}  // namespace flatslide::nn
