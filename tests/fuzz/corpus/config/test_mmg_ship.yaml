# Test fixture for tests/config: a frozen copy of config/ships/s175.yaml (the tests edit single lines of it).
# S-175 (SR108) container ship, loading condition A: T = 9.5 m even keel, GM 0.996 m (the ITTC / Yasukawa
# condition used by Seo & Kim, IWWWFB 2011). MMG model (Yasukawa & Yoshimura 2015) extended to roll.
#
# No public MMG derivative table exists for this condition (Yasukawa 2006/2008 could not be read; see
# ../shared/reference/s175_reference.md 2.5). The hull, propeller and rudder-interaction coefficients below are
# therefore the Son & Nomoto (1981) captive-test values for the same hull (SR108, condition B, MSS container.m,
# "S1") transcribed to MMG form: ESTIMATED, not measured for condition A. docs/ship_data.md gives every
# transcription step and what it assumes.
#
# Quantities: "<number> <unit>"; plain numbers are dimensionless. [V] read in the named source, [C] computed
# from [V] values by the method stated, [B] from Seo & Kim (2011) Table 1.
ship:
  name: S-175 container ship, condition A (T 9.5 m even keel)
  model: mmg

environment:
  source: "ITTC fresh-to-sea-water standard values as used by the S4 ShipX run (rho 1025, g 9.81) [V] S4 input.log"
  water_density: 1025 kg/m^3
  gravity: 9.81 m/s^2

particulars:
  source: "S4: MSS HYDRO/vessels_shipx/s175 (ShipX/VERES, T = 9.5 m), via ../shared/reference/s175_reference.md 1 [V]"
  lpp: 175.0 m
  breadth: 25.4 m
  draft: 9.5 m
  displacement: 24009.4 m^3
  mass: {value: 24610 t, source: "condition A of docs/ship_data.md; = rho * displacement of S4 (24 609.6 t) [V]"}
  lcg: -2.547 m          # + forward of midship; S4 LCB 2.547 m aft
  kg: 9.55 m             # above base; S4 VCG
  gm: 0.996 m
  kxx: 8.331 m
  kzz: 42.0 m

mmg:
  added_mass:
    source: "S1 mx 0.000238, my 0.007049, Jz 0.000419 (0.5 rho L^3 / L^5) times L/d = 18.421 to the MMG 0.5 rho L^2 d basis [C]"
    m_x: 0.004384
    m_y: 0.129850
    j_z: 0.007718
  hull:
    source: "S1 Son & Nomoto hull derivatives times L/d = 18.421 (d = 9.5 m) [C]; R'0 = -Xuu L/d; X'vv = (Xvv - Xuu) L/d since S1 writes Xuu u'^2 = Xuu (1 - v'^2)"
    r0: 0.007785
    x_vv: -0.063321
    x_vr: -0.057289
    x_rr: 0.003684
    x_vvvv: {value: 0.0, source: "no v'^4 term in S1"}
    y_v: -0.213684
    y_r: 0.044579
    y_vvv: -2.007895
    y_vvr: 0.394211
    y_vrr: -0.746053
    y_rrr: 0.032605
    n_v: -0.071004
    n_r: -0.040895
    n_vvv: 0.027484
    n_vvr: -0.781053
    n_vrr: 0.028737
    n_rrr: -0.042184
  propeller:
    source: "S1 container.m: K_T = 0.527 - 0.455 J, t = 0.175, wp = 0.184, tau = 1.09, xp = -0.526 [V]"
    diameter: {value: 6.507 m, source: "Seo & Kim 2011 Table 1 [B]"}
    t_p: 0.175
    w_p0: 0.184
    k_t: [0.527, -0.455, 0.0]
    x_p: -0.526
    wake:
      model: son_nomoto_1981
      tau: 1.09
  rudder:
    source: "S1 container.m interaction constants [V]: tR = 1 - cRX = 0.29, aH 0.237, xH -0.48, xR -0.5, epsilon 0.921, kappa 0.631, gamma 0.088"
    area: {value: 32.46 m^2, source: "Seo & Kim 2011 Table 1 [B]"}
    span: {value: 7.707 m, source: "H_R = sqrt(aspect ratio * area) = sqrt(1.83 * 32.46) [C] from Table 1 [B]"}
    f_alpha: {value: 2.7495, source: "Fujii: 6.13 L/(L + 2.25), aspect ratio L = 1.83 (Table 1) [C]"}
    t_r: 0.29
    a_h: 0.237
    x_h: -0.48
    x_r: -0.5
    epsilon: 0.921
    kappa: 0.631
    l_r: {value: -1.7727, source: "S1 linear rudder inflow vR = gamma v' + cRr r' matched to MMG gamma_R (beta - l'_R r'): l'_R = cRr/gamma = -0.156/0.088 [C]"}
    gamma_r_pos: 0.088
    gamma_r_neg: 0.088
  roll:
    source: "S1 container.m roll terms [V], transcribed [C]; docs/ship_data.md"
    j_xx: {value: 3.2997e8 kg*m^2, source: "S1 Jx/Ix = 0.0000034/0.0000176 times m kxx^2 of condition A [C]"}
    damping_ratio: {value: 0.0160, source: "S1 Kp = -7.5e-6 (0.5 rho L^4 U) at U = 6.215 m/s over 2 sqrt((Ixx + Jxx) W GM) [C]; hull lift only, no bilge-keel or viscous part: likely low"}
    z_h: {value: 4.565 m, source: "S1 z_h = -Kv/Yv = 0.02609 L (-Kr/Yr 0.02603, -Kvvv/Yvvv 0.02608 agree) [C]; S1 levers are about G (see docs/ship_data.md)"}
    z_r: {value: 5.775 m, source: "S1 zR = 0.033 L [V]"}
    z_added_mass: {value: 5.4775 m, source: "S1 lx = ly = 0.0313 L [V]"}

steering:
  source: "SOLAS II-1 reg. 29.3.2: 35 deg one side to 30 deg the other in 28 s (65 deg / 28 s = 2.32 deg/s)"
  max_angle: 35 deg
  max_rate: 2.32 deg/s

engine:
  source: "S1 container.m shaft: n_max 160 rpm, T_m = 5.65/n s for n > 0.3 rps, else 18.83 s [V]"
  max_rate: 160 rpm
  time_constant: 18.83 s
  inverse_rps_coefficient: 5.65
  inverse_rps_threshold: 0.3 rps
