# Golden-hash scenario (tests/tools/run_golden_test.cc): 600 s of the S-175 with a rudder/telegraph/wave script
# and a seakeeping worker every second. Changing anything here changes the golden hash.
scenario:
  name: S-175 600 s scripted run (golden hash)
  ship: ../ships/s175_golden.yaml
  dt: 0.01 s
  duration: 600 s
loop:
  rate: 100 Hz
  worker_period: 100
  worker_latency: 20
initial:
  froude_number: 0.15
  propeller: self_propulsion
  waves: {height: 3.5 m, period: 10.59 s, direction: 180 deg}
script:
  - {t: 20 s, rudder: 20 deg}
  - {t: 120 s, rudder: -15 deg}
  - {t: 240 s, rudder: 35 deg}
  - {t: 300 s, telegraph: 0.8 rps}
  - {t: 400 s, rudder: 0 deg}
  - {t: 450 s, waves: {height: 2 m, period: 8 s, direction: 90 deg}}
  - {t: 500 s, rudder: -10 deg}
