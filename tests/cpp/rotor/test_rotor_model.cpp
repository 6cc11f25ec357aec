// Rotor model construction (core/rotor/rotor_model.hpp): solidity, Lock number, rigid-blade
// flap and lag frequencies against the closed forms of shared/validation/README.md, the radial
// Gauss points, and input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/io/case_models.hpp"
#include "base/error.hpp"
#include "core/rotor/rotor_model.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft::rotor {
namespace {

// Closed-form frequencies are evaluated from a few exact polynomial integrals (or Gauss rules
// exact for them), so they hold to rounding; 1e-12 leaves room for a few hundred ulps.
constexpr double kExact = 1e-12;

TEST(RotorModel, ModelRotorSolidityAndLockNumber) {
  const RotorModel m = io::build_rotor_model(testing::model_rotor());
  // Seed Part II section 4 gives sigma = 0.0891 (3 significant digits; 4 x 0.0582 / (pi 0.832)
  // = 0.08907), so 1e-3 relative is the precision of the published figure.
  EXPECT_NEAR(m.sigma, 0.0891, 1e-3 * 0.0891);
  EXPECT_NEAR(m.sigma, 4 * 0.0582 / (std::numbers::pi * 0.832), kExact);
  EXPECT_NEAR(m.c_mean, 0.0582 / 0.832, kExact);
  EXPECT_EQ(m.blades, 4);
  EXPECT_NEAR(m.tip_speed, 137.0, 1e-12 * 137.0);
  // Lock number gamma = a c / I* (nondimensional): given 5.80, and the flap inertia built from
  // it reproduces it.
  EXPECT_DOUBLE_EQ(m.lock_number, 5.80);
  EXPECT_NEAR(m.lock_lift_slope * m.c_mean / m.flap.inertia, 5.80, kExact * 5.80);
}

TEST(RotorModel, LockNumberFromMassPerLength) {
  // Uniform blade, central hinge: I_b = m R^3 / 3, gamma = rho a c R^4 / I_b = 3 rho a c R / m.
  // The mass integrals use Gauss rules exact for this polynomial: agreement to rounding.
  io::Case c = testing::model_rotor();
  const double gamma = 5.80;
  const double m_per_length = 3.0 * c.environment.density * 5.73 * 0.0582 * 0.832 / gamma;
  c.rotor.blade.lock_number = io::unset;
  c.rotor.blade.mass_per_length = io::RadialTable::constant(m_per_length);
  const RotorModel m = io::build_rotor_model(c);
  EXPECT_NEAR(m.lock_number, gamma, kExact * gamma);
  EXPECT_NEAR(m.flap.nu2, 1.0, kExact);
}

TEST(RotorModel, ArticulatedFlapFrequencyWithHingeOffset) {
  // nu_flap^2 = 1 + 1.5 e / (1 - e) for a uniform blade (the Lock-number blade is uniform
  // outboard of the hinge), no spring.
  for (double e : {0.0, 0.05, 0.1}) {
    io::Case c = testing::model_rotor();
    c.rotor.hub.flap_hinge_over_R = e;
    const RotorModel m = io::build_rotor_model(c);
    EXPECT_NEAR(m.flap.nu2, 1.0 + 1.5 * e / (1.0 - e), kExact) << "e " << e;
    EXPECT_DOUBLE_EQ(m.flap.e, e);
    EXPECT_NEAR(m.flap.spring, 0.0, kExact);
    EXPECT_FALSE(m.has_lag);
    // Same closed form from a uniform mass distribution (mass integrals, not the Lock shortcut).
    c.rotor.blade.lock_number = io::unset;
    c.rotor.blade.mass_per_length = io::RadialTable::constant(0.5);
    EXPECT_NEAR(io::build_rotor_model(c).flap.nu2, 1.0 + 1.5 * e / (1.0 - e), kExact) << "e " << e;
  }
}

TEST(RotorModel, ArticulatedLagFrequencyWithHingeOffset) {
  // nu_lag^2 = 1.5 e / (1 - e), no spring.
  for (double e : {0.05, 0.1, 0.2}) {
    for (double flap_e : {0.0, e}) {
      io::Case c = testing::model_rotor();
      c.rotor.hub.lag = true;
      c.rotor.hub.lag_hinge_over_R = e;
      c.rotor.hub.flap_hinge_over_R = flap_e;
      const RotorModel m = io::build_rotor_model(c);
      ASSERT_TRUE(m.has_lag);
      EXPECT_NEAR(m.lag.nu2, 1.5 * e / (1.0 - e), kExact) << "e " << e << " flap e " << flap_e;
      EXPECT_NEAR(m.lag.spring, 0.0, kExact);
      EXPECT_DOUBLE_EQ(m.lag.e, e);
      c.rotor.blade.lock_number = io::unset;
      c.rotor.blade.mass_per_length = io::RadialTable::constant(0.5);
      EXPECT_NEAR(io::build_rotor_model(c).lag.nu2, 1.5 * e / (1.0 - e), kExact) << "e " << e;
    }
  }
}

TEST(RotorModel, HingelessFlapFrequencyReproduced) {
  // A given rotating frequency fixes nu^2; the equivalent spring is what remains after the
  // centrifugal stiffening 1 + e S / I = 1 + 1.5 e / (1 - e).
  for (double e : {0.0, 0.1}) {
    for (double nu : {1.08, 1.15}) {
      io::Case c = testing::model_rotor();
      c.rotor.hub.type = io::HubType::hingeless;
      c.rotor.hub.flap_hinge_over_R = e;
      c.rotor.hub.flap_frequency_per_rev = nu;
      const RotorModel m = io::build_rotor_model(c);
      EXPECT_NEAR(m.flap.nu2, nu * nu, kExact) << "e " << e << " nu " << nu;
      EXPECT_NEAR(m.flap.spring, nu * nu - 1.0 - 1.5 * e / (1.0 - e), kExact);
    }
  }
}

TEST(RotorModel, FlapSpringAddsToFrequency) {
  // K / (I Omega^2) adds to nu^2; I = I* rho R^5 with I* = a c / gamma.
  io::Case c = testing::model_rotor();
  c.rotor.hub.type = io::HubType::hingeless;
  const double omega = 137.0 / 0.832;
  const double I = 5.73 * (0.0582 / 0.832) / 5.80 * c.environment.density * std::pow(0.832, 5);
  const double spring_per_rev2 = 0.2;
  c.rotor.hub.flap_spring = spring_per_rev2 * I * omega * omega;
  const RotorModel m = io::build_rotor_model(c);
  EXPECT_NEAR(m.flap.spring, spring_per_rev2, kExact);
  EXPECT_NEAR(m.flap.nu2, 1.0 + spring_per_rev2, kExact);
}

TEST(RotorModel, GaussPointsOnLiftingSpanAndTip) {
  io::Case c = testing::model_rotor();
  c.rotor.blade.root_cutout_over_R = 0.2;
  c.rotor.blade.tip_loss = 0.97;
  c.solution.radial_points = 16;
  c.solution.tip_points = 2;
  const RotorModel m = io::build_rotor_model(c);
  ASSERT_EQ(m.points.size(), 18u);
  double lifting_span = 0.0, tip_span = 0.0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const RadialPoint& p = m.points[i];
    const bool lifting = i < 16;
    EXPECT_EQ(p.lifting, lifting) << "point " << i;
    if (lifting) {
      EXPECT_GT(p.r, 0.2);
      EXPECT_LT(p.r, 0.97);
      lifting_span += p.weight;
    } else {
      EXPECT_GT(p.r, 0.97);
      EXPECT_LT(p.r, 1.0);
      tip_span += p.weight;
    }
    if (i > 0) {
      EXPECT_GT(p.r, m.points[i - 1].r);
    }
    EXPECT_GT(p.weight, 0.0);
    // Point properties: constant chord, linear twist -8 deg root to tip.
    EXPECT_NEAR(p.chord, 0.0582 / 0.832, kExact);
    EXPECT_NEAR(p.twist, -8.0 * std::numbers::pi / 180.0 * p.r, kExact);
    EXPECT_NE(p.airfoil.inner, nullptr);
  }
  // Gauss weights sum to the interval lengths to rounding (1e-14: 16 terms of ~0.05).
  EXPECT_NEAR(lifting_span, 0.97 - 0.2, 1e-14);
  EXPECT_NEAR(tip_span, 1.0 - 0.97, 1e-14);
}

TEST(RotorModel, LagWithoutRestoringMomentIsRejected) {
  io::Case c = testing::model_rotor();
  c.rotor.hub.lag = true;
  c.rotor.hub.lag_hinge_over_R = 0.0;
  c.rotor.hub.lag_spring = 0.0;
  try {
    io::build_rotor_model(c);
    FAIL() << "expected InputError for a lag DOF with no offset and no spring";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("rotor.hub"), std::string::npos) << err.what();
    EXPECT_NE(err.key().find("rotor.hub"), std::string::npos) << err.key();
  }
  // A lag spring alone makes it valid.
  c.rotor.hub.lag_spring = 100.0;
  const RotorModel m = io::build_rotor_model(c);
  EXPECT_GT(m.lag.nu2, 0.0);
}

}  // namespace
}  // namespace rotorcraft::rotor
