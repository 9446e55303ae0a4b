// The undimensioned arithmetic the dimension tests build on: a Scalar (one
// double) and a Vector, whose operators return Scalar and Vector, so no
// dimension is in the types. Each test declares the dimensioned classes it
// needs in the .oce itself (ocepp lowers 'dimension:' in the .oce only):
//
//   struct Length : Scalar { dimension: L; using Scalar::Scalar;
//                            Length(Scalar s) : Scalar(s) {} };
//
// and the check infers the dimension of each result from the operands.
#ifndef DIMENSIONS_SCALAR_H
#define DIMENSIONS_SCALAR_H

struct Scalar {
  double v;
  Scalar(double x = 0) : v(x) {}
  Scalar &operator+=(Scalar o) {
    v += o.v;
    return *this;
  }
  Scalar &operator-=(Scalar o) {
    v -= o.v;
    return *this;
  }
  Scalar &operator*=(Scalar o) {
    v *= o.v;
    return *this;
  }
  Scalar &operator/=(Scalar o) {
    v /= o.v;
    return *this;
  }
};
inline Scalar operator+(Scalar a, Scalar b) { return a.v + b.v; }
inline Scalar operator-(Scalar a, Scalar b) { return a.v - b.v; }
inline Scalar operator*(Scalar a, Scalar b) { return a.v * b.v; }
inline Scalar operator/(Scalar a, Scalar b) { return a.v / b.v; }
inline Scalar operator%(Scalar a, Scalar b) {
  return a.v - b.v * int(a.v / b.v);
}
inline Scalar operator-(Scalar a) { return -a.v; }
inline Scalar operator+(Scalar a) { return a; }
inline bool operator<(Scalar a, Scalar b) { return a.v < b.v; }
inline bool operator>(Scalar a, Scalar b) { return a.v > b.v; }
inline bool operator<=(Scalar a, Scalar b) { return a.v <= b.v; }
inline bool operator>=(Scalar a, Scalar b) { return a.v >= b.v; }
inline bool operator==(Scalar a, Scalar b) { return a.v == b.v; }
inline bool operator!=(Scalar a, Scalar b) { return a.v != b.v; }

// The functions ocepp knows by name (their dimension rules), on Scalar.
Scalar sqrt(Scalar a);
Scalar cbrt(Scalar a);
Scalar pow(Scalar a, double e);
Scalar abs(Scalar a);
Scalar fabs(Scalar a);
Scalar min(Scalar a, Scalar b);
Scalar max(Scalar a, Scalar b);
Scalar hypot(Scalar a, Scalar b);
Scalar fmod(Scalar a, Scalar b);
Scalar atan2(Scalar y, Scalar x);
Scalar exp(Scalar a);
Scalar log(Scalar a);
Scalar log10(Scalar a);
Scalar sin(Scalar a);
Scalar cos(Scalar a);
Scalar tan(Scalar a);
Scalar asin(Scalar a);
Scalar tanh(Scalar a);

// Three components: '^' is the cross product and '|' the outer product
// (thesis §7.2.5), which compose dimensions like '*'.
struct Vector {
  double x, y, z;
};
Vector operator+(Vector a, Vector b);
Vector operator-(Vector a, Vector b);
Vector operator-(Vector a);
Vector operator*(Scalar k, Vector a);
Vector operator*(Vector a, Scalar k);
Vector operator/(Vector a, Scalar k);
Vector operator^(Vector a, Vector b);
Vector operator|(Vector a, Vector b);
Scalar dot(Vector a, Vector b);

#endif
