# SR108 high-speed container ship (S-175 hull form), Son & Nomoto loading condition B: dF 8.0 m, dA 9.0 m (1 m trim by
# the stern), GM 0.3 m. Son & Nomoto (1981/82) nonlinear 4-DOF (surge-sway-roll-yaw) model with shaft dynamics,
# exactly as coded in MSS container.m ("S1": cybergalactic/MSS CRAFT/SHIP/models/container.m, formerly
# VESSELS/container.m; Son & Nomoto, "On the coupled motion of steering and rolling of a high speed container ship",
# J.S.N.A. Japan 150, 1981 / Naval Architect of Ocean Engineering 20:73-83, 1982), with the 2022 propeller-inflow
# fix (MSS commit 9a7ed30, "S1h"). Every constant transcribed from ../shared/reference/s175_reference.md 2.1.
#
# Prime system (Son & Nomoto): L and U; masses on 0.5 rho L^3, inertias on 0.5 rho L^5, forces on 0.5 rho L^2 U^2,
# moments on 0.5 rho L^3 U^2; v' = v/U, r' = r L/U, p' = p L/U. Origin at G (xG = 0).
#
# Quantities: "<number> <unit>"; plain numbers are dimensionless. [V] read in S1, [C] computed from [V] values.
ship:
  name: SR108 container ship, Son & Nomoto condition B (dF 8.0 m, dA 9.0 m, GM 0.3 m)
  model: son_nomoto

environment:
  source: "S1 rho = 1025, g = 9.81 [V]"
  water_density: 1025 kg/m^3
  gravity: 9.81 m/s^2

particulars:
  source: "S1 dimensional constants [V]; s175_reference.md 1 and 2.1"
  lpp: 175.0 m
  breadth: 25.40 m
  draft: {value: 8.50 m, source: "S1 d = 8.50 m, mean of dF 8.00 / dA 9.00 [V]"}
  displacement: {value: 21222 m^3, source: "S1 nabla [V]; rho*V = 21 752.6 t, m' = 0.00792 gives 21 753.7 t [C] (0.005 % apart)"}
  lcg: {value: 0.0 m, source: "S1 xG = 0 (origin at G) [V]"}
  kg: {value: 10.09 m, source: "KM - GM = 10.39 - 0.3 [C] from S1 [V]"}
  gm: 0.3 m
  kxx: {value: 8.25 m, source: "sqrt(Ix' 0.5 rho L^5 / (rho V)) = sqrt(1.76e-5 * 512.5 * 175^5 / 21752550) = 8.250 m [C] from S1 Ix [V]; the dynamics use Ix' directly"}
  kzz: {value: 42.0 m, source: "sqrt(Iz' 0.5 rho L^5 / (rho V)), Iz' = 4.56e-4 -> 41.99 m = 0.24 L [C] from S1 [V]; the dynamics use Iz' directly"}

son_nomoto:
  masses:
    source: "S1 mass and inertia constants [V] (my = 0.007049 since MSS revision 2001-07-20; Ix listed twice in S1 with the same value)"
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
    source: "S1 X derivatives [V]"
    x_uu: -0.0004226
    x_vr: -0.00311
    x_rr: 0.00020
    x_phiphi: -0.00020
    x_vv: -0.00386
  sway:
    source: "S1 Y derivatives [V] (Yp = 0 in S1)"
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
    source: "S1 K derivatives [V]"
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
    source: "S1 N derivatives [V]"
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
    source: "S1 propeller, rudder and interaction constants [V] (kk = kappa, ga = gamma, cRr/cRrrr/cRrrv/cRX, t = thrust deduction, D, AR, Delta = rudder aspect ratio); K_T = 0.527 - 0.455 J [V]; inflow u_P = u (...) per S1h commit 9a7ed30 (2022)"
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
  source: "S1 rudder: rate clipped to 5 deg/s [V]. S1 clips |delta_c| at 10 deg (delta_max = 10) and the model was NOT identified beyond that; 35 deg is set here only so that the standard 35 deg turn can run (the usual mechanical limit, SOLAS II-1 reg. 29). Results above 10 deg are an extrapolation of the Son & Nomoto model"
  max_angle: 35 deg
  max_rate: 5 deg/s
  time_constant: {value: 1 s, source: "S1 container.m rudder: delta_dot = delta_c - delta (rad/s per rad), i.e. a first-order lag with T = 1 s inside the 5 deg/s clip [V]"}

engine:
  source: "S1 shaft: n_max 160 rpm; T_m = 5.65/n s for n > 0.3 rps, else 18.83 s; n_dot = (n_c - n)/T_m [V]"
  max_rate: 160 rpm
  time_constant: 18.83 s
  inverse_rps_coefficient: 5.65
  inverse_rps_threshold: 0.3 rps
