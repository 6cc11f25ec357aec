#include "core/solvers/airframe_vibration.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace rotorcraft::solvers {
namespace {
using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;

bool same_speed(const AircraftRotor& a, const AircraftRotor& b) {
  return std::abs(a.omega - b.omega) <= 1e-9 * a.omega;
}
}  // namespace

VibrationResponse vibration_response(const AircraftProblem& p, std::size_t i,
                                     const HubLoads& hub) {
  const AircraftRotor& ar = p.rotors[i];
  VibrationResponse r;
  r.rotor = ar.name;
  r.omega = ar.omega;
  std::vector<int> rows;
  for (Eigen::Index h = 0; h < hub.harmonic_numbers.size(); ++h)
    if (hub.harmonic_numbers[h] > 0) rows.push_back(static_cast<int>(h));
  const auto H = static_cast<Eigen::Index>(rows.size());
  const auto K = static_cast<Eigen::Index>(p.modes.size());
  r.harmonics.resize(H);
  r.hub_loads = Eigen::MatrixXcd::Zero(H, 6);
  r.modal = Eigen::MatrixXcd::Zero(H, K);
  r.hub_motion = Eigen::MatrixXcd::Zero(H, 6);
  r.mast_pitch = Eigen::MatrixXcd::Zero(H, 2);
  // The hub reactions are coefficients in the aircraft's shaft axes (y to the right for either
  // sense of rotation; CQ the torque): to SI, then to body axes (S^T: S is a rotation).
  const double OR = ar.omega * ar.radius;
  const double Fs = p.density * pi * ar.radius * ar.radius * OR * OR;
  const Eigen::Matrix3d St = ar.shaft_from_body.transpose();
  for (Eigen::Index k = 0; k < H; ++k) {
    const Eigen::Index h = rows[static_cast<std::size_t>(k)];
    r.harmonics[k] = hub.harmonic_numbers[h];
    // c cos(n psi) + s sin(n psi) = Re((c - i s) e^{i n psi}), psi = omega t + offset: in the
    // aircraft's time the amplitude carries e^{i n offset}.
    const cd phase = std::polar(1.0, hub.harmonic_numbers[h] * ar.azimuth_offset);
    Eigen::Matrix<cd, 6, 1> c;
    for (int j = 0; j < 6; ++j)
      c[j] = phase * cd(hub.harmonics_cos(h, j), -hub.harmonics_sin(h, j));
    const Eigen::Matrix<cd, 3, 1> F(Fs * c[0], Fs * c[1], Fs * c[2]);
    const Eigen::Matrix<cd, 3, 1> M(Fs * ar.radius * c[3], Fs * ar.radius * c[4],
                                    -ar.mirror * Fs * ar.radius * c[5]);
    r.hub_loads.block(k, 0, 1, 3) = (St.cast<cd>() * F).transpose();
    r.hub_loads.block(k, 3, 1, 3) = (St.cast<cd>() * M).transpose();
  }
  // Modal equation per harmonic: q = phi_hub . F / (M (w_k^2 - w^2 + 2 i zeta w_k w)).
  for (Eigen::Index m = 0; m < K; ++m) {
    const aircraft::AirframeMode& mode = p.modes[static_cast<std::size_t>(m)];
    const aircraft::Vector6d& phi = mode.hub_shape[i];
    for (Eigen::Index k = 0; k < H; ++k) {
      const cd Q = phi.cast<cd>().dot(r.hub_loads.row(k).transpose());  // dot: no conjugate
      r.modal(k, m) = aircraft::modal_response(mode, r.harmonics[k] * ar.omega, Q);
    }
    for (const auto& [name, shape] : mode.point_shape) {
      auto it = std::find(r.points.begin(), r.points.end(), name);
      if (it == r.points.end()) {
        r.points.push_back(name);
        r.point_acceleration.push_back(Eigen::MatrixXcd::Zero(H, 3));
        it = r.points.end() - 1;
      }
      auto& acc = r.point_acceleration[static_cast<std::size_t>(it - r.points.begin())];
      for (Eigen::Index k = 0; k < H; ++k) {
        const double w = r.harmonics[k] * ar.omega;
        acc.row(k) += (-w * w * r.modal(k, m)) * shape.cast<cd>().transpose();
      }
    }
  }
  return r;
}

std::shared_ptr<const rotor::HubVibration> hub_vibration(
    const AircraftProblem& p, std::size_t i, const std::vector<VibrationResponse>& responses,
    VibrationResponse& report) {
  const AircraftRotor& ar = p.rotors[i];
  if (ar.vibration_feedback == rotor::VibrationFeedback::none || p.modes.empty()) return nullptr;
  const VibrationResponse& own = responses[i];
  auto out = std::make_shared<rotor::HubVibration>();
  const Eigen::Matrix3d& S = ar.shaft_from_body;
  const double m = ar.mirror;
  for (Eigen::Index k = 0; k < own.harmonics.size(); ++k) {
    const int n = own.harmonics[k];
    // The modal amplitudes at this harmonic: this rotor's part, and with `all` the parts of the
    // rotors turning at its speed at the same harmonic (a multiple of both blade numbers).
    Eigen::VectorXcd q = own.modal.row(k).transpose();
    if (ar.vibration_feedback == rotor::VibrationFeedback::all)
      for (std::size_t j = 0; j < responses.size(); ++j) {
        if (j == i || !same_speed(ar, p.rotors[j])) continue;
        const auto& rj = responses[j];
        for (Eigen::Index l = 0; l < rj.harmonics.size(); ++l)
          if (rj.harmonics[l] == n) q += rj.modal.row(l).transpose();
      }
    Eigen::Matrix<std::complex<double>, 6, 1> x = Eigen::Matrix<std::complex<double>, 6, 1>::Zero();
    std::complex<double> d1c = 0.0, d1s = 0.0;
    for (std::size_t mode = 0; mode < p.modes.size(); ++mode) {
      const auto& md = p.modes[mode];
      x += q[static_cast<Eigen::Index>(mode)] * md.hub_shape[i].cast<std::complex<double>>();
      d1c -= q[static_cast<Eigen::Index>(mode)] * md.mast_pitch_cos[i];
      d1s -= q[static_cast<Eigen::Index>(mode)] * md.mast_pitch_sin[i];
    }
    report.hub_motion.row(k) = x.transpose();
    report.mast_pitch(k, 0) = d1c;
    report.mast_pitch(k, 1) = d1s;
    // To the rotor's analysis frame: shaft axes (S: a rotation), y mirrored for a clockwise
    // rotor (a polar vector's y, an axial vector's x and z change sign), the linear part / R.
    const Eigen::Matrix<std::complex<double>, 3, 1> lin = S.cast<std::complex<double>>() * x.head<3>();
    const Eigen::Matrix<std::complex<double>, 3, 1> ang = S.cast<std::complex<double>>() * x.tail<3>();
    // In the rotor's own azimuth psi = omega t + offset: Re(X e^{i n omega t}) = Re(X
    // e^{-i n offset} e^{i n psi}).
    const std::complex<double> to_rotor = std::polar(1.0, -n * ar.azimuth_offset);
    rotor::HubVibration::Amplitude a;
    a << lin[0] / ar.radius, m * lin[1] / ar.radius, lin[2] / ar.radius, m * ang[0], ang[1],
        m * ang[2], d1c, d1s;
    a *= to_rotor;
    out->harmonics.push_back(n);
    out->amplitude.push_back(a);
  }
  return out;
}

Eigen::VectorXd modal_vector(const std::vector<VibrationResponse>& r) {
  Eigen::Index n = 0;
  for (const auto& v : r) n += 2 * v.modal.size();
  Eigen::VectorXd x(n);
  Eigen::Index k = 0;
  for (const auto& v : r)
    for (Eigen::Index j = 0; j < v.modal.size(); ++j) {
      x[k++] = v.modal.data()[j].real();
      x[k++] = v.modal.data()[j].imag();
    }
  return x;
}

std::vector<VibrationResponse> with_modal(std::vector<VibrationResponse> r,
                                          const Eigen::VectorXd& x) {
  Eigen::Index k = 0;
  for (auto& v : r)
    for (Eigen::Index j = 0; j < v.modal.size(); ++j, k += 2)
      v.modal.data()[j] = {x[k], x[k + 1]};
  return r;
}

Eigen::VectorXd VibrationFixedPoint::step(const Eigen::VectorXd& x, const Eigen::VectorXd& f) {
  const Eigen::Index n = x.size();
  if (H_.rows() != n) {
    H_ = -Eigen::MatrixXd::Identity(n, n);
    have_last_ = false;
  }
  if (have_last_) {
    const Eigen::VectorXd dx = x - x_last_, df = f - f_last_;
    const Eigen::VectorXd Hdf = H_ * df;
    const double denom = dx.dot(Hdf);
    if (std::abs(denom) > 1e-14 * dx.norm() * Hdf.norm())
      H_ += (dx - Hdf) * (dx.transpose() * H_) / denom;
  }
  x_last_ = x;
  f_last_ = f;
  have_last_ = true;
  return x - H_ * f;
}

}  // namespace rotorcraft::solvers
