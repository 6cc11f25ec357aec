#pragma once
// The rotor's mean hub loads and flapping from one periodic solution: what the inflow
// iteration and the trim read (shaft axes, rotor coefficients C = F / (rho pi R^2 (Omega R)^2),
// moments / R; flap harmonics in rad).
namespace rotorcraft::rotor {

struct MeanLoads {
  double CT = 0, CH = 0, CY = 0, CQ = 0, CMx = 0, CMy = 0;  // shaft axes
  double CMx_aero = 0, CMy_aero = 0;                         // aerodynamic hub moments
  double beta0 = 0, beta1c = 0, beta1s = 0;
};

}  // namespace rotorcraft::rotor
