# Das & Thaokar, Fig. 17 e-h: Skalak capsule, t_H = 10, Ca = 0.8, sigma_r = 0.1, C_m = 50,
# G_m = 0, eps_r = 1, kappa_b = 0.001.
# Paper: squaring but no biconcave or hexagonal shapes (t = 0, 78, 230, inf; snapshots every 5
# draw t = 80 for 78); larger Ca made the paper's code fail at the square corners.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 10.0}
field: {model: capacitor, ca: 0.8, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 3000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig17_th10_ca0.8_sr0.1_skalak, every: 5.0}
