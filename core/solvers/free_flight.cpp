#include "core/solvers/free_flight.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "core/solvers/airframe_vibration.hpp"
#include "core/solvers/rotor_solver.hpp"

namespace rotorcraft::solvers {
using aircraft::LocalFlow;
using aircraft::local_flow;
using aircraft::tail_loads;
using aircraft::wing_body_loads;
namespace {
constexpr double pi = std::numbers::pi;
constexpr int pilot_controls = 4;  // collective, lateral, longitudinal stick, pedal (no throttle:
                                   // the rotor speed is fixed in the trim)
}  // namespace

Eigen::Matrix3d shaft_from_body(double tilt, double cant) {
  const double ct = std::cos(tilt), st = std::sin(tilt), cc = std::cos(cant), sc = std::sin(cant);
  Eigen::Matrix3d R;
  R.row(0) << -ct, -sc * st, cc * st;   // x_S: aft at zero tilt
  R.row(1) << 0.0, cc, sc;              // y_S: right at zero cant
  R.row(2) << -st, sc * ct, -cc * ct;   // z_S: up the shaft
  return R;
}

Eigen::Matrix3d body_from_earth(double pitch, double roll) {
  const double ct = std::cos(pitch), st = std::sin(pitch), cp = std::cos(roll),
               sp = std::sin(roll);
  Eigen::Matrix3d C;
  C << ct, 0.0, -st,
       sp * st, cp, sp * ct,
       cp * st, -sp, cp * ct;
  return C;
}

double wake_interference_factor(const Eigen::Vector3d& point, const Eigen::Vector3d& hub,
                                const Eigen::Vector3d& wake_direction, double radius) {
  const double n = wake_direction.norm();
  if (!(n > 0)) return 1.0;
  const Eigen::Vector3d d = wake_direction / n, p = point - hub;
  const double along = p.dot(d);
  if (along < 0) return 0.0;  // upstream of the disk: the wake does not reach it
  const double l = ((p - along * d).norm() - radius) / radius;
  return 1.0 / std::max(1.0, 1.0 + l);
}

namespace {

// A rotor's vortex-wake velocity at an airframe component: its time average (the air's, body
// axes, m/s) and the mean square of its fluctuation about that average (m^2/s^2).
struct WakeVelocity {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double mean_square = 0.0;
};

// The aircraft's state that the trim iterates on, evaluated into loads.
class AircraftModel {
 public:
  AircraftModel(const AircraftProblem& p, std::vector<std::shared_ptr<const inflow::InflowModel>>
                                              stage_models)
      : p_(p) {
    for (std::size_t i = 0; i < p.rotors.size(); ++i) {
      for (double k : p.rotors[i].interference) has_interference_ = has_interference_ || k != 0.0;
      has_feedback_ = has_feedback_ || (!p.modes.empty() && p.rotors[i].vibration_feedback !=
                                                                rotor::VibrationFeedback::none);
      RotorProblem rp = p.rotors[i].problem;
      if (!stage_models.empty() && stage_models[i]) rp.inflow = stage_models[i];
      solvers_.push_back(std::make_unique<RotorSolver>(std::move(rp)));
    }
    for (std::size_t i = 0; i < p.rotors.size(); ++i) {
      const auto& K = p.rotors[i].interference;
      for (std::size_t j = 0; j < K.size(); ++j)
        has_wake_interference_ = has_wake_interference_ || (K[j] != 0.0 && has_vortex_wake(j));
    }
  }

  // Whether rotor j's present inflow model is a vortex wake (its interference is then computed
  // from the wake at the other rotors' blades).
  bool has_vortex_wake(std::size_t j) const {
    const std::string_view model = solvers_[j]->problem().inflow->name();
    return model == "prescribed_wake" || model == "free_wake";
  }

  // The inflow K_ij times rotor j's vortex wake induces at rotor i's blade points (its radial
  // points at its J azimuths, in its disk plane), for every rotor i with such a source (null
  // for the others): lambda down rotor i's shaft / (Omega R)_i. Rotor j's wake velocity is its
  // time average over J / N azimuths (the wake of identical blades is N/rev periodic), as at the
  // airframe components: the rotors' relative phase is not resolved.
  std::vector<std::shared_ptr<const Eigen::MatrixXd>> wake_inflow_at_blades() const {
    const std::size_t R = p_.rotors.size();
    std::vector<std::shared_ptr<const Eigen::MatrixXd>> out(R);
    std::vector<std::optional<RotorSolution>> solutions(R);
    for (std::size_t i = 0; i < R; ++i) {
      const AircraftRotor& ai = p_.rotors[i];
      const auto& K = ai.interference;
      const auto& points = ai.problem.rotor->points;
      const auto P = static_cast<Eigen::Index>(points.size());
      const int J = solvers_[i]->azimuth_steps();
      const Eigen::Matrix3d body_from_i =
          ai.shaft_from_body.transpose() * Eigen::Vector3d(1.0, ai.mirror, 1.0).asDiagonal();
      const Eigen::Vector3d up_i = ai.shaft_from_body.row(2).transpose();
      auto table = std::make_shared<Eigen::MatrixXd>(Eigen::MatrixXd::Zero(P, J));
      bool any = false;
      for (std::size_t j = 0; j < R && j < K.size(); ++j) {
        if (K[j] == 0.0 || j == i || !has_vortex_wake(j)) continue;
        if (!solutions[j]) solutions[j] = solvers_[j]->wake_only();
        const RotorSolution& sol = *solutions[j];
        if (!sol.wake.present || !sol.wake.lattice) continue;
        const AircraftRotor& aj = p_.rotors[j];
        const Eigen::Matrix3d to_wake =
            Eigen::Vector3d(1.0, aj.mirror, 1.0).asDiagonal() * aj.shaft_from_body;
        Eigen::MatrixXd field(P * J, 3);
        for (int l = 0; l < J; ++l) {
          const double psi = solvers_[i]->azimuth(l);
          for (Eigen::Index k = 0; k < P; ++k) {
            const double r = points[static_cast<std::size_t>(k)].r * ai.radius;
            const Eigen::Vector3d body =
                ai.hub + body_from_i * Eigen::Vector3d(r * std::cos(psi), r * std::sin(psi), 0.0);
            field.row(l * P + k) = (to_wake * (body - aj.hub) / aj.radius).transpose();
          }
        }
        const int Jj = sol.wake.lattice->azimuth_steps, Nj = std::max(sol.blades, 1);
        const int steps = Jj % Nj == 0 ? Jj / Nj : Jj;
        Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(P * J, 3);
        for (int l = 0; l < steps; ++l) mean += wake_induced_velocity(sol, field, l);
        mean /= steps;
        // The air's velocity in body axes, then its component down rotor i's shaft.
        const Eigen::Vector3d down_in_j = to_wake * (-up_i);
        const double scale = K[j] * aj.omega * aj.radius / (ai.omega * ai.radius);
        for (int l = 0; l < J; ++l)
          for (Eigen::Index k = 0; k < P; ++k)
            (*table)(k, l) += scale * mean.row(l * P + k).dot(down_in_j);
        any = true;
      }
      if (any) out[i] = table;
    }
    return out;
  }

  std::size_t rotor_count() const { return solvers_.size(); }
  RotorSolver& solver(std::size_t i) { return *solvers_[i]; }

  struct Evaluation {
    SolveInfo info;
    AircraftSolution parts;  // loads, flows, controls (no rotor solutions)
  };

  // x: pilot controls (4), pitch, roll, [flight-path angle].
  Evaluation evaluate(const Eigen::VectorXd& x, const Monitor& monitor) {
    Evaluation e;
    AircraftSolution& s = e.parts;
    const std::size_t R = p_.rotors.size();
    s.pilot_controls = x.head(pilot_controls);
    s.pitch = x[pilot_controls];
    s.roll = x[pilot_controls + 1];
    s.flight = p_.flight;
    if (x.size() > pilot_controls + 2) s.flight.flight_path_angle = x[pilot_controls + 2];
    Eigen::VectorXd vp = Eigen::VectorXd::Zero(5);
    vp.head(pilot_controls) = s.pilot_controls;
    s.controls = p_.mixing * vp + p_.controls_centred;
    const MotionPerturbation& d = perturbation_;
    if (d.controls.size() == s.controls.size()) s.controls += d.controls;
    const Eigen::Matrix3d C = body_from_earth(s.pitch, s.roll);
    const FlightState& f = s.flight;
    const double cg = std::cos(f.flight_path_angle), sg = std::sin(f.flight_path_angle);
    const Eigen::Vector3d v_earth(cg * std::cos(f.sideslip), cg * std::sin(f.sideslip), -sg);
    s.velocity = C * (f.speed * v_earth) + d.velocity;
    const Eigen::Vector3d k_earth = C.col(2);  // the earth's down axis in body axes
    s.angular_velocity = f.turn_rate * k_earth + d.angular_velocity;
    // The aircraft's velocity over the ground (the inertial terms) and relative to the air (the
    // aerodynamics): they differ by a gust, the air's own velocity.
    const Eigen::Vector3d V = s.velocity - d.gust;
    const Eigen::Vector3d& w = s.angular_velocity;

    // Rotors: the air's velocity at each hub in its analysis frame, solved at its controls.
    s.rotor_loads.resize(R);
    e.info.status = SolverStatus::converged;
    // Rotor-rotor interference (seed section 1.2): rotor j's mean induced velocity, K_ij C_ij
    // v_j down its shaft, in the flow at hub i. The rotors' induced velocities depend on each
    // other: a fixed point, iterated here over the rotor solutions (Gauss-Seidel, each rotor
    // warm-started) until they change by less than 1e-9 Omega R, so that the trim sees a
    // function of its variables alone.
    std::vector<double> v_induced = last_induced_;
    v_induced.resize(R, 0.0);
    auto interference_at = [&](std::size_t i) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      const auto& K = p_.rotors[i].interference;
      for (std::size_t j = 0; j < R && j < K.size(); ++j) {
        if (K[j] == 0.0 || j == i || has_vortex_wake(j)) continue;  // a wake: at the blades
        const AircraftRotor& aj = p_.rotors[j];
        const Eigen::Vector3d up_j = aj.shaft_from_body.row(2).transpose();
        const Eigen::Vector3d wake = -(V + w.cross(aj.hub)) - v_induced[j] * up_j;
        const double c = wake_interference_factor(p_.rotors[i].hub, aj.hub, wake, aj.radius);
        u -= K[j] * c * v_induced[j] * up_j;
      }
      return u;
    };
    // The airframe's vibration (seed section 2.1, Fig. 1): each pass solves the rotors with the
    // hub motion from the last pass's loads, until the modal amplitudes settle (a fixed point
    // like the interference's, warm-started from the last evaluation's hub motion).
    const bool feedback = has_feedback_;
    hub_motion_.resize(R);
    fixed_point_.new_evaluation();
    std::vector<VibrationResponse> responses;
    const int passes = std::max(has_interference_ ? max_interference_passes : 1,
                                feedback ? p_.vibration_passes : 1);
    double vibration_change = 0.0;
    std::vector<OperatingPoint> ops(R);
    for (int pass = 1; pass <= passes; ++pass) {
      double change = 0.0;
      s.vibration_passes = pass;
      e.info.status = SolverStatus::converged;  // this pass's rotor solutions
      e.info.message.clear();
      for (std::size_t i = 0; i < R; ++i) {
        const AircraftRotor& ar = p_.rotors[i];
        const Eigen::Matrix3d& S = ar.shaft_from_body;
        const double OR = ar.omega * ar.radius, m = ar.mirror;
        const Eigen::Vector3d interference = interference_at(i);
        // The air relative to the hub, with the other rotors' induced velocity.
        const Eigen::Vector3d air = S * (-(V + w.cross(ar.hub)) + interference);
        const Eigen::Vector3d rate = S * w;
        const Eigen::Vector3d g_shaft = S * k_earth;
        OperatingPoint op;
        op.controls.theta0 = s.controls[3 * i];
        op.controls.theta1c = s.controls[3 * i + 1];
        op.controls.theta1s = s.controls[3 * i + 2];
        op.shaft_angle = std::atan2(-g_shaft.x(), -g_shaft.z());
        op.hub = HubCondition{air.x() / OR, -m * air.y() / OR, -air.z() / OR,
                              m * rate.x() / ar.omega, rate.y() / ar.omega,
                              m * rate.z() / ar.omega};
        op.vibration = hub_motion_[i];
        if (i < external_.size()) op.external_inflow = external_[i];
        ops[i] = op;
        const SolveInfo si = solvers_[i]->solve(op, monitor);
        if (si.status != SolverStatus::converged && e.info.status == SolverStatus::converged) {
          e.info = si;
          e.info.message = ar.name + " rotor: " + si.message;
        }
        e.info.free_wake_iterations += si.free_wake_iterations;
        const auto& L = solvers_[i]->mean_loads();
        const double Fs = p_.density * pi * ar.radius * ar.radius * OR * OR;
        const Eigen::Vector3d F_shaft(Fs * L.CH, m * Fs * L.CY, Fs * L.CT);
        const Eigen::Vector3d M_shaft(m * Fs * ar.radius * L.CMx, Fs * ar.radius * L.CMy,
                                      -m * Fs * ar.radius * L.CQ);
        RotorLoads& rl = s.rotor_loads[i];
        rl.name = ar.name;
        rl.loads.force = S.transpose() * F_shaft;
        rl.loads.moment = S.transpose() * M_shaft + ar.hub.cross(rl.loads.force);
        rl.power = Fs * OR * L.CQ;
        rl.induced_velocity = solvers_[i]->inflow().lambda_i * OR;
        rl.up = S.row(2).transpose();
        rl.shaft_from_body = S;
        rl.mirror = m;
        rl.force_scale = Fs;
        rl.radius = ar.radius;
        rl.omega = ar.omega;
        rl.azimuth_offset = ar.azimuth_offset;
        rl.interference_velocity = interference;
        rl.interference_power = Fs * L.CT * (-interference.dot(rl.up));
        change = std::max(change, std::abs(rl.induced_velocity - v_induced[i]) / OR);
        v_induced[i] = rl.induced_velocity;
      }
      // The other rotors' vortex wakes at each rotor's blades, from this pass's wakes (held
      // with the geometry during the trim's Jacobian increments).
      // Settled when they change by less than 1e-6 of their size: the wakes themselves are
      // converged to the circulation tolerance only, not to the momentum fixed point's 1e-9.
      double wake_change = 0.0;
      if (has_wake_interference_ && !(holding_wake_ && external_.size() == R)) {
        std::vector<std::shared_ptr<const Eigen::MatrixXd>> next = wake_inflow_at_blades();
        for (std::size_t i = 0; i < R; ++i) {
          if (!next[i]) continue;
          const double size = std::max(next[i]->cwiseAbs().maxCoeff(), 1e-12);
          const double d = i < external_.size() && external_[i]
                               ? (*next[i] - *external_[i]).cwiseAbs().maxCoeff()
                               : size;
          wake_change = std::max(wake_change, d / size);
        }
        external_ = std::move(next);
      }
      bool settled = !has_interference_ || (change < 1e-9 && wake_change < 1e-6);
      if (!p_.modes.empty()) {
        responses.clear();
        for (std::size_t i = 0; i < R; ++i) {
          responses.push_back(vibration_response(p_, i, solvers_[i]->hub_loads()));
          if (i < motion_seen_.size()) {  // the hub motion this pass's solution was given
            responses[i].hub_motion = motion_seen_[i].hub_motion;
            responses[i].mast_pitch = motion_seen_[i].mast_pitch;
          }
        }
        if (feedback) {
          // Settled when the loads' modal response is the one the hub motion came from: the
          // fixed point x = G(x), solved by Broyden's method (airframe_vibration.hpp).
          const Eigen::VectorXd G = modal_vector(responses);
          if (motion_from_.size() != G.size()) motion_from_ = Eigen::VectorXd::Zero(G.size());
          const Eigen::VectorXd f = G - motion_from_;
          const double scale = G.cwiseAbs().maxCoeff();
          vibration_change = scale > 0 ? f.cwiseAbs().maxCoeff() / scale : 0.0;
          if (vibration_change >= p_.vibration_tolerance) {
            settled = false;
            if (!fixed_point_.has_inverse()) fixed_point_.set_inverse(vibration_jacobian(G, ops, responses));
            motion_from_ = fixed_point_.step(motion_from_, f);
            const auto source = with_modal(responses, motion_from_);
            motion_seen_ = responses;
            for (std::size_t i = 0; i < R; ++i)
              hub_motion_[i] = hub_vibration(p_, i, source, motion_seen_[i]);
          }
        }
      }
      if (settled) break;
      if (pass == passes && e.info.status == SolverStatus::converged) {
        e.info.status = SolverStatus::max_iterations;
        e.info.message =
            has_interference_ && (change >= 1e-9 || wake_change >= 1e-6)
                ? "rotor-rotor interference: the rotors' induced velocities did not settle in " +
                      std::to_string(passes) + " passes (last change " + std::to_string(change) +
                      " Omega R, of the vortex-wake inflow at the blades " +
                      std::to_string(wake_change) + " of its size)"
                : "airframe vibration: the rotor-airframe coupling did not settle in " +
                      std::to_string(passes) + " passes (modal amplitudes changed by " +
                      std::to_string(vibration_change) + " of their size in the last; the "
                      "modes may be too close to a rotor harmonic, or too lightly damped)";
      }
    }
    last_induced_ = v_induced;
    s.vibration = std::move(responses);
    // The reported interference with vortex-wake sources: the mean of their inflow over the
    // disk (along the shaft) and its power from the section thrust (as the rotor's solution
    // counts it in its induced power).
    for (std::size_t i = 0; i < R && i < external_.size(); ++i) {
      if (!external_[i] || !ops[i].external_inflow) continue;
      RotorLoads& rl = s.rotor_loads[i];
      const AircraftRotor& ar = p_.rotors[i];
      const double OR = ar.omega * ar.radius;
      rl.interference_velocity -= external_[i]->mean() * OR * rl.up;
      rl.wake_interference_power = rl.force_scale * OR * solvers_[i]->external_inflow_power();
      rl.interference_power += rl.wake_interference_power;
    }

    // Airframe: the velocity of each component relative to the air, the rotors' induced
    // velocity subtracted from the air's: K C lambda_i Omega R down each shaft (momentum
    // inflow, seed section 1.2), or with a vortex wake K times the wake's time-averaged velocity
    // computed at the component (wake_velocity_at).
    const std::array<Eigen::Vector3d, 3> positions{p_.wing_body.position,
                                                   p_.horizontal_tail.position,
                                                   p_.vertical_tail.position};
    const std::array<const std::vector<double>*, 3> factors{&p_.wing_body.interference,
                                                            &p_.horizontal_tail.interference,
                                                            &p_.vertical_tail.interference};
    // Held with the wake geometry during the trim's Jacobian increments (the wake's velocity
    // at the components moves with its geometry and circulation, as the geometry is held).
    if (!holding_wake_ || held_wake_velocity_.size() != R)
      held_wake_velocity_ = wake_velocity_at(positions, factors);
    const auto& wake_velocity = held_wake_velocity_;
    auto flow_at = [&](int component) {
      const Eigen::Vector3d& r = positions[component];
      const std::vector<double>& K = *factors[component];
      Eigen::Vector3d u = V + w.cross(r);
      double mean_square = 0.0;  // the rotors' wake fluctuations, taken as uncorrelated
      for (std::size_t i = 0; i < R && i < K.size(); ++i) {
        if (K[i] == 0.0) continue;
        if (wake_velocity[i]) {
          u -= K[i] * (*wake_velocity[i])[component].mean;
          mean_square += K[i] * K[i] * (*wake_velocity[i])[component].mean_square;
          continue;
        }
        const AircraftRotor& ar = p_.rotors[i];
        const RotorLoads& rl = s.rotor_loads[i];
        const Eigen::Vector3d wake = -(V + w.cross(ar.hub)) - rl.induced_velocity * rl.up;
        const double c = wake_interference_factor(r, ar.hub, wake, ar.radius);
        u += K[i] * c * rl.induced_velocity * rl.up;
      }
      return local_flow(u, p_.density, mean_square);
    };
    AirframeControls ac{s.controls[3 * R], s.controls[3 * R + 1], s.controls[3 * R + 2],
                        s.controls[3 * R + 3]};
    const LocalFlow wb_flow = flow_at(0);
    if (p_.has_wing_body) s.components.push_back(wing_body_loads(p_.wing_body, wb_flow, ac));
    if (p_.has_horizontal_tail)
      s.components.push_back(tail_loads(p_.horizontal_tail, flow_at(1), wb_flow, ac));
    if (p_.has_vertical_tail)
      s.components.push_back(tail_loads(p_.vertical_tail, flow_at(2), wb_flow, ac));

    // Equilibrium (seed section 2.3): sum F + m g k_E - m omega x V = 0,
    // sum M - omega x (I omega) = 0.
    Loads total;
    for (const auto& rl : s.rotor_loads) total += rl.loads;
    for (const auto& c : s.components) total += c.loads;
    s.weight = p_.weight();
    s.gravity_force = s.weight * k_earth;
    s.inertial_force = -p_.mass * w.cross(s.velocity);
    s.inertial_moment = -w.cross(p_.inertia * w);
    s.residual_force = total.force + s.gravity_force + s.inertial_force;
    s.residual_moment = total.moment + s.inertial_moment;
    s.load_factor = total.force.norm() / s.weight;
    for (const auto& rl : s.rotor_loads) s.power += rl.power;
    s.engine_power = s.power / p_.transmission_efficiency;
    return e;
  }

  // The inverse of d(G - x)/dx at the present hub motion x = motion_from_ (G: the modal
  // amplitudes the rotors' loads excite, G0 at x), by finite differences: each amplitude some
  // rotor's hub motion is built from is perturbed, those rotors re-solved (at the pass's
  // operating points, warm-started) and their responses differenced. The map is linear to the
  // order of the hub motion, so the step (1e-3 of the largest amplitude) is not critical. The
  // rotors are left at a perturbed motion: the next pass re-solves them.
  Eigen::MatrixXd vibration_jacobian(const Eigen::VectorXd& G0, std::vector<OperatingPoint>& ops,
                                     const std::vector<VibrationResponse>& layout) {
    const std::size_t R = p_.rotors.size();
    const Eigen::Index n = G0.size();
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);  // dG/dx
    // Which rotors each rotor's amplitudes reach, and where its entries start in x.
    std::vector<std::vector<std::size_t>> reaches(R);
    std::vector<Eigen::Index> start(R + 1, 0);
    for (std::size_t j = 0; j < R; ++j) {
      start[j + 1] = start[j] + 2 * layout[j].modal.size();
      for (std::size_t i = 0; i < R; ++i) {
        const auto f = p_.rotors[i].vibration_feedback;
        const bool same = std::abs(p_.rotors[i].omega - p_.rotors[j].omega) <=
                          1e-9 * p_.rotors[i].omega;
        if (f == rotor::VibrationFeedback::own ? i == j
                                               : f == rotor::VibrationFeedback::all && same)
          reaches[j].push_back(i);
      }
    }
    const double scale = std::max(G0.cwiseAbs().maxCoeff(), 1e-12);
    const double h = 1e-3 * scale;
    for (std::size_t j = 0; j < R; ++j) {
      if (reaches[j].empty()) continue;
      for (Eigen::Index k = start[j]; k < start[j + 1]; ++k) {
        Eigen::VectorXd x = motion_from_;
        x[k] += h;
        const auto source = with_modal(layout, x);
        for (std::size_t i : reaches[j]) {
          VibrationResponse report = layout[i];
          ops[i].vibration = hub_vibration(p_, i, source, report);
          solvers_[i]->solve(ops[i]);
          const Eigen::VectorXd Gi =
              modal_vector({vibration_response(p_, i, solvers_[i]->hub_loads())});
          D.block(start[i], k, start[i + 1] - start[i], 1) =
              (Gi - G0.segment(start[i], start[i + 1] - start[i])) / h;
        }
      }
    }
    const Eigen::MatrixXd Jf = D - Eigen::MatrixXd::Identity(n, n);
    return Jf.fullPivLu().inverse();
  }

  // The time-averaged velocity (of the air, body axes, m/s) each rotor's vortex wake induces
  // at the three component positions, for the rotors with a vortex wake that some component's
  // K refers to (else empty): the wake solution's field velocity (wake_induced_velocity, the
  // mean over its J azimuths), in the rotor's hub frame (shaft axes, y mirrored for a
  // clockwise rotor, / R), turned back to body axes.
  std::vector<std::optional<std::array<WakeVelocity, 3>>> wake_velocity_at(
      const std::array<Eigen::Vector3d, 3>& positions,
      const std::array<const std::vector<double>*, 3>& factors) const {
    const std::size_t R = p_.rotors.size();
    std::vector<std::optional<std::array<WakeVelocity, 3>>> out(R);
    for (std::size_t i = 0; i < R; ++i) {
      bool used = false;
      for (const auto* K : factors) used = used || (i < K->size() && (*K)[i] != 0.0);
      const std::string_view model = solvers_[i]->problem().inflow->name();
      if (!used || (model != "prescribed_wake" && model != "free_wake")) continue;
      const RotorSolution sol = solvers_[i]->wake_only();
      if (!sol.wake.present || !sol.wake.lattice) continue;
      const AircraftRotor& ar = p_.rotors[i];
      const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, ar.mirror, 1.0).asDiagonal();
      const Eigen::Matrix3d to_wake = mirror * ar.shaft_from_body;
      Eigen::MatrixXd points(3, 3);
      for (int c = 0; c < 3; ++c)
        points.row(c) = (to_wake * (positions[c] - ar.hub) / ar.radius).transpose();
      // The wake of N identical blades is N/rev periodic (the lattice at psi_l + 2 pi / N is
      // the one at psi_l with the blades relabelled; J is a multiple of N for a vortex wake),
      // so the mean over the first J / N azimuths is the mean over the revolution.
      const int J = sol.wake.lattice->azimuth_steps, N = std::max(sol.blades, 1);
      const int steps = J % N == 0 ? J / N : J;
      // The mean and, for the dynamic pressure, the mean square of the fluctuation about it.
      Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(3, 3), square = Eigen::MatrixXd::Zero(3, 3);
      for (int j = 0; j < steps; ++j) {
        const Eigen::MatrixXd u = wake_induced_velocity(sol, points, j);
        mean += u;
        square += u.cwiseProduct(u);
      }
      mean /= steps;
      square /= steps;
      std::array<WakeVelocity, 3> v;
      const double OR = ar.omega * ar.radius;
      for (int c = 0; c < 3; ++c) {
        v[c].mean = to_wake.transpose() * mean.row(c).transpose() * OR;
        v[c].mean_square =
            std::max(0.0, (square.row(c) - mean.row(c).cwiseProduct(mean.row(c))).sum()) * OR * OR;
      }
      out[i] = v;
    }
    return out;
  }

  // The trim's measures: F / W and M / (0.05 W R), and P / P_available when power-limited.
  Eigen::VectorXd measures(const AircraftSolution& s) const {
    const double W = p_.weight(), Mref = 0.05 * W * p_.reference_length();
    Eigen::VectorXd m(p_.power_available > 0 ? 7 : 6);
    m.head(3) = s.residual_force / W;
    m.segment(3, 3) = s.residual_moment / Mref;
    if (p_.power_available > 0) m[6] = s.engine_power / p_.power_available;
    return m;
  }

  std::vector<RotorSolver::State> states() const {
    std::vector<RotorSolver::State> out;
    for (const auto& s : solvers_) out.push_back(s->state());
    return out;
  }
  void set_states(const std::vector<RotorSolver::State>& st) {
    for (std::size_t i = 0; i < solvers_.size(); ++i) solvers_[i]->set_state(st[i]);
  }
  // The perturbation applied by every later evaluation (flight-dynamics derivatives).
  void set_perturbation(const MotionPerturbation& d) { perturbation_ = d; }
  void hold_wake_geometry(bool hold) {
    for (auto& s : solvers_) s->hold_wake_geometry(hold);
    holding_wake_ = hold;
  }

 private:
  static constexpr int max_interference_passes = 30;
  const AircraftProblem& p_;
  std::vector<std::unique_ptr<RotorSolver>> solvers_;
  bool has_interference_ = false;
  bool has_feedback_ = false;
  bool has_wake_interference_ = false;
  // The other rotors' vortex-wake inflow at each rotor's blades (null: none), from the last pass.
  std::vector<std::shared_ptr<const Eigen::MatrixXd>> external_;
  // The vibratory hub motion each rotor is solved with (null: none), kept between evaluations
  // as the warm start of the coupled iteration; the responses it was computed from, and the
  // motion itself in body axes for the report.
  std::vector<std::shared_ptr<const rotor::HubVibration>> hub_motion_;
  Eigen::VectorXd motion_from_;
  std::vector<VibrationResponse> motion_seen_;
  VibrationFixedPoint fixed_point_;
  std::vector<double> last_induced_;  // the rotors' induced velocities of the last evaluation
  bool holding_wake_ = false;
  std::vector<std::optional<std::array<WakeVelocity, 3>>> held_wake_velocity_;
  MotionPerturbation perturbation_;
};

class FreeFlightSystem final : public TrimSystem {
 public:
  FreeFlightSystem(AircraftModel& model, Eigen::VectorXd start, std::string stage)
      : model_(model), start_(std::move(start)), stage_(std::move(stage)) {}
  Eigen::VectorXd variables() const override { return start_; }
  SolveInfo evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& measures,
                     const Monitor& monitor) override {
    last_ = model_.evaluate(v, monitor);
    last_x_ = v;
    measures = model_.measures(last_.parts);
    return last_.info;
  }
  void begin_increments() override {
    saved_ = model_.states();
    model_.hold_wake_geometry(true);
  }
  void restore() override { model_.set_states(saved_); }
  void end_increments() override { model_.hold_wake_geometry(false); }
  std::string progress_stage() const override { return "free-flight trim: " + stage_; }
  const AircraftModel::Evaluation& last() const { return last_; }
  const Eigen::VectorXd& last_variables() const { return last_x_; }

 private:
  AircraftModel& model_;
  Eigen::VectorXd start_;
  std::string stage_;
  AircraftModel::Evaluation last_;
  Eigen::VectorXd last_x_;
  std::vector<RotorSolver::State> saved_;
};

TrimProblem trim_problem(const AircraftProblem& p) {
  TrimProblem t;
  t.variables = {"collective_stick", "lateral_stick", "longitudinal_stick", "pedal",
                 "pitch_attitude", "roll_attitude"};
  t.targets = {"Fx/W", "Fy/W", "Fz/W", "Mx/(0.05 W R)", "My/(0.05 W R)", "Mz/(0.05 W R)"};
  if (p.power_available > 0) {
    t.variables.push_back("flight_path_angle");
    t.targets.push_back("power/power_available");
  }
  const auto n = static_cast<Eigen::Index>(t.targets.size());
  t.target_values = Eigen::VectorXd::Zero(n);
  if (p.power_available > 0) t.target_values[6] = 1.0;
  t.residual_scale = Eigen::VectorXd::Ones(n);
  t.settings = p.settings;
  return t;
}

std::string stage_name(const std::vector<std::shared_ptr<const inflow::InflowModel>>& models,
                       const AircraftProblem& p) {
  std::string out;
  for (std::size_t i = 0; i < p.rotors.size(); ++i) {
    const auto& m = models.empty() || !models[i] ? p.rotors[i].problem.inflow : models[i];
    if (!out.empty()) out += ", ";
    out += p.rotors[i].name + " " + std::string(m->name());
  }
  return out;
}

AircraftSolution finish(const AircraftProblem& p, AircraftModel& model,
                        const FreeFlightSystem& system, TrimInfo trim) {
  AircraftSolution s = system.last().parts;
  s.name = p.name;
  s.trim = std::move(trim);
  s.status = s.trim.status;
  s.message = s.trim.message;
  for (std::size_t i = 0; i < model.rotor_count(); ++i)
    s.rotors.push_back(model.solver(i).solution());
  return s;
}

}  // namespace

AircraftSolution solve_aircraft(const AircraftProblem& p, bool trimmed, const Monitor& monitor) {
  const std::size_t R = p.rotors.size();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.power_available > 0 ? 7 : 6);
  if (p.power_available > 0) x[6] = p.flight.flight_path_angle;
  const TrimProblem problem = trim_problem(p);
  if (!trimmed) {
    AircraftModel model(p, {});
    FreeFlightSystem system(model, x, stage_name({}, p));
    Eigen::VectorXd m;
    const SolveInfo si = system.evaluate(x, m, monitor);
    TrimInfo t;
    t.status = si.status;
    t.targets = problem.targets;
    t.variables = problem.variables;
    t.target_values = problem.target_values;
    t.achieved = m;
    t.residuals = problem.target_values - m;
    t.message = si.message;
    return finish(p, model, system, t);
  }
  // Stages: each rotor's own trim stages (uniform, then prescribed wake, ...), in step; a rotor
  // with fewer stages uses its own model in the later ones.
  std::size_t stages = 0;
  std::vector<std::vector<std::shared_ptr<const inflow::InflowModel>>> per_rotor(R);
  for (std::size_t i = 0; i < R; ++i) {
    per_rotor[i] = p.rotors[i].problem.inflow->trim_stages();
    stages = std::max(stages, per_rotor[i].size());
  }
  std::vector<std::string> reports;
  Eigen::MatrixXd D;
  for (std::size_t k = 0; k <= stages; ++k) {
    std::vector<std::shared_ptr<const inflow::InflowModel>> models(R);
    if (k < stages)
      for (std::size_t i = 0; i < R; ++i)
        models[i] = k < per_rotor[i].size() ? per_rotor[i][k] : nullptr;
    const std::string name = stage_name(models, p);
    if (k == 0 && p.power_available > 0) {
      // Power-limited: first the trim at the given flight-path angle (six equations), then the
      // seventh variable from there. The power is nearly linear in the flight-path angle
      // (W V sin gamma), but from untrimmed controls the seven-variable Newton wanders: the
      // power row couples every control, and its steps leave the range of the attitudes.
      AircraftProblem fixed_path = p;
      fixed_path.power_available = 0.0;
      AircraftModel model(fixed_path, models);
      FreeFlightSystem system(model, x.head(6), name);
      TrimInfo t = newton_trim(trim_problem(fixed_path), system, monitor, nullptr);
      reports.push_back(name + ", flight-path angle held: " + to_string(t.status) + " in " +
                        std::to_string(t.iterations) + " iterations");
      if (t.status != SolverStatus::converged) {
        t.message = "free-flight trim at the start flight-path angle (" + name +
                    ") failed before the power-limited trim: " + t.message;
        t.stages = reports;
        return finish(fixed_path, model, system, std::move(t));
      }
      x.head(6) = system.last_variables();
    }
    AircraftModel model(p, models);
    FreeFlightSystem system(model, x, name);
    TrimInfo t = newton_trim(problem, system, monitor, D.size() ? &D : nullptr);
    reports.push_back(name + ": " + to_string(t.status) + " in " + std::to_string(t.iterations) +
                      " iterations");
    if (t.status != SolverStatus::converged || k == stages) {
      if (t.status != SolverStatus::converged && stages > 0)
        t.message = "free-flight trim stage (" + name + ") failed: " + t.message;
      t.stages = reports;
      return finish(p, model, system, std::move(t));
    }
    x = system.last_variables();
    D = t.jacobian;
  }
  return {};  // not reached
}

namespace {

// x of the perturbed evaluations: the trim's variables (evaluate's layout).
void check_trim_variables(const Eigen::VectorXd& x) {
  require(x.size() == pilot_controls + 2 || x.size() == pilot_controls + 3, "trim variables",
          static_cast<double>(x.size()), "the pilot controls, pitch and roll [, flight path]");
}

PerturbedLoads loads_of(const AircraftSolution& s, const SolveInfo& info) {
  PerturbedLoads l;
  l.info = info;
  for (const auto& rl : s.rotor_loads) {
    l.rotors.push_back(rl.loads);
    l.total += rl.loads;
  }
  for (const auto& c : s.components) {
    l.components.push_back(c);
    l.total += c.loads;
  }
  l.power = s.power;
  return l;
}

}  // namespace

struct PerturbationEvaluator::Impl {
  AircraftProblem problem;  // owned: the model refers to it
  Eigen::VectorXd x;
  AircraftModel model;
  Impl(const AircraftProblem& p, const Eigen::VectorXd& v) : problem(p), x(v), model(problem, {}) {}
};

PerturbationEvaluator::PerturbationEvaluator(const AircraftProblem& p, const Eigen::VectorXd& x)
    : impl_((check_trim_variables(x), std::make_unique<Impl>(p, x))) {}

PerturbationEvaluator::~PerturbationEvaluator() = default;

PerturbedLoads PerturbationEvaluator::evaluate(const MotionPerturbation& d,
                                               const Monitor& monitor) {
  impl_->model.set_perturbation(d);
  const auto e = impl_->model.evaluate(impl_->x, monitor);
  return loads_of(e.parts, e.info);
}

std::vector<PerturbedLoads> perturbed_loads(const AircraftProblem& p, const Eigen::VectorXd& x,
                                            const std::vector<MotionPerturbation>& perturbations,
                                            const Monitor& monitor) {
  check_trim_variables(x);
  const std::size_t n = perturbations.size();
  std::vector<PerturbedLoads> out(n);
  // The unperturbed evaluation: every perturbation's warm start (rotor states and, with vortex
  // wakes, the geometry held from here, as the trim's Jacobian increments hold it).
  AircraftModel base(p, {});
  const auto e0 = base.evaluate(x, monitor);
  if (e0.info.status != SolverStatus::converged) {
    for (auto& l : out) l.info = e0.info;
    return out;
  }
  const auto start = base.states();
  parallel_for(n, 1, [&](std::size_t b, std::size_t end) {
    AircraftModel model(p, {});
    model.set_states(start);
    model.evaluate(x, monitor);  // this model's own caches (interference, wake velocities)
    model.hold_wake_geometry(true);
    const auto warm = model.states();
    for (std::size_t k = b; k < end; ++k) {
      if (monitor.stop_requested()) {
        out[k].info.status = SolverStatus::interrupted;
        out[k].info.message = "interrupted";
        continue;
      }
      model.set_states(warm);
      model.set_perturbation(perturbations[k]);
      const auto e = model.evaluate(x, monitor);
      out[k] = loads_of(e.parts, e.info);
    }
  });
  return out;
}

}  // namespace rotorcraft::solvers
