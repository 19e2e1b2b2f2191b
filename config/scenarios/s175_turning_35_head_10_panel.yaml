# The source paper's case of s175_turning_35_head_10.yaml (read it for the ship, the sea and the maneuver)
# with the live panel coupling of issue #15: the same keys plus seakeeping.panel.
# S-175 container ship, condition A (../ships/s175.yaml): the source paper's 35 deg starboard turn at Fn 0.15 in regular
# head waves, lambda/L 1.0, H 3.5 m (H/L = 0.02; Seo & Kim, IWWWFB 2011, section 3 and Figs. 4-6).
# The ship starts heading north (the initial heading, 0 deg); the waves come
# from ahead at the execute (chi = 180 deg): FROM = the initial heading, north.
# wavelength 175.0 m, period 10.587 s (deep water, g 9.81). The rudder is put over at the first passage of a
# wave trough at midship after a 600 s approach at the calm-water self-propulsion rate (the speed settles to its
# in-waves value meanwhile); then 2000 s of turning as in s175_turning_35_calm.yaml (> 720 deg of heading change,
# so the drift between 360 and 720 deg is measured).
scenario:
  name: s175_turning_35_head_10_panel   # S-175, Fn 0.15, 35 deg starboard, head waves lambda/L 1.0, H 3.5 m, panel
  ship: ../ships/s175.yaml
  dt: 0.01 s
  duration: 2600 s

initial:
  froude_number: 0.15   # U = 0.15 sqrt(g L) = 6.215 m/s
  # the calm-water self-propulsion rate at Fn 0.15 (see s175_turning_35_calm.yaml: not the paper's 1.42 rps, whose
  # propeller is not public); held through the approach and the turn
  propeller: self_propulsion
  waves: {height: 3.5 m, wavelength_ratio: 1.0, direction: 0 deg}

# The panel solver's answer to the request of tick k is applied at tick k + 10 (one worker period): at k + 5 a few
# answers in a thousand came late in real time on the 2-core development VM (bench/live_coupling.sh, 2026-12-24:
# 4 of 1,199 at L = 5, none at L = 10); a deterministic run waits for it either way.
loop: {worker_period: 10, worker_latency: 10}

seakeeping:
  # The table model the panel solver is blended with, and its fallback where the solver has no answer (warming up,
  # tau near 1/4): the panel solver's own database on the same mesh (config/hydro/README.md; 0 and Fn 0.15, 8
  # directions, lambda/L 0.5-1.6), so that this live case and the table case on that database differ only in the
  # coupling. The VERES table case is s175_turning_35_<case>.yaml.
  database: ../hydro/s175_panel.nc
  # The live coupling (docs/live_coupling.md): the time-domain Rankine panel solver on the loop's worker, fed the
  # ship's track every worker period (0.1 s); once warmed up (4 encounter periods of ramp and one of running mean)
  # its drift of the source paper's eq. (9) replaces the table's over blend_time, the table staying the fallback.
  # The mesh and free surface of config/hydro/s175_panel.nc, the panel solver's own database (820 hull panels, 12
  # free-surface panels per incident wavelength and 2 per shortest wave at Fn 0.15, 2 wavelengths with a
  # 1-wavelength beach), so that this live case and the table case on that database differ only in the coupling.
  # `shipsim maneuver --no-panel` / `shipsim run --no-panel` run the same case on the table alone.
  panel:
    time_step: 0.1 s
    panels: 40
    panels_per_wavelength: 12
    panels_per_short_wavelength: 2
    domain_wavelengths: 2
    beach_wavelengths: 1

maneuver:
  type: turning
  rudder_angle: 35 deg
  direction: starboard
  execute: wave_trough_midship   # the first trough at midship after the approach
  execute_time: 600 s            # the approach (straight running) before the execute
  # Heading hold on the approach, so that the waves meet the ship at the intended angle at the execute (in beam seas
  # the mean drift yaw moment otherwise turns the unsteered ship 25 deg off in 100 s; holding it there takes about
  # 22 deg of rudder at lambda/L 0.7, so the limit is the full 35 deg). Gains chosen by hand for a
  # well-damped response (closed loop about 0.05 rad/s, damping ratio 0.8) on a Nomoto model K' = T' = 2 (K = 0.071
  # 1/s, T = 56 s at 6.2 m/s), typical of a container ship; an assumption, not a source's autopilot.
  approach_autopilot: {kp: 2.0, kd: 50 s, ti: 150 s, max_rudder: 35 deg}
