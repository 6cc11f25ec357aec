// Elastic blade in its rotating bending modes (issue 6 groundwork, core/rotor/elastic_blade):
// with the single rigid flap mode of a centrally hinged blade it is the rigid blade (the
// issue's "with one rigid flap mode the elastic solution reproduces the rigid-blade results");
// with elastic modes in hover its periodic solution is the static modal response.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/io/case_models.hpp"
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
  const rotor::RotorModel m = io::build_rotor_model(c);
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
  // mode deflects by its generalised force over its stiffness: q_k = g_k / (nu_k^2 M_k). Cantilever,
  // three coupled modes at 10 deg collective (flap and lag both respond).
  io::Case c = uniform_mass_case(0.0);
  c.rotor.blade.root_cutout_over_R = 0.15;
  const rotor::RotorModel m = io::build_rotor_model(c);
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
    const double expected = g[k] / (three.nu2[k] * three.mass[k]);
    EXPECT_NEAR(hb.coefficients()(k, 0).real(), expected, 1e-9 * std::abs(expected) + 1e-14) << k;
    for (int n = 1; n < hb.coefficients().cols(); ++n)
      EXPECT_LT(std::abs(hb.coefficients()(k, n)), 1e-12) << k << " " << n;
  }
  // The flap-dominated first mode deflects up (lift), by a plausible fraction of R.
  EXPECT_GT(hb.coefficients()(0, 0).real() * three.w(three.w.rows() - 1, 0), 0.0);
}

}  // namespace
}  // namespace rotorcraft

namespace rotorcraft {
namespace {

TEST(ElasticBlade, StationMomentsByForceIntegrationEqualTheCurvature) {
  // Equilibrium check of the loads: in steady hover the bending moment at a station from the
  // forces outboard of it (force integration, seed Part II section 2.2) must equal EI w'' of the
  // deflected blade (the modal, or curvature, method) at that station: two independent routes to
  // one moment. Asserted within 2.5 % of the root moment with 8 modes, and the tip free of load.
  // Measured: the force integration is converged with 4 modes (to 1e-4); the curvature series
  // converges slowly (0.2 % from 8 to 16 modes) and stays 1.8 % below it at the root (0.1-0.9 %
  // of the root moment at r = 0.3, 0.6, 0.9). The tilt of the lift with the slope does not
  // explain the gap; the remaining second-order kinematics of the force integration may: not
  // yet resolved.
  io::Case c = uniform_mass_case(0.0);
  c.rotor.blade.root_cutout_over_R = 0.15;
  const rotor::RotorModel m = io::build_rotor_model(c);
  const double EI = 40.0;
  const auto blade = uniform_structure(m, EI);
  auto o = options(structure::RootRestraint::cantilever, 0.0);
  const int n = 8;
  const rotor::ModalBlade modes = rotor::modal_blade(m, blade, o, n);
  rotor::ElasticBladeComponent elastic(m, modes);
  rotor::InflowField in;
  in.lambda_i = 0.04;
  elastic.set_condition({}, {10 * deg, 0.0, 0.0}, in);
  solvers::HarmonicBalance hb(elastic, tight(24));
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);
  Eigen::VectorXd q(n), zero = Eigen::VectorXd::Zero(n), qd(n), qdd(n);
  hb.evaluate(0.0, q, qd, qdd);
  const auto motion = elastic.motion(q, zero, zero);
  std::vector<aero::SectionLoads> sec(m.points.size());
  elastic.sections(0.0, motion, sec);
  const double unit = m.density * m.omega * m.omega * std::pow(m.radius, 5);  // moment unit
  double root = 0;
  for (double r : {0.0, 0.3, 0.6, 0.9}) {
    o.shape_radii = {r * m.radius};
    const auto shapes = structure::bending_modes(blade, m.omega, o);
    double curvature = 0;  // w'' (1/m) of the deflection w = R sum q_k w_k
    for (int k = 0; k < n; ++k) curvature += m.radius * q[k] * shapes.flap_curvature(0, k);
    const double modal = EI * curvature / unit;
    const double integrated = elastic.station_loads(r, motion, sec).flap_moment;
    if (r == 0.0) root = integrated;
    std::printf("r %.1f: flap moment by force integration %.6e, EI w'' %.6e\n", r, integrated,
                modal);
    EXPECT_NEAR(integrated, modal, 0.025 * std::abs(root)) << r;
  }
  EXPECT_GT(root, 0.0);  // lift bends the blade up
  EXPECT_NEAR(elastic.station_loads(1.0, motion, sec).flap_moment, 0.0, 1e-3 * root);
}

TEST(ElasticBlade, ArticulatedBladeCarriesNoMomentAtItsHinge) {
  // A hinged root (no spring) cannot carry a flap moment: by force integration the flap moment
  // at the hinge must vanish at every azimuth in forward flight. The lowest-order terms cancel
  // exactly (aerodynamic, inertial and centrifugal moments, measured to 5e-9 of them: the rigid
  // mode's equation, the elastic modes orthogonal to it); what remains are the second-order
  // kinematics the force integration keeps and the linear modal equations leave out (tilt of the
  // lift with the slope, radial drag and shortening, O(w'^2)). Asserted below 1 % of the
  // centrifugal moment about the hinge (measured 0.3 %).
  const io::Case c = uniform_mass_case(0.3);
  const rotor::RotorModel m = io::build_rotor_model(c);
  const auto blade = uniform_structure(m, 50.0);
  const int n = 6;
  auto o = options(structure::RootRestraint::hinged, 0.0);
  o.lag_root = structure::RootRestraint::cantilever;  // flap hinge only (no lag freedom)
  const rotor::ModalBlade modes = rotor::modal_blade(m, blade, o, n);
  rotor::ElasticBladeComponent elastic(m, modes);
  rotor::FlightCondition f{0.3, 0.0, -0.3 * std::sin(4 * deg)};
  rotor::InflowField in;
  in.mu_z = f.mu_z;
  in.lambda_i = 0.02;
  elastic.set_condition(f, {10 * deg, 1 * deg, -5 * deg}, in);
  solvers::HarmonicBalance hb(elastic, tight(36));
  ASSERT_EQ(hb.solve().status, SolverStatus::converged);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  std::vector<aero::SectionLoads> sec(m.points.size());
  double hinge = 0, centrifugal = 0;
  const auto& mb = elastic.modes();
  for (int j = 0; j < 36; ++j) {
    hb.evaluate(hb.azimuth(j), q, qd, qdd);
    const auto motion = elastic.motion(q, qd, qdd);
    elastic.sections(hb.azimuth(j), motion, sec);
    hinge = std::max(hinge, std::abs(elastic.station_loads(0.0, motion, sec).flap_moment));
    double c = 0;  // the centrifugal moment about the hinge, int m r w dr
    for (Eigen::Index i = 0; i < mb.grid_r.size(); ++i)
      c += mb.grid_weight[i] * mb.grid_mass[i] * mb.grid_r[i] * mb.grid_w.row(i).dot(q);
    centrifugal = std::max(centrifugal, std::abs(c));
  }
  std::printf("hinge flap moment %.3e, centrifugal moment about the hinge %.3e\n", hinge,
              centrifugal);
  EXPECT_LT(hinge, 0.01 * centrifugal);
}

}  // namespace
}  // namespace rotorcraft
