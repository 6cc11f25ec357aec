#pragma once
// One rotor's analysis as immutable data, built from the case at the translation boundary
// (core/io/case_models.hpp): the rotor model, the elastic blade's modes, the discretisation,
// the operating condition in the analysis' units, the initial controls and the inflow model.
// The solvers never see the case. Copies share the models, so the stages of a trim, the
// points of a sweep and the columns of a Jacobian are cheap to set up from one problem.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/inflow/inflow_model.hpp"
#include "core/rotor/blade_component.hpp"
#include "core/rotor/elastic_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/harmonic_balance.hpp"

namespace rotorcraft::solvers {

// The hub's condition when an aircraft model sets it (seed Part II section 1.1): the air's
// velocity relative to the hub in the rotor's analysis shaft axes / (Omega R) (mu_x aft, mu_y
// toward -y, mu_z down through the disk, as rotor::FlightCondition) and the shaft's steady
// angular rates / Omega.
struct HubCondition {
  double mu_x = 0, mu_y = 0, mu_z = 0;
  double rate_x = 0, rate_y = 0;
  double rate_z = 0;  // about the shaft: the rotor turns at Omega (1 + rate_z) in space
};

struct OperatingPoint {
  rotor::ControlAngles controls;
  double shaft_angle = 0;  // rad, positive aft (with `hub`: the gravity direction only)
  // Set: the aircraft's hub condition; unset: the problem's wind-tunnel condition (mu, climb
  // and the shaft angle).
  std::optional<HubCondition> hub;
  // The airframe's vibratory hub motion at this point (null: none; seed Part II section 2.1).
  std::shared_ptr<const rotor::HubVibration> vibration;
  // Inflow induced by other rotors' vortex wakes (null: none): lambda, positive down through
  // the disk, at the model's radial points (rows) and the J solution azimuths (columns), added
  // to this rotor's own induced inflow (rotor-rotor interference, seed Part II section 1.2).
  std::shared_ptr<const Eigen::MatrixXd> external_inflow;
};

// Where a rotor sits on the aircraft (seed Part II section 1): the hub position in body axes F
// (x forward, y right, z down; / the aircraft's reference length, here the rotor radius), the
// shaft orientation (rotations from the body axes, rad) and the rotor speed as a ratio of the
// reference rotor speed. The wind-tunnel case is one rotor at the origin with its own shaft.
struct RotorInstallation {
  double x = 0, y = 0, z = 0;              // p_FH_F / R
  double shaft_tilt = 0, shaft_cant = 0;   // rad: aft tilt, lateral cant of the shaft
  double speed_ratio = 1.0;                // Omega / Omega_reference
};

struct RotorProblem {
  std::string name;
  std::shared_ptr<const rotor::RotorModel> rotor;
  // Elastic blade: its modes (null for the rigid blade), and the modes at another collective
  // (rad), computed once per collective, for rotor.blade.modes.follow_trim.
  std::shared_ptr<const rotor::ModalBlade> elastic;
  std::function<std::shared_ptr<const rotor::ModalBlade>(double collective)> modes_at;
  double modes_collective = 0;    // rad, the collective of `elastic`
  bool follow_trim = false;
  double follow_trim_tolerance = 0;  // rad: the collective change that ends the passes
  HarmonicBalanceOptions harmonic_balance;
  // Operating condition: the air's velocity relative to the hub, / (Omega R), horizontal (mu)
  // and climb; steady shaft angular rates / Omega in the rotor's shaft axes (x aft, y toward
  // psi = 90 deg).
  double mu = 0, climb = 0;
  double hub_rate_x = 0, hub_rate_y = 0;
  OperatingPoint initial;
  std::shared_ptr<const inflow::InflowModel> inflow;
  RotorInstallation installation;
};

}  // namespace rotorcraft::solvers
