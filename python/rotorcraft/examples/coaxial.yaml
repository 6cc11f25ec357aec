# A coaxial helicopter (issue 16, configuration example, beyond the seed): two UH-60A-like
# rotors (the main rotor of the uh60a example, its sources in docs/examples/uh60a.md) on one
# shaft line 1.5 m (0.18 R) apart, counter-rotating. Not a specific aircraft: the spacing, mass,
# inertia and interference factors are assumed (each marked). The lower rotor works in the
# upper rotor's wake (K = 1: the upper's induced velocity as at its disk; the upper sees none in
# hover, the lower's wake being downstream, C = 0; with vortex wakes the wakes' velocity at the
# blades is used instead, docs/theory/aircraft.md). Yaw is trimmed by differential collective
# (the torque split) and the cyclic acts on both rotors (aircraft.mixing: coaxial).
name: coaxial (two UH-60A-like rotors, assumed layout)
rotors:
  - name: upper
    blades: 4                 # source: [GH] NB = 4
    radius: 8.1778            # m; source: [GH] R = 26.83 ft
    rotation: counterclockwise  # seen from above
    tip_speed: 220.80         # m/s; source: [GH] Omega = 27.0 rad/s (258 rpm): 27.0 x 8.1778
    hub:
      type: articulated       # source: [GH] flap and lag at one elastomeric-bearing hinge
      flap_hinge_over_R: 0.0466   # source: [GH] HOFFSET = 1.25 ft, 1.25 / 26.83
      lag_hinge_over_R: 0.0466    # source: [GH] the same hinge (coincident flap and lag)
      lag_damper: 12900.0     # N m s/rad; derived (uncertain): [GH]'s linear damper CLAG = 1500
                              # times its damper geometry (rate 8.72 in/rad, arm 0.726 ft) as
                              # J-GenHel codes it = 9,500 ft lb s/rad (about 40 % of critical
                              # lag damping); 1,070 if CLAG is per ft/s as its comment says.
                              # Used only with the lag degree of freedom (`lag: true`); [GH]
                              # also has a lag spring KLAG = 15,060 ft lb/rad = 20,400 N m/rad
      precone_deg: 0.0        # articulated hub: no precone
    blade:
      root_cutout_over_R: 0.130   # source: [GH] hinge 1.25 ft + SPAR 2.25 ft to the first
                                  # aerodynamic segment: 3.50 / 26.83
      chord: 0.5273           # m; source: [GH] CHORDR = CHORDT = 1.73 ft (rectangular);
                              # solidity 4 c / (pi R) = 0.0821 ([SH] SOL = 0.0821)
      twist_deg:              # source: [GH] TWISTTABTHET, nonlinear, 0 inboard (collective is
                              # the root pitch); tip reversal at 1.0 kept as given
        r_over_R: [0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
                   0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
        value: [0.0, 0.0, 0.0, 0.0, -0.15, -0.95, -1.80, -2.75, -3.55, -4.40, -5.30,
                -6.15, -7.10, -7.90, -8.80, -9.65, -10.30, -10.75, -12.30, -13.10, -10.90]
      airfoils: [{r_over_R: 0.0, table: naca0012}]  # simplified: the UH-60A blade has SC1095
                              # (root, tip) and SC1094 R8 (mid-span) sections; [GH] uses its
                              # own tables for them; only naca0012 is built in
      tip_loss: 0.97          # the project's standard value (assumed)
      lock_number: 8.07       # gamma = rho a c R^4 / I_b = 1.225 x 5.73 x 0.5273 x 8.1778^4
                              # / 2050.8; I_b = 1512.6 slug ft^2 about the flap hinge [GH]
                              # (blade 256.9 lb [GH]); [SH] GAMMA = 8.0755 at 0.002378 slug/ft^3
    installation:
      position: [0.0, 0.0, -2.5]   # m from the c.g.; assumed
      shaft_tilt_deg: -3.0         # assumed, as the uh60a main rotor
      interference: [0.0, 1.0]     # the lower rotor's wake: downstream of this disk (C = 0)
  - name: lower
    blades: 4                 # source: [GH] NB = 4
    radius: 8.1778            # m; source: [GH] R = 26.83 ft
    rotation: clockwise     # opposite to the upper rotor: the torques cancel
    tip_speed: 220.80         # m/s; source: [GH] Omega = 27.0 rad/s (258 rpm): 27.0 x 8.1778
    hub:
      type: articulated       # source: [GH] flap and lag at one elastomeric-bearing hinge
      flap_hinge_over_R: 0.0466   # source: [GH] HOFFSET = 1.25 ft, 1.25 / 26.83
      lag_hinge_over_R: 0.0466    # source: [GH] the same hinge (coincident flap and lag)
      lag_damper: 12900.0     # N m s/rad; derived (uncertain): [GH]'s linear damper CLAG = 1500
                              # times its damper geometry (rate 8.72 in/rad, arm 0.726 ft) as
                              # J-GenHel codes it = 9,500 ft lb s/rad (about 40 % of critical
                              # lag damping); 1,070 if CLAG is per ft/s as its comment says.
                              # Used only with the lag degree of freedom (`lag: true`); [GH]
                              # also has a lag spring KLAG = 15,060 ft lb/rad = 20,400 N m/rad
      precone_deg: 0.0        # articulated hub: no precone
    blade:
      root_cutout_over_R: 0.130   # source: [GH] hinge 1.25 ft + SPAR 2.25 ft to the first
                                  # aerodynamic segment: 3.50 / 26.83
      chord: 0.5273           # m; source: [GH] CHORDR = CHORDT = 1.73 ft (rectangular);
                              # solidity 4 c / (pi R) = 0.0821 ([SH] SOL = 0.0821)
      twist_deg:              # source: [GH] TWISTTABTHET, nonlinear, 0 inboard (collective is
                              # the root pitch); tip reversal at 1.0 kept as given
        r_over_R: [0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
                   0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
        value: [0.0, 0.0, 0.0, 0.0, -0.15, -0.95, -1.80, -2.75, -3.55, -4.40, -5.30,
                -6.15, -7.10, -7.90, -8.80, -9.65, -10.30, -10.75, -12.30, -13.10, -10.90]
      airfoils: [{r_over_R: 0.0, table: naca0012}]  # simplified: the UH-60A blade has SC1095
                              # (root, tip) and SC1094 R8 (mid-span) sections; [GH] uses its
                              # own tables for them; only naca0012 is built in
      tip_loss: 0.97          # the project's standard value (assumed)
      lock_number: 8.07       # gamma = rho a c R^4 / I_b = 1.225 x 5.73 x 0.5273 x 8.1778^4
                              # / 2050.8; I_b = 1512.6 slug ft^2 about the flap hinge [GH]
                              # (blade 256.9 lb [GH]); [SH] GAMMA = 8.0755 at 0.002378 slug/ft^3
    installation:
      position: [0.0, 0.0, -1.0]   # m; assumed: 1.5 m below the upper hub
      shaft_tilt_deg: -3.0
      interference: [1.0, 0.0]     # K of the upper rotor's induced velocity at this hub;
                                   # assumed 1: the wake 0.18 R below the upper disk has not
                                   # contracted much
aircraft:
  mass: 14515.0               # kg; assumed: twice the uh60a's 7257.5 kg (one rotor each)
  inertia: {Ixx: 12600.0, Iyy: 60000.0, Izz: 50000.0, Ixz: 0.0}  # kg m^2; assumed
  mixing: coaxial
airframe:
  wing_body:                  # the uh60a's fuselage tables scaled by 1.5 (assumed): f = 4.88 m^2
    position: [0.0, 0.0, 0.4]
    alpha_deg: [-90, -60, -40, -30, -20, -15, -10, -5, 0, 5, 10, 15, 20, 30, 40, 60, 90]
    lift_over_q: [0.0, -1.299, -1.478, -1.299, -0.965, -0.750, -0.513, -0.261, 0.0,
                  0.261, 0.513, 0.750, 0.965, 1.299, 1.478, 1.299, 0.0]
    drag_over_q: [40.88, 28.27, 14.44, 9.383, 6.324, 5.507, 5.072, 4.907, 4.883,
                  4.907, 5.072, 5.507, 6.324, 9.383, 14.44, 28.27, 40.88]
    pitch_moment_over_q: [0.0, -20.78, -23.64, -20.78, -15.43, -12.0, -8.208, -4.167, 0.0,
                          4.167, 8.208, 12.0, 15.43, 20.78, 23.64, 20.78, 0.0]
    beta_deg: [-90, -60, -40, -30, -20, -15, -10, -5, 0, 5, 10, 15, 20, 30, 40, 60, 90]
    side_force_over_q: [30.0, 22.5, 12.40, 7.5, 3.51, 2.01, 0.905, 0.228, 0.0,
                        -0.228, -0.905, -2.01, -3.51, -7.5, -12.40, -22.5, -30.0]
    roll_moment_over_q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                         0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    yaw_moment_over_q: [0.0, 19.49, 22.16, 19.49, 14.46, 11.25, 7.695, 3.908, 0.0,
                        -3.908, -7.695, -11.25, -14.46, -19.49, -22.16, -19.49, 0.0]
trim: {type: free_flight}
operating: {speed: 40.0}       # m/s, level flight
