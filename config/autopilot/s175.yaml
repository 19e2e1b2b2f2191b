# The reference autopilot's gains for the S-175 container ship (config/ships/s175.yaml) at Fn 0.15 (6.2 m/s):
# `shipsim autopilot --gains config/autopilot/s175.yaml` (docs/autopilot.md). The law is rt_core/heading_pid.h:
#   order = -(kp e + ki * integral of e dt) - kd r, limited to +-max_rudder and moved at most max_rate per second,
# e the heading error (heading - set course, + bow to starboard), r the rate of turn from PGN 127251.
# Not from a publication: tuned by hand in this repository on the S-175 model itself, in the beam sea of
# tests/testdata/scenarios/s175_autopilot_beam.yaml (regular, H 3 m, lambda/L 1.0, from starboard), with the
# closed-loop host test tests/tools/autopilot_test.cc (hold 000, then a 30 deg change to starboard): a grid over kp
# 2-10, kd 40-160 s, ki 0.013-0.3 1/s. The scenario files' approach autopilot (kp 2, kd 50 s, ki 0.013 1/s) leaves
# ~4.5 deg of error in this sea (a standing rudder of ~12 deg needs either a large kp or a fast integral); kd/kp
# of ~12 s sets how fast the ship closes on a new course (the derivative brakes the swing), and the integral at
# kp/ki ~ 50 s removes the standing error within the 80 s before each steady window without overshoot. Result in
# simulated time: steady heading error RMS 0.37 deg, overshoot 0.46 deg, new course reached 76 s after the order.
autopilot:
  name: S-175 reference heading autopilot
  source: "tuned by hand on the S-175 model in this repository (tests/tools/autopilot_test.cc); not a published autopilot"
  kp: 8.0              # rad of rudder per rad of heading error (= deg per deg)
  ki: 0.15 1/s         # rad of rudder per rad s of integrated heading error (integral time kp / ki = 53 s)
  kd: 100 s            # rad of rudder per rad/s of rate of turn
  max_rudder: 25 deg   # |order| limit of the autopilot, below the steering gear's 35 deg
  max_rate: 2.3 deg/s  # |d order / dt| limit: the S-175 steering gear's own rate (2.32 deg/s)
