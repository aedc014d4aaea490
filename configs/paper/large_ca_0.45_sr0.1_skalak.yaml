# Das & Thaokar, Figs. 7 and 8 (and the t_H = 1 curve of Fig. 16): Skalak capsule, Ca = 0.45,
# sigma_r = 0.1, C_m = 50, G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: shapes at t = 10 (oblate), 23, 50 (onset of biconcavity), 75 (biconcave), 120 (squaring),
# 150 (hexagonal), steady prolate; tensions T_s, T_phi in the insets of Fig. 8
# (snapshots every 5: t = 23 is drawn as the nearest, 25).
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.45, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 3000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/large_ca_0.45_sr0.1_skalak, every: 5.0}
