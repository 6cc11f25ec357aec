// Elastic blade in its rotating bending modes (issue 6 groundwork, core/rotor/elastic_blade):
// with the single rigid flap mode of a centrally hinged blade it is the rigid blade (the
// issue's "with one rigid flap mode the elastic solution reproduces the rigid-blade results");
// with elastic modes in hover its periodic solution is the static modal response.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rotor/elastic_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

// The model rotor with a uniform blade given by its mass per length (so that the rigid blade's
// inertia and the modes' generalised mass come from the same distribution): 0.5 kg/m.
io::Case uniform_mass_case(double mu) {
  io::Case c = testing::model_rotor(mu);
  c.rotor.blade.lock_number = io::unset;
  c.rotor.blade.mass_per_length = io::RadialTable::constant(0.5);
  c.rotor.blade.root_cutout_over_R = 0.0;  // the modes start at the hinge, as the rigid blade
  c.solution.azimuth_steps = 36;
  return c;
}

structure::BladeStructure uniform_structure(const rotor::RotorModel& m, double EI_flap) {
  return structure::uniform_blade(m.radius, 0.5, EI_flap, 1e3 * EI_flap, 1.0, 1.0);
}

structure::BendingModeOptions options(structure::RootRestraint root, double collective) {
  structure::BendingModeOptions o;
  o.root = root;
  o.collective = collective;
  return o;
}

solvers::HarmonicBalanceOptions tight(int J) {
  solvers::HarmonicBalanceOptions o;
  o.azimuth_steps = J;
  o.tolerance = 1e-12;
  o.max_revolutions = 500;
  return o;
}

TEST(ElasticBlade, RigidFlapModeReproducesTheRigidBlade) {
  // Centrally hinged blade: the rigid rotation about the hinge is an exact rotating mode (1/rev,
  // w = r, unit tip deflection), its generalised mass is the flap inertia, its generalised
  // force the flap moment, and its velocities are the rigid blade's with beta = q. So the two
  // periodic solutions agree to the round-off of the two quadratures of the same inertia.
  const io::Case c = uniform_mass_case(0.3);
  const rotor::RotorModel m = rotor::build_rotor_model(c);
  const auto blade = uniform_structure(m, 50.0);
  const auto o = options(structure::RootRestraint::hinged, 0.0);
  const auto modes = structure::bending_modes(blade, m.omega, o);
  int flap = -1;
  for (int k = 0; k < modes.omega.size(); ++k)
    if (std::abs(modes.per_rev[k] - 1.0) < 1e-9 && std::abs(modes.flap(modes.r.size() - 1, k)) > 0.5)
      flap = k;
  ASSERT_GE(flap, 0);
  const rotor::ModalBlade one = rotor::modal_blade(m, blade, o, 0, {flap});
  EXPECT_NEAR(one.mass[0], m.flap.inertia, 1e-12 * m.flap.inertia);
  EXPECT_NEAR(one.nu2[0], 1.0, 1e-12);

  rotor::FlightCondition f{0.3, 0.0, -0.3 * std::sin(4 * deg)};
  rotor::ControlAngles u{10 * deg, 1 * deg, -5 * deg};
  rotor::InflowField in;
  in.mu_z = f.mu_z;
  in.lambda_i = 0.02;
  in.kappa_x = 1.0;
  rotor::RigidBladeComponent rigid(m);
  rigid.set_condition(f, u, in);
  rotor::ElasticBladeComponent elastic(m, one);
  elastic.set_condition(f, u, in);
  solvers::HarmonicBalance a(rigid, tight(36)), b(elastic, tight(36));
  ASSERT_EQ(a.solve().status, SolverStatus::converged);
  ASSERT_EQ(b.solve().status, SolverStatus::converged);
  const auto& ha = a.coefficients();
  const auto& hb = b.coefficients();
  ASSERT_EQ(ha.cols(), hb.cols());
  for (int n = 0; n < ha.cols(); ++n) EXPECT_LT(std::abs(ha(0, n) - hb(0, n)), 1e-10) << n;
  EXPECT_GT(std::abs(ha(0, 1)), 1e-2);  // a real response: 1/rev flapping of about a degree
}

TEST(ElasticBlade, HoverResponseIsTheStaticModalDeflection) {
  // Hover with uniform inflow: the forcing does not depend on the motion once it is steady
  // (no in-plane wind, no pitch-flap coupling), so the periodic solution is constant and each
  // mode deflects by its generalised force over its stiffness: q_k = g_k / nu_k^2. Cantilever,
  // three coupled modes at 10 deg collective (flap and lag both respond).
  io::Case c = uniform_mass_case(0.0);
  c.rotor.blade.root_cutout_over_R = 0.15;
  const rotor::RotorModel m = rotor::build_rotor_model(c);
  const rotor::ModalBlade three = rotor::modal_blade(
      m, uniform_structure(m, 40.0), options(structure::RootRestraint::cantilever, 10 * deg), 3);
  rotor::ElasticBladeComponent elastic(m, three);
  rotor::InflowField in;
  in.lambda_i = 0.04;
  elastic.set_condition({}, {10 * deg, 0.0, 0.0}, in);
  solvers::HarmonicBalance hb(elastic, tight(24));
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(3), g(3);
  elastic.forcing(0.0, zero, zero, g);
  for (int k = 0; k < 3; ++k) {
    const double expected = g[k] / three.nu2[k];
    EXPECT_NEAR(hb.coefficients()(k, 0).real(), expected, 1e-9 * std::abs(expected) + 1e-14) << k;
    for (int n = 1; n < hb.coefficients().cols(); ++n)
      EXPECT_LT(std::abs(hb.coefficients()(k, n)), 1e-12) << k << " " << n;
  }
  // The flap-dominated first mode deflects up (lift), by a plausible fraction of R.
  EXPECT_GT(hb.coefficients()(0, 0).real() * three.w(three.w.rows() - 1, 0), 0.0);
}

}  // namespace
}  // namespace rotorcraft
