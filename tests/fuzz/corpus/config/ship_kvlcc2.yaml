# KVLCC2 VLCC tanker, full scale (Lpp 320 m, scale 45.714 from the 7.00 m model L7), even keel T = 20.8 m.
# MMG standard method (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52), 3-DOF: surge, sway, yaw. The MMG
# standard is a 3-DOF model, so there is no roll section.
#
# The tables of Yasukawa & Yoshimura (2015) could not be read here. Every coefficient below is the set that public
# codes copy from that paper, cross-checked between them in ../research/kvlcc2_mmg.md (sec. 1). Where the codes
# disagree the chosen value and the alternative are both named in the per-value source. The non-dimensional set is
# the model-scale (L7) one; it is used unchanged at full scale (no Reynolds-scale correction of R'_0 or w_P0, as
# in the MMG-standard paper's own full-scale use). docs/ship_data.md lists every step.
#
# Code names used in sources: SMMG = ShipMMG/shipmmg tests/test_mmg_3dof.py and ShipMMG/ShipMMG.jl src/data.jl;
# MPC-file = an unnamed do-mpc style file with get_KVLCC2_L7model_basic_params; nikpau = nikpau/mmgdynamics
# src/mmgdynamics/calibrated_vessels.py (kvlcc2_full; TUD_RL copies it); SIMMAN2008 = simman2008.dk KVLCC1
# "Geometry and Test Conditions" page (KVLCC1 and KVLCC2 share main particulars); SIMMAN2020 = simman2020.kr
# test_case_1.2.
#
# Quantities: "<number> <unit>"; plain numbers are dimensionless. [V] read in the named source, [C] computed from
# [V] values by the method stated, [U] uncertain / not confirmed.
ship:
  name: KVLCC2 tanker, full scale (Lpp 320 m, T 20.8 m even keel)
  model: mmg

environment:
  source: "rho 1025 as ShipMMG.jl src/data.jl [V]; SIMMAN2020 and nikpau use 1000. All MMG forces and m = rho*V scale with rho, so the choice does not change the motion"
  water_density: 1025 kg/m^3
  gravity: 9.81 m/s^2

particulars:
  source: "nikpau kvlcc2_full, Lab-file kvlcc2 dict, SIMMAN2008 / SIMMAN2020 [V]; ../research/kvlcc2_mmg.md 1a"
  lpp: 320.0 m
  breadth: 58.0 m
  draft: 20.8 m
  displacement: {value: 312600 m^3, source: "nikpau m = 312600e3 kg at rho 1000 [V]; alternatives 312622 m^3 (Lab-file), 312738 m^3 (SIMMAN2008 KVLCC1 test cond.), 3.27 * 45.714^3 = 312389 m^3 [C]; all within 0.05 %"}
  lcg: {value: 11.1 m, source: "SIMMAN2008 LCG 11.1 m (0.244 m model) and Lab-file x_g 11.1 [V]; alternatives 11.2 m (nikpau/TUD_RL) and 0.25 m * 45.714 = 11.43 m (SMMG model value scaled) [C]"}
  gm: {value: 5.71 m, source: "SIMMAN2008, SIMMAN2020 [V]; not used in 3-DOF"}
  kxx: {value: 23.2 m, source: "0.40 B, SIMMAN2008 ixx/B 0.40, SIMMAN2020 'roll 0.4B (in air)' [V]/[C]; not used in 3-DOF"}
  kzz: {value: 80.0 m, source: "0.25 Lpp: SMMG, MPC-file, Lab-file I_zG = m (0.25 L)^2 and SIMMAN2008 izz/Lpp 0.25 [V]; alternative 0.24 Lpp = 76.8 m (SIMMAN2020, 'in air')"}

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
    diameter: {value: 9.86 m, source: "nikpau kvlcc2_full [V]; 0.216 m * 45.714 = 9.87 m [C]"}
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
    area: {value: 112.5 m^2, source: "nikpau / TUD_RL [V]; 0.0539 m^2 * 45.714^2 = 112.6 m^2 [C]"}
    span: {value: 15.77 m, source: "H_R = 0.345 m (SMMG, MPC-file) * 45.714 [C]; D_P/eta = 9.86/0.626 = 15.75 m [C] with eta 0.626 (nikpau) agrees. No code lists a full-scale H_R"}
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
  source: "max angle 35 deg (MMG-standard turning test, SIMMAN 35 deg turn); rate 2.34 deg/s full scale, SIMMAN2008 KVLCC1 page 'Turn rate 2.34 deg/s' [V] (= 15.8 deg/s model / sqrt(45.714) [C]); alternative 2.32 deg/s (SIMMAN2020)"
  max_angle: 35 deg
  max_rate: 2.34 deg/s

engine:
  source: "MMG standard and SIMMAN simulate at constant propeller rate (SIMMAN2020: 'working at constant RPM ... longitudinal equilibrium at 15.5 knots'), so no shaft lag: time_constant 0 [V]. max_rate 180 rpm is ONLY an order limit [U], set above the Froude-scaled literature rate 17.95/sqrt(45.714) = 2.65 rps = 159 rpm [C] and the coefficient set's self-propulsion rate (1.75 rps at 15.5 kn [C]) so it never binds. No KVLCC2 engine rating or shaft dynamics exist in any accessible source (KVLCC2 is a hull form, not a built ship)"
  max_rate: 180 rpm
  time_constant: 0 s
