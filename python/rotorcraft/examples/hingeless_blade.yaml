# A four-bladed hingeless rotor with an elastic blade, for the blade modes (rc.modes,
# rc.fan_plot; seed Part I section 2.3). Representative values, assumed here (not a particular
# helicopter): R = 4.9 m, 425 rpm (tip speed 218 m/s), chord 0.27 m, -8 deg linear twist; a
# stiff root section (0 - 0.1 R: 5 x the bending stiffness, 2.5 x the mass) and a uniform blade
# outboard: 6 kg/m, EI_flap 1.2e4 N m^2, EI_lag 2.0e5 N m^2, GJ 2.5e4 N m^2, polar inertia
# 0.1 kg m. The blade is cantilevered at the 0.05 R hub (rotor.hub.flap_hinge_over_R: the stiff
# hub's offset). At 8 deg collective the first lag mode is 0.91 / rev (soft in plane), the
# first flap mode 1.13 / rev, the second flap 2.9 / rev and the first (nonrotating) torsion
# 4.0 / rev.
name: hingeless rotor, elastic blade (modes)
rotor:
  blades: 4
  radius: 4.9               # m
  rotation: counterclockwise
  rpm: 425.0
  hub:
    type: hingeless
    flap_hinge_over_R: 0.05
    lag_hinge_over_R: 0.05
  blade:
    root_cutout_over_R: 0.2
    chord: 0.27             # m
    twist_deg: -8.0
    airfoils: [{r_over_R: 0.0, table: naca0012}]
    tip_loss: 0.97
    structure:
      r_over_R:        [0.0, 0.1, 0.1, 1.0]
      mass_per_length: [15.0, 15.0, 6.0, 6.0]          # kg/m
      EI_flap:         [6.0e4, 6.0e4, 1.2e4, 1.2e4]    # N m^2
      EI_lag:          [1.0e6, 1.0e6, 2.0e5, 2.0e5]    # N m^2
      GJ:              [1.25e5, 1.25e5, 2.5e4, 2.5e4]  # N m^2
      polar_inertia:   [0.25, 0.25, 0.1, 0.1]          # kg m
    modes: {bending: 4, torsion: 1}
operating:
  advance_ratio: 0.0
inflow:
  model: uniform
trim:
  type: none
controls:
  collective_deg: 8.0
