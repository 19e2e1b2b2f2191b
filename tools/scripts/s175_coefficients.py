#!/usr/bin/env python3
"""Derives the estimated S-175 (condition A) coefficients of config/ships/s175.yaml from published formulas.

Python 3 standard library only. Every number it prints is [C]: computed here from the inputs named below. It
changes no file; docs/ship_data.md shows its output and config/ships/s175.yaml carries the values with their
sources. Run:  python3 tools/scripts/s175_coefficients.py

Inputs (../shared/reference/s175_reference.md, "S4" = MSS ShipX/VERES S-175, "[B]" = Seo & Kim 2011 Table 1):
  L 175 m, B 25.4 m, d 9.5 m even keel, Cb 0.572 (S4 0.570 specified / 0.569 computed; 0.572 is the ITTC value used
  by S5; the derivatives move by < 0.5 % between them), displacement 24 009.4 m^3, Cm 0.967, kxx 8.331 m, GM 0.996 m,
  KG 9.55 m, bilge keels 0.35 m x 52.5 m (S4 input.veres), propeller D 6.507 m, P/D 0.73 [B], rudder 32.46 m^2,
  aspect ratio 1.83 [B].

Methods:
  1. Wageningen B-series open water K_T(J), K_Q(J): the polynomials of Oosterveld & van Oossanen (1975), "Further
     computer-analyzed data of the Wageningen B-screw series", Int. Shipbuilding Progress 22(251):251-262
     (39 K_T and 47 K_Q terms, Rn = 2e6), as tabulated by Bernitsas, Ray & Kinley (1981), Univ. Michigan NAME
     report 237. The table below was compared term by term with two independent public listings (xdyn's
     WageningenControlledForceModel.cpp, Sirehna, and a Python package's wageningen.py citing the 1975 paper);
     all 86 terms agree. K_T and K_Q are then fitted by least squares with a quadratic in J (the MMG model's
     K_T form) over 0 <= J <= J(K_T = 0); the fit error is printed.
  2. Fujii's rudder normal-force slope f_alpha = 6.13 Lambda / (Lambda + 2.25) (Fujii & Tsuda 1961).
  3. Kijima, Katsuno, Nakiri & Furukawa (1990), "On the manoeuvring performance of a ship with the parameter of
     loading condition", J. Soc. Naval Arch. Japan 168 (1990): linear and nonlinear sway/yaw derivatives from
     k = 2d/L, Cb, B/L, d/B (even keel, so the trim terms vanish). Kijima writes the hull force in the drift angle
     beta = -v' with modulus terms: Y' = Y'b b + Y'r r' + Y'bb b|b| + Y'rr r'|r'| + (Y'bbr b + Y'brr r') b r'
     (and N' alike). The MMG standard's cubic form (Yasukawa & Yoshimura 2015) is reached with beta = -v':
     Y'v = -Y'b, Y'vvr = Y'bbr, Y'vrr = -Y'brr (N likewise), and each modulus term a x|x| replaced by the cubic
     c x^3 that fits it best in least squares over |x| <= x_m: c = 7 a / (6 x_m), with x_m = 0.35 rad for the
     drift (20 deg) and 0.8 for r' (about the largest drift and yaw rate of the 35 deg turns). The x_m are an
     assumption; docs/maneuvering.md shows the sensitivity to them.
  4. Roll damping: the simplified Ikeda method of Kawahara, Maekawa & Ikeda (2009/2011), "A simple prediction
     formula of roll damping of conventional cargo ships on the basis of Ikeda's method and its limitation"
     (Osaka Prefecture Univ. Roll_Damping.for, as transcribed in public Python codes), for the viscous parts:
     skin friction (with Ikeda's forward-speed factor 1 + 4.1 U/(omega L)), eddy (with Ikeda's forward-speed
     factor (0.04 K)^2/(1 + (0.04 K)^2), K = omega L / U) and bilge keels; plus the wave-radiation damping B44 of
     the VERES strip-theory run at the roll natural frequency (s175_reference.md 5.2, zero speed). The hull-lift
     part is the existing Son & Nomoto Kp term (zeta 0.0160) and is not recomputed (Ikeda's lift term would count
     it twice). Equivalent linear damping at roll amplitude 5 deg and the natural frequency 0.346 rad/s
     (s175_reference.md 5.2, T4 = 18.2 s with hull A44).
"""

import math

RHO, G = 1025.0, 9.81
L, B, D_RAFT, CB = 175.0, 25.4, 9.5, 0.572
VOL = 24009.4
CM = 0.967
KXX, GM, KG = 8.331, 0.996, 9.55
U = 0.15 * math.sqrt(G * L)  # Fn 0.15

# ---- 1. Wageningen B-series (coefficient, s, t, u, v): K = sum C J^s (P/D)^t (AE/A0)^u Z^v ----
KT_TERMS = [
    (0.00880496, 0, 0, 0, 0), (-0.204554, 1, 0, 0, 0), (0.166351, 0, 1, 0, 0), (0.158114, 0, 2, 0, 0),
    (-0.147581, 2, 0, 1, 0), (-0.481497, 1, 1, 1, 0), (0.415437, 0, 2, 1, 0), (0.0144043, 0, 0, 0, 1),
    (-0.0530054, 2, 0, 0, 1), (0.0143481, 0, 1, 0, 1), (0.0606826, 1, 1, 0, 1), (-0.0125894, 0, 0, 1, 1),
    (0.0109689, 1, 0, 1, 1), (-0.133698, 0, 3, 0, 0), (0.00638407, 0, 6, 0, 0), (-0.00132718, 2, 6, 0, 0),
    (0.168496, 3, 0, 1, 0), (-0.0507214, 0, 0, 2, 0), (0.0854559, 2, 0, 2, 0), (-0.0504475, 3, 0, 2, 0),
    (0.010465, 1, 6, 2, 0), (-0.00648272, 2, 6, 2, 0), (-0.00841728, 0, 3, 0, 1), (0.0168424, 1, 3, 0, 1),
    (-0.00102296, 3, 3, 0, 1), (-0.0317791, 0, 3, 1, 1), (0.018604, 1, 0, 2, 1), (-0.00410798, 0, 2, 2, 1),
    (-0.000606848, 0, 0, 0, 2), (-0.0049819, 1, 0, 0, 2), (0.0025983, 2, 0, 0, 2), (-0.000560528, 3, 0, 0, 2),
    (-0.00163652, 1, 2, 0, 2), (-0.000328787, 1, 6, 0, 2), (0.000116502, 2, 6, 0, 2), (0.000690904, 0, 0, 1, 2),
    (0.00421749, 0, 3, 1, 2), (0.0000565229, 3, 6, 1, 2), (-0.00146564, 0, 3, 2, 2),
]
KQ_TERMS = [
    (0.00379368, 0, 0, 0, 0), (0.00886523, 2, 0, 0, 0), (-0.032241, 1, 1, 0, 0), (0.00344778, 0, 2, 0, 0),
    (-0.0408811, 0, 1, 1, 0), (-0.108009, 1, 1, 1, 0), (-0.0885381, 2, 1, 1, 0), (0.188561, 0, 2, 1, 0),
    (-0.00370871, 1, 0, 0, 1), (0.00513696, 0, 1, 0, 1), (0.0209449, 1, 1, 0, 1), (0.00474319, 2, 1, 0, 1),
    (-0.00723408, 2, 0, 1, 1), (0.00438388, 1, 1, 1, 1), (-0.0269403, 0, 2, 1, 1), (0.0558082, 3, 0, 1, 0),
    (0.0161886, 0, 3, 1, 0), (0.00318086, 1, 3, 1, 0), (0.015896, 0, 0, 2, 0), (0.0471729, 1, 0, 2, 0),
    (0.0196283, 3, 0, 2, 0), (-0.0502782, 0, 1, 2, 0), (-0.030055, 3, 1, 2, 0), (0.0417122, 2, 2, 2, 0),
    (-0.0397722, 0, 3, 2, 0), (-0.00350024, 0, 6, 2, 0), (-0.0106854, 3, 0, 0, 1), (0.00110903, 3, 3, 0, 1),
    (-0.000313912, 0, 6, 0, 1), (0.0035985, 3, 0, 1, 1), (-0.00142121, 0, 6, 1, 1), (-0.00383637, 1, 0, 2, 1),
    (0.0126803, 0, 2, 2, 1), (-0.00318278, 2, 3, 2, 1), (0.00334268, 0, 6, 2, 1), (-0.00183491, 1, 1, 0, 2),
    (0.000112451, 3, 2, 0, 2), (-0.0000297228, 3, 6, 0, 2), (0.000269551, 1, 0, 1, 2), (0.00083265, 2, 0, 1, 2),
    (0.00155334, 0, 2, 1, 2), (0.000302683, 0, 6, 1, 2), (-0.0001843, 0, 0, 2, 2), (-0.000425399, 0, 3, 2, 2),
    (0.0000869243, 3, 3, 2, 2), (-0.0004659, 0, 6, 2, 2), (0.0000554194, 1, 6, 2, 2),
]
assert len(KT_TERMS) == 39 and len(KQ_TERMS) == 47

P_D = 0.73          # [B] Seo & Kim Table 1
Z_BLADES = 5        # ASSUMED: not in any accessible S-175 source
AE_A0 = 0.70        # ASSUMED: not in any accessible S-175 source
D_PROP = 6.507      # [B]


def poly(terms, j, pd, ae, z):
    return sum(c * j**s * pd**t * ae**u * z**v for c, s, t, u, v in terms)


def kt(j, pd=P_D, ae=AE_A0, z=Z_BLADES):
    return poly(KT_TERMS, j, pd, ae, z)


def kq(j, pd=P_D, ae=AE_A0, z=Z_BLADES):
    return poly(KQ_TERMS, j, pd, ae, z)


def zero_thrust_j(pd=P_D, ae=AE_A0, z=Z_BLADES):
    lo, hi = 0.0, 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        (lo, hi) = (mid, hi) if kt(mid, pd, ae, z) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def solve3(a, b):
    """Gaussian elimination for a 3x3 system."""
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for i in range(3):
        p = max(range(i, 3), key=lambda r: abs(m[r][i]))
        m[i], m[p] = m[p], m[i]
        for r in range(3):
            if r != i:
                f = m[r][i] / m[i][i]
                for c in range(4):
                    m[r][c] -= f * m[i][c]
    return [m[i][3] / m[i][i] for i in range(3)]


def quad_fit(f, j_max, n=400):
    js = [j_max * i / n for i in range(n + 1)]
    a = [[sum(j ** (p + q) for j in js) for q in range(3)] for p in range(3)]
    b = [sum(f(j) * j**p for j in js) for p in range(3)]
    c = solve3(a, b)
    err = max(abs(f(j) - (c[0] + c[1] * j + c[2] * j * j)) for j in js)
    return c, err


# ---- 2. Fujii ----
def fujii(aspect):
    return 6.13 * aspect / (aspect + 2.25)


# ---- 3. Kijima et al. (1990), even keel ----
def kijima(L_, B_, d_, cb, m_nd, mx_nd, beta_max=0.35, r_max=0.8):
    k = 2 * d_ / L_
    cbl = cb * B_ / L_
    y_b = 0.5 * math.pi * k + 1.4 * cbl
    y_r = m_nd + mx_nd - 1.5 * cbl          # Kijima: Y'r - (m' + m'x) = -1.5 Cb B/L
    n_b = k
    n_r = -0.54 * k + k * k
    y_bb = 2.5 * d_ * (1 - cb) / B_ + 0.5
    y_rr = 0.343 * d_ * cb / B_ - 0.07
    y_bbr = 1.5 * d_ * cb / B_ - 0.65
    y_brr = 5.95 * d_ * (1 - cb) / B_
    n_bb = -0.96 * d_ * (1 - cb) / B_ + 0.066
    n_rr = 0.5 * cbl - 0.09
    n_bbr = -(57.5 * cbl**2 - 18.4 * cbl + 1.6)
    n_brr = -(0.5 * d_ * cb / B_ - 0.05)
    cube_b = 7.0 / (6.0 * beta_max)   # a b|b| ~ (7 a / (6 b_m)) b^3
    cube_r = 7.0 / (6.0 * r_max)
    kij = dict(y_b=y_b, y_r=y_r, n_b=n_b, n_r=n_r, y_bb=y_bb, y_rr=y_rr, y_bbr=y_bbr, y_brr=y_brr, n_bb=n_bb,
               n_rr=n_rr, n_bbr=n_bbr, n_brr=n_brr)
    # beta = -v': odd powers of v change sign
    mmg = dict(
        y_v=-y_b, y_r=y_r, y_vvv=-y_bb * cube_b, y_vvr=y_bbr, y_vrr=-y_brr, y_rrr=y_rr * cube_r,
        n_v=-n_b, n_r=n_r, n_vvv=-n_bb * cube_b, n_vvr=n_bbr, n_vrr=-n_brr, n_rrr=n_rr * cube_r,
    )
    return kij, mmg


# ---- 4. Roll damping, Kawahara-Maekawa-Ikeda simplified formula ----
def ikeda_viscous(phi_deg, omega, u, og, bk_b, bk_l):
    """Nondimensional B44 parts, B^ = B44 / (rho V B^2) sqrt(B / (2 g)); og + downward from the waterline."""
    nu = 1.14e-6
    bd = B / D_RAFT
    ogd = og / D_RAFT
    phi = math.radians(phi_deg)
    tw = 2 * math.pi / omega
    omd = omega * math.sqrt(B / 2 / G)
    # friction (Kato), with Ikeda's speed factor
    rf = D_RAFT * ((0.887 + 0.145 * CB) * (1.7 + CB * bd) - 2.0 * ogd) / math.pi
    sf = L * (1.75 * D_RAFT + CB * B)
    cf = 1.328 * ((3.22 * rf**2 * phi**2) / (tw * nu)) ** -0.5
    bf = 4.0 / 3.0 / math.pi * RHO * sf * rf**3 * phi * omega * cf
    bf_hat = bf / (RHO * L * B**3 * D_RAFT * CB) * math.sqrt(B / 2 / G) * (1 + 4.1 * u / (omega * L))
    # eddy, with Ikeda's speed factor
    fe1 = (-0.0182 * CB + 0.0155) * (bd - 1.8) ** 3
    fe2 = -79.414 * CB**4 + 215.695 * CB**3 - 215.883 * CB**2 + 93.894 * CB - 14.848
    ae = fe1 + fe2
    be1 = (3.98 * CB - 5.1525) * (-0.2 * bd + 1.6) * ogd * ((0.9717 * CB**2 - 1.55 * CB + 0.723) * ogd
                                                            + 0.04567 * CB + 0.9408)
    be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * CB**3 + 443.7 * CB**2 - 283.3 * CB + 59.6
    be3 = -15 * CB * bd + 46.5 * CB + 11.2 * bd - 28.6
    cr = ae * math.exp(be1 + be2 * CM**be3)
    be_hat0 = 4.0 * omd * phi / (3.0 * math.pi * CB * bd**3) * cr
    kk = omega * L / u if u > 0 else float("inf")
    be_hat = be_hat0 * ((0.04 * kk) ** 2 / (1 + (0.04 * kk) ** 2) if u > 0 else 1.0)
    # bilge keels
    lbkl, bbkb = bk_l / L, bk_b / B
    fbk1 = (-0.3651 * CB + 0.3907) * (bd - 2.83) ** 2 - 2.21 * CB + 2.632
    fbk2 = 0.00255 * phi_deg**2 + 0.122 * phi_deg + 0.4794
    fbk3 = (-0.8913 * bbkb**2 - 0.0733 * bbkb) * lbkl**2 + (5.2857 * bbkb**2 - 0.01185 * bbkb + 0.00189) * lbkl
    abk = fbk1 * fbk2 * fbk3
    bbk1 = (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phi_deg**2 - 0.0425 * phi_deg - 1.86) * ogd
    bbk2 = -15.0 * bbkb + 1.2 * CB - 0.1 * bd - 0.0657 * ogd**2 + 0.0586 * ogd + 1.6164
    bbk3 = 2.5 * ogd + 15.75
    bbk_hat = abk * math.exp(bbk1 + bbk2 * CM**bbk3) * omd
    return bf_hat, be_hat, bbk_hat, be_hat0


def main():
    print("# S-175 condition A: estimated coefficients [C] (tools/scripts/s175_coefficients.py)\n")
    m_nd = VOL / (0.5 * L * L * D_RAFT)
    mx_nd = 0.004384  # S1 transcription (s175.yaml added_mass.m_x)
    print(f"U(Fn 0.15) = {U:.4f} m/s, m' = V/(0.5 L^2 d) = {m_nd:.5f}")

    print("\n## 1. Propeller: Wageningen B-series, P/D %.2f, Z %d (assumed), AE/A0 %.2f (assumed)" % (P_D, Z_BLADES, AE_A0))
    j0 = zero_thrust_j()
    print(f"K_T(0) = {kt(0):.5f}, K_Q(0) = {kq(0):.6f}, K_T = 0 at J = {j0:.4f}")
    ckt, ekt = quad_fit(kt, j0)
    ckq, ekq = quad_fit(kq, j0)
    print(f"k_t fit [0, {j0:.3f}]: [{ckt[0]:.5f}, {ckt[1]:.5f}, {ckt[2]:.5f}], max |error| {ekt:.5f}")
    print(f"k_q fit [0, {j0:.3f}]: [{ckq[0]:.6f}, {ckq[1]:.6f}, {ckq[2]:.6f}], max |error| {ekq:.6f}")
    for j in (0.0, 0.2, 0.4, 0.5, 0.6, 0.7):
        print(f"  J {j:.1f}: K_T {kt(j):.4f} (fit {ckt[0] + ckt[1] * j + ckt[2] * j * j:.4f}), 10K_Q {10 * kq(j):.4f},"
              f" eta0 {j * kt(j) / (2 * math.pi * kq(j)) if kq(j) > 0 else float('nan'):.3f}")
    print("  sensitivity of the zero-thrust J and K_T(0.5) to the assumed blade data:")
    for z, ae in ((4, 0.55), (4, 0.70), (5, 0.55), (5, 0.70), (5, 0.85), (6, 0.70)):
        print(f"    Z {z}, AE/A0 {ae:.2f}: K_T(0) {kt(0, P_D, ae, z):.4f}, K_T(0.5) {kt(0.5, P_D, ae, z):.4f},"
              f" J0 {zero_thrust_j(P_D, ae, z):.3f}")
    print("  for comparison, P/D 1.0 (Z 5, AE/A0 0.73):"
          f" K_T(0) {kt(0, 1.0, 0.73, 5):.4f}, J0 {zero_thrust_j(1.0, 0.73, 5):.3f}")

    print("\n## 2. Rudder (Seo & Kim Table 1: A_R 32.46 m^2, Lambda 1.83)")
    a_r, lam = 32.46, 1.83
    span = math.sqrt(lam * a_r)
    print(f"f_alpha = 6.13*1.83/(1.83+2.25) = {fujii(lam):.4f}; span H_R = sqrt(Lambda A_R) = {span:.4f} m;"
          f" chord = A_R/H_R = {a_r / span:.4f} m; eta = D/H_R = {D_PROP / span:.4f}")

    print("\n## 3. Hull derivatives, Kijima et al. (1990), even keel")
    kij, mmg = kijima(L, B, D_RAFT, CB, m_nd, mx_nd)
    print("Kijima (beta form): " + ", ".join(f"{k} {v:.5f}" for k, v in kij.items()))
    print("MMG cubic form (beta_m 0.35 rad, r'_m 0.8):")
    for k, v in mmg.items():
        print(f"  {k}: {v:.5f}")
    for bm, rm in ((0.25, 0.8), (0.5, 0.8), (0.35, 0.6), (0.35, 1.0)):
        _, alt = kijima(L, B, D_RAFT, CB, m_nd, mx_nd, bm, rm)
        print(f"  with beta_m {bm}, r'_m {rm}: y_vvv {alt['y_vvv']:.4f}, n_vvv {alt['n_vvv']:.4f},"
              f" y_rrr {alt['y_rrr']:.4f}, n_rrr {alt['n_rrr']:.4f}")
    # check of the method on a ship with a published captive-test set: KVLCC2 (Yasukawa & Yoshimura 2015)
    kv_m = 312600 / (0.5 * 320**2 * 20.8)
    _, kv = kijima(320, 58, 20.8, 0.81, kv_m, 0.022)
    pub = dict(y_v=-0.315, y_r=0.083, n_v=-0.137, n_r=-0.049, y_vvv=-1.607, y_vvr=0.379, y_vrr=-0.391,
               y_rrr=0.008, n_vvv=-0.030, n_vvr=-0.294, n_vrr=0.055, n_rrr=-0.013)
    print("Method check on KVLCC2 (Kijima estimate vs Yasukawa & Yoshimura 2015 captive tests):")
    print("  " + ", ".join(f"{k} {kv[k]:.3f}/{pub[k]:.3f}" for k in pub))

    print("\n## 4. Roll damping at phi_a 5 deg, omega 0.346 rad/s, U %.3f m/s" % U)
    mass = RHO * VOL
    jxx = 3.2997e8  # s175.yaml roll.j_xx
    i_tot = mass * KXX**2 + jxx
    w_gm = mass * G * GM
    b_crit = 2 * math.sqrt(i_tot * w_gm)
    scale = RHO * VOL * B**2 * math.sqrt(2 * G / B)  # B44 = B^ * scale
    og = -(KG - D_RAFT)  # G is 0.05 m above the waterline: OG = -0.05 m (positive down)
    for phi in (2.0, 5.0, 10.0):
        bf, be, bbk, be0 = ikeda_viscous(phi, 0.346, U, og, 0.35, 52.5)
        b_visc = (bf + be + bbk) * scale
        print(f"  phi_a {phi:4.1f} deg: B^F {bf:.5f}, B^E {be:.5f} (zero speed {be0:.5f}), B^BK {bbk:.5f};"
              f" viscous B44 {b_visc:.4e} N m s = zeta {b_visc / b_crit:.4f}")
    bf, be, bbk, _ = ikeda_viscous(5.0, 0.346, U, og, 0.35, 52.5)
    b_visc = (bf + be + bbk) * scale
    b_wave = 2.105e6  # VERES potential B44 at omega 0.3491 rad/s (s175_reference.md 5.2)
    zeta_lift = 0.0160
    zeta = zeta_lift + (b_visc + b_wave) / b_crit
    print(f"  critical 2 sqrt(I W GM) = {b_crit:.4e} N m s; wave (VERES) B44 {b_wave:.3e} -> zeta {b_wave / b_crit:.4f}")
    print(f"  total damping ratio = lift {zeta_lift} + viscous {b_visc / b_crit:.4f} + wave {b_wave / b_crit:.4f}"
          f" = {zeta:.4f}")


if __name__ == "__main__":
    main()
