# HIL scenario for the SocketCAN checks (tests/vcan/shipsim_can_vm_test.sh): the S-175 straight at Fn 0.15,
# commanded only over CAN by a helm at source 0x23.
scenario:
  name: S-175 over CAN (vcan test)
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
  origin: {lat: 59.9 deg, lon: 10.7 deg}
