# S-175 container ship, condition A, with the SECOND coefficient set: the Son & Nomoto (SR108) transcription
# (../ships/s175_sr108_derived.yaml), for comparison with s175_turning_35_calm.yaml on ../ships/s175.yaml.
# Duration: long enough for > 800 deg of heading change (steady-turn indices need >= 720 deg).
scenario:
  name: s175_sr108_derived_turning_35_calm   # S-175 condition A, Fn 0.15: 35 deg turning circle to starboard, calm water
  ship: ../ships/s175_sr108_derived.yaml
  dt: 0.01 s
  duration: 2000 s

initial:
  froude_number: 0.15   # U = 0.15 sqrt(g L) = 6.215 m/s (Yasukawa / Seo & Kim validation speed)
  # The paper's 1.42 rps (Seo & Kim 2011) belongs to its Table 1 propeller (P/D 0.73). This file keeps S1's
  # K_T = 0.527 - 0.455 J, with which the self-propulsion rate at 6.215 m/s is 0.995 rps (J = 0.78); the rate is
  # found from the model's own surge balance.
  propeller: self_propulsion

maneuver:
  type: turning
  rudder_angle: 35 deg
  direction: starboard
