#include "core/stability/stability_analysis.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/error.hpp"
#include "base/parallel.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/stability/coupled_equations.hpp"
#include "core/stability/floquet.hpp"
#include "core/stability/rotor_coordinates.hpp"

namespace rotorcraft::stability {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The analysis' fixed parts: the blade components, the coordinates, the coupling model and the
// quasistatic sets.
class Analysis {
 public:
  explicit Analysis(const StabilityProblem& p) : p_(p) {
    const int N = static_cast<int>(p.blades.size());
    require(N >= 1, "stability blades", N, "at least one blade");
    for (int m = 0; m < N; ++m) {
      if (p.identical && m > 0) {
        components_.push_back(components_[0]);
      } else {
        components_.push_back(blade_component(p.blades[static_cast<std::size_t>(m)]));
      }
    }
    const StabilityBlade& b0 = p.blades[0];
    names_ = blade_dof_names(*b0.model, b0.modes.get());
    const rotor::BladeComponent& c0 = *components_[0];
    const bool hub_constrained = b0.model->hub_type == rotor::HubType::gimballed ||
                                 b0.model->hub_type == rotor::HubType::teetering;
    RotorCoordinates kind = p.options.coordinates;
    if (kind == RotorCoordinates::automatic)
      kind = p.identical ? RotorCoordinates::multiblade : RotorCoordinates::individual;
    if (kind == RotorCoordinates::individual) {
      require(!hub_constrained, "stability.coordinates", "individual",
              "multiblade coordinates for a gimballed or teetering hub (the hub's motion is a "
              "multiblade coordinate)");
      coords_ = RotorCoordinateSet::individual(N, names_);
    } else {
      coords_ = RotorCoordinateSet::multiblade(
          N, names_, [&c0](int dof, int n) { return c0.harmonic_allowed(dof, n); });
    }
    const rotor::BladeCondition& c = b0.trim.condition;
    coupling_.coordinates = &coords_;
    coupling_.support = &p.support;
    coupling_.inflow = &p.inflow;
    coupling_.mu_x = c.flight.mu_x;
    coupling_.mu_y = c.flight.mu_y;
    coupling_.mu_z = c.inflow.mu_z;
    axial_ = std::abs(c.flight.mu_x) < 1e-12 && std::abs(c.flight.mu_y) < 1e-12;
    symmetric_ = p.identical && N >= 3 && coords_.is_multiblade();
    // Quasistatic sets (seed section 3.3).
    inflow_quasistatic_ = p.inflow.model == InflowDynamicsModel::quasistatic ||
                          p.inflow.model == InflowDynamicsModel::uniform;
    const rotor::ModalBlade* modes = b0.modes.get();
    for (QuasistaticSet s : p.options.quasistatic) {
      if (s == QuasistaticSet::inflow) inflow_quasistatic_ = true;
      for (int i = 0; i < coords_.size(); ++i) {
        const int dof = coords_.coordinates()[static_cast<std::size_t>(i)].dof;
        const bool pitch = modes && dof == modes->pitch_dof;
        const bool torsion = modes && modes->torsion_first >= 0 && dof >= modes->torsion_first;
        if (s == QuasistaticSet::rotor || (s == QuasistaticSet::pitch && pitch) ||
            (s == QuasistaticSet::torsion && torsion))
          quasistatic_dofs_.push_back(i);
      }
    }
  }

  const RotorCoordinateSet& coordinates() const { return coords_; }
  // The period of the coefficients: 2 pi / N for identical blades in multiblade coordinates,
  // except that the reactionless coordinate (-1)^m changes sign when the blades move on by
  // 2 pi / N, so that its couplings with the other coordinates repeat only after 4 pi / N; 2 pi
  // otherwise.
  double period() const {
    const int N = coords_.blades();
    if (!p_.identical || !coords_.is_multiblade()) return two_pi;
    // The fixed-frame states (support, inflow) count as other coordinates.
    bool differential = false;
    bool other = p_.support.size() > 0 || p_.inflow.model != InflowDynamicsModel::off;
    for (const RotorCoordinate& c : coords_.coordinates())
      (c.kind == CoordinateKind::differential ? differential : other) = true;
    return two_pi / N * (differential && other ? 2.0 : 1.0);
  }
  bool axial() const { return axial_; }
  bool symmetric() const { return symmetric_; }
  const std::vector<std::string>& names() const { return names_; }

  // The coupled equations at rotor azimuth psi, every blade linearised there.
  CoupledEquations equations(double psi) const {
    const int N = static_cast<int>(components_.size());
    std::vector<BladeLinearisation> L(static_cast<std::size_t>(N));
    std::vector<BladeTerm> terms;
    for (int m = 0; m < N; ++m) {
      const auto& comp = *components_[static_cast<std::size_t>(m)];
      const StabilityBlade& b = p_.blades[static_cast<std::size_t>(m)];
      LinearisationWorkspace w(comp, b.model->points.size());
      L[static_cast<std::size_t>(m)] =
          linearise_blade(comp, b.trim, psi + two_pi * m / N, p_.options.increment, w,
                          p_.support.governor.input == aircraft::GovernorInput::collective);
      terms.push_back({m, &L[static_cast<std::size_t>(m)], 1.0});
    }
    return assemble(coupling_, psi, terms);
  }
  CoupledEquations reduced(const CoupledEquations& e, std::vector<int>& kept) const {
    return quasistatic(e, inflow_quasistatic_, quasistatic_dofs_, kept);
  }

 private:
  const StabilityProblem& p_;
  std::vector<std::shared_ptr<const rotor::BladeComponent>> components_;
  std::vector<std::string> names_;
  RotorCoordinateSet coords_;
  CouplingModel coupling_;
  bool axial_ = false, symmetric_ = false, inflow_quasistatic_ = false;
  std::vector<int> quasistatic_dofs_;
};

// The content groups of the state (x kept, z): what a mode is labelled by.
struct Group {
  std::string label;     // "lag", "body roll", "inflow"
  enum Kind { collective, cyclic, differential, blades, support, inflow } kind;
  int harmonic = 0;
  std::vector<int> rows;  // rows of the mode vector (x kept, then z)
  int cos_row = -1, sin_row = -1;
};

// A mode's label and its frequencies in both frames from the eigenvector's dominant group.
// Every coordinate is an angle or a displacement over R (rad-like), so the components are
// compared as they are; a mass weighting would let the rotor's flap coordinates, which follow a
// body rotation nearly one for one, hide the body modes.
struct ModeLabel {
  std::string label;
  double rotating = 0, nonrotating = 0;
  bool rotor_content = false;
};

ModeLabel label_mode(const std::vector<Group>& groups, const Eigen::VectorXcd& v, double omega,
                     const RotorCoordinateSet& coords, const std::vector<int>& kept) {
  auto energy = [&v](const Group& g) {
    double e = 0;
    for (int r : g.rows) e += std::norm(v[r]);
    return e;
  };
  const Group* best = nullptr;
  double best_e = -1;
  for (const Group& g : groups) {
    const double e = energy(g);
    if (e > best_e) {
      best_e = e;
      best = &g;
    }
  }
  // A body mode carries the rotor with it (a hingeless rotor's flap follows the shaft's tilt
  // nearly one for one): the support names the mode when it holds at least a quarter of the
  // largest group's content.
  for (const Group& g : groups) {
    if (g.kind != Group::support || &g == best) continue;
    if (energy(g) >= 0.25 * best_e && (!best || best->kind != Group::support)) best = &g;
  }
  std::string label = best ? best->label : "mode";
  double rotating = omega, nonrotating = omega;
  bool rotor_content = best && best->kind != Group::support && best->kind != Group::inflow;
  if (best) {
    switch (best->kind) {
      case Group::collective: label = "collective " + best->label; break;
      case Group::differential: label = "differential " + best->label; break;
      case Group::cyclic: {
        std::complex<double> ac = best->cos_row >= 0 ? v[best->cos_row] : 0.0;
        std::complex<double> as = best->sin_row >= 0 ? v[best->sin_row] : 0.0;
        const std::complex<double> i1(0.0, 1.0);
        // The tilt x_c + i x_s whirls with the rotation (progressive in the fixed frame) when
        // |a_c + i a_s| > |a_c - i a_s| (docs/theory/stability.md).
        const double whirl = std::abs(ac + i1 * as) >= std::abs(ac - i1 * as) ? omega : -omega;
        const double rel = whirl - best->harmonic;
        rotating = std::abs(rel);
        label = std::string(rel >= 0 ? "progressive " : "regressing ") + best->label;
        if (best->harmonic > 1) label += " (" + std::to_string(best->harmonic) + "/rev cyclic)";
        break;
      }
      case Group::blades: {
        // Individual blades: the rotating frame; name the blade when one carries most of it.
        nonrotating = nan;
        int top = -1;
        double top_e = 0;
        for (int r : best->rows) {
          const double e = std::norm(v[r]);
          if (e > top_e) {
            top_e = e;
            top = r;
          }
        }
        if (top >= 0 && top_e > 0.6 * best_e) {
          const int x = kept[static_cast<std::size_t>(top)];
          label += ", blade " +
                   std::to_string(coords.coordinates()[static_cast<std::size_t>(x)].blade + 1);
        }
        break;
      }
      case Group::support:
        if (!coords.is_multiblade()) rotating = nan;
        break;
      case Group::inflow:
        if (!coords.is_multiblade()) rotating = nan;
        break;
    }
  }
  return {label, rotating, nonrotating, rotor_content};
}

}  // namespace

std::unique_ptr<rotor::BladeComponent> blade_component(const StabilityBlade& b) {
  if (b.modes) return std::make_unique<rotor::ElasticBladeComponent>(*b.model, *b.modes);
  return std::make_unique<rotor::RigidBladeComponent>(*b.model);
}

std::vector<std::string> blade_dof_names(const rotor::RotorModel& model,
                                         const rotor::ModalBlade* modes) {
  if (!modes) {
    std::vector<std::string> names = {"flap"};
    if (model.has_lag) names.push_back("lag");
    return names;
  }
  std::vector<std::string> names;
  int flap = 0, lag = 0;
  const int n = static_cast<int>(modes->nu2.size());
  for (int k = 0; k < n; ++k) {
    if (k == modes->hub_dof) {
      names.push_back(model.hub_type == rotor::HubType::teetering ? "teeter" : "gimbal");
    } else if (k == modes->pitch_dof) {
      names.push_back("pitch");
    } else if (modes->torsion_first >= 0 && k >= modes->torsion_first) {
      names.push_back("torsion " + std::to_string(k - modes->torsion_first + 1));
    } else {
      const double w = modes->grid_w.col(k).norm(), v = modes->grid_v.col(k).norm();
      names.push_back(w >= v ? "flap " + std::to_string(++flap) : "lag " + std::to_string(++lag));
    }
  }
  return names;
}

StabilityResult analyse_stability(const StabilityProblem& p, const Monitor& monitor) {
  const Analysis a(p);
  StabilityResult res;
  res.coordinates = a.coordinates().is_multiblade() ? "multiblade" : "individual";
  res.exact_constant = a.axial() && a.symmetric();
  StabilityMethod method = p.options.method;
  if (method == StabilityMethod::automatic)
    method = res.exact_constant ? StabilityMethod::constant : StabilityMethod::floquet;
  res.method = method == StabilityMethod::constant ? "constant" : "floquet";

  // The equations at psi = 0 (their size, and the matrices reported).
  auto t0 = std::chrono::steady_clock::now();
  std::vector<int> kept;
  const CoupledEquations e0 = a.equations(0.0);
  CoupledEquations r0 = a.reduced(e0, kept);
  const int n1 = r0.dofs(), nz = r0.states(), n = 2 * n1 + nz;
  if (monitor.stop_requested()) {
    res.status = "interrupted";
    return res;
  }

  std::vector<Mode> modes;
  Eigen::MatrixXd A_first;
  if (method == StabilityMethod::constant) {
    CoupledEquations e = e0;
    if (!res.exact_constant) {
      // The seed's approximation: the mean of the periodic coefficients over their period.
      res.period = a.period();
      const int K = std::max(
          1, static_cast<int>(std::lround(p.options.azimuth_steps * res.period / two_pi)));
      res.steps = K;
      std::vector<CoupledEquations> at(static_cast<std::size_t>(K));
      parallel_for(static_cast<std::size_t>(K), 1, [&](std::size_t b, std::size_t end) {
        for (std::size_t k = b; k < end; ++k) at[k] = a.equations(res.period * k / K);
      });
      e = at[0];
      for (int k = 1; k < K; ++k) e += at[static_cast<std::size_t>(k)];
      e *= 1.0 / K;
      for (int k = 0; k < K; ++k) {
        std::vector<int> k_i;
        res.coefficient_azimuths.push_back(res.period * k / K);
        res.coefficients.push_back(
            first_order_matrix(a.reduced(at[static_cast<std::size_t>(k)], k_i)));
      }
    }
    r0 = a.reduced(e, kept);
    A_first = first_order_matrix(r0);
    if (res.exact_constant) {
      res.coefficient_azimuths = {0.0};
      res.coefficients = {A_first};
    }
    res.seconds_linearisation = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    modes = constant_modes(A_first);
    res.seconds_modes = seconds_since(t0);
  } else {
    res.period = a.period();
    const int K = std::max(
        1, static_cast<int>(std::lround(p.options.azimuth_steps * res.period / two_pi)));
    res.steps = K;
    // The coefficients at the Magnus propagators' Gauss points (floquet.hpp), computed first in
    // parallel (the linearisation) and looked up by the integration.
    const double h = res.period / K;
    const double c[2] = {0.5 - std::sqrt(3.0) / 6.0, 0.5 + std::sqrt(3.0) / 6.0};
    std::vector<Eigen::MatrixXd> table(static_cast<std::size_t>(2 * K));
    parallel_for(table.size(), 1, [&](std::size_t b, std::size_t end) {
      for (std::size_t i = b; i < end; ++i) {
        std::vector<int> k_i;
        const double psi = h * (static_cast<double>(i / 2) + c[i % 2]);
        table[i] = first_order_matrix(a.reduced(a.equations(psi), k_i));
      }
    });
    res.seconds_linearisation = seconds_since(t0);
    if (monitor.stop_requested()) {
      res.status = "interrupted";
      return res;
    }
    const CoefficientFunction A = [&](double psi, Eigen::MatrixXd& out) {
      const double x = psi / h;
      const double k = std::floor(x);
      const int g = (x - k) < 0.5 ? 0 : 1;
      auto i = static_cast<std::size_t>(2 * static_cast<long>(k) + g);
      if (i >= table.size() || std::abs(x - k - c[g]) > 1e-9) {
        // Not a tabulated point (another integrator): linearise there.
        std::vector<int> k_i;
        out = first_order_matrix(a.reduced(a.equations(psi), k_i));
        return;
      }
      out = table[i];
    };
    Eigen::VectorXd weight = Eigen::VectorXd::Zero(n);
    weight.head(n1).setOnes();
    weight.tail(nz).setOnes();
    FloquetOptions fo;
    fo.steps = K;
    const FloquetResult f = floquet(A, n, res.period, fo, weight);
    res.seconds_linearisation += f.seconds_propagators;  // A lookups and the propagators
    res.seconds_integration = f.seconds_columns;
    res.seconds_modes = f.seconds_modes;
    modes = f.modes;
    res.transition = f.transition;
    for (std::size_t i = 0; i < table.size(); ++i)
      res.coefficient_azimuths.push_back(h * (static_cast<double>(i / 2) + c[i % 2]));
    res.coefficients = std::move(table);
    A_first = first_order_matrix(r0);
  }
  {
    const InflowDynamics& d = p.inflow;
    const rotor::RotorModel& m = *p.blades[0].model;
    const double sigma_a = m.sigma * m.lock_lift_slope;
    res.inflow = {to_string(d.model), d.dl_dT, d.dl_dM, d.tau_L, d.tau_M, d.dl_dz,
                  lift_deficiency_thrust(sigma_a, d), lift_deficiency_moment(sigma_a, d)};
  }
  res.A2 = r0.A2;
  res.A1 = r0.A1;
  res.A0 = r0.A0;
  res.A_first = A_first;

  // State names and content groups.
  const RotorCoordinateSet& coords = a.coordinates();
  const int nR = coords.size();
  std::vector<Group> groups;
  auto group_of = [&](const std::string& label, Group::Kind kind, int harmonic) -> Group& {
    for (Group& g : groups)
      if (g.label == label && g.kind == kind && g.harmonic == harmonic) return g;
    groups.push_back({label, kind, harmonic, {}, -1, -1});
    return groups.back();
  };
  for (int i = 0; i < n1; ++i) {
    const int x = kept[static_cast<std::size_t>(i)];
    if (x < nR) {
      const RotorCoordinate& rc = coords.coordinates()[static_cast<std::size_t>(x)];
      res.state_names.push_back(rc.name);
      const std::string& dof = a.names()[static_cast<std::size_t>(rc.dof)];
      switch (rc.kind) {
        case CoordinateKind::collective:
          group_of(dof, Group::collective, 0).rows.push_back(i);
          break;
        case CoordinateKind::cosine: {
          Group& g = group_of(dof, Group::cyclic, rc.harmonic);
          g.rows.push_back(i);
          g.cos_row = i;
          break;
        }
        case CoordinateKind::sine: {
          Group& g = group_of(dof, Group::cyclic, rc.harmonic);
          g.rows.push_back(i);
          g.sin_row = i;
          break;
        }
        case CoordinateKind::differential:
          group_of(dof, Group::differential, rc.harmonic).rows.push_back(i);
          break;
        case CoordinateKind::blade:
          group_of(dof, Group::blades, 0).rows.push_back(i);
          break;
      }
    } else {
      const std::string& name = p.support.labels[static_cast<std::size_t>(x - nR)];
      res.state_names.push_back(name);
      group_of(name, Group::support, 0).rows.push_back(i);
    }
  }
  // The first-order states: the inflow's, then the drive train governor's.
  const char* inflow_names[3] = {"lambda_u", "lambda_x", "lambda_y"};
  const int ni = r0.inflow_states;
  for (int k = 0; k < nz; ++k) {
    if (k < ni) {
      res.state_names.push_back(inflow_names[k]);
      group_of("inflow", Group::inflow, 0).rows.push_back(n1 + k);
    } else {
      res.state_names.push_back(p.support.governor.names[static_cast<std::size_t>(k - ni)]);
      group_of("governor", Group::support, 0).rows.push_back(n1 + k);
    }
  }
  const int M = static_cast<int>(modes.size());
  res.modes.resize(n1 + nz, M);
  res.real_part.resize(M);
  res.frequency_hz.resize(M);
  res.frequency_per_rev.resize(M);
  res.frequency_rotating_per_rev.resize(M);
  res.frequency_nonrotating_per_rev.resize(M);
  res.damping_ratio.resize(M);
  res.content.resize(M);
  for (int j = 0; j < M; ++j) {
    const Mode& mode = modes[static_cast<std::size_t>(j)];
    Eigen::VectorXcd v(n1 + nz);
    v.head(n1) = mode.vector.head(n1);
    v.tail(nz) = mode.vector.tail(nz);
    res.modes.col(j) = v;
    const std::complex<double> s = mode.s;
    const double omega = std::abs(s.imag());
    res.eigenvalues.push_back(s * p.omega);
    res.real_part[j] = s.real() * p.omega;
    res.frequency_per_rev[j] = omega;
    res.frequency_hz[j] = omega * p.omega / two_pi;
    res.damping_ratio[j] = std::abs(s) > 0 ? -s.real() / std::abs(s) : 0.0;
    res.content[j] = mode.content;
    const ModeLabel named = label_mode(groups, v, omega, coords, kept);
    const std::string& label = named.label;
    const double rotating = named.rotating, nonrotating = named.nonrotating;
    const bool rotor_content = named.rotor_content;
    res.labels.push_back(label);
    res.frequency_rotating_per_rev[j] = rotating;
    res.frequency_nonrotating_per_rev[j] = nonrotating;
    res.frame.push_back(!coords.is_multiblade() && rotor_content ? "rotating" : "nonrotating");
  }
  return res;
}

}  // namespace rotorcraft::stability
