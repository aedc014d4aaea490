# Das & Thaokar, Fig. 13: shapes of a Skalak capsule with C_m = 1, Ca = 0.45, sigma_r = 0.1,
# G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: oblate spheroid (t = 12) -> nearly spherical (t = 40) -> prolate steady spheroid; no
# squaring or biconcave shapes at low capacitance.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.45, sigma_r: 0.1, eps_r: 1.0, c_m: 1.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 1000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig13_cm1_ca0.45_sr0.1_skalak, every: 2.0}
