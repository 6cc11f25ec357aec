# An XV-15-like tiltrotor (issue 16, configuration example): two three-bladed gimballed
# proprotors at the wing tips, counter-rotating, tilting with aircraft.nacelle_angle_deg (90 deg
# helicopter mode, 0 airplane mode) about pivots at the wing tips. Not the XV-15's data set:
# the numbers marked [XV] are the values widely published for the XV-15 (e.g. M. D. Maisel et
# al., "The History of the XV-15 Tilt Rotor Research Aircraft", NASA SP-2000-4517), not checked
# here against a primary source; every other number is assumed (marked). Roll by differential
# collective, yaw by differential longitudinal cyclic, with the elevator, aileron and rudder on
# the same sticks (aircraft.mixing: tiltrotor, docs/theory/aircraft.md).
name: tiltrotor (XV-15-like, assumed data)
rotors:
  - name: right
    blades: 3                 # [XV]
    radius: 3.81              # m; [XV] diameter 25 ft
    rotation: counterclockwise  # assumed (the pair counter-rotates)
    tip_speed: 235.0          # m/s; [XV] 589 rpm in helicopter mode (517 rpm in airplane mode)
    hub:
      type: gimballed         # [XV] gimballed, stiff in plane
      precone_deg: 2.5        # [XV]
    blade:
      root_cutout_over_R: 0.10  # assumed
      chord: 0.356            # m; [XV] 14 in, solidity 3 c / (pi R) = 0.089
      twist_deg:              # assumed: the ideal twist atan(0.15 / r) from 0.1 R (48 deg to
                              # the tip), a hover-to-cruise compromise like the XV-15's
                              # nonlinear twist; values relative to the root (collective)
        r_over_R: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
        value: [0.0, 0.0, -19.44, -29.74, -35.75, -39.61, -42.27, -44.22, -45.69, -46.85, -47.78]
      airfoils: [{r_over_R: 0.0, table: naca0012}]  # simplified (the XV-15 has NACA 64-series
                                                     # sections; only naca0012 is built in)
      tip_loss: 0.97          # the project's standard value
      lock_number: 3.83       # assumed
    installation:
      position: [0.0, 4.9, -1.5]  # m, helicopter mode; assumed: hub 1.3 m above the pivot,
                                  # rotors 9.8 m apart ([XV] wing span 32.2 ft)
      nacelle_pivot: [0.0, 4.9, -0.2]  # m; assumed, at the wing tip
  - name: left
    blades: 3
    radius: 3.81
    rotation: clockwise
    tip_speed: 235.0
    hub: {type: gimballed, precone_deg: 2.5}
    blade:
      root_cutout_over_R: 0.10
      chord: 0.356
      twist_deg:
        r_over_R: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
        value: [0.0, 0.0, -19.44, -29.74, -35.75, -39.61, -42.27, -44.22, -45.69, -46.85, -47.78]
      airfoils: [{r_over_R: 0.0, table: naca0012}]
      tip_loss: 0.97
      lock_number: 3.83
    installation:
      position: [0.0, -4.9, -1.5]
      nacelle_pivot: [0.0, -4.9, -0.2]
aircraft:
  mass: 5897.0                # kg; [XV] gross weight 13,000 lb
  inertia: {Ixx: 69000.0, Iyy: 35000.0, Izz: 100000.0, Ixz: 0.0}  # kg m^2; assumed
  mixing: tiltrotor
  nacelle_angle_deg: 90.0     # helicopter mode
airframe:
  wing_body:                  # wing and fuselage together, assumed: wing area 15.7 m^2 ([XV]
                              # 169 ft^2), lift slope about 4.6 / rad with the fuselage, zero
                              # lift at -2 deg, stall near 14 deg; parasite f = 0.9 m^2; D/q at
                              # +-90 deg 18 m^2 (the wing in the rotors' downwash in hover: the
                              # download)
    position: [0.0, 0.0, -0.5]
    alpha_deg: [-90, -30, -10, 0, 10, 14, 20, 30, 90]
    lift_over_q: [0.0, -12.0, -7.0, 2.5, 12.0, 15.0, 12.0, 9.0, 0.0]
    drag_over_q: [18.0, 7.0, 1.2, 0.9, 1.3, 2.0, 4.0, 7.0, 18.0]
    pitch_moment_over_q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    roll_moment_over_q_per_aileron_deg: 0.5   # m^3/deg; assumed
    interference: [0.75, 0.75]  # K of [right, left] rotor; assumed: the wing partly under the
                              # rotors (a download of about 10 % of the weight in hover)
  horizontal_tail:            # assumed: 4.7 m^2, lift slope about 3.4 / rad, in the wing's
                              # downwash (d epsilon / d alpha = 0.4), set 3 deg nose down
    position: [-6.5, 0.0, -0.5]
    incidence_deg: -3.0
    downwash_factor: 0.4
    angle_deg: [-90, -20, 0, 20, 90]
    lift_over_q: [0.0, -4.0, 0.0, 4.0, 0.0]
    drag_over_q: [4.0, 0.6, 0.05, 0.6, 4.0]
    lift_over_q_per_control_deg: 0.08  # m^2/deg of elevator; assumed
  vertical_tail:              # assumed: twin fins together, 2.9 m^2
    position: [-6.5, 0.0, -1.5]
    angle_deg: [-90, -20, 0, 20, 90]
    lift_over_q: [0.0, -2.5, 0.0, 2.5, 0.0]
    drag_over_q: [2.5, 0.4, 0.03, 0.4, 2.5]
    lift_over_q_per_control_deg: 0.05  # m^2/deg of rudder; assumed
controls: {collective_deg: 54.0}  # deg at the root: the start of the trim (the thrust has a
                                  # stalled second branch at high collective; docs/theory/aircraft.md)
trim: {type: free_flight}
operating: {speed: 30.0}       # m/s, level flight in helicopter mode
