# Das & Thaokar, Fig. 15: shapes of a Skalak capsule with a conducting membrane, G_m = 10,
# Ca = 0.45, sigma_r = 0.1, C_m = 50, eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: shapes at t = 0, 30, 110, inf; the steady state is oblate (prolate for G_m = 0).
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.45, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 10.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 1000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig15_gm10_ca0.45_sr0.1_skalak, every: 5.0}
