#pragma once
// The joint-space mass matrix M(q), two ways: the composite-rigid-body algorithm, and the
// thesis's columns of NE0 (III.86). Both return it full and symmetric, rotors included.
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// CRBA in world coordinates (composite inertias add without transforms). Fills data.M
/// (nv × nv, both triangles), data.J (the joints' axes in world) and data.Ic.
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q);

/// M by nv calls of NE0(q, 0, e_i, 0) (III.86): slow, an independent check of CRBA.
const MatrixX& massMatrixByNe0Columns(const Model& model, Data& data, ConstVectorRef q);

}  // namespace freefloat
