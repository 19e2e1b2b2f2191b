# SR108, Son & Nomoto condition B (MSS container.m model; ../ships/sr108.yaml). container.m itself clips the rudder at
# 10 deg; angles above that extrapolate the identified model.
# Duration: long enough for > 800 deg of heading change (steady-turn indices need >= 720 deg).
scenario:
  name: sr108_turning_35_calm   # SR108 condition B (Son & Nomoto), 7.3 m/s: 35 deg turning circle to starboard, calm water
  ship: ../ships/sr108.yaml
  dt: 0.01 s
  duration: 2000 s

initial:
  speed: 7.3 m/s          # MSS example speed (S3 exRRD2/exRRD3: u0 = 7.3 m/s at n = 70 rpm)
  # self-propulsion at 7.3 m/s with S1's coefficients is 1.16 rps = 69.7 rpm, consistent with S3's 70 rpm
  propeller: self_propulsion

maneuver:
  type: turning
  rudder_angle: 35 deg
  direction: starboard
