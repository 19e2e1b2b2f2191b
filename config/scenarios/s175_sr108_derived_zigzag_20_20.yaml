# S-175 container ship, condition A, with the SECOND coefficient set: the Son & Nomoto (SR108) transcription
# (../ships/s175_sr108_derived.yaml), for comparison with s175_zigzag_20_20.yaml on ../ships/s175.yaml.
# Duration: long enough for at least 5 rudder executes (first order + 4 reversals) and the period.
scenario:
  name: s175_sr108_derived_zigzag_20_20   # S-175 condition A, Fn 0.15: 20/20 zig-zag, first rudder to starboard
  ship: ../ships/s175_sr108_derived.yaml
  dt: 0.01 s
  duration: 1200 s

initial:
  froude_number: 0.15   # U = 0.15 sqrt(g L) = 6.215 m/s (Yasukawa / Seo & Kim validation speed)
  # The paper's 1.42 rps (Seo & Kim 2011) belongs to its Table 1 propeller (P/D 0.73). This file keeps S1's
  # K_T = 0.527 - 0.455 J, with which the self-propulsion rate at 6.215 m/s is 0.995 rps (J = 0.78); the rate is
  # found from the model's own surge balance.
  propeller: self_propulsion

maneuver:
  type: zigzag
  rudder_angle: 20 deg
  heading_change: 20 deg
  direction: starboard
