# S-175 (SR108) container ship, loading condition A: T = 9.5 m even keel, GM 0.996 m (the ITTC / Yasukawa
# condition used by Seo & Kim, IWWWFB 2011, the source paper). MMG model (Yasukawa & Yoshimura 2015) extended to
# roll. The best-founded S-175 file (issue #12); config/ships/s175_sr108_derived.yaml keeps the earlier Son & Nomoto
# transcription as a second set, and docs/maneuvering.md compares the two.
#
# What is from a checkable source and what is estimated (docs/ship_data.md has the full table):
#  * propeller: Table 1's D 6.507 m and P/D 0.73 [B] with the Wageningen B-series polynomials (Oosterveld &
#    van Oossanen 1975); blade number 5 and area ratio 0.70 are ASSUMPTIONS (no accessible S-175 source gives them).
#  * rudder: Table 1's area 32.46 m^2 and aspect ratio 1.83 [B], Fujii's normal-force slope.
#  * sway and yaw hull derivatives: ESTIMATED for condition A with Kijima et al. (1990) from L, B, d, Cb. No
#    checkable published MMG derivative set for this condition was found (Yasukawa 2006/2008, Yasukawa & Nakayama
#    2009, Zhang, Zou & Deng 2017 could not be read; the public "S5" set is Son & Nomoto rescaled by L/d:
#    ../shared/reference/s175_reference.md 2.4-2.5).
#  * surge derivatives, added masses, wake and thrust deduction, rudder-interaction coefficients and roll levers:
#    Son & Nomoto's (1981) captive-test values for the same hull in condition B (MSS container.m, "S1"),
#    transcribed to MMG form as in s175_sr108_derived.yaml: measured, but for another loading condition.
#  * roll damping: S1's hull-lift part plus a viscous part by Ikeda's method (Kawahara, Maekawa & Ikeda) and the
#    VERES wave damping: ESTIMATED.
# The estimated numbers are computed by tools/scripts/s175_coefficients.py (standard-library Python).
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
    source: "S1 (condition B) mx 0.000238, my 0.007049, Jz 0.000419 (0.5 rho L^3 / L^5) times L/d = 18.421 to the MMG 0.5 rho L^2 d basis [C]; measured for the same hull in condition B, not re-estimated"
    m_x: 0.004384
    m_y: 0.129850
    j_z: 0.007718
  hull:
    source: "sway/yaw: Kijima, Katsuno, Nakiri & Furukawa (1990) J. SNAJ 168 regression, even keel, L 175, B 25.4, d 9.5 m, Cb 0.572, m' 0.16505 [C] by tools/scripts/s175_coefficients.py (beta = -v'; modulus terms a x|x| as the least-squares cubic 7a/(6 x_m) over |beta| <= 0.35 rad, |r'| <= 0.8: an assumption); surge: S1 (condition B) Xuu, Xvv, Xvr, Xrr times L/d = 18.421 [C] as in s175_sr108_derived.yaml"
    r0: {value: 0.007785, source: "-Xuu L/d = 0.0004226 * 18.421, S1 condition B [C]"}
    x_vv: {value: -0.063321, source: "(Xvv - Xuu) L/d, S1 [C]"}
    x_vr: {value: -0.057289, source: "Xvr L/d, S1 [C]"}
    x_rr: {value: 0.003684, source: "Xrr L/d, S1 [C]"}
    x_vvvv: {value: 0.0, source: "no v'^4 term in S1"}
    y_v: {value: -0.28677, source: "-(pi k/2 + 1.4 Cb B/L), k = 2d/L, Kijima 1990 [C]"}
    y_r: {value: 0.04490, source: "m' + m'x - 1.5 Cb B/L, Kijima 1990 [C]"}
    y_vvv: {value: -3.0007, source: "-(2.5 d(1-Cb)/B + 0.5) * 7/(6*0.35), Kijima 1990 Y'bb as a cubic [C]"}
    y_vvr: {value: -0.32909, source: "1.5 d Cb/B - 0.65, Kijima 1990 Y'bbr [C]; NOTE sign opposite to S1 (+0.394) and KVLCC2 (+0.379)"}
    y_vrr: {value: -0.95247, source: "-5.95 d(1-Cb)/B, Kijima 1990 Y'brr [C]"}
    y_rrr: {value: 0.00493, source: "(0.343 d Cb/B - 0.07) * 7/(6*0.8), Kijima 1990 Y'rr as a cubic [C]"}
    n_v: {value: -0.10857, source: "-k = -2d/L, Kijima 1990 [C]"}
    n_r: {value: -0.04684, source: "-0.54 k + k^2, Kijima 1990 [C]"}
    n_vvv: {value: 0.29225, source: "-(-0.96 d(1-Cb)/B + 0.066) * 7/(6*0.35), Kijima 1990 N'bb as a cubic [C]"}
    n_vvr: {value: -0.46873, source: "-(57.5 (Cb B/L)^2 - 18.4 Cb B/L + 1.6), Kijima 1990 N'bbr [C]"}
    n_vrr: {value: 0.05697, source: "0.5 d Cb/B - 0.05 (= -N'brr), Kijima 1990 [C]"}
    n_rrr: {value: -0.07071, source: "(0.5 Cb B/L - 0.09) * 7/(6*0.8), Kijima 1990 N'rr as a cubic [C]"}
  propeller:
    source: "Wageningen B-series open water (Oosterveld & van Oossanen 1975, Int. Shipbuild. Prog. 22:251-262; 39 K_T / 47 K_Q terms) at P/D 0.73 [B], Z 5 and AE/A0 0.70 (ASSUMED), least-squares quadratics over 0 <= J <= 0.785 (K_T = 0), max error 0.0019 in K_T, 0.00003 in K_Q [C] tools/scripts/s175_coefficients.py. t, w_P0, tau, x_P: S1 container.m (condition B) [V]"
    diameter: {value: 6.507 m, source: "Seo & Kim 2011 Table 1 [B]"}
    t_p: {value: 0.175, source: "S1 t = 0.175, same hull, condition B [V]"}
    w_p0: {value: 0.184, source: "S1 wp = 0.184, same hull, condition B [V]; Taylor's 0.5 Cb - 0.05 would give 0.236"}
    k_t: [0.32940, -0.28780, -0.17059]
    k_q: [0.036923, -0.024099, -0.020708]
    x_p: -0.526
    wake:
      model: son_nomoto_1981
      tau: 1.09
  rudder:
    source: "area and aspect ratio: Seo & Kim 2011 Table 1 [B]; interaction constants S1 container.m (condition B) [V]: tR = 1 - cRX = 0.29, aH 0.237, xH -0.48, xR -0.5, epsilon 0.921, kappa 0.631, gamma 0.088"
    area: {value: 32.46 m^2, source: "Seo & Kim 2011 Table 1 [B]"}
    span: {value: 7.707 m, source: "H_R = sqrt(aspect ratio * area) = sqrt(1.83 * 32.46) [C] from Table 1 [B]; mean chord 4.212 m"}
    f_alpha: {value: 2.7495, source: "Fujii: 6.13 L/(L + 2.25), aspect ratio L = 1.83 (Table 1) [C]"}
    t_r: 0.29
    a_h: 0.237
    x_h: -0.48
    x_r: -0.5
    epsilon: 0.921
    kappa: 0.631
    inflow_model: son_nomoto_1981   # S1's own form u_R = eps u_P sqrt(1 + 8 kappa K_T/(pi J^2)): kappa 0.631 belongs to it
    l_r: {value: -1.7727, source: "S1 linear rudder inflow vR = gamma v' + cRr r' matched to MMG gamma_R (beta - l'_R r'): l'_R = cRr/gamma = -0.156/0.088 [C]"}
    gamma_r_pos: 0.088
    gamma_r_neg: 0.088
  roll:
    source: "S1 container.m roll terms [V], transcribed [C] as in s175_sr108_derived.yaml (levers relative to G, given below the waterline: S1 lever - 0.05 m); viscous damping by Ikeda's method (docs/ship_data.md)"
    j_xx: {value: 3.2997e8 kg*m^2, source: "S1 Jx/Ix = 0.0000034/0.0000176 times m kxx^2 of condition A [C]"}
    damping_ratio: {value: 0.0160, source: "hull lift: S1 Kp = -7.5e-6 (0.5 rho L^4 U) at U = 6.215 m/s over 2 sqrt((Ixx + Jxx) W GM) [C]"}
    viscous_damping_ratio: {value: 0.0156, source: "ESTIMATED: simplified Ikeda method (Kawahara, Maekawa & Ikeda 2009/2011) friction + eddy (Ikeda's forward-speed factors) + bilge keels 0.35 m x 52.5 m (S4 input.veres) at roll amplitude 5 deg, omega 0.346 rad/s, U 6.215 m/s: zeta 0.0141; plus the VERES wave-radiation B44 2.1e6 N m s at 0.349 rad/s (s175_reference.md 5.2): zeta 0.0015 [C] tools/scripts/s175_coefficients.py. 2 deg / 10 deg amplitude give 0.0089 / 0.0239 viscous"}
    z_h: {value: 4.515 m, source: "4.565 m - 0.05 m; S1 z_h = -Kv/Yv = 0.02609 L (-Kr/Yr 0.02603, -Kvvv/Yvvv 0.02608 agree) [C]; S1 levers are measured from its origin, G (docs/ship_data.md)"}
    z_r: {value: 5.725 m, source: "S1 zR = 0.033 L = 5.775 m [V], - 0.05 m"}
    z_added_mass: {value: 5.4275 m, source: "S1 lx = ly = 0.0313 L = 5.4775 m [V], - 0.05 m"}

steering:
  source: "SOLAS II-1 reg. 29.3.2: 35 deg one side to 30 deg the other in 28 s (65 deg / 28 s = 2.32 deg/s); no lag (time_constant absent): the Yasukawa model tests' gear is not documented in an accessible source"
  max_angle: 35 deg
  max_rate: 2.32 deg/s

engine:
  source: "S1 container.m shaft: n_max 160 rpm, T_m = 5.65/n s for n > 0.3 rps, else 18.83 s [V]"
  max_rate: 160 rpm
  time_constant: 18.83 s
  inverse_rps_coefficient: 5.65
  inverse_rps_threshold: 0.3 rps

hull_geometry:
  source: "S4: MSS HYDRO/vessels_shipx/s175, shipx_geometry.mgf from S175.shipx_ship (ShipX/VERES 4.02.3, T = 9.5 m), cybergalactic/MSS commit 736a3d1, MIT licence; see ../hulls/README.md [V]"
  format: shipx_mgf
  offsets_file: ../hulls/s175_shipx_geometry.mgf
