# The second own ship of the two-ship exercise test (tests/tools/exercise_netns_test.sh): the S-175 straight ahead
# at Fn 0.10 (slower than own1) in calm water from 59.91 N 10.72 E, about 1.1 km north and 1.1 km east of own1's
# origin: own1 overtakes it with a CPA of about the east offset.
scenario:
  name: S-175, own2 of the two-ship exercise test
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 120 s
initial:
  froude_number: 0.10
  propeller: self_propulsion
can:
  source_address: 0x40
  accepted_sources: [0x23]
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.91 deg, lon: 10.72 deg}
