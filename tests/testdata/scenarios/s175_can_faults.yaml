# Fault scenario for the SocketCAN fault checks (tests/vcan/shipsim_can_faults_vm_test.sh): the S-175 straight at
# Fn 0.15 on a bus with a helm at 0x23 and a second known node at 0x30 whose telegraph orders are obeyed but whose
# rudder orders are not (can.allow_sources). The watchdog is long: the faults must not be hidden by a trip.
scenario:
  name: S-175 over CAN with faults (vcan test)
  ship: ../../../config/ships/s175.yaml
  dt: 0.01 s
  duration: 60 s
initial:
  froude_number: 0.15
  propeller: self_propulsion
can:
  source_address: 0x40
  accepted_sources: [0x23, 0x30]
  allow_sources:
    127245: [0x23]   # the rudder: the helm only
  watchdog: {timeout: 60 s, policy: hold_last}
  origin: {lat: 59.9 deg, lon: 10.7 deg}
