# The soak test's session (tests/tools/soak_test.sh, bench/soak_realtime.sh): the S-175 at Fn 0.15 for an hour
# in a short-crested JONSWAP sea with the reduced-order seakeeping, steered over CAN by a helm (a replayed log,
# tests/tools/soak_helm_log.py), publishing on DDS; the sea state changes twice (ramped) on the way.
scenario:
  name: S-175 soak, one hour in waves over CAN and DDS
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 3600 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
  waves: {spectrum: jonswap, significant_height: 2.5 m, peak_period: 9 s, gamma: 3.3, direction: 30 deg,
          spreading: 4, directions: 5, components: 40, seed: 7}
seakeeping:
  database: ../../../config/hydro/s175_veres.nc
script:
  - t: 1200 s
    waves: {height: 3 m, period: 10 s, direction: 90 deg}
  - t: 2400 s
    waves: {spectrum: pierson_moskowitz, significant_height: 3 m, peak_period: 10 s, direction: 200 deg}
can:
  source_address: 0x40
  accepted_sources: [0x23]
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.9 deg, lon: 10.7 deg}
dds:
  ship_id: soak
  state_rate: 50 Hz
