// A header is plain C++: ocepp lowers the .oce file only.
struct Force {
  dimension: MLT-2;
};
