//===- SparseMatrix.cpp - The general sparse matrix -----------------------===//

#include "oce/structuring/SparseMatrix.h"

#include "oce/core/Error.h"

#include <string>

namespace oce {

SparseMatrix::SparseMatrix(Eigen::Index Rows, Eigen::Index Cols) {
  if (Rows < 0 || Cols < 0)
    throw Error("oce::SparseMatrix: negative size " + std::to_string(Rows) +
                "x" + std::to_string(Cols));
  Base::resize(Rows, Cols);
}

SparseMatrix SparseMatrix::fromDense(const Eigen::MatrixXd &A) {
  return SparseMatrix(Base(A.sparseView()));
}

SparseMatrix SparseMatrix::fromTriplets(Eigen::Index Rows, Eigen::Index Cols,
                                        const std::vector<Triplet> &Triplets) {
  SparseMatrix S(Rows, Cols);
  for (const Triplet &T : Triplets)
    S.checkIndex(T.row(), T.col(), "oce::SparseMatrix::fromTriplets");
  S.setFromTriplets(Triplets.begin(), Triplets.end());
  return S;
}

void SparseMatrix::multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                            Eigen::Ref<Eigen::VectorXd> Y) const {
  checkMultiply(X.size(), Y.size(), "oce::SparseMatrix::multiply");
  Y.noalias() = base() * X;
}

} // namespace oce
