# CI-size live panel coupling (tests/tools/run_panel_test.sh, the CPU-dispatch test): the S-175 turning in head
# waves lambda/L 0.7 as config/scenarios/s175_turning_35_head_07_panel.yaml, on a coarse mesh and a small free
# surface, 60 s with the execute at 20 s. Not a validation case: the numbers are not converged.
scenario:
  name: s175_panel_small   # S-175, Fn 0.15, 35 deg starboard, head waves lambda/L 0.7, H 3.5 m, live panel
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 60 s

initial:
  froude_number: 0.15   # U = 0.15 sqrt(g L) = 6.215 m/s
  # the calm-water self-propulsion rate at Fn 0.15 (see s175_turning_35_calm.yaml: not the paper's 1.42 rps, whose
  # propeller is not public); held through the approach and the turn
  propeller: self_propulsion
  waves: {height: 3.5 m, wavelength_ratio: 0.7, direction: 0 deg}

seakeeping:
  # VERES strip theory, S-175 at T 9.5 m, forward speeds 0-20 kn, with the mean drift coefficients (docs/validation.md)
  database: ../../../config/hydro/s175_veres.nc
  # the live coupling (docs/live_coupling.md): the panel solver on the loop's worker, fed the ship's track every
  # worker period; its running-mean drift replaces the table's once warmed up (the table stays the fallback)
  panel:
    time_step: 0.1 s
    panels: 16                      # a coarse hull (CI size; not converged)
    panels_per_wavelength: 6
    panels_per_short_wavelength: 0
    domain_wavelengths: 1.2
    beach_wavelengths: 0.6
    min_domain: 60 m
    ramp_periods: 2
    blend_time: 4 s

maneuver:
  type: turning
  rudder_angle: 35 deg
  direction: starboard
  execute: wave_trough_midship   # the first trough at midship after the approach
  execute_time: 20 s             # a short approach: the turn starts while the panel solver is fading in
  # Heading hold on the approach, so that the waves meet the ship at the intended angle at the execute (in beam seas
  # the mean drift yaw moment otherwise turns the unsteered ship 25 deg off in 100 s; holding it there takes about
  # 22 deg of rudder at lambda/L 0.7, so the limit is the full 35 deg). Gains chosen by hand for a
  # well-damped response (closed loop about 0.05 rad/s, damping ratio 0.8) on a Nomoto model K' = T' = 2 (K = 0.071
  # 1/s, T = 56 s at 6.2 m/s), typical of a container ship; an assumption, not a source's autopilot.
  approach_autopilot: {kp: 2.0, kd: 50 s, ti: 150 s, max_rudder: 35 deg}
