// periodmatrix: WeightedLaplacian::apply (the matrix-free product with the full Laplacian).
#include <string>

#include "core/error.hpp"
#include "solve/scalar.hpp"
#include "solve/solver.hpp"

namespace pm {

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> WeightedLaplacian<T>::apply(
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x) const {
  if (x.rows() != num_vertices)
    throw Error(ErrorCode::usage, "WeightedLaplacian::apply: wrong number of rows",
                std::to_string(x.rows()) + " rows");
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> y =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(x.rows(), x.cols());
  for (size_t k = 0; k < edges.size(); ++k) {
    const int u = edges[k][0], v = edges[k][1];
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      T flow = weights[k] * (x(u, c) - x(v, c));
      y(u, c) += flow;
      y(v, c) -= flow;
    }
  }
  return y;
}

#define PM_X(T) template struct WeightedLaplacian<T>;
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
