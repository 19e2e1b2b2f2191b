# S-175 container ship, condition A (MMG + roll; ../ships/s175.yaml: Table 1 propeller and rudder, Kijima-estimated
# hull derivatives). s175_sr108_derived_*.yaml run the same manoeuvre on the SR108-derived second coefficient set.
# Duration: long enough for > 800 deg of heading change (steady-turn indices need >= 720 deg).
scenario:
  name: s175_turning_35_calm   # S-175 condition A, Fn 0.15: 35 deg turning circle to starboard, calm water
  ship: ../ships/s175.yaml
  dt: 0.01 s
  duration: 2000 s

initial:
  froude_number: 0.15   # U = 0.15 sqrt(g L) = 6.215 m/s (Yasukawa / Seo & Kim validation speed)
  # The paper states 1.42 rps (Seo & Kim 2011; S5 model 10.05 rps at 1/50). s175.yaml carries its Table 1 propeller
  # (D 6.507 m, P/D 0.73, Wageningen B-series K_T), with which the self-propulsion rate at 6.215 m/s is 1.312 rps
  # (J = 0.59; the 1/50 model self-propels against a higher, model-scale friction: docs/ship_data.md 1.3). The rate is
  # found from the model's own surge balance, not set to 1.42 rps.
  propeller: self_propulsion

maneuver:
  type: turning
  rudder_angle: 35 deg
  direction: starboard
