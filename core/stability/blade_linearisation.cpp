#include "core/stability/blade_linearisation.hpp"

#include <Eigen/Geometry>

#include "base/error.hpp"
#include "core/solvers/harmonic_balance.hpp"

namespace rotorcraft::stability {

int BladeLinearisation::offset(Input in, int n) {
  switch (in) {
    case Input::q: return 0;
    case Input::q_dot: return n;
    case Input::q_ddot: return 2 * n;
    case Input::hub: return 3 * n;
    case Input::hub_dot: return 3 * n + hub_components;
    case Input::hub_ddot: return 3 * n + 2 * hub_components;
    case Input::inflow: return 3 * n + 3 * hub_components;
    case Input::collective: return 3 * n + 3 * hub_components + inflow_components;
  }
  return 0;
}

int BladeLinearisation::width(Input in, int n) {
  switch (in) {
    case Input::q:
    case Input::q_dot:
    case Input::q_ddot: return n;
    case Input::hub:
    case Input::hub_dot:
    case Input::hub_ddot: return hub_components;
    case Input::inflow: return inflow_components;
    case Input::collective: return 1;
  }
  return 0;
}

rotor::BladeCondition perturbed_condition(const rotor::BladeCondition& trim,
                                          const Eigen::Ref<const Eigen::VectorXd>& a,
                                          const Eigen::Ref<const Eigen::VectorXd>& a_dot,
                                          const Eigen::Ref<const Eigen::VectorXd>& a_ddot,
                                          const Eigen::Ref<const Eigen::VectorXd>& z) {
  rotor::BladeCondition c = trim;
  // The air's velocity relative to the hub in shaft axes: W = (mu_x, -mu_y, -mu_z) (mu_y is the
  // air moving toward -y, mu_z the axial flow down through the disk). A small rotation alpha of
  // the shaft turns a vector fixed in space into W - alpha x W in the new shaft axes; the hub's
  // velocity is subtracted.
  const Eigen::Vector3d W(trim.flight.mu_x, -trim.flight.mu_y, -trim.inflow.mu_z);
  const Eigen::Vector3d alpha(a[3], a[4], a[5]);
  const Eigen::Vector3d Wp = W - alpha.cross(W) - a_dot.head<3>();
  c.flight.mu_x = Wp.x();
  c.flight.mu_y = -Wp.y();
  c.flight.mu_z = -Wp.z();
  c.inflow.mu_z = -Wp.z();
  // The shaft's angular velocity: its gyroscopic force and the blade velocity it adds; about
  // the shaft, a rotor-speed change (the blades' speed, centrifugal and Coriolis forces).
  c.flight.hub_rate_x += a_dot[3];
  c.flight.hub_rate_y += a_dot[4];
  c.flight.hub_rate_z += a_dot[5];
  c.flight.hub_accel_x += a_ddot[0];
  c.flight.hub_accel_y += a_ddot[1];
  c.flight.hub_accel_z += a_ddot[2];
  c.flight.hub_angular_accel_x += a_ddot[3];
  c.flight.hub_angular_accel_y += a_ddot[4];
  c.flight.hub_angular_accel_z += a_ddot[5];
  c.inflow.delta_u += z[0];
  c.inflow.delta_x += z[1];
  c.inflow.delta_y += z[2];
  return c;
}

LinearisationWorkspace::LinearisationWorkspace(const rotor::BladeComponent& blade,
                                               std::size_t section_points)
    : component(blade.make_workspace()), sections(section_points), g(blade.dof_count()) {}

namespace {

// The outputs (E, R, A) at inputs u = (q, q', q'', a, a', a'', z), into out (size n + 9). With
// `base_sections` the section loads are not recomputed (inputs the aerodynamics does not see:
// the accelerations), and with `loads_only` the blade equations are not (q'': E = M q'' is
// the model's own).
void evaluate(const rotor::BladeComponent& blade, const rotor::BladeCondition& trim, double psi,
              const Eigen::VectorXd& u, LinearisationWorkspace& w, Eigen::VectorXd& out,
              const std::vector<aero::SectionLoads>* base_sections = nullptr,
              bool loads_only = false) {
  const int n = blade.dof_count();
  auto seg = [&](Input in) {
    return u.segment(BladeLinearisation::offset(in, n), BladeLinearisation::width(in, n));
  };
  rotor::BladeCondition c = perturbed_condition(trim, seg(Input::hub), seg(Input::hub_dot),
                                                seg(Input::hub_ddot), seg(Input::inflow));
  c.controls.theta0 += seg(Input::collective)[0];
  w.q = seg(Input::q);
  w.q_dot = seg(Input::q_dot);
  w.q_ddot = seg(Input::q_ddot);
  if (!loads_only) {
    blade.forcing(c, psi, w.q, w.q_dot, *w.component, w.g);
    out.head(n).noalias() = blade.mass() * w.q_ddot;
    out.head(n).noalias() += blade.stiffness() * w.q;
    out.head(n) -= w.g;
  }
  const rotor::BladeMotion m = blade.motion(w.q, w.q_dot, w.q_ddot);
  if (!base_sections) blade.sections(c, psi, m, w.sections);
  const rotor::RootLoads r = blade.root_loads(c, psi, m, base_sections ? *base_sections : w.sections);
  out.segment<3>(n) = r.force;
  out.segment<3>(n + 3) = r.moment;
  out[n + 6] = r.aero_force.z();
  out[n + 7] = r.aero_moment.x();
  out[n + 8] = r.aero_moment.y();
}

// How an input's column is obtained.
enum class Difference {
  none,       // no effect: the hub's translation (the air does not see where the hub is)
  one_sided,  // exactly linear, no aerodynamics: q'' and the hub accelerations (body forces);
              // one evaluation, the sections of the trim point reused
  central     // everything the aerodynamics sees
};

Difference difference_of(int k, int n) {
  const int hub = BladeLinearisation::offset(Input::hub, n);
  if (k >= hub && k < hub + 3) return Difference::none;
  const int qdd = BladeLinearisation::offset(Input::q_ddot, n);
  const int hub_ddot = BladeLinearisation::offset(Input::hub_ddot, n);
  if ((k >= qdd && k < qdd + n) || (k >= hub_ddot && k < hub_ddot + hub_components))
    return Difference::one_sided;
  return Difference::central;
}

}  // namespace

BladeLinearisation linearise_blade(const rotor::BladeComponent& blade, const BladeTrim& trim,
                                   double psi, double increment, LinearisationWorkspace& w,
                                   bool with_collective) {
  require(increment > 0 && increment < 1, "stability.increment", increment,
          "a finite-difference increment between 0 and 1 (analysis units)");
  const int n = blade.dof_count();
  require(trim.harmonics.rows() == n, "trim harmonics rows", static_cast<double>(trim.harmonics.rows()),
          "the blade's degrees of freedom");
  const int inputs = BladeLinearisation::input_count(n);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  solvers::HarmonicBalance::evaluate(trim.harmonics, psi, q, qd, qdd);
  w.u.setZero(inputs);
  w.u.segment(0, n) = q;
  w.u.segment(n, n) = qd;
  w.u.segment(2 * n, n) = qdd;
  w.out_base.resize(n + 9);
  w.out_plus.resize(n + 9);
  w.out_minus.resize(n + 9);
  // The trim point itself, and its section loads (reused by the one-sided columns).
  evaluate(blade, trim.condition, psi, w.u, w, w.out_base);
  w.base_sections = w.sections;

  BladeLinearisation L;
  L.dofs = n;
  L.E.setZero(n, inputs);
  L.R.setZero(6, inputs);
  L.A.setZero(3, inputs);
  const int qdd_first = BladeLinearisation::offset(Input::q_ddot, n);
  const double h = increment;
  const int collective = BladeLinearisation::offset(Input::collective, n);
  for (int k = 0; k < inputs; ++k) {
    if (k == collective && !with_collective) continue;
    const Difference how = difference_of(k, n);
    if (how == Difference::none) continue;
    const bool loads_only = k >= qdd_first && k < qdd_first + n;
    if (how == Difference::one_sided) {
      w.u[k] += h;
      evaluate(blade, trim.condition, psi, w.u, w, w.out_plus, &w.base_sections, loads_only);
      w.u[k] -= h;
      w.out_plus -= w.out_base;
      w.out_plus /= h;
    } else {
      w.u[k] += h;
      evaluate(blade, trim.condition, psi, w.u, w, w.out_plus);
      w.u[k] -= 2.0 * h;
      evaluate(blade, trim.condition, psi, w.u, w, w.out_minus);
      w.u[k] += h;
      w.out_plus -= w.out_minus;
      w.out_plus /= 2.0 * h;
    }
    if (!loads_only) L.E.col(k) = w.out_plus.head(n);
    L.R.col(k) = w.out_plus.segment<6>(n);
    L.A.col(k) = w.out_plus.segment<3>(n + 6);
  }
  // The inertia of the blade's own equations exactly from the model.
  L.E.middleCols(qdd_first, n) = blade.mass();
  return L;
}

}  // namespace rotorcraft::stability
