# The first own ship of the two-ship exercise test (tests/tools/exercise_netns_test.sh): the S-175 straight ahead
# at Fn 0.15 in calm water from 59.9 N 10.7 E.
scenario:
  name: S-175, own1 of the two-ship exercise test
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 120 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
can:
  source_address: 0x40
  accepted_sources: [0x23]
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.9 deg, lon: 10.7 deg}
