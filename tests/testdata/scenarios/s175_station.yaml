# The instructor station's browser test (tests/station/station_browser_test.sh): the S-175 straight ahead at Fn 0.15,
# heading north from 59.9N 10.7E, calm at the start; the reduced-order seakeeping on VERES's database, so that a sea
# state set from the page gives drift forces and motions. Orders come from the page only.
scenario:
  name: S-175 at the instructor station (browser test)
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 600 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
seakeeping:
  database: ../../../config/hydro/s175_veres.nc
can:
  source_address: 0x40
  accepted_sources: [0x23]
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.9 deg, lon: 10.7 deg}
