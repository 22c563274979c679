#include "freefloat/sensing/wrench_reading.hpp"

namespace freefloat {

Vector6 atiWrench(const Force& f) {
  Vector6 r;
  r << f.linear, f.angular;
  return r;
}

Force forceFromAtiWrench(const Vector6& reading) { return {reading.tail<3>(), reading.head<3>()}; }

Matrix36 planarSelectionMatrix() {
  Matrix36 S = Matrix36::Zero();  // III.50
  S(0, kFx) = 1.0;
  S(1, kFy) = 1.0;
  S(2, kTz) = 1.0;
  return S;
}

Vector3 planarWrench(const Vector6& reading) { return {reading[kFx], reading[kFy], reading[kTz]}; }  // III.50

}  // namespace freefloat
