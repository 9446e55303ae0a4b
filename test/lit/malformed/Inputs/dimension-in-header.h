// clang-format off
struct Force { // a header is plain C++: ocepp lowers the .oce file only
  dimension: MLT-2;
};
