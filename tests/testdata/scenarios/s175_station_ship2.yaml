# The second ship of the instructor station's browser test (tests/station/station_browser_test.sh): the S-175 straight
# ahead at Fn 0.15 in calm water, from an origin 0.001 deg north and 0.002 deg east of s175_station.yaml's.
scenario:
  name: S-175, the second ship (station test)
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 60 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
can:
  source_address: 0x40
  accepted_sources: [0x23]
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.901 deg, lon: 10.702 deg}
