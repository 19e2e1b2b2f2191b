# KVLCC2 VLCC tanker, model scale L7 (Lpp 7.00 m, scale 1/45.714), even keel, the model of Yasukawa & Yoshimura
# (2015) "Introduction of MMG standard method for ship maneuvering predictions" (J. Mar. Sci. Technol. 20:37-52).
# MMG standard, 3-DOF. The same non-dimensional set as kvlcc2.yaml, here at the scale the coefficients were
# measured, for comparison with the model-scale literature (n = 17.95 rps, U = 1.179 m/s).
#
# The paper's tables could not be read; the coefficients are those the public codes copy from it, cross-checked in
# ../research/kvlcc2_mmg.md sec. 1 (source short names as in kvlcc2.yaml: SMMG = ShipMMG/shipmmg
# tests/test_mmg_3dof.py and ShipMMG/ShipMMG.jl src/data.jl; MPC-file; nikpau = nikpau/mmgdynamics;
# SIMMAN2008 / SIMMAN2020 pages). docs/ship_data.md lists every step.
#
# Quantities: "<number> <unit>"; plain numbers are dimensionless. [V] read in the named source, [C] computed, [U]
# uncertain.
ship:
  name: KVLCC2 tanker, model L7 (Lpp 7.00 m)
  model: mmg

environment:
  source: "rho 1025 as ShipMMG.jl src/data.jl (model scale) [V]; the tank is fresh water (SIMMAN2020 rho 1000). All forces and m = rho*V scale with rho, so the choice does not change the motion"
  water_density: 1025 kg/m^3
  gravity: 9.81 m/s^2

particulars:
  source: "SMMG-py / SMMG-jl get_KVLCC2_L7_basic_params [V]; ../research/kvlcc2_mmg.md 1a"
  lpp: 7.00 m
  breadth: 1.27 m
  draft: {value: 0.46 m, source: "SMMG [V]; SIMMAN gives 0.455 m = 20.8/45.714 [C]"}
  displacement: {value: 3.27 m^3, source: "SMMG [V]; SIMMAN2008 KVLCC1 test condition 3.2737 m^3"}
  lcg: {value: 0.25 m, source: "SMMG x_G 0.25 m [V]; SIMMAN2008 gives 0.244 m (11.1 m full scale); 11.2/45.714 = 0.245 m [C]. [U] whether 0.25 is the paper's value or a rounding of 0.244"}
  gm: {value: 0.125 m, source: "SIMMAN2008, SIMMAN2020 model value [V]; not used in 3-DOF"}
  kxx: {value: 0.508 m, source: "0.40 B (SIMMAN2008 / SIMMAN2020) [C]; not used in 3-DOF"}
  kzz: {value: 1.75 m, source: "0.25 Lpp: SMMG I_zG = m (0.25 L)^2 and SIMMAN2008 izz/Lpp 0.25 [V]; alternative 0.24 Lpp = 1.68 m (SIMMAN2020, 'in air')"}

mmg:
  added_mass:
    source: "SMMG-py, SMMG-jl, MPC-file, nikpau, TUD_RL all agree [V] (0.5 rho L^2 d; J'z on 0.5 rho L^4 d)"
    m_x: 0.022
    m_y: 0.223
    j_z: 0.011
  hull:
    source: "identical in SMMG-py/jl, MPC-file, nikpau (kvlcc2 and kvlcc2_full), TUD_RL and the Lab-file excerpt [V]; ../research/kvlcc2_mmg.md 1c"
    r0: 0.022
    x_vv: -0.040
    x_vr: 0.002
    x_rr: 0.011
    x_vvvv: 0.771
    y_v: -0.315
    y_r: 0.083
    y_vvv: -1.607
    y_vvr: 0.379
    y_vrr: -0.391
    y_rrr: 0.008
    n_v: -0.137
    n_r: -0.049
    n_vvv: -0.030
    n_vvr: -0.294
    n_vrr: 0.055
    n_rrr: -0.013
  propeller:
    source: "SMMG-py/jl, MPC-file, nikpau [V]; ../research/kvlcc2_mmg.md 1d. K_T: k0 0.2931, k1 -0.2753 in all codes [V]; k2 -0.1385 SMMG-py/jl and MPC-file [V], alternative k2 -0.1359 (nikpau/TUD_RL); [U] which one the paper prints"
    diameter: {value: 0.216 m, source: "SMMG, MPC-file [V]"}
    t_p: 0.220
    w_p0: {value: 0.40, source: "SMMG-py/jl, MPC-file, nikpau 1/5-scale dict [V]; alternative 0.35 in nikpau kvlcc2_full / TUD_RL, commented 'Assumed wake fraction coefficient'"}
    k_t: [0.2931, -0.2753, -0.1385]
    x_p: {value: -0.48, source: "MPC-file x_P_dash -0.480 [V]; alternatives -0.690 (SMMG-py/jl; 0.69 L aft of midship is behind the stern, physically impossible for a 320 m ship) and -0.5 (nikpau placeholder -Lpp/2). [U] against the paper"}
    wake:
      model: yasukawa_2015
      c1: {value: 2.0, source: "nikpau / TUD_RL C_1 [V] (ShipMMG does not implement C_1/C_2)"}
      c2_pos: {value: 1.6, source: "nikpau / TUD_RL C_2_plus (beta_P > 0) [V]"}
      c2_neg: {value: 1.1, source: "nikpau / TUD_RL C_2_minus (beta_P < 0) [V]"}
  rudder:
    source: "SMMG-py/jl, MPC-file, nikpau, TUD_RL all agree [V]; ../research/kvlcc2_mmg.md 1e"
    area: {value: 0.0539 m^2, source: "SMMG, MPC-file [V]"}
    span: {value: 0.345 m, source: "H_R, SMMG and MPC-file [V]; eta = D_P/H_R = 0.626 (nikpau [V])"}
    f_alpha: {value: 2.747, source: "all codes [V]; do NOT recompute: Fujii with Lambda = H_R^2/A_R = 2.21 gives 3.04; 2.747 corresponds to Lambda 1.827 [C]"}
    t_r: 0.387
    a_h: 0.312
    x_h: -0.464
    x_r: -0.500
    epsilon: 1.09
    kappa: 0.50
    l_r: -0.710
    gamma_r_pos: {value: 0.640, source: "gamma_R for beta_R > 0, all codes [V]"}
    gamma_r_neg: {value: 0.395, source: "gamma_R for beta_R < 0, all codes [V]"}

steering:
  source: "max angle 35 deg (MMG-standard turning test); rate 15.8 deg/s model scale, SIMMAN2008 KVLCC1 page [V] (= 2.34 * sqrt(45.714) [C]); alternative 15.68 deg/s (SIMMAN2020). The ShipMMG tests use 10 and 15 deg/s as test settings, not the paper's value"
  max_angle: 35 deg
  max_rate: 15.8 deg/s

engine:
  source: "MMG standard: constant propeller rate, no shaft lag, so time_constant 0 [V]. max_rate 20 rps is ONLY an order limit [U], above the literature's 17.95 rps (SMMG-py/jl [V]) so it never binds; no model motor data exist in any accessible source"
  max_rate: 20 rps
  time_constant: 0 s
