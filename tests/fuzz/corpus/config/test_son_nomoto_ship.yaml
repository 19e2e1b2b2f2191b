# Test fixture for tests/config: a Son & Nomoto (1981) ship. Values after MSS container.m (SR108); only the file
# format matters to the tests.
ship:
  name: SR108 container ship (Son & Nomoto 1981)
  model: son_nomoto

environment:
  source: "test fixture"
  water_density: 1025 kg/m^3
  gravity: 9.81 m/s^2

particulars:
  source: "MSS container.m"
  lpp: 175 m
  breadth: 25.4 m
  draft: 8.5 m
  displacement: 21222 m^3
  lcg: -2.7 m
  kg: 9.5 m
  gm: 0.3 m
  kxx: 8.5 m
  kzz: 43.75 m

son_nomoto:
  masses:
    source: "MSS container.m"
    m: 0.00792
    m_x: 0.000238
    m_y: 0.007049
    i_x: 0.0000176
    i_z: 0.000456
    j_x: 0.0000034
    j_z: 0.000419
    alpha_y: 0.05
    l_x: 0.0313
    l_y: 0.0313
  surge:
    source: "MSS container.m"
    x_uu: -0.0004226
    x_vr: -0.00311
    x_rr: 0.00020
    x_phiphi: -0.00020
    x_vv: -0.00386
  sway:
    source: "MSS container.m"
    v: -0.0116
    r: 0.00242
    p: 0.0
    phi: -0.000063
    vvv: -0.109
    rrr: 0.00177
    vvr: 0.0214
    vrr: -0.0405
    vvphi: 0.04605
    vphiphi: 0.00304
    rrphi: 0.009325
    rphiphi: -0.001368
  roll:
    source: "MSS container.m"
    v: 0.0003026
    r: -0.000063
    p: -0.0000075
    phi: -0.000021
    vvv: 0.002843
    rrr: -0.0000462
    vvr: -0.000588
    vrr: 0.0010565
    vvphi: -0.0012012
    vphiphi: -0.0000793
    rrphi: -0.000243
    rphiphi: 0.00003569
  yaw:
    source: "MSS container.m"
    v: -0.0038545
    r: -0.00222
    p: 0.000213
    phi: -0.0001424
    vvv: 0.001492
    rrr: -0.00229
    vvr: -0.0424
    vrr: 0.00156
    vvphi: -0.019058
    vphiphi: -0.0053766
    rrphi: -0.0038592
    rphiphi: 0.0024195
  propulsion:
    source: "MSS container.m"
    kappa: 0.631
    epsilon: 0.921
    x_r: -0.5
    w_p: 0.184
    tau: 1.09
    x_p: -0.526
    c_pv: 0.0
    c_pr: 0.0
    gamma: 0.088
    c_rr: -0.156
    c_rrrr: -0.275
    c_rrrv: 1.96
    c_rx: 0.71
    a_h: 0.237
    z_r: 0.033
    x_h: -0.48
    k_t: [0.527, -0.455]
    thrust_deduction: 0.175
    propeller_diameter: 6.533 m
    rudder_area: 33.0376 m^2
    rudder_aspect_ratio: 1.8219
    inflow_fix_2022: true

steering:
  source: "SOLAS II-1 reg. 29.3.2"
  max_angle: 10 deg
  max_rate: 2.32 deg/s

engine:
  source: "MSS container.m"
  max_rate: 160 rpm
  time_constant: 18.83 s
