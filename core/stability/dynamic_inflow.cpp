#include "core/stability/dynamic_inflow.hpp"

#include <numbers>
#include <string>

#include "base/error.hpp"

namespace rotorcraft::stability {
namespace {

constexpr double pi = std::numbers::pi;
// Apparent masses of the actuator disk (Pitt & Peters 1981; Peters & HaQuang 1988 for the
// uniform component consistent with the Mangler pressure distribution).
constexpr double kM11PittPeters = 8.0 / (3.0 * pi);
constexpr double kM11PetersHaQuang = 128.0 / (75.0 * pi);
constexpr double kMCyclic = 16.0 / (45.0 * pi);

constexpr std::array<std::string_view, 6> kNames = [] {
  std::array<std::string_view, 6> names{};
  for (const auto& [name, value] : enum_names(InflowDynamicsModel{}).values)
    names[static_cast<std::size_t>(value)] = name;
  return names;
}();

void require_finite(double v, const char* name) {
  require(std::isfinite(v), std::string("InflowDynamicsInput.") + name, v, "a finite number");
}

// Cheeseman & Bennett (1955) image-vortex factor as in the trim model (core/inflow/momentum.cpp):
// lambda_i,IGE = g lambda_i,OGE, g = 1 - cos^2(eps) / (16 h^2), cos^2(eps) = lambda^2 / V_T^2.
// Holding the flow angle, d lambda_i / dh = lambda_i,OGE g'(h) = lambda_i,IGE g'(h) / g(h),
// g'(h) = 2 cos^2(eps) / (16 h^3). Hover (cos^2 = 1): lambda_i (2 / (16 h^3)) / (1 - 1/(16 h^2)).
double ground_slope(const InflowDynamicsInput& in, double V_T) {
  if (std::isnan(in.height) || in.height == INFINITY) return 0.0;
  require(in.height > 0.25, "InflowDynamicsInput.height", in.height,
          "a hub height over R > 0.25 (the ground-effect factor 1 - 1/(16 h^2) is not positive "
          "below; the image-vortex result holds for h > about 0.5), or infinity out of ground "
          "effect");
  const double cos2 = in.lambda * in.lambda / (V_T * V_T);
  const double h = in.height;
  const double g = 1.0 - cos2 / (16.0 * h * h);
  return in.lambda_i * (2.0 * cos2 / (16.0 * h * h * h)) / g;
}

}  // namespace

const std::array<std::string_view, 6>& inflow_dynamics_model_names() { return kNames; }

std::string_view inflow_dynamics_model_name(InflowDynamicsModel model) {
  return kNames[static_cast<std::size_t>(model)];
}

InflowDynamicsModel parse_inflow_dynamics_model(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<InflowDynamicsModel>(i);
  std::string allowed;
  for (auto n : kNames) {
    if (!allowed.empty()) allowed += ", ";
    allowed += n;
  }
  throw InputError("stability.inflow_dynamics", "'" + std::string(name) + "'",
                   "expected one of: " + allowed);
}

InflowDynamics inflow_dynamics(InflowDynamicsModel model, const InflowDynamicsInput& in) {
  InflowDynamics d;
  d.model = model;
  if (model == InflowDynamicsModel::off) return d;

  require_finite(in.CT, "CT");
  require_finite(in.mu_x, "mu_x");
  require_finite(in.mu_y, "mu_y");
  require_finite(in.lambda, "lambda");
  require_finite(in.lambda_i, "lambda_i");
  require_finite(in.kappa_x, "kappa_x");
  require_finite(in.kappa_y, "kappa_y");
  const double mu2 = in.mu_x * in.mu_x + in.mu_y * in.mu_y;
  d.V_T = std::sqrt(mu2 + in.lambda * in.lambda);
  require(d.V_T > 0, "InflowDynamicsInput.lambda", in.lambda,
          "nonzero when mu = 0 (V_T = sqrt(mu^2 + lambda^2) = 0: hover at zero thrust has no "
          "mass flow, so momentum theory gives no inflow gain)");
  // Linearising C_T = 2 lambda_i V_T in lambda_i at fixed hub velocity: dC_T = 2 V_m d lambda.
  d.V_m = (mu2 + in.lambda * (in.lambda + in.lambda_i)) / d.V_T;
  require(d.V_m > 0, "InflowDynamicsInput.lambda", in.lambda,
          "a state with mass-flow parameter V_m = (mu^2 + lambda (lambda + lambda_i)) / V_T > 0; "
          "got V_m = " + to_text(d.V_m) + " with lambda_i = " + to_text(in.lambda_i) +
              " (vortex-ring state: momentum theory gives no inflow gain)");
  // The skew is measured from the disk normal on the side the wake leaves (|lambda|): a rotor
  // at negative thrust is the mirror image and keeps chi in [0, 90 deg].
  d.skew = std::atan2(std::sqrt(mu2), std::abs(in.lambda));

  d.dl_dT = 1.0 / (2.0 * d.V_m);
  d.dl_dM = 2.0 / d.V_T;
  d.tau_L = kM11PittPeters * d.dl_dT;
  d.tau_M = kMCyclic * d.dl_dM;
  d.ct_velocity = -(in.CT / (d.V_T * d.V_T)) * Eigen::Vector3d(in.mu_x, in.mu_y, in.lambda);
  d.dl_dz = ground_slope(in, d.V_T);

  switch (model) {
    case InflowDynamicsModel::quasistatic:
    case InflowDynamicsModel::momentum:
      // Seed section 3.1: thrust drives all three components (kappa from the trim model).
      d.L << d.dl_dT, 0, 0,                //
          in.kappa_x * d.dl_dT, d.dl_dM, 0,  //
          in.kappa_y * d.dl_dT, 0, d.dl_dM;
      if (model == InflowDynamicsModel::momentum)
        d.T = Eigen::Vector3d(d.tau_L, d.tau_M, d.tau_M).asDiagonal();
      break;
    case InflowDynamicsModel::pitt_peters:
    case InflowDynamicsModel::peters_haquang: {
      // Pitt-Peters Lhat in our ordering (u, x = cos, y = sin): the Pitt-Peters lambda_c / C_M
      // pair is our lambda_x / -C_My, lambda_s / C_L is lambda_y / C_Mx; the thrust-to-lambda_x
      // coupling is positive (more inflow aft under the skewed wake), and symmetric.
      const double X = std::tan(d.skew / 2.0);
      const double k = 15.0 * pi / 64.0 * X;
      Eigen::Matrix3d Lhat;
      Lhat << 0.5, k, 0,                //
          k, 2.0 * (1.0 - X * X), 0,    //
          0, 0, 2.0 * (1.0 + X * X);
      d.L = Lhat / d.V_m;
      const double m11 =
          model == InflowDynamicsModel::pitt_peters ? kM11PittPeters : kM11PetersHaQuang;
      const Eigen::Vector3d M(m11, kMCyclic, kMCyclic);
      d.T = d.L * M.asDiagonal();  // M z' + L^-1 z = c  =>  L M z' + z = L c
      break;
    }
    case InflowDynamicsModel::uniform:
      // The thrust's momentum gain alone, quasistatic: the inflow a uniform-inflow rotor
      // solution re-converges to (no first harmonics from the moments).
      d.L << d.dl_dT, 0, 0, in.kappa_x * d.dl_dT, 0, 0, in.kappa_y * d.dl_dT, 0, 0;
      break;
    case InflowDynamicsModel::off:
      break;
  }
  return d;
}

double lift_deficiency_thrust(double sigma_a, const InflowDynamics& d) {
  require(std::isfinite(sigma_a) && sigma_a >= 0, "sigma_a", sigma_a,
          "solidity times lift-curve slope, finite and >= 0");
  return 1.0 / (1.0 + sigma_a / 4.0 * d.dl_dT);
}

double lift_deficiency_moment(double sigma_a, const InflowDynamics& d) {
  require(std::isfinite(sigma_a) && sigma_a >= 0, "sigma_a", sigma_a,
          "solidity times lift-curve slope, finite and >= 0");
  return 1.0 / (1.0 + sigma_a / 16.0 * d.dl_dM);
}

}  // namespace rotorcraft::stability
