#include "core/solvers/rotor_solver.hpp"

#include "base/error.hpp"
#include "core/rotor/elastic_blade.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace rotorcraft::solvers {
namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

RotorSolver::RotorSolver(RotorProblem problem) : problem_(std::move(problem)) {
  require(problem_.rotor != nullptr, "problem.rotor", "null", "a rotor model");
  require(problem_.inflow != nullptr, "problem.inflow", "null", "an inflow model");
  if (problem_.elastic) {
    blade_ = std::make_unique<rotor::ElasticBladeComponent>(*problem_.rotor, *problem_.elastic);
  } else {
    blade_ = std::make_unique<rotor::RigidBladeComponent>(*problem_.rotor);
  }
  hb_ = std::make_unique<HarmonicBalance>(*blade_, problem_.harmonic_balance);
  point_ = initial_point();
  flight_ = flight_at(point_);
}

rotor::FlightCondition RotorSolver::flight_at(const OperatingPoint& op) const {
  rotor::FlightCondition f;
  const double alpha = op.shaft_angle;
  f.shaft_angle = alpha;
  f.vibration = op.vibration;
  if (op.hub) {
    f.mu_x = op.hub->mu_x;
    f.mu_y = op.hub->mu_y;
    f.mu_z = op.hub->mu_z;
    f.hub_rate_x = op.hub->rate_x;
    f.hub_rate_y = op.hub->rate_y;
    f.hub_rate_z = op.hub->rate_z;
    return f;
  }
  const double mu = problem_.mu, lc = problem_.climb;
  // Air velocity (mu aft, lambda_c down) resolved in shaft axes tilted aft by alpha.
  f.mu_x = mu * std::cos(alpha) + lc * std::sin(alpha);
  f.mu_z = -mu * std::sin(alpha) + lc * std::cos(alpha);
  f.hub_rate_x = problem_.hub_rate_x;
  f.hub_rate_y = problem_.hub_rate_y;
  return f;
}

rotor::RootLoads RotorSolver::root_loads_at(double psi,
                                            std::vector<aero::SectionLoads>& sec) const {
  const int n = blade_->dof_count();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  hb_->evaluate(psi, q, qd, qdd);
  const auto motion = blade_->motion(q, qd, qdd);
  blade_->sections(psi, motion, sec);
  return blade_->root_loads(psi, motion, sec);
}

MeanLoads RotorSolver::compute_mean_loads() const {
  // Mean hub reactions = N x the azimuthal mean of one blade's root loads (exact for periodic
  // motion evaluated on the J points), divided by pi for rotor coefficients.
  MeanLoads L;
  const int J = hb_->azimuth_steps();
  std::vector<aero::SectionLoads> sec(problem_.rotor->points.size());
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero(),
                  Ma = Eigen::Vector3d::Zero();
  for (int j = 0; j < J; ++j) {
    const auto r = root_loads_at(hb_->azimuth(j), sec);
    F += r.force;
    M += r.moment;
    Ma += r.aero_moment;
  }
  const double k = problem_.rotor->blades / (pi * J);
  L.CH = k * F.x();
  L.CY = k * F.y();
  L.CT = k * F.z();
  L.CMx = k * M.x();
  L.CMy = k * M.y();
  L.CQ = -k * M.z();
  L.CMx_aero = k * Ma.x();
  L.CMy_aero = k * Ma.y();
  // Flap harmonics of beta = c . q (the rigid blade's flap degree of freedom, or the elastic
  // blade's tip deflection over its arm).
  const Eigen::VectorXcd b = hb_->coefficients().transpose() * blade_->flap_combination();
  const double offset = blade_->flap_offset();
  L.beta0 = b(0).real() + offset;
  L.beta1c = 2.0 * b(1).real();
  L.beta1s = -2.0 * b(1).imag();
  return L;
}

SolveInfo RotorSolver::solve(const OperatingPoint& op, const Monitor& monitor) {
  point_ = op;
  flight_ = flight_at(op);
  last_info_ = problem_.inflow->solve(*this, inflow_state_, monitor);
  return last_info_;
}

rotor::InflowField RotorSolver::with_external_inflow(const rotor::InflowField& own) const {
  const auto& ext = point_.external_inflow;
  if (!ext) return own;
  // The field as a table at the radial points and the J azimuths (the momentum models' linear
  // variation sampled there), plus the other rotors' inflow.
  const auto& points = problem_.rotor->points;
  const int J = hb_->azimuth_steps();
  auto table = std::make_shared<Eigen::MatrixXd>(static_cast<Eigen::Index>(points.size()), J);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int j = 0; j < J; ++j)
      (*table)(static_cast<Eigen::Index>(i), j) =
          own.steady_induced(static_cast<int>(i), points[i].r, hb_->azimuth(j)) +
          (*ext)(static_cast<Eigen::Index>(i), j);
  rotor::InflowField field = own;
  field.table = std::move(table);
  return field;
}

double RotorSolver::external_inflow_power() const {
  const auto& ext = point_.external_inflow;
  if (!ext) return 0.0;
  const auto& m = *problem_.rotor;
  const int J = hb_->azimuth_steps();
  std::vector<aero::SectionLoads> sec(m.points.size());
  double sum = 0.0;
  for (int j = 0; j < J; ++j) {
    sections(j, sec, nullptr);
    for (std::size_t i = 0; i < m.points.size(); ++i)
      sum += m.points[i].weight * (*ext)(static_cast<Eigen::Index>(i), j) * sec[i].fz;
  }
  return m.blades / (pi * J) * sum;
}

inflow::MotionOutcome RotorSolver::solve_motion(const rotor::InflowField& inflow,
                                                const Monitor& monitor) {
  if (point_.external_inflow) {
    const auto& e = *point_.external_inflow;
    require(e.rows() == static_cast<Eigen::Index>(problem_.rotor->points.size()) &&
                e.cols() == hb_->azimuth_steps(),
            "external_inflow", std::to_string(e.rows()) + " x " + std::to_string(e.cols()),
            "the rotor's radial points x azimuth steps");
    blade_->set_condition(flight_, point_.controls, with_external_inflow(inflow));
  } else {
    blade_->set_condition(flight_, point_.controls, inflow);
  }
  const auto hb = hb_->solve(monitor);
  if (hb.status != SolverStatus::diverged && hb.status != SolverStatus::interrupted)
    loads_ = compute_mean_loads();
  return {hb.status, hb.revolutions, hb.residual, hb.history};
}

void RotorSolver::sections(int j, std::vector<aero::SectionLoads>& loads,
                           std::vector<rotor::SectionVelocity>* velocities) const {
  const int n = blade_->dof_count();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  const double psi = hb_->azimuth(j);
  hb_->evaluate(psi, q, qd, qdd);
  blade_->sections(psi, blade_->motion(q, qd, qdd), loads, velocities);
}

std::vector<double> RotorSolver::flap_angles() const {
  // The flap angle from the present motion at the J azimuths, measured from the shaft plane
  // (gimballed and teetering hubs carry the precone as an offset, as in compute_mean_loads).
  const int J = hb_->azimuth_steps();
  const int n = blade_->dof_count();
  const double offset = blade_->flap_offset();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  std::vector<double> beta(J);
  const Eigen::VectorXd c = blade_->flap_combination();
  for (int j = 0; j < J; ++j) {
    hb_->evaluate(hb_->azimuth(j), q, qd, qdd);
    beta[j] = c.dot(q) + offset;
  }
  return beta;
}

RotorSolver::State RotorSolver::state() const {
  return {hb_->coefficients(), hb_->last_forcing(), blade_->inflow(), inflow_state_};
}

void RotorSolver::set_state(const State& s) {
  hb_->set_state(s.beta, s.last_forcing);
  const bool hold = inflow_state_.hold_geometry;
  inflow_state_ = s.inflow_state;
  inflow_state_.hold_geometry = hold;
}

}  // namespace rotorcraft::solvers
