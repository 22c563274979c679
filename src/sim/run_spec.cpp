#include "freefloat/sim/run_spec.hpp"

#include <cmath>
#include <numbers>

namespace freefloat {

double Excitation::at(double t) const {
  switch (kind) {
    case Kind::Sine:
      if (t < start) return 0.0;
      return offset + amplitude * std::sin(2.0 * std::numbers::pi * frequency * (t - start) + phase);
    case Kind::Step:
      return t >= time ? value : initial;
    case Kind::Constant:
      break;
  }
  return value;
}

}  // namespace freefloat
