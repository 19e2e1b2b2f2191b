# KVLCC2 full scale, MMG standard 3-DOF (../ships/kvlcc2.yaml).
# Duration: long enough for at least 5 rudder executes (first order + 4 reversals) and the period.
scenario:
  name: kvlcc2_zigzag_10_10   # KVLCC2 full scale, 15.5 kn: 10/10 zig-zag, first rudder to starboard
  ship: ../ships/kvlcc2.yaml
  dt: 0.01 s
  duration: 1500 s

initial:
  speed: 7.974 m/s        # 15.5 kn (x 0.5144), Fn 0.142: SIMMAN 2008/2020 approach speed
  # MMG standard / SIMMAN: constant propeller rate at the self-propulsion point of the approach speed. With this
  # coefficient set that is about 1.75 rps (105 rpm); the Froude-scaled literature rate 17.95/sqrt(45.714) = 2.65 rps
  # is NOT the self-propulsion point of these coefficients (see docs/ship_data.md).
  propeller: self_propulsion

maneuver:
  type: zigzag
  rudder_angle: 10 deg
  heading_change: 10 deg
  direction: starboard
