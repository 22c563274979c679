#pragma once
// Forward kinematics: placements, velocities and accelerations of every body.
#include "freefloat/multibody/data.hpp"

namespace freefloat {

using ConstVectorRef = const Eigen::Ref<const VectorX>&;

/// Fills data.X_parent and data.X_world for configuration q (nq).
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q);

/// Also data.v: body spatial velocities in body coordinates, for velocity v (nv).
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// Also data.a: body spatial accelerations in body coordinates (no gravity), for a (nv).
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a);

/// The world-frame spatial velocity of body i, after forwardKinematics(q, v).
inline Motion worldVelocity(const Data& data, int body) { return data.X_world[body].act(data.v[body]); }

}  // namespace freefloat
