# A training session (docs/operating.md): the S-175 at Fn 0.15 off Oslo in a moderate short-crested sea, driven
# by a helm on CAN and by the instructor over DDS. No maneuver and no script: every order comes from the bridge
# (CAN) or the instructor (DDS: `shipsim instructor`, `shipsim console`, `shipsim station`).
scenario:
  name: S-175 training session
  ship: ../ships/s175.yaml
  dt: 0.01 s
  duration: 2 h
initial:
  froude_number: 0.15
  propeller: self_propulsion
  waves: {spectrum: jonswap, significant_height: 2 m, peak_period: 8 s, direction: 200 deg,
          spreading: 4, directions: 5, components: 40, seed: 1}
seakeeping:
  database: ../hydro/s175_veres.nc
can:
  source_address: 0x40
  accepted_sources: [0x23]             # the helm (shipsim helm's default source)
  watchdog: {timeout: 2 s, policy: hold_last}
  origin: {lat: 59.85 deg, lon: 10.6 deg}
dds:
  ship_id: s175
  state_rate: 50 Hz
