//===- oce/structuring/GenericMatrix.h - One interface ----------*- C++ -*-===//
//
// Layer 5 (thesis §7.2.2, "Matrices"): "Each of the types of matrices is
// derived from the class GenericMatrix ... After a matrix (of any type) is
// declared, it can be accessed and operated with uniformly." GenericMatrix
// is that common, abstract interface: a program can hold a dense Matrix, a
// SparseMatrix, a BandMatrix or a TriangularMatrix by reference and ask its
// shape, read coefficients, multiply a vector, convert it to dense or
// sparse, and ask what it is (kind()), which is how solve_linear_system
// picks a method for it.
//
// The interface is for code that must not care about the storage; each
// type's own API (Eigen's for Matrix and SparseMatrix) is the fast path and
// keeps Eigen's lazy expressions. A call through GenericMatrix is virtual
// and returns plain results (an Eigen::VectorXd, an Eigen::MatrixXd).
//
//===----------------------------------------------------------------------===//
#ifndef OCE_STRUCTURING_GENERICMATRIX_H
#define OCE_STRUCTURING_GENERICMATRIX_H

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace oce {

namespace detail {
[[noreturn]] void rowOutside(const char *Who, Eigen::Index Row,
                             Eigen::Index Rows);
[[noreturn]] void colOutside(const char *Who, Eigen::Index Col,
                             Eigen::Index Cols);
} // namespace detail

/// What storage a GenericMatrix has.
enum class MatrixKind {
  Dense,      ///< Matrix: every coefficient stored (Eigen::MatrixXd)
  Sparse,     ///< SparseMatrix: the non-zeros, compressed columns
  Banded,     ///< BandMatrix: the diagonals of a band, LAPACK band storage
  Triangular, ///< TriangularMatrix: the upper or the lower triangle
};

/// "Dense", "Sparse", "Banded", "Triangular".
const char *kindName(MatrixKind K);

/// A coefficient of a structured matrix (BandMatrix, TriangularMatrix), as
/// its non-const operator() returns it: it reads as its value, 0 where the
/// structure stores none, and writes through to the storage; writing where
/// the structure stores none is an oce::Error.
class CoefficientRef {
public:
  /// Where is the stored coefficient or null; Refuse throws the error for a
  /// write to (Row, Col) of Owner.
  using RefuseFn = void (*)(const void *Owner, Eigen::Index Row,
                            Eigen::Index Col);
  CoefficientRef(double *Where, const void *Owner, Eigen::Index Row,
                 Eigen::Index Col, RefuseFn Refuse)
      : Where(Where), Owner(Owner), Row(Row), Col(Col), Refuse(Refuse) {}

  operator double() const { return Where ? *Where : 0.0; }
  CoefficientRef &operator=(double V) {
    ref() = V;
    return *this;
  }
  CoefficientRef &operator=(const CoefficientRef &O) {
    return *this = static_cast<double>(O);
  }
  CoefficientRef &operator+=(double V) {
    ref() += V;
    return *this;
  }
  CoefficientRef &operator-=(double V) {
    ref() -= V;
    return *this;
  }
  CoefficientRef &operator*=(double V) {
    ref() *= V;
    return *this;
  }
  CoefficientRef &operator/=(double V) {
    ref() /= V;
    return *this;
  }
  /// The stored coefficient; an oce::Error where there is none.
  double &ref() const {
    if (!Where)
      Refuse(Owner, Row, Col);
    return *Where;
  }

private:
  double *Where;
  const void *Owner;
  Eigen::Index Row, Col;
  RefuseFn Refuse;
};

class GenericMatrix {
public:
  virtual ~GenericMatrix() = default;

  virtual MatrixKind kind() const = 0;
  virtual Eigen::Index rows() const = 0;
  virtual Eigen::Index cols() const = 0;

  /// The coefficient (Row, Col), bounds-checked (an oce::Error outside the
  /// matrix); zero where the storage keeps none (off the band, the other
  /// triangle, outside the sparsity pattern).
  virtual double at(Eigen::Index Row, Eigen::Index Col) const = 0;
  double operator()(Eigen::Index Row, Eigen::Index Col) const {
    return at(Row, Col);
  }

  /// Y = A X without allocating (Y must not alias X). Sizes are checked.
  virtual void multiply(const Eigen::Ref<const Eigen::VectorXd> &X,
                        Eigen::Ref<Eigen::VectorXd> Y) const = 0;
  /// A X, as a new vector (the concrete types also have their own, faster
  /// or lazy, products).
  Eigen::VectorXd operator*(const Eigen::VectorXd &X) const;

  /// Every coefficient, as a dense Eigen matrix (a copy).
  virtual Eigen::MatrixXd toDense() const = 0;
  /// The non-zeros, as an Eigen sparse matrix (a copy); exact zeros of the
  /// storage are left out.
  virtual Eigen::SparseMatrix<double> toSparse() const;

protected:
  GenericMatrix() = default;
  GenericMatrix(const GenericMatrix &) = default;
  GenericMatrix &operator=(const GenericMatrix &) = default;

  /// An oce::Error naming Who unless (Row, Col) is inside the matrix.
  void checkIndex(Eigen::Index Row, Eigen::Index Col, const char *Who) const;
  /// An oce::Error naming Who unless X has cols() and Y rows() entries.
  void checkMultiply(Eigen::Index XSize, Eigen::Index YSize,
                     const char *Who) const;
};

} // namespace oce

#endif // OCE_STRUCTURING_GENERICMATRIX_H
