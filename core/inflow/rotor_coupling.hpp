#pragma once
// What an inflow model needs from the rotor it serves (implemented by solvers::RotorSolver):
// the periodic blade motion for a given inflow field, the mean loads and section loads of that
// motion, and the rotor's model and flight condition. The inflow models (inflow_model.hpp) are
// written against this alone, so that they hold no rotor state of their own and one model can
// serve many solvers at once.
#include <vector>

#include "core/aero/section_aero.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/status.hpp"
#include "core/rotor/blade_component.hpp"
#include "core/rotor/mean_loads.hpp"
#include "core/rotor/rotor_model.hpp"

namespace rotorcraft::inflow {

// Outcome of one periodic motion solution (the harmonic balance of seed Part II section 2.1).
struct MotionOutcome {
  SolverStatus status = SolverStatus::converged;
  int revolutions = 0;
  double residual = 0;                // last rms motion change (rad)
  std::vector<double> history;        // per revolution
};

class RotorCoupling {
 public:
  virtual ~RotorCoupling() = default;
  virtual const rotor::RotorModel& model() const = 0;
  // Flight condition and controls of the present solve.
  virtual const rotor::FlightCondition& flight() const = 0;
  virtual const rotor::ControlAngles& controls() const = 0;
  // The J solution azimuths psi_j = 2 pi j / J.
  virtual int azimuth_steps() const = 0;
  virtual double azimuth(int j) const = 0;
  // Solves the periodic motion with this inflow field (warm-started from the last motion) and
  // updates the mean loads.
  virtual MotionOutcome solve_motion(const rotor::InflowField& inflow, const Monitor& monitor) = 0;
  virtual const rotor::MeanLoads& loads() const = 0;
  // The inflow field of the last motion solution.
  virtual const rotor::InflowField& inflow() const = 0;
  // Section loads (and velocities, when wanted) of the present motion at azimuth psi_j.
  virtual void sections(int j, std::vector<aero::SectionLoads>& loads,
                        std::vector<rotor::SectionVelocity>* velocities) const = 0;
  // Flap angle of the present motion at the J azimuths, from the shaft plane (rad).
  virtual std::vector<double> flap_angles() const = 0;
};

}  // namespace rotorcraft::inflow
