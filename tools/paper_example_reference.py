#!/usr/bin/env python3
"""Independent derivation of the paper example (Lawrence & Whorton, Sec. V.B, Fig. 4).

Pure Python (math only) so that it shares no code with the C++ library. It
 1. computes the mass properties and orbit of the 3 kg, 40 m^2 sailcraft at 700 km,
 2. calibrates tau_am and tau_sm from the three facts the paper states
    (docs/corrections.md §14) and prints the density rho and specular fraction f_s they
    imply for C_D = 2.2 (only the product rho*C_D is fixed by the facts),
 3. prints the reference values the C++ tests compare against.

Derivation used for the reference values (written out here, not taken from the code):
  With n = (-sin b sin p, sin b cos p, cos b) in L = (r, v, o) and the effective potential
  U(n) = Psi_a + Psi_s + Psi_g + 1/2 w_o^2 I_T (o.n)^2 - w_o w_n I_n (o.n)
  (V_2 of Eq. 34 with docs/corrections.md §7-8 at fixed w_n), every type III branch satisfies
  w_n/w_o = cos b * K / (w_o^2 I_n) with
     III.A.1: K = w_o^2 I_T + tau_am - tau_sm sgn(cos b)
     III.A.2: K = w_o^2 I_T - tau_am - tau_sm sgn(cos b)
     III.B  : K = w_o^2 I_T - 3 tau_gm - tau_sm sgn(cos b).
Run:  python3 tools/paper_example_reference.py
"""
import math

MU = 3.986004418e14       # m^3/s^2, Earth
R_E = 6378137.0           # m
P_SUN = 4.56e-6           # N/m^2 at 1 AU

# --- design (paper Sec. V.B)
A_s, m_sail, m_bus, r_c, h = 40.0, 1.7, 1.3, 0.095, 700e3
M = m_sail + m_bus
side2 = A_s                                     # side^2 of the square sail
I_n = m_sail * side2 / 6.0                      # thin square plate about its normal
# transverse: plate about an in-plane centroidal axis + parallel-axis terms of plate
# (at r_c from the c.m.) and bus (at d - r_c, where m_bus d = M r_c)
d_bus = M * r_c / m_bus
I_T = m_sail * side2 / 12.0 + m_sail * r_c**2 + m_bus * (d_bus - r_c)**2
a = R_E + h
w_o = math.sqrt(MU / a**3)
v = math.sqrt(MU / a)
tau_gm = w_o**2 * (I_n - I_T)
S = w_o**2 * I_n                                # torque scale

# --- calibration: (i) largest upper end of (31) = III.A.1+ end = 0.72;
#                  (ii) III.A.2 (cos b > 0) at b = 0.524 needs w_n/w_o = -1.036.
t = I_T / I_n
c0 = math.cos(0.524)
# (i):  t + A - s = 0.72 ;  (ii): c0 (t - A - s) = -1.036   (A, s normalized by S)
A_n = 0.5 * (0.72 + 1.036 / c0)
s_n = t + A_n - 0.72
tau_am, tau_sm = A_n * S, s_n * S
C_D = 2.2
rho = tau_am / (0.5 * r_c * C_D * v**2 * A_s)
f_s = 1.0 - tau_sm / (r_c * P_SUN * A_s)

def ends(tam, tsm):
    """Upper/lower ends (31a-f) in w_n/w_o, keyed by (family, sign cos b)."""
    k = {('III.A.1', +1): t + tam - tsm, ('III.A.1', -1): t + tam + tsm,
         ('III.A.2', +1): t - tam - tsm, ('III.A.2', -1): t - tam + tsm,
         ('III.B', +1): t - 3 * (1 - t) - tsm, ('III.B', -1): t - 3 * (1 - t) + tsm}
    return {key: key[1] * val for key, val in k.items()}

print(f"I_n = {I_n:.17g} kg m^2\nI_T = {I_T:.17g} kg m^2\nomega_o = {w_o:.17g} rad/s")
print(f"v = {v:.17g} m/s\ntau_gm = {tau_gm:.17g} N m")
print(f"tau_am = {tau_am:.17g} N m   ({A_n:.12g} w_o^2 I_n)")
print(f"tau_sm = {tau_sm:.17g} N m   ({s_n:.12g} w_o^2 I_n)")
print(f"implied density (C_D = {C_D}) rho = {rho:.17g} kg/m^3")
print(f"implied specular fraction f_s = {f_s:.17g}")
E = ends(A_n, s_n)
for key, val in sorted(E.items()):
    print(f"  end (31) {key[0]:8s} {'+' if key[1] > 0 else '-'}: {val:.12f}")
# (iii) III.A.1 with cos b < 0 at -1.036
cb = -1.036 / (t + A_n + s_n)
print(f"(iii) III.A.1- at -1.036: beta = {math.acos(cb):.12f} rad")
# Type I stability boundaries (57), (58) in w_n/w_o (first conditions bind here)
print(f"I.A stable for w > {A_n - s_n + t:.12f} (57a) and w > {-(s_n + 3 - 4 * t):.12f} (57b)")
print(f"I.B stable for w < {-(A_n + s_n + t):.12f} (58)")
# Stable set per type III branch (independent of spin): (62)-(64) first and second
def stable(fam, sg):
    if fam == 'III.A.1':
        return A_n - s_n * sg + t > 0 and A_n + 3 * (1 - t) > 0
    if fam == 'III.A.2':
        return -A_n - s_n * sg + t > 0 and -A_n + 3 * (1 - t) > 0
    return -s_n * sg - 3 * (1 - t) + t > 0 and -A_n - 3 * (1 - t) > 0
for key in sorted(E):
    print(f"  {key[0]:8s} {'+' if key[1] > 0 else '-'} stable: {stable(*key)}")
print(f"II.A.1 stable: {A_n - s_n + t > 0 and A_n + 3 * (1 - t) > 0}")
print(f"II.A.2 stable: {-A_n - s_n + t > 0 and -A_n + 3 * (1 - t) > 0}")

# --- Stable set on each spin interval of Fig. 4 (damped system), from the conditions above.
def stable_set(w):
    out = []
    if A_n - s_n + t - 0 < w and (s_n + 3 - 4 * t) + w > 0:
        out.append('I.A')
    if -(A_n + s_n + t) > w and (3 * (1 - t) - s_n - t) - w > 0:
        out.append('I.B')
    for key, end in sorted(E.items()):
        lo, hi = min(0.0, end), max(0.0, end)
        if lo < w < hi and stable(*key):
            out.append(f"{key[0]}{'+' if key[1] > 0 else '-'}")
    return out
cuts = sorted(set(round(c, 12) for c in [0.0] + list(E.values()) + [A_n - s_n + t, -(A_n + s_n + t)]))
pts = [cuts[0] - 0.5] + [0.5 * (a + b) for a, b in zip(cuts, cuts[1:])] + [cuts[-1] + 0.5]
print("stable sets (spin ratio: stable equilibria):")
for w in pts:
    print(f"  {w:+.6f}: {stable_set(w)}")
