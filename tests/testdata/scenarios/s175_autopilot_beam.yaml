# HIL scenario for the reference autopilot (tests/vcan/shipsim_autopilot_vm_test.sh, tests/tools/autopilot_test.cc):
# the S-175 at Fn 0.15 heading north in regular beam waves from the east (lambda/L 1.0, H 3 m), no rudder program:
# the rudder is ordered only over CAN, by `shipsim autopilot` at source 0x23. The mean wave drift yaw moment turns
# the unsteered ship away (docs/validation.md), so holding the course takes a standing rudder and integral action.
scenario:
  name: S-175 autopilot in beam seas (vcan test)
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 200 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
  waves: {height: 3 m, wavelength_ratio: 1.0, direction: 90 deg}
seakeeping:
  database: ../../../config/hydro/s175_veres.nc
can:
  source_address: 0x40
  accepted_sources: [0x23]
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.9 deg, lon: 10.7 deg}
