// The hot path does not allocate: once Data exists, every algorithm runs without a single
// call to operator new. This executable replaces the global allocator to count calls.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/forward_dynamics.hpp"
#include "freefloat/multibody/jacobian.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "mimic_models.hpp"
#include "test_support.hpp"

namespace freefloat {
namespace {

TEST(NoAllocation, EveryAlgorithmRunsOnPreallocatedData) {
  std::vector<Model> models;
  for (const auto& options : test::agreementTrees()) models.push_back(randomTree(options));
  // Mimic joints' paths (the independent tree's workspace, the projections) included.
  models.push_back(test::gripper(test::Coupling::All, JointType::FreeFlyer, true));
  for (std::size_t m = 0; m < models.size(); ++m) {
    const Model& model = models[m];
    Data data(model);
    std::mt19937 rng(static_cast<unsigned>(m) + 1);
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng);
    const VectorX tau = test::randomVector(model.nv(), rng);
    VectorX out(model.nv()), q_next(model.nq());
    Matrix6X J(6, model.nv());
    std::vector<Force> fext(static_cast<std::size_t>(model.nbodies()));
    const int frame = static_cast<int>(model.frames().size()) - 1;
    const RneaOptions no_gravity{.gravity = Vector3::Zero()};

    const long before = test::allocationCount();
    aba(model, data, q, v, tau);
    aba(model, data, q, v, tau, fext);
    rnea(model, data, q, v, tau);
    rnea(model, data, q, v, tau, no_gravity);
    crba(model, data, q);
    massMatrixByNe0Columns(model, data, q);
    nonLinearEffects(model, data, q, v);
    generalizedGravity(model, data, q);
    forwardDynamicsCholesky(model, data, q, v, tau);
    forwardKinematics(model, data, q, v, tau);
    computeJointJacobians(model, data, q);
    frameJacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J);
    centerOfMass(model, data, q);
    centerOfMassJacobian(model, data, q);
    momentum(model, data, q, v, 1, Vector3(0.1, 0.2, 0.3));
    kineticEnergy(model, data, q, v);
    potentialEnergy(model, data, q);
    passiveJointForces(model, q, v, out);
    integrate(model, q, v, 1e-3, q_next);
    difference(model, q, q_next, out);
    configurationRate(model, q, v, q_next);
    const long after = test::allocationCount();
    EXPECT_EQ(after - before, 0) << "allocations on model " << m << " (" << model.name() << ")";
  }
}

}  // namespace
}  // namespace freefloat
