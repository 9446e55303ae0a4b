//===- oce/structuring/ExpressionCheck.h - Expression shapes ----*- C++ -*-===//
//
// Layer 5: Eigen checks the operand sizes of its lazy expressions with
// eigen_assert, which a release build compiles out: `a + b` of a 3-vector
// and a 4-vector then reads past the end of one. OCE's rule is that bad
// input is an oce::Error, never a crash, without giving up Eigen's lazy
// evaluation. So the types that hold results (Vector, Matrix, SparseMatrix,
// Vector3) walk an expression's tree once, when it is stored, and compare
// the shapes of the operands at every node: elementwise operations (+, -,
// scalar products, cwise...), products, transposes, blocks (row(), col(),
// segment(), block() within their matrix) and the wrappers around them.
// That costs a few integer comparisons per node, nothing per coefficient,
// and nothing allocates. Nodes it does not know are taken as they are (and
// not looked into).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_EXPRESSIONCHECK_H
#define OCE_STRUCTURING_EXPRESSIONCHECK_H

#include <Eigen/Core>

namespace oce {
namespace detail {

/// Throws oce::Error: "<Who>: <What> of a RxC and a RxC operand".
[[noreturn]] void shapeMismatch(const char *Who, const char *What,
                                Eigen::Index Rows1, Eigen::Index Cols1,
                                Eigen::Index Rows2, Eigen::Index Cols2);
/// Throws oce::Error for a block that does not lie inside its matrix.
[[noreturn]] void blockOutside(const char *Who, Eigen::Index StartRow,
                               Eigen::Index StartCol, Eigen::Index Rows,
                               Eigen::Index Cols, Eigen::Index MatrixRows,
                               Eigen::Index MatrixCols);

template <typename Xpr> struct ExpressionShape {
  // A plain matrix, a constant, or a node not looked into.
  static void check(const Xpr &, const char *) {}
};

template <typename Xpr> void checkNode(const Xpr &E, const char *Who) {
  ExpressionShape<Xpr>::check(E, Who);
}

/// Checks every node of E; throws oce::Error naming Who at the first
/// mismatch.
template <typename Derived>
void checkExpression(const Eigen::EigenBase<Derived> &E, const char *Who) {
  checkNode(E.derived(), Who);
}

template <typename Op, typename Lhs, typename Rhs>
struct ExpressionShape<Eigen::CwiseBinaryOp<Op, Lhs, Rhs>> {
  static void check(const Eigen::CwiseBinaryOp<Op, Lhs, Rhs> &E,
                    const char *Who) {
    if (E.lhs().rows() != E.rhs().rows() || E.lhs().cols() != E.rhs().cols())
      shapeMismatch(Who, "an elementwise operation (+, -, ...)", E.lhs().rows(),
                    E.lhs().cols(), E.rhs().rows(), E.rhs().cols());
    checkNode(E.lhs(), Who);
    checkNode(E.rhs(), Who);
  }
};

template <typename Lhs, typename Rhs, int Option>
struct ExpressionShape<Eigen::Product<Lhs, Rhs, Option>> {
  static void check(const Eigen::Product<Lhs, Rhs, Option> &E,
                    const char *Who) {
    if (E.lhs().cols() != E.rhs().rows())
      shapeMismatch(Who, "a product", E.lhs().rows(), E.lhs().cols(),
                    E.rhs().rows(), E.rhs().cols());
    checkNode(E.lhs(), Who);
    checkNode(E.rhs(), Who);
  }
};

template <typename Op, typename Xpr>
struct ExpressionShape<Eigen::CwiseUnaryOp<Op, Xpr>> {
  static void check(const Eigen::CwiseUnaryOp<Op, Xpr> &E, const char *Who) {
    checkNode(E.nestedExpression(), Who);
  }
};

template <typename Xpr> struct ExpressionShape<Eigen::Transpose<Xpr>> {
  static void check(const Eigen::Transpose<Xpr> &E, const char *Who) {
    checkNode(E.nestedExpression(), Who);
  }
};

template <typename Xpr> struct ExpressionShape<Eigen::ArrayWrapper<Xpr>> {
  static void check(const Eigen::ArrayWrapper<Xpr> &E, const char *Who) {
    checkNode(E.nestedExpression(), Who);
  }
};

template <typename Xpr> struct ExpressionShape<Eigen::MatrixWrapper<Xpr>> {
  static void check(const Eigen::MatrixWrapper<Xpr> &E, const char *Who) {
    checkNode(E.nestedExpression(), Who);
  }
};

template <typename Xpr, int BlockRows, int BlockCols, bool InnerPanel>
struct ExpressionShape<Eigen::Block<Xpr, BlockRows, BlockCols, InnerPanel>> {
  static void
  check(const Eigen::Block<Xpr, BlockRows, BlockCols, InnerPanel> &E,
        const char *Who) {
    const auto &M = E.nestedExpression();
    Eigen::Index R = E.startRow(), C = E.startCol();
    if (R < 0 || C < 0 || E.rows() < 0 || E.cols() < 0 ||
        R + E.rows() > M.rows() || C + E.cols() > M.cols())
      blockOutside(Who, R, C, E.rows(), E.cols(), M.rows(), M.cols());
    checkNode(M, Who);
  }
};

} // namespace detail
} // namespace oce

#endif // OCE_STRUCTURING_EXPRESSIONCHECK_H
