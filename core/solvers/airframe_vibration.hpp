#pragma once
// The airframe's N/rev vibration in the aircraft's periodic solution (seed Part II section 2.1
// and Fig. 1): each rotor's hub loads at the harmonics the hub transmits excite the airframe's
// elastic modes; the modes' motion at the hubs (and the mast-bending pitch) is fed back into the
// rotors that ask for it, each from its own loads or from every rotor turning at its speed.
// Used by the free-flight trim (free_flight.cpp); docs/theory/airframe-vibration.md.
#include <memory>
#include <utility>
#include <vector>

#include "core/solvers/free_flight.hpp"
#include "core/solvers/rotor_solution.hpp"

namespace rotorcraft::solvers {

// Rotor i's vibratory hub loads (body axes at the hub, SI) from its solution's hub reactions,
// and the modes' response to them with the accelerations at the modes' points.
VibrationResponse vibration_response(const AircraftProblem& p, std::size_t i,
                                     const HubLoads& hub);

// The hub motion rotor i sees from the responses (its feedback: none gives null), in its
// analysis frame (rotor::HubVibration); `motion` receives the body-axes hub motion and mast
// pitch for the report.
std::shared_ptr<const rotor::HubVibration> hub_vibration(
    const AircraftProblem& p, std::size_t i, const std::vector<VibrationResponse>& responses,
    VibrationResponse& report);

// The modal amplitudes of every rotor's response as one real vector (real and imaginary parts),
// and back into copies of the responses.
Eigen::VectorXd modal_vector(const std::vector<VibrationResponse>& r);
std::vector<VibrationResponse> with_modal(std::vector<VibrationResponse> r,
                                          const Eigen::VectorXd& x);

// The coupled rotor-airframe fixed point x = G(x) (x: the modal amplitudes the hub motion is
// built from, G: the amplitudes the rotors' loads then excite) by Broyden's method (the "good"
// update of the inverse Jacobian, Broyden 1965). The plain iteration x <- G(x) diverges when
// the rotor's inertial reaction to the hub's acceleration exceeds the mode's own stiffness
// margin (a mode near a rotor harmonic with a light generalised mass: the rotor's blades shift
// the coupled frequency); the map is nearly linear, so Broyden converges in a few passes for
// any loop gain. It starts from a finite-difference inverse Jacobian (set_inverse; without one
// from H = -I, the plain iteration), kept between the trim's evaluations (their maps differ
// little) and updated by the secant steps.
class VibrationFixedPoint {
 public:
  // The next iterate from x and f = G(x) - x.
  Eigen::VectorXd step(const Eigen::VectorXd& x, const Eigen::VectorXd& f);
  // A new evaluation: the secant pair of the last one does not apply to its first step.
  void new_evaluation() { have_last_ = false; }
  // The inverse Jacobian to start from (a finite-difference one), in place of -I.
  bool has_inverse() const { return H_.size() > 0; }
  void set_inverse(Eigen::MatrixXd H) {
    H_ = std::move(H);
    have_last_ = false;
  }

 private:
  Eigen::MatrixXd H_;  // inverse Jacobian estimate of f
  Eigen::VectorXd x_last_, f_last_;
  bool have_last_ = false;
};

}  // namespace rotorcraft::solvers
