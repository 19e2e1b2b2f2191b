# S-175 container ship, condition A (../ships/s175.yaml): straight running at the calm-water self-propulsion rate for
# Fn 0.15 in regular head seas (waves FROM the initial heading, north: chi = 180 deg), lambda/L 1.0, H 3.5 m (H/L =
# 0.02). The propeller rate is held, so the speed settles where thrust balances the calm resistance plus the mean wave
# drift (added resistance) of the database: the speed loss of docs/validation.md, checked there by hand against
# VERES's sigma_X (../shared/reference/s175_reference.md 5.4). No maneuver: run with:
#   shipsim run config/scenarios/s175_straight_head_10.yaml --deterministic --speed max --no-dds --trace FILE
scenario:
  name: s175_straight_head_10   # S-175, Fn 0.15 approach, straight, head waves lambda/L 1.0, H 3.5 m
  ship: ../ships/s175.yaml
  dt: 0.01 s
  duration: 2000 s   # several surge time constants: the speed has settled well before the end

initial:
  froude_number: 0.15   # U = 0.15 sqrt(g L) = 6.215 m/s at the start, the calm-water self-propulsion point
  propeller: self_propulsion
  waves: {height: 3.5 m, wavelength_ratio: 1.0, direction: 0 deg}

seakeeping:
  # VERES strip theory with the mean drift coefficients (docs/validation.md)
  database: ../hydro/s175_veres.nc
