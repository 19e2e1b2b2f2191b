// The immutable ship model: every parameter that stays constant during a run, in SI units.
// Built once by BuildShipModel() (config/ fills the parameter structs), then only read. Its mutable counterpart
// is ShipState (ship_state.h). The split follows MuJoCo's mjModel/mjData.
#pragma once

#include <expected>
#include <string>
#include <variant>

#include <Eigen/Core>

namespace shipsim {

using Vector4d = Eigen::Matrix<double, 4, 1>;  // generalised 4-DOF quantity, order (surge, sway, roll, yaw)
using Matrix4d = Eigen::Matrix<double, 4, 4>;

inline constexpr int kSurge = 0;
inline constexpr int kSway = 1;
inline constexpr int kRoll = 2;
inline constexpr int kYaw = 3;

// Sea water and gravity used by a model; the ship file states them.
struct Environment {
  double rho_kgpm3 = 1025.0;  // water density
  double g_mps2 = 9.81;       // gravitational acceleration
};

// Principal particulars. Body axes: origin at midship on the waterline, x forward, y starboard, z down.
struct Particulars {
  double lpp_m = 0;           // length between perpendiculars
  double breadth_m = 0;       // moulded breadth
  double draft_m = 0;         // mean draught
  double displacement_m3 = 0; // displacement volume
  double mass_kg = 0;         // ship mass (rho * displacement unless stated otherwise)
  double x_g_m = 0;           // longitudinal centre of gravity, + forward of midship
  double z_g_m = 0;           // vertical centre of gravity, + below the waterline (KG above it gives < 0)
  double gm_m = 0;            // transverse metacentric height
  double k_xx_m = 0;          // roll radius of gyration about G
  double k_zz_m = 0;          // yaw radius of gyration about G
};

// Steering gear: the rudder follows its order at a bounded rate and never passes its limit. With a time constant
// T > 0 it approaches the (limited) order through a first-order lag, delta_dot = (order - delta) / T, and the rate
// limit still caps |delta_dot| (hydraulic gears; MSS container.m models delta_dot = order - delta, T = 1 s).
// T = 0: the rudder moves at the full rate limit until it reaches its order (pure rate limit).
struct SteeringGear {
  double max_angle_rad = 0.0;     // mechanical limit (|delta| <= this)
  double max_rate_radps = 0.0;    // slew-rate limit
  double time_constant_s = 0.0;   // first-order lag towards the order; 0 = none
};

// Engine and shaft: ordered propeller rate (telegraph order) -> actual rate through a first-order lag.
struct Engine {
  double max_rps = 0.0;           // |n| limit, both directions
  double time_constant_s = 0.0;   // lag time constant; 0 = the shaft follows its order at once
  // Optional rate-dependent lag T = inverse_rps_coefficient / |n| (for |n| > inverse_rps_threshold_rps), else
  // time_constant_s: the Son & Nomoto (1981) shaft model as coded in MSS container.m. 0 disables it.
  double inverse_rps_coefficient = 0.0;
  double inverse_rps_threshold_rps = 0.0;
};

// MMG standard model (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52). Prime (') values are
// nondimensionalised as in that paper: forces by 0.5 rho L d U^2, yaw moment by 0.5 rho L^2 d U^2,
// masses by 0.5 rho L^2 d, yaw inertia by 0.5 rho L^4 d, v' = v_m/U, r' = r L/U.
struct MmgHull {
  // added masses
  double m_x_nd = 0, m_y_nd = 0, j_z_nd = 0;
  // hull forces
  double r0_nd = 0;  // straight-running resistance coefficient R'_0
  double x_vv = 0, x_vr = 0, x_rr = 0, x_vvvv = 0;
  double y_v = 0, y_r = 0, y_vvv = 0, y_vvr = 0, y_vrr = 0, y_rrr = 0;
  double n_v = 0, n_r = 0, n_vvv = 0, n_vvr = 0, n_vrr = 0, n_rrr = 0;
  // propeller
  double prop_diameter_m = 0;
  double t_p = 0;                 // thrust deduction factor
  double w_p0 = 0;                // wake fraction in straight running
  double k_t[3] = {0, 0, 0};      // K_T(J) = k0 + k1 J + k2 J^2
  double k_q[3] = {0, 0, 0};      // K_Q(J) = q0 + q1 J + q2 J^2 (open-water torque; optional, not yet used by the
                                  // forces: kept for an engine model; all zero when the ship file has none)
  double x_p_nd = 0;              // propeller position x'_P
  // Wake change with drift and yaw, one of two published forms:
  //  kYasukawa2015:  1 - w_P = (1 - w_P0) (1 + (1 - exp(-C_1 |beta_P|)) (C_2 - 1)),  beta_P = beta - x'_P r'
  //  kSonNomoto1981: 1 - w_P = (1 - w_P0) + tau (v' + x'_P r')^2           (MSS container.m)
  enum class WakeModel { kYasukawa2015, kSonNomoto1981 } wake_model = WakeModel::kYasukawa2015;
  double wake_c1 = 0;             // C_1
  double wake_c2_pos = 1, wake_c2_neg = 1;  // C_2 for beta_P > 0 and beta_P < 0
  double wake_tau = 0;            // tau
  // rudder
  double rudder_area_m2 = 0;
  double rudder_span_m = 0;       // H_R, gives eta = D_P / H_R
  double f_alpha = 0;             // rudder lift gradient (per rad)
  double t_r = 0, a_h = 0, x_h_nd = 0;   // interaction: steering resistance, hull-induced force and its position
  double x_r_nd = 0;              // rudder position x'_R
  double epsilon = 0, kappa = 0;  // wake ratio rudder/propeller; propeller-slipstream factor
  // Axial rudder inflow u_R from the propeller slipstream, one of two published forms:
  //  kYasukawa2015:  u_R = eps u_P sqrt(eta (1 + kappa (sqrt(1 + 8 K_T / (pi J^2)) - 1))^2 + 1 - eta)
  //  kSonNomoto1981: u_R = eps u_P sqrt(1 + 8 kappa K_T / (pi J^2))                       (MSS container.m)
  enum class RudderInflowModel { kYasukawa2015, kSonNomoto1981 } rudder_inflow = RudderInflowModel::kYasukawa2015;
  double l_r_nd = 0;              // effective longitudinal coordinate of the rudder, l'_R
  double gamma_r_pos = 0, gamma_r_neg = 0;  // flow straightening for beta_R > 0 and beta_R < 0
  // 4-DOF roll extension (source paper eq. 8). Without it (has_roll = false) the model is the 3-DOF standard.
  bool has_roll = false;
  double j_xx_kgm2 = 0;           // roll added inertia
  double roll_damping_ratio = 0;  // linear roll damping as a fraction of critical
  double roll_viscous_damping_ratio = 0;  // an additional viscous part (friction, eddy, bilge keels), same basis;
                                          // the model damps with the sum
  double z_h_m = 0;               // vertical lever of the hull lateral force, + below the waterline
  double z_r_m = 0;               // vertical lever of the rudder lateral force, + below the waterline
  double z_added_mass_m = 0;      // vertical lever of the sway/surge added-mass forces, + below the waterline
};

// Son & Nomoto (1981) high-speed container ship (SR108), 4-DOF, as coded in MSS container.m with the 2022
// propeller-inflow fix (MSS commit 9a7ed30). Prime system: L, U; masses 0.5 rho L^3, inertias 0.5 rho L^5,
// forces 0.5 rho L^2 U^2, moments 0.5 rho L^3 U^2. All symbols as in ../shared/reference/s175_reference.md 2.1.
struct SonNomotoHull {
  double m = 0, m_x = 0, m_y = 0, i_x = 0, i_z = 0, j_x = 0, j_z = 0;
  double alpha_y = 0, l_x = 0, l_y = 0;
  double x_uu = 0, x_vr = 0, x_rr = 0, x_phiphi = 0, x_vv = 0;
  // The 12-term lateral polynomials: order v, r, p, phi, vvv, rrr, vvr, vrr, vvphi, vphiphi, rrphi, rphiphi.
  double y[12] = {}, k[12] = {}, n[12] = {};
  double kappa = 0, epsilon = 0, x_r = 0, w_p = 0, tau = 0, x_p = 0, c_pv = 0, c_pr = 0;
  double gamma = 0, c_rr = 0, c_rrrr = 0, c_rrrv = 0, c_rx = 0, a_h = 0, z_r = 0, x_h = 0;
  double k_t0 = 0, k_t1 = 0;      // K_T = k_t0 + k_t1 J
  double thrust_deduction = 0;
  double prop_diameter_m = 0;
  double rudder_area_m2 = 0;
  double rudder_aspect_ratio = 0;
  bool inflow_fix_2022 = true;    // u_P = u (...) after MSS 9a7ed30; false: the pre-2022 cos(v) factor
};

using HullModel = std::variant<MmgHull, SonNomotoHull>;

// Everything a ship file describes, before the derived quantities are built.
struct ShipParams {
  std::string name;
  Environment env;
  Particulars particulars;
  HullModel hull;
  SteeringGear steering;
  Engine engine;
};

// The built, immutable model: parameters plus what is derived from them once (mass matrix and its inverse).
struct ShipModel {
  ShipParams params;
  Matrix4d mass_matrix;       // rigid-body + added mass, about the body origin, order (u, v, p, r)
  Matrix4d mass_matrix_inv;
  bool has_roll = true;       // false: 3-DOF, p and phi stay zero
  double weight_N = 0;        // rho g displacement
  double roll_damping_Nms = 0;  // linear roll damping coefficient (MMG roll extension)

  const Particulars& particulars() const { return params.particulars; }
  double lpp_m() const { return params.particulars.lpp_m; }
};

// Builds the derived quantities and checks the physical consistency a config loader cannot see
// (positive-definite mass matrix, etc.). The message names the failing quantity.
std::expected<ShipModel, std::string> BuildShipModel(const ShipParams& params);

// Human-readable model name: "MMG (Yasukawa & Yoshimura 2015)" or "Son & Nomoto (1981)".
const char* HullModelName(const HullModel& hull);

}  // namespace shipsim
